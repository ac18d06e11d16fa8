name: v8-wp20-s3
size: [200.0, 200.0]
units: {distance: mi, time: h}
vehicles:
- id: uav1
  start: [85.37, 43.02]
  heading: 73.7
  speed: 133.5
  turn_radius: 1.42
- id: uav2
  start: [101.42, 110.54]
  heading: 99.2
  speed: 135.6
  turn_radius: 1.49
- id: uav3
  start: [72.69, 162.22]
  heading: 15.1
  speed: 116.7
  turn_radius: 1.21
- id: uav4
  start: [40.01, 182.15]
  heading: 162.4
  speed: 111.8
  turn_radius: 1.02
- id: uav5
  start: [83.47, 77.03]
  heading: 193.0
  speed: 119.6
  turn_radius: 1.11
- id: uav6
  start: [178.05, 30.3]
  heading: 269.1
  speed: 119.1
  turn_radius: 1.39
- id: uav7
  start: [83.23, 27.04]
  heading: 8.2
  speed: 136.9
  turn_radius: 1.22
- id: uav8
  start: [44.29, 14.43]
  heading: 160.7
  speed: 144.5
  turn_radius: 1.07
waypoints:
- id: w1
  center: [93.34, 163.93]
  radius: 0.62
  window: [2.0191, 2.0614]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w2
  center: [83.83, 174.13]
  radius: 2.22
  window: [1.1303, null]
  heading: [54.6, 212.3]
  forbidden_vehicles: []
- id: w3
  center: [45.92, 171.61]
  radius: 0.85
  window: [1.7731, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w4
  center: [51.54, 61.78]
  radius: 0.94
  window: [0.0, 0.7693]
  heading: [131.3, 196.7]
  forbidden_vehicles: []
- id: w5
  center: [83.64, 46.54]
  radius: 2.41
  window: [0.0, 0.4193]
  heading: [37.9, 114.0]
  forbidden_vehicles: []
- id: w6
  center: [150.01, 173.36]
  radius: 2.43
  window: [1.3446, 1.9462]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w7
  center: [134.87, 169.39]
  radius: 2.73
  window: [0.3546, null]
  heading: [21.3, 132.1]
  forbidden_vehicles: []
- id: w8
  center: [146.39, 137.53]
  radius: 2.58
  window: [0.5505, 1.2635]
  heading: [9.3, 102.8]
  forbidden_vehicles: []
- id: w9
  center: [135.53, 163.61]
  radius: 2.2
  window: [0.5237, 0.9664]
  heading: [213.3, 252.8]
  forbidden_vehicles: []
- id: w10
  center: [95.08, 79.9]
  radius: 2.8
  window: [0.0781, 0.6314]
  heading: [303.6, 83.2]
  forbidden_vehicles: []
- id: w11
  center: [29.2, 113.27]
  radius: 0.65
  window: [0.6927, 1.4405]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w12
  center: [30.74, 70.28]
  radius: 0.89
  window: [0.1664, 0.8037]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w13
  center: [37.26, 178.86]
  radius: 0.85
  window: [1.726, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w14
  center: [116.4, 129.98]
  radius: 1.85
  window: [0.8818, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w15
  center: [119.84, 142.01]
  radius: 0.86
  window: [0.0, 0.7024]
  heading: [40.9, 201.1]
  forbidden_vehicles: []
- id: w16
  center: [80.13, 180.56]
  radius: 1.35
  window: [0.0, null]
  heading: [325.1, 11.1]
  forbidden_vehicles: []
- id: w17
  center: [128.86, 166.64]
  radius: 1.99
  window: [0.9316, 1.0131]
  heading: [145.4, 310.8]
  forbidden_vehicles: [uav2]
- id: w18
  center: [54.06, 23.91]
  radius: 2.66
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w19
  center: [176.98, 170.44]
  radius: 2.24
  window: [1.1062, 1.5026]
  heading: [336.6, 91.9]
  forbidden_vehicles: []
- id: w20
  center: [160.03, 46.02]
  radius: 1.75
  window: [0.0, 0.5194]
  heading: [95.2, 145.2]
  forbidden_vehicles: []
relative:
- {from: w5, to: w9, min: null, max: 1.2387}
- {from: w17, to: w11, min: -0.2313, max: 0.3874}
- {from: w11, to: w8, min: null, max: 0.1757}
- {from: w6, to: w3, min: 0.712503182900972, max: 0.712503182900972}
cost:
  base: 1.0
  gaussians:
  - center: [14.08, 115.75]
    height: 14.52
    sigma: [15.02, 24.01]
    correlation: -0.51
  - center: [27.56, 55.2]
    height: 4.21
    sigma: [22.81, 26.35]
    correlation: 0.46
  - center: [93.63, 35.08]
    height: 4.37
    sigma: [16.28, 14.28]
    correlation: -0.51
  - center: [160.4, 26.85]
    height: 9.14
    sigma: [18.92, 7.61]
    correlation: -0.09
  - center: [80.94, 86.37]
    height: 18.54
    sigma: [22.02, 19.52]
    correlation: -0.11
  - center: [8.97, 143.82]
    height: 18.15
    sigma: [19.36, 10.15]
    correlation: 0.18
keepouts:
- - [178.76, 75.84]
  - [165.1, 66.2]
  - [184.41, 54.65]
- - [165.1, 77.58]
  - [175.84, 102.43]
  - [148.2, 99.4]
objective: {makespan_weight: 0.0}
