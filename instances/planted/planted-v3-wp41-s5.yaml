name: planted-v3-wp41-s5
size: [200.0, 200.0]
units: {distance: mi, time: h}
vehicles:
- id: uav1
  start: [102.64, 63.16]
  heading: 19.4
  speed: 140.3
  turn_radius: 1.4
- id: uav2
  start: [21.79, 22.39]
  heading: 359.7
  speed: 119.2
  turn_radius: 1.2
- id: uav3
  start: [88.81, 181.56]
  heading: 323.2
  speed: 132.6
  turn_radius: 1.12
waypoints:
- id: w1
  center: [76.91, 149.79]
  radius: 2.72
  window: [0.2302, 0.4546]
  heading: [217.2, 19.5]
  forbidden_vehicles: []
- id: w2
  center: [81.63, 74.33]
  radius: 1.12
  window: [1.5826, 3.2406]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w3
  center: [68.89, 60.54]
  radius: 2.2
  window: [4.1825, 4.2986]
  heading: [211.7, 265.4]
  forbidden_vehicles: []
- id: w4
  center: [83.34, 48.15]
  radius: 1.11
  window: [4.239, 4.4297]
  heading: [0.0, 360.0]
  forbidden_vehicles: [uav2, uav3]
- id: w5
  center: [100.2, 52.19]
  radius: 1.16
  window: [0.0, null]
  heading: [5.8, 78.2]
  forbidden_vehicles: []
- id: w6
  center: [101.03, 142.3]
  radius: 1.99
  window: [1.8296, null]
  heading: [20.1, 95.7]
  forbidden_vehicles: [uav1]
- id: w7
  center: [75.5, 110.52]
  radius: 0.96
  window: [3.5165, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w8
  center: [44.85, 35.19]
  radius: 2.5
  window: [1.0297, null]
  heading: [192.1, 300.5]
  forbidden_vehicles: [uav1, uav2]
- id: w9
  center: [108.75, 121.17]
  radius: 2.97
  window: [2.8889, 3.0644]
  heading: [230.8, 304.3]
  forbidden_vehicles: [uav3]
- id: w10
  center: [99.71, 66.78]
  radius: 2.91
  window: [0.6873, 0.8629]
  heading: [291.7, 71.4]
  forbidden_vehicles: []
- id: w11
  center: [75.38, 143.63]
  radius: 1.67
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w12
  center: [48.9, 93.98]
  radius: 2.9
  window: [0.3228, 2.6597]
  heading: [126.3, 234.2]
  forbidden_vehicles: []
- id: w13
  center: [74.11, 137.3]
  radius: 1.96
  window: [1.4868, 1.6376]
  heading: [113.5, 169.4]
  forbidden_vehicles: []
- id: w14
  center: [95.68, 117.76]
  radius: 0.52
  window: [1.605, 3.4066]
  heading: [106.6, 246.1]
  forbidden_vehicles: []
- id: w15
  center: [105.87, 97.94]
  radius: 0.91
  window: [0.0, null]
  heading: [22.7, 170.8]
  forbidden_vehicles: []
- id: w16
  center: [135.99, 145.17]
  radius: 0.77
  window: [2.0412, 2.2995]
  heading: [158.7, 322.9]
  forbidden_vehicles: [uav2]
- id: w17
  center: [74.21, 113.36]
  radius: 1.64
  window: [0.0, null]
  heading: [25.3, 135.2]
  forbidden_vehicles: [uav3]
- id: w18
  center: [68.56, 85.34]
  radius: 2.44
  window: [5.9364, 7.4333]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w19
  center: [50.77, 77.98]
  radius: 1.67
  window: [0.8782, 1.09]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w20
  center: [29.91, 44.16]
  radius: 1.83
  window: [4.3035, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: [uav1, uav2]
- id: w21
  center: [119.79, 173.37]
  radius: 2.21
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: [uav1]
- id: w22
  center: [78.39, 95.61]
  radius: 2.67
  window: [0.6631, 3.0185]
  heading: [0.0, 360.0]
  forbidden_vehicles: [uav2]
- id: w23
  center: [29.46, 110.25]
  radius: 0.86
  window: [0.872, 2.9168]
  heading: [307.1, 13.7]
  forbidden_vehicles: []
- id: w24
  center: [104.41, 86.38]
  radius: 1.55
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w25
  center: [120.55, 150.87]
  radius: 0.99
  window: [1.2469, null]
  heading: [287.9, 97.0]
  forbidden_vehicles: []
- id: w26
  center: [56.31, 94.39]
  radius: 1.62
  window: [0.3636, 1.5718]
  heading: [235.1, 319.1]
  forbidden_vehicles: []
- id: w27
  center: [92.51, 113.51]
  radius: 0.88
  window: [4.9452, 6.4707]
  heading: [186.0, 285.0]
  forbidden_vehicles: [uav2]
- id: w28
  center: [58.8, 148.37]
  radius: 1.72
  window: [0.6594, 0.8558]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w29
  center: [63.27, 55.69]
  radius: 0.5
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: [uav2]
- id: w30
  center: [52.19, 39.82]
  radius: 1.89
  window: [0.0, null]
  heading: [0.6, 40.2]
  forbidden_vehicles: []
- id: w31
  center: [82.39, 16.89]
  radius: 1.08
  window: [0.0, null]
  heading: [251.8, 49.2]
  forbidden_vehicles: [uav2, uav3]
- id: w32
  center: [119.9, 112.65]
  radius: 2.53
  window: [3.4921, 3.5737]
  heading: [251.3, 13.0]
  forbidden_vehicles: []
- id: w33
  center: [113.42, 159.34]
  radius: 1.72
  window: [1.8304, 4.0206]
  heading: [262.6, 311.6]
  forbidden_vehicles: []
- id: w34
  center: [56.16, 37.57]
  radius: 2.31
  window: [0.98, null]
  heading: [47.6, 219.3]
  forbidden_vehicles: []
- id: w35
  center: [83.29, 102.87]
  radius: 2.14
  window: [1.7542, 2.5847]
  heading: [323.1, 19.8]
  forbidden_vehicles: []
- id: w36
  center: [52.47, 135.93]
  radius: 1.04
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w37
  center: [105.09, 169.13]
  radius: 0.87
  window: [5.2004, null]
  heading: [300.4, 63.7]
  forbidden_vehicles: []
- id: w38
  center: [88.82, 21.44]
  radius: 1.05
  window: [3.2103, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w39
  center: [91.71, 63.56]
  radius: 0.77
  window: [2.1928, 4.7586]
  heading: [232.1, 286.5]
  forbidden_vehicles: []
- id: w40
  center: [77.74, 108.47]
  radius: 1.71
  window: [3.6126, 5.4541]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w41
  center: [131.61, 160.08]
  radius: 1.39
  window: [5.2569, 6.0196]
  heading: [187.0, 351.8]
  forbidden_vehicles: []
relative:
- {from: w29, to: w15, min: -0.243, max: null}
- {from: w35, to: w9, min: 0.7852903824267026, max: 0.7852903824267026}
- {from: w19, to: w16, min: null, max: 2.5682}
- {from: w18, to: w21, min: null, max: -2.6289}
cost:
  base: 1.0
  gaussians:
  - center: [43.9, 186.14]
    height: 6.9
    sigma: [12.35, 24.51]
    correlation: 0.09
  - center: [103.34, 114.18]
    height: 3.99
    sigma: [8.62, 29.49]
    correlation: 0.24
  - center: [122.93, 112.14]
    height: 6.23
    sigma: [9.76, 20.02]
    correlation: -0.59
  - center: [5.54, 68.65]
    height: 12.54
    sigma: [28.31, 16.86]
    correlation: -0.23
  - center: [190.93, 59.48]
    height: 10.66
    sigma: [17.46, 7.06]
    correlation: -0.47
  - center: [1.64, 158.81]
    height: 8.83
    sigma: [22.34, 16.71]
    correlation: -0.01
keepouts:
- - [146.77, 74.91]
  - [168.23, 81.2]
  - [152.22, 94.57]
- - [165.39, 41.02]
  - [168.64, 68.07]
  - [146.68, 53.91]
objective: {makespan_weight: 0.0}
