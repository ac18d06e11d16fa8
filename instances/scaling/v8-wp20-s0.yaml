name: v8-wp20-s0
size: [200.0, 200.0]
units: {distance: mi, time: h}
vehicles:
- id: uav1
  start: [137.11, 165.37]
  heading: 230.9
  speed: 107.8
  turn_radius: 1.13
- id: uav2
  start: [72.02, 184.4]
  heading: 264.7
  speed: 141.8
  turn_radius: 1.31
- id: uav3
  start: [105.56, 167.88]
  heading: 243.3
  speed: 104.0
  turn_radius: 1.03
- id: uav4
  start: [138.32, 78.35]
  heading: 169.2
  speed: 144.3
  turn_radius: 1.13
- id: uav5
  start: [53.63, 23.72]
  heading: 157.8
  speed: 145.5
  turn_radius: 1.49
- id: uav6
  start: [16.62, 66.86]
  heading: 8.8
  speed: 129.3
  turn_radius: 1.14
- id: uav7
  start: [137.16, 120.59]
  heading: 229.4
  speed: 100.3
  turn_radius: 1.24
- id: uav8
  start: [171.42, 29.86]
  heading: 24.4
  speed: 134.5
  turn_radius: 1.21
waypoints:
- id: w1
  center: [124.8, 111.89]
  radius: 1.86
  window: [0.4753, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w2
  center: [146.37, 119.68]
  radius: 1.6
  window: [0.4115, 0.4744]
  heading: [162.2, 338.1]
  forbidden_vehicles: []
- id: w3
  center: [97.7, 66.46]
  radius: 1.6
  window: [0.6863, 0.7464]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w4
  center: [88.64, 162.27]
  radius: 2.65
  window: [1.0485, null]
  heading: [169.4, 262.0]
  forbidden_vehicles: [uav3]
- id: w5
  center: [77.86, 147.7]
  radius: 2.22
  window: [1.4153, 1.4855]
  heading: [0.0, 360.0]
  forbidden_vehicles: [uav5]
- id: w6
  center: [63.88, 157.33]
  radius: 0.84
  window: [1.177, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: [uav1]
- id: w7
  center: [169.0, 181.74]
  radius: 1.45
  window: [0.5479, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w8
  center: [136.6, 55.03]
  radius: 1.14
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w9
  center: [131.52, 154.24]
  radius: 1.82
  window: [0.0193, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w10
  center: [113.6, 92.34]
  radius: 1.09
  window: [0.0, null]
  heading: [190.0, 266.7]
  forbidden_vehicles: []
- id: w11
  center: [29.54, 147.97]
  radius: 1.67
  window: [0.0, null]
  heading: [343.4, 78.6]
  forbidden_vehicles: []
- id: w12
  center: [55.77, 66.31]
  radius: 0.88
  window: [0.3597, 0.4011]
  heading: [0.0, 360.0]
  forbidden_vehicles: [uav1, uav7]
- id: w13
  center: [62.18, 54.19]
  radius: 0.92
  window: [0.0, 0.4756]
  heading: [55.8, 117.9]
  forbidden_vehicles: []
- id: w14
  center: [88.45, 84.09]
  radius: 1.6
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w15
  center: [111.35, 101.23]
  radius: 0.91
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: [uav1]
- id: w16
  center: [158.2, 126.98]
  radius: 1.26
  window: [0.2131, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w17
  center: [169.98, 153.44]
  radius: 1.81
  window: [0.3022, 0.9401]
  heading: [11.2, 125.5]
  forbidden_vehicles: []
- id: w18
  center: [37.19, 51.79]
  radius: 1.73
  window: [1.119, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w19
  center: [117.3, 67.59]
  radius: 2.92
  window: [1.2161, 1.7716]
  heading: [107.8, 167.6]
  forbidden_vehicles: [uav2]
- id: w20
  center: [92.52, 158.81]
  radius: 2.94
  window: [0.0, 0.4983]
  heading: [256.3, 343.2]
  forbidden_vehicles: [uav4]
relative:
- {from: w19, to: w7, min: null, max: -0.4094}
- {from: w19, to: w5, min: null, max: 0.147}
- {from: w18, to: w17, min: -1.2, max: -0.6355}
- {from: w6, to: w20, min: null, max: -1.0215}
cost:
  base: 1.0
  gaussians:
  - center: [174.27, 95.4]
    height: 17.81
    sigma: [29.83, 14.68]
    correlation: 0.12
  - center: [150.3, 47.56]
    height: 7.78
    sigma: [12.44, 25.76]
    correlation: -0.48
  - center: [116.45, 131.64]
    height: 6.39
    sigma: [8.82, 19.26]
    correlation: -0.03
  - center: [114.68, 29.62]
    height: 17.9
    sigma: [27.77, 8.47]
    correlation: 0.17
  - center: [98.06, 191.34]
    height: 6.01
    sigma: [15.87, 25.85]
    correlation: 0.11
  - center: [168.43, 163.11]
    height: 9.35
    sigma: [20.45, 10.75]
    correlation: 0.28
keepouts:
- - [37.27, 109.74]
  - [30.72, 94.92]
  - [45.21, 99.26]
- - [54.7, 83.69]
  - [49.87, 109.05]
  - [37.29, 94.54]
objective: {makespan_weight: 0.0}
