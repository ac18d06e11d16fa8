name: wp20-v4-s4
size: [200.0, 200.0]
units: {distance: mi, time: h}
vehicles:
- id: uav1
  start: [95.24, 174.78]
  heading: 81.8
  speed: 129.8
  turn_radius: 1.4
- id: uav2
  start: [138.77, 18.81]
  heading: 253.4
  speed: 107.7
  turn_radius: 1.15
- id: uav3
  start: [164.13, 174.89]
  heading: 299.7
  speed: 105.4
  turn_radius: 1.14
- id: uav4
  start: [40.99, 95.23]
  heading: 17.5
  speed: 128.2
  turn_radius: 1.09
waypoints:
- id: w1
  center: [145.08, 61.64]
  radius: 1.9
  window: [0.0, 1.2648]
  heading: [0.0, 360.0]
  forbidden_vehicles: [uav1]
- id: w2
  center: [149.14, 122.86]
  radius: 1.29
  window: [0.411, null]
  heading: [163.5, 246.2]
  forbidden_vehicles: []
- id: w3
  center: [156.96, 178.23]
  radius: 1.04
  window: [1.047, null]
  heading: [158.0, 286.9]
  forbidden_vehicles: []
- id: w4
  center: [148.65, 110.58]
  radius: 1.15
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w5
  center: [64.21, 131.08]
  radius: 1.22
  window: [0.9933, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: [uav2, uav4]
- id: w6
  center: [117.5, 54.23]
  radius: 2.09
  window: [0.0, null]
  heading: [223.1, 280.4]
  forbidden_vehicles: [uav3]
- id: w7
  center: [106.05, 176.14]
  radius: 1.85
  window: [1.7041, 2.7264]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w8
  center: [173.8, 123.25]
  radius: 2.38
  window: [0.0, 0.9881]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w9
  center: [18.78, 79.61]
  radius: 0.74
  window: [0.6147, 1.4214]
  heading: [139.2, 309.6]
  forbidden_vehicles: []
- id: w10
  center: [150.21, 135.16]
  radius: 2.1
  window: [0.6032, null]
  heading: [40.2, 179.4]
  forbidden_vehicles: []
- id: w11
  center: [154.77, 82.78]
  radius: 2.74
  window: [2.3296, 2.8118]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w12
  center: [125.74, 130.98]
  radius: 0.64
  window: [2.4471, 2.5245]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w13
  center: [33.81, 95.45]
  radius: 2.45
  window: [0.2581, null]
  heading: [147.7, 265.3]
  forbidden_vehicles: []
- id: w14
  center: [77.23, 170.65]
  radius: 0.71
  window: [0.4293, 1.1615]
  heading: [351.9, 106.6]
  forbidden_vehicles: []
- id: w15
  center: [73.2, 87.97]
  radius: 2.91
  window: [1.4704, 2.507]
  heading: [266.0, 333.3]
  forbidden_vehicles: []
- id: w16
  center: [88.17, 156.67]
  radius: 1.33
  window: [0.0, 0.989]
  heading: [163.9, 236.4]
  forbidden_vehicles: []
- id: w17
  center: [52.95, 117.17]
  radius: 1.04
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: [uav1, uav3]
- id: w18
  center: [94.17, 109.87]
  radius: 2.82
  window: [0.0, null]
  heading: [170.6, 238.0]
  forbidden_vehicles: []
- id: w19
  center: [156.26, 146.03]
  radius: 1.57
  window: [0.0, null]
  heading: [237.7, 26.9]
  forbidden_vehicles: []
- id: w20
  center: [132.24, 77.9]
  radius: 2.31
  window: [2.5593, 3.1636]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
relative:
- {from: w10, to: w2, min: -0.7549, max: null}
- {from: w18, to: w10, min: -0.3491, max: null}
- {from: w6, to: w16, min: -3.0718, max: -2.6958}
- {from: w7, to: w19, min: -0.07265185159866361, max: -0.07265185159866361}
cost:
  base: 1.0
  gaussians:
  - center: [113.72, 46.26]
    height: 16.91
    sigma: [29.63, 24.04]
    correlation: -0.46
  - center: [158.04, 77.68]
    height: 9.54
    sigma: [23.51, 18.09]
    correlation: 0.41
  - center: [189.06, 40.46]
    height: 13.0
    sigma: [12.07, 21.71]
    correlation: -0.33
  - center: [48.43, 49.8]
    height: 19.36
    sigma: [19.22, 12.21]
    correlation: -0.03
  - center: [119.49, 151.89]
    height: 13.75
    sigma: [29.97, 26.45]
    correlation: -0.46
  - center: [124.09, 79.67]
    height: 9.02
    sigma: [11.4, 17.67]
    correlation: 0.6
keepouts:
- - [107.02, 134.14]
  - [102.2, 148.54]
  - [88.63, 139.4]
- - [20.53, 35.75]
  - [20.94, 18.91]
  - [33.47, 30.35]
objective: {makespan_weight: 0.0}
