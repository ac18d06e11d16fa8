name: wp30-v4-s1
size: [200.0, 200.0]
units: {distance: mi, time: h}
vehicles:
- id: uav1
  start: [125.15, 45.71]
  heading: 283.7
  speed: 106.6
  turn_radius: 1.13
- id: uav2
  start: [153.39, 66.33]
  heading: 309.2
  speed: 140.1
  turn_radius: 1.13
- id: uav3
  start: [37.37, 21.36]
  heading: 199.6
  speed: 130.6
  turn_radius: 1.15
- id: uav4
  start: [117.89, 148.5]
  heading: 7.3
  speed: 121.3
  turn_radius: 1.19
waypoints:
- id: w1
  center: [105.65, 168.3]
  radius: 0.65
  window: [1.1207, null]
  heading: [35.4, 201.2]
  forbidden_vehicles: []
- id: w2
  center: [103.93, 141.71]
  radius: 1.08
  window: [0.9558, 2.4793]
  heading: [200.0, 349.8]
  forbidden_vehicles: []
- id: w3
  center: [123.84, 74.29]
  radius: 2.36
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w4
  center: [125.69, 74.13]
  radius: 1.68
  window: [0.0, null]
  heading: [358.2, 172.9]
  forbidden_vehicles: []
- id: w5
  center: [118.83, 121.09]
  radius: 2.08
  window: [0.3179, 0.4565]
  heading: [258.1, 308.2]
  forbidden_vehicles: []
- id: w6
  center: [157.28, 99.34]
  radius: 0.61
  window: [0.0, null]
  heading: [121.5, 151.7]
  forbidden_vehicles: []
- id: w7
  center: [134.71, 69.16]
  radius: 1.58
  window: [0.2496, 0.4123]
  heading: [51.6, 103.0]
  forbidden_vehicles: []
- id: w8
  center: [131.51, 155.71]
  radius: 1.89
  window: [0.9411, null]
  heading: [120.3, 201.7]
  forbidden_vehicles: []
- id: w9
  center: [70.2, 150.31]
  radius: 1.11
  window: [1.1731, 2.6235]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w10
  center: [163.62, 67.52]
  radius: 2.29
  window: [0.0, null]
  heading: [355.5, 154.9]
  forbidden_vehicles: []
- id: w11
  center: [118.43, 125.05]
  radius: 1.29
  window: [1.5288, 3.454]
  heading: [273.9, 8.9]
  forbidden_vehicles: []
- id: w12
  center: [125.5, 76.56]
  radius: 2.28
  window: [3.0679, 4.3563]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w13
  center: [151.3, 39.15]
  radius: 2.82
  window: [0.245, 1.6957]
  heading: [0.0, 360.0]
  forbidden_vehicles: [uav2]
- id: w14
  center: [153.48, 92.04]
  radius: 1.44
  window: [1.1685, 2.3342]
  heading: [74.3, 224.0]
  forbidden_vehicles: []
- id: w15
  center: [152.18, 49.55]
  radius: 2.03
  window: [3.0842, 3.2616]
  heading: [164.7, 314.6]
  forbidden_vehicles: [uav1, uav2]
- id: w16
  center: [64.68, 22.85]
  radius: 1.3
  window: [0.1397, 0.3139]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w17
  center: [100.79, 147.97]
  radius: 1.3
  window: [0.9879, 2.4943]
  heading: [202.2, 343.6]
  forbidden_vehicles: []
- id: w18
  center: [167.54, 80.56]
  radius: 2.61
  window: [0.0, null]
  heading: [309.3, 34.3]
  forbidden_vehicles: []
- id: w19
  center: [108.43, 24.93]
  radius: 1.79
  window: [0.0, null]
  heading: [6.5, 101.6]
  forbidden_vehicles: []
- id: w20
  center: [122.22, 141.77]
  radius: 1.47
  window: [1.8607, 1.9891]
  heading: [94.3, 177.5]
  forbidden_vehicles: []
- id: w21
  center: [79.92, 129.84]
  radius: 0.98
  window: [2.0726, 2.2036]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w22
  center: [131.39, 127.05]
  radius: 1.29
  window: [0.031, null]
  heading: [345.5, 150.5]
  forbidden_vehicles: []
- id: w23
  center: [142.49, 36.5]
  radius: 0.6
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: [uav1, uav2]
- id: w24
  center: [85.97, 103.68]
  radius: 1.69
  window: [4.3693, 4.5549]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w25
  center: [85.27, 48.4]
  radius: 0.61
  window: [0.0, null]
  heading: [255.0, 309.2]
  forbidden_vehicles: []
- id: w26
  center: [109.89, 136.56]
  radius: 2.51
  window: [1.4312, 1.5689]
  heading: [0.0, 360.0]
  forbidden_vehicles: [uav3]
- id: w27
  center: [102.81, 30.45]
  radius: 2.53
  window: [0.0, null]
  heading: [245.2, 53.6]
  forbidden_vehicles: []
- id: w28
  center: [128.83, 104.41]
  radius: 2.85
  window: [1.7922, 3.4771]
  heading: [0.0, 360.0]
  forbidden_vehicles: [uav1, uav4]
- id: w29
  center: [92.25, 92.59]
  radius: 2.7
  window: [1.3362, 2.9219]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w30
  center: [138.02, 135.45]
  radius: 1.25
  window: [0.1055, 2.0462]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
relative:
- {from: w18, to: w8, min: 0.5929880494613434, max: 0.5929880494613434}
- {from: w21, to: w16, min: -2.6627, max: -1.0507}
- {from: w7, to: w30, min: -0.1404, max: 1.168}
- {from: w8, to: w26, min: -0.3986, max: 0.4459}
cost:
  base: 1.0
  gaussians:
  - center: [25.32, 132.88]
    height: 16.91
    sigma: [15.86, 24.98]
    correlation: 0.43
  - center: [127.78, 124.4]
    height: 16.86
    sigma: [10.08, 18.38]
    correlation: -0.38
  - center: [60.77, 146.93]
    height: 11.91
    sigma: [6.52, 26.93]
    correlation: -0.02
  - center: [70.97, 73.21]
    height: 10.03
    sigma: [19.75, 10.78]
    correlation: 0.04
  - center: [56.98, 92.48]
    height: 8.95
    sigma: [13.92, 8.0]
    correlation: -0.27
  - center: [53.2, 66.96]
    height: 8.98
    sigma: [13.86, 13.49]
    correlation: -0.39
keepouts:
- - [24.84, 65.41]
  - [34.07, 74.14]
  - [23.24, 79.27]
- - [25.4, 169.05]
  - [38.13, 145.71]
  - [47.6, 171.47]
objective: {makespan_weight: 0.0}
