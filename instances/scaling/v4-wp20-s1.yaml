name: v4-wp20-s1
size: [200.0, 200.0]
units: {distance: mi, time: h}
vehicles:
- id: uav1
  start: [118.35, 149.97]
  heading: 193.4
  speed: 123.5
  turn_radius: 1.42
- id: uav2
  start: [145.92, 18.76]
  heading: 311.5
  speed: 121.9
  turn_radius: 1.44
- id: uav3
  start: [93.01, 17.73]
  heading: 96.1
  speed: 119.8
  turn_radius: 1.17
- id: uav4
  start: [110.08, 149.71]
  heading: 280.4
  speed: 118.2
  turn_radius: 1.38
waypoints:
- id: w1
  center: [124.14, 97.49]
  radius: 1.15
  window: [1.3662, null]
  heading: [234.9, 274.1]
  forbidden_vehicles: []
- id: w2
  center: [127.71, 58.89]
  radius: 2.19
  window: [1.8308, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w3
  center: [155.6, 149.23]
  radius: 1.53
  window: [1.5184, null]
  heading: [39.6, 210.1]
  forbidden_vehicles: []
- id: w4
  center: [149.1, 75.62]
  radius: 1.92
  window: [0.5645, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w5
  center: [112.95, 26.05]
  radius: 1.43
  window: [0.157, 0.2129]
  heading: [341.7, 38.4]
  forbidden_vehicles: []
- id: w6
  center: [174.44, 103.85]
  radius: 1.13
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w7
  center: [153.17, 43.8]
  radius: 2.91
  window: [1.5698, null]
  heading: [85.0, 223.3]
  forbidden_vehicles: []
- id: w8
  center: [132.64, 163.17]
  radius: 2.88
  window: [0.0, null]
  heading: [348.8, 25.8]
  forbidden_vehicles: []
- id: w9
  center: [184.08, 45.04]
  radius: 1.4
  window: [1.4099, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w10
  center: [143.74, 65.68]
  radius: 0.5
  window: [0.0, null]
  heading: [36.8, 134.8]
  forbidden_vehicles: []
- id: w11
  center: [159.59, 103.23]
  radius: 1.13
  window: [1.3984, null]
  heading: [68.8, 177.0]
  forbidden_vehicles: []
- id: w12
  center: [131.54, 143.39]
  radius: 1.26
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w13
  center: [156.01, 169.28]
  radius: 2.43
  window: [0.0, null]
  heading: [203.2, 308.9]
  forbidden_vehicles: [uav2, uav4]
- id: w14
  center: [167.44, 151.33]
  radius: 1.53
  window: [0.0, null]
  heading: [233.0, 16.5]
  forbidden_vehicles: [uav2, uav3]
- id: w15
  center: [180.54, 62.13]
  radius: 0.96
  window: [1.1139, null]
  heading: [261.2, 311.4]
  forbidden_vehicles: []
- id: w16
  center: [160.55, 146.25]
  radius: 2.9
  window: [0.5109, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w17
  center: [164.32, 85.5]
  radius: 2.97
  window: [1.4137, 1.4932]
  heading: [0.0, 360.0]
  forbidden_vehicles: [uav4]
- id: w18
  center: [143.41, 37.25]
  radius: 1.49
  window: [0.1448, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w19
  center: [150.42, 156.79]
  radius: 2.01
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w20
  center: [139.44, 93.61]
  radius: 2.04
  window: [0.5136, 0.7416]
  heading: [60.0, 215.1]
  forbidden_vehicles: []
relative:
- {from: w9, to: w5, min: -1.370178770880828, max: -1.370178770880828}
- {from: w9, to: w12, min: null, max: -0.3257}
- {from: w11, to: w14, min: -1.3287, max: null}
- {from: w19, to: w3, min: 1.608216593683524, max: 1.608216593683524}
cost:
  base: 1.0
  gaussians:
  - center: [77.96, 0.31]
    height: 17.98
    sigma: [7.11, 18.76]
    correlation: 0.51
  - center: [106.47, 167.74]
    height: 5.75
    sigma: [13.85, 28.41]
    correlation: 0.52
  - center: [78.1, 23.68]
    height: 6.23
    sigma: [27.43, 14.27]
    correlation: -0.38
  - center: [182.99, 185.87]
    height: 13.34
    sigma: [19.96, 12.25]
    correlation: -0.34
  - center: [0.19, 41.64]
    height: 3.09
    sigma: [20.52, 20.32]
    correlation: -0.53
  - center: [195.6, 197.55]
    height: 4.54
    sigma: [28.36, 26.86]
    correlation: -0.03
keepouts:
- - [70.67, 33.51]
  - [53.65, 38.09]
  - [56.39, 22.03]
- - [40.56, 74.85]
  - [38.2, 96.46]
  - [19.36, 85.45]
objective: {makespan_weight: 0.0}
