name: wp40-v4-s1
size: [200.0, 200.0]
units: {distance: mi, time: h}
vehicles:
- id: uav1
  start: [17.29, 26.17]
  heading: 208.0
  speed: 110.4
  turn_radius: 1.3
- id: uav2
  start: [90.04, 152.23]
  heading: 274.1
  speed: 132.7
  turn_radius: 1.42
- id: uav3
  start: [183.9, 61.73]
  heading: 134.5
  speed: 130.0
  turn_radius: 1.4
- id: uav4
  start: [144.04, 146.03]
  heading: 139.6
  speed: 132.1
  turn_radius: 1.02
waypoints:
- id: w1
  center: [39.53, 35.19]
  radius: 1.99
  window: [2.7356, 2.8219]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w2
  center: [118.5, 61.1]
  radius: 1.52
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: [uav1]
- id: w3
  center: [114.58, 41.41]
  radius: 2.69
  window: [0.4664, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w4
  center: [118.94, 109.72]
  radius: 2.95
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: [uav2]
- id: w5
  center: [79.82, 32.22]
  radius: 2.02
  window: [2.5029, 3.651]
  heading: [0.0, 360.0]
  forbidden_vehicles: [uav2, uav3]
- id: w6
  center: [118.27, 105.48]
  radius: 1.3
  window: [3.3907, 5.0886]
  heading: [124.2, 277.8]
  forbidden_vehicles: [uav2, uav4]
- id: w7
  center: [173.86, 164.42]
  radius: 2.62
  window: [1.8239, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w8
  center: [44.05, 86.73]
  radius: 1.51
  window: [0.0, null]
  heading: [27.3, 119.4]
  forbidden_vehicles: []
- id: w9
  center: [97.78, 64.61]
  radius: 2.1
  window: [2.6428, 4.374]
  heading: [0.0, 360.0]
  forbidden_vehicles: [uav3]
- id: w10
  center: [89.99, 82.11]
  radius: 2.73
  window: [0.807, 0.9434]
  heading: [0.0, 360.0]
  forbidden_vehicles: [uav1, uav4]
- id: w11
  center: [113.77, 57.32]
  radius: 2.17
  window: [0.305, 1.7506]
  heading: [265.4, 78.7]
  forbidden_vehicles: []
- id: w12
  center: [91.16, 63.37]
  radius: 1.13
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w13
  center: [30.14, 49.14]
  radius: 0.52
  window: [0.0, null]
  heading: [123.5, 229.8]
  forbidden_vehicles: []
- id: w14
  center: [122.8, 80.65]
  radius: 2.62
  window: [2.5435, 5.1268]
  heading: [52.5, 217.9]
  forbidden_vehicles: []
- id: w15
  center: [52.78, 43.55]
  radius: 1.84
  window: [2.7038, 2.8181]
  heading: [303.1, 92.9]
  forbidden_vehicles: [uav2, uav3]
- id: w16
  center: [47.79, 164.91]
  radius: 1.34
  window: [1.3306, 3.0625]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w17
  center: [82.68, 70.74]
  radius: 0.99
  window: [3.4407, 5.3944]
  heading: [197.5, 342.5]
  forbidden_vehicles: []
- id: w18
  center: [160.87, 55.51]
  radius: 0.69
  window: [0.0, null]
  heading: [217.4, 0.1]
  forbidden_vehicles: []
- id: w19
  center: [156.33, 66.59]
  radius: 1.82
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w20
  center: [130.0, 67.29]
  radius: 1.68
  window: [0.0228, 2.4614]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w21
  center: [133.04, 105.31]
  radius: 2.65
  window: [2.2305, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w22
  center: [56.96, 104.58]
  radius: 0.78
  window: [0.0, 1.3026]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w23
  center: [60.78, 85.31]
  radius: 2.5
  window: [0.7918, 2.4821]
  heading: [155.7, 204.5]
  forbidden_vehicles: []
- id: w24
  center: [104.54, 178.53]
  radius: 1.78
  window: [1.5271, null]
  heading: [333.0, 56.2]
  forbidden_vehicles: []
- id: w25
  center: [60.26, 54.62]
  radius: 2.32
  window: [3.6542, 3.8583]
  heading: [15.2, 51.0]
  forbidden_vehicles: [uav1, uav2]
- id: w26
  center: [82.11, 59.18]
  radius: 2.39
  window: [1.2117, 2.8578]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w27
  center: [113.32, 87.5]
  radius: 0.74
  window: [3.4696, 4.9065]
  heading: [197.6, 275.5]
  forbidden_vehicles: [uav2]
- id: w28
  center: [166.06, 151.5]
  radius: 2.59
  window: [1.5723, null]
  heading: [114.4, 290.0]
  forbidden_vehicles: []
- id: w29
  center: [92.78, 56.39]
  radius: 1.71
  window: [1.142, 1.2744]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w30
  center: [63.58, 163.39]
  radius: 1.87
  window: [0.0982, 0.3377]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w31
  center: [118.66, 41.01]
  radius: 1.88
  window: [5.2828, 6.7415]
  heading: [283.3, 58.7]
  forbidden_vehicles: [uav2, uav3]
- id: w32
  center: [44.27, 21.61]
  radius: 1.64
  window: [1.0419, 3.7788]
  heading: [0.0, 360.0]
  forbidden_vehicles: [uav4]
- id: w33
  center: [75.26, 30.88]
  radius: 0.79
  window: [2.0316, 2.1845]
  heading: [169.0, 231.7]
  forbidden_vehicles: []
- id: w34
  center: [64.6, 185.69]
  radius: 1.99
  window: [1.511, null]
  heading: [248.1, 48.1]
  forbidden_vehicles: []
- id: w35
  center: [115.35, 39.73]
  radius: 1.83
  window: [0.0, null]
  heading: [56.0, 178.1]
  forbidden_vehicles: []
- id: w36
  center: [167.75, 140.95]
  radius: 1.91
  window: [0.0, null]
  heading: [351.2, 74.6]
  forbidden_vehicles: []
- id: w37
  center: [36.57, 40.49]
  radius: 0.91
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: [uav2]
- id: w38
  center: [77.94, 77.09]
  radius: 1.12
  window: [0.6555, null]
  heading: [265.5, 61.1]
  forbidden_vehicles: []
- id: w39
  center: [86.3, 43.09]
  radius: 2.77
  window: [5.3065, 5.5131]
  heading: [315.7, 76.4]
  forbidden_vehicles: []
- id: w40
  center: [143.25, 112.14]
  radius: 1.97
  window: [1.745, 1.8774]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
relative:
- {from: w16, to: w34, min: null, max: 0.5247}
- {from: w21, to: w7, min: -0.6345, max: 0.6145}
- {from: w18, to: w13, min: null, max: -1.8401}
- {from: w37, to: w1, min: 2.416027795942444, max: 2.416027795942444}
cost:
  base: 1.0
  gaussians:
  - center: [25.8, 91.66]
    height: 3.47
    sigma: [12.6, 7.73]
    correlation: -0.54
  - center: [94.27, 191.83]
    height: 14.78
    sigma: [7.94, 19.02]
    correlation: 0.54
  - center: [99.92, 197.12]
    height: 13.14
    sigma: [11.26, 17.91]
    correlation: -0.35
  - center: [37.31, 65.73]
    height: 16.02
    sigma: [21.72, 8.89]
    correlation: 0.35
  - center: [101.89, 27.02]
    height: 12.87
    sigma: [10.85, 7.23]
    correlation: -0.33
  - center: [17.59, 49.2]
    height: 11.08
    sigma: [23.01, 21.58]
    correlation: 0.39
keepouts:
- - [171.44, 127.25]
  - [165.46, 107.08]
  - [187.16, 110.32]
- - [82.58, 100.14]
  - [89.58, 124.21]
  - [71.04, 119.28]
objective: {makespan_weight: 0.0}
