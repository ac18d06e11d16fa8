name: application-s8
size: [200.0, 200.0]
units: {distance: mi, time: h}
vehicles:
- id: uav1
  start: [40.06, 63.61]
  heading: 135.5
  speed: 118.5
  turn_radius: 1.14
- id: uav2
  start: [76.01, 99.44]
  heading: 68.8
  speed: 127.2
  turn_radius: 1.36
- id: uav3
  start: [27.08, 156.49]
  heading: 250.0
  speed: 102.1
  turn_radius: 1.16
waypoints:
- id: w1
  center: [159.37, 81.13]
  radius: 2.21
  window: [0.0, null]
  heading: [303.3, 104.2]
  forbidden_vehicles: []
- id: w2
  center: [42.79, 78.72]
  radius: 2.28
  window: [0.9322, 5.9234]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w3
  center: [128.33, 114.43]
  radius: 1.12
  window: [0.1219, null]
  heading: [117.4, 260.3]
  forbidden_vehicles: []
- id: w4
  center: [143.5, 94.24]
  radius: 2.69
  window: [0.0, null]
  heading: [114.5, 284.2]
  forbidden_vehicles: [uav3]
- id: w5
  center: [111.09, 108.81]
  radius: 0.83
  window: [0.0, 2.6969]
  heading: [0.0, 360.0]
  forbidden_vehicles: [uav2, uav3]
- id: w6
  center: [27.53, 49.65]
  radius: 0.59
  window: [1.4749, null]
  heading: [3.6, 119.1]
  forbidden_vehicles: []
- id: w7
  center: [134.83, 54.01]
  radius: 0.61
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w8
  center: [61.04, 132.68]
  radius: 2.05
  window: [1.5741, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w9
  center: [58.3, 120.05]
  radius: 1.46
  window: [1.2053, null]
  heading: [278.1, 126.3]
  forbidden_vehicles: []
- id: w10
  center: [66.47, 117.72]
  radius: 1.23
  window: [0.0, 2.7345]
  heading: [263.1, 16.9]
  forbidden_vehicles: []
- id: w11
  center: [35.75, 80.79]
  radius: 1.11
  window: [1.0041, null]
  heading: [193.0, 293.2]
  forbidden_vehicles: []
- id: w12
  center: [118.47, 129.49]
  radius: 2.41
  window: [1.9476, 6.1438]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w13
  center: [51.55, 84.32]
  radius: 0.52
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: [uav1, uav3]
- id: w14
  center: [107.48, 97.93]
  radius: 0.81
  window: [2.1788, 7.3698]
  heading: [0.0, 360.0]
  forbidden_vehicles: [uav1, uav3]
- id: w15
  center: [176.01, 117.33]
  radius: 1.64
  window: [0.0, null]
  heading: [303.1, 112.3]
  forbidden_vehicles: []
- id: w16
  center: [154.9, 63.79]
  radius: 0.75
  window: [0.5159, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w17
  center: [77.71, 90.09]
  radius: 1.16
  window: [0.0, null]
  heading: [14.7, 241.8]
  forbidden_vehicles: []
- id: w18
  center: [107.96, 119.39]
  radius: 2.92
  window: [1.7697, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w19
  center: [88.33, 99.7]
  radius: 1.63
  window: [1.5015, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w20
  center: [62.9, 87.42]
  radius: 0.83
  window: [2.7023, 7.8707]
  heading: [0.0, 360.0]
  forbidden_vehicles: [uav1]
- id: w21
  center: [87.11, 94.06]
  radius: 2.26
  window: [0.0, 2.048]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w22
  center: [153.79, 55.14]
  radius: 2.78
  window: [0.0, 4.5162]
  heading: [321.3, 108.9]
  forbidden_vehicles: []
- id: w23
  center: [133.46, 76.64]
  radius: 2.95
  window: [0.0, 5.4743]
  heading: [277.0, 156.1]
  forbidden_vehicles: []
- id: w24
  center: [103.0, 110.46]
  radius: 1.22
  window: [1.7156, null]
  heading: [208.6, 55.7]
  forbidden_vehicles: []
- id: w25
  center: [146.39, 60.21]
  radius: 0.71
  window: [1.7279, 5.4354]
  heading: [0.0, 360.0]
  forbidden_vehicles: [uav1, uav2]
- id: w26
  center: [144.77, 128.83]
  radius: 1.91
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w27
  center: [87.26, 83.09]
  radius: 0.75
  window: [0.0, 6.1664]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w28
  center: [71.49, 104.89]
  radius: 2.96
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w29
  center: [62.5, 156.41]
  radius: 1.66
  window: [1.2199, 7.4167]
  heading: [173.1, 283.9]
  forbidden_vehicles: []
- id: w30
  center: [159.11, 109.67]
  radius: 2.1
  window: [0.0, 4.8922]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w31
  center: [134.4, 103.96]
  radius: 2.22
  window: [0.0872, 4.4808]
  heading: [107.6, 255.0]
  forbidden_vehicles: []
- id: w32
  center: [100.83, 147.47]
  radius: 2.25
  window: [4.9046, 10.054]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w33
  center: [149.33, 88.89]
  radius: 1.5
  window: [0.0412, 4.7122]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w34
  center: [91.04, 117.88]
  radius: 0.78
  window: [3.6876, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w35
  center: [44.68, 111.9]
  radius: 1.25
  window: [1.2959, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w36
  center: [171.47, 101.54]
  radius: 2.87
  window: [0.0, 3.713]
  heading: [0.0, 360.0]
  forbidden_vehicles: [uav2, uav3]
- id: w37
  center: [95.96, 89.53]
  radius: 1.06
  window: [0.0, 1.8178]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w38
  center: [172.31, 19.58]
  radius: 0.79
  window: [0.0, null]
  heading: [181.8, 357.5]
  forbidden_vehicles: [uav2]
- id: w39
  center: [158.57, 86.13]
  radius: 1.6
  window: [0.8917, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w40
  center: [122.93, 109.3]
  radius: 0.96
  window: [0.0, null]
  heading: [295.4, 142.4]
  forbidden_vehicles: []
- id: w41
  center: [96.04, 127.35]
  radius: 0.7
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: [uav2]
relative:
- {from: w7, to: w13, min: 0.1531, max: 2.7846}
- {from: w13, to: w16, min: -0.5897, max: 2.298}
- {from: w28, to: w18, min: null, max: 3.1136}
- {from: w24, to: w32, min: 1.7415, max: 5.3321}
- {from: w22, to: w6, min: 0.6475, max: null}
- {from: w28, to: w24, min: -3.2635, max: 1.3913}
cost:
  base: 1.0
  gaussians:
  - center: [25.63, 189.54]
    height: 7.44
    sigma: [9.02, 22.5]
    correlation: 0.43
  - center: [4.96, 178.83]
    height: 11.36
    sigma: [17.28, 12.8]
    correlation: 0.12
  - center: [31.19, 153.53]
    height: 10.21
    sigma: [24.16, 17.04]
    correlation: 0.5
  - center: [187.99, 57.01]
    height: 19.6
    sigma: [26.43, 12.59]
    correlation: -0.47
  - center: [120.79, 26.37]
    height: 10.91
    sigma: [10.91, 27.54]
    correlation: 0.28
  - center: [136.82, 120.17]
    height: 8.08
    sigma: [24.01, 21.32]
    correlation: -0.04
  - center: [51.23, 7.16]
    height: 15.27
    sigma: [20.11, 12.16]
    correlation: -0.46
  - center: [10.92, 31.37]
    height: 5.57
    sigma: [29.16, 14.05]
    correlation: -0.52
  - center: [61.93, 19.25]
    height: 11.07
    sigma: [16.9, 10.15]
    correlation: 0.2
  - center: [151.9, 121.17]
    height: 12.52
    sigma: [11.22, 21.03]
    correlation: -0.21
keepouts:
- - [92.18, 26.15]
  - [99.78, 36.56]
  - [86.63, 39.5]
- - [74.98, 45.53]
  - [64.34, 45.02]
  - [64.42, 35.02]
objective: {makespan_weight: 0.0}
