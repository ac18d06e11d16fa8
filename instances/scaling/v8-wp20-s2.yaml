name: v8-wp20-s2
size: [200.0, 200.0]
units: {distance: mi, time: h}
vehicles:
- id: uav1
  start: [38.66, 75.77]
  heading: 249.9
  speed: 109.7
  turn_radius: 1.38
- id: uav2
  start: [47.53, 27.15]
  heading: 222.5
  speed: 137.2
  turn_radius: 1.33
- id: uav3
  start: [99.46, 158.24]
  heading: 277.2
  speed: 144.2
  turn_radius: 1.12
- id: uav4
  start: [97.74, 103.35]
  heading: 106.3
  speed: 136.5
  turn_radius: 1.09
- id: uav5
  start: [21.74, 74.78]
  heading: 330.0
  speed: 130.4
  turn_radius: 1.25
- id: uav6
  start: [24.13, 116.42]
  heading: 227.8
  speed: 137.4
  turn_radius: 1.03
- id: uav7
  start: [87.81, 160.91]
  heading: 273.8
  speed: 115.7
  turn_radius: 1.25
- id: uav8
  start: [169.54, 92.37]
  heading: 153.1
  speed: 124.2
  turn_radius: 1.39
waypoints:
- id: w1
  center: [60.52, 14.83]
  radius: 0.92
  window: [0.0, null]
  heading: [135.2, 288.2]
  forbidden_vehicles: []
- id: w2
  center: [138.0, 98.88]
  radius: 1.21
  window: [0.0, null]
  heading: [133.7, 182.8]
  forbidden_vehicles: [uav1, uav7]
- id: w3
  center: [92.89, 102.09]
  radius: 2.89
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w4
  center: [35.22, 121.41]
  radius: 2.46
  window: [0.3891, 0.4212]
  heading: [21.1, 93.9]
  forbidden_vehicles: []
- id: w5
  center: [86.18, 50.71]
  radius: 1.58
  window: [1.5775, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w6
  center: [44.19, 94.13]
  radius: 1.73
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: [uav2, uav8]
- id: w7
  center: [112.82, 102.94]
  radius: 1.96
  window: [0.5843, 1.612]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w8
  center: [90.3, 125.42]
  radius: 2.59
  window: [0.4944, null]
  heading: [123.3, 276.6]
  forbidden_vehicles: []
- id: w9
  center: [134.4, 103.77]
  radius: 2.77
  window: [0.2679, 0.3543]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w10
  center: [64.31, 58.71]
  radius: 0.54
  window: [0.4117, null]
  heading: [46.1, 97.4]
  forbidden_vehicles: [uav6, uav7]
- id: w11
  center: [55.85, 147.86]
  radius: 1.09
  window: [0.7282, 0.8058]
  heading: [213.8, 31.9]
  forbidden_vehicles: []
- id: w12
  center: [74.8, 128.76]
  radius: 1.38
  window: [0.1539, null]
  heading: [203.5, 0.4]
  forbidden_vehicles: []
- id: w13
  center: [44.26, 110.11]
  radius: 1.19
  window: [0.0, null]
  heading: [293.5, 51.3]
  forbidden_vehicles: []
- id: w14
  center: [127.06, 105.07]
  radius: 0.58
  window: [1.5272, 1.6009]
  heading: [167.6, 244.5]
  forbidden_vehicles: []
- id: w15
  center: [118.46, 130.23]
  radius: 1.74
  window: [0.0, null]
  heading: [304.9, 17.2]
  forbidden_vehicles: [uav2]
- id: w16
  center: [44.83, 49.27]
  radius: 1.46
  window: [0.0577, null]
  heading: [68.9, 101.5]
  forbidden_vehicles: [uav6]
- id: w17
  center: [102.83, 153.36]
  radius: 2.59
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: [uav4]
- id: w18
  center: [148.06, 123.49]
  radius: 0.62
  window: [0.5079, 1.0866]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w19
  center: [27.89, 76.29]
  radius: 2.99
  window: [0.0, 0.6181]
  heading: [49.7, 123.0]
  forbidden_vehicles: []
- id: w20
  center: [52.46, 50.56]
  radius: 0.7
  window: [0.0, null]
  heading: [199.5, 314.3]
  forbidden_vehicles: [uav4, uav6]
relative:
- {from: w19, to: w2, min: null, max: 1.2302}
- {from: w13, to: w12, min: 0.09308436053804917, max: 0.09308436053804917}
- {from: w10, to: w19, min: -0.8574, max: null}
- {from: w12, to: w11, min: 0.487494730996288, max: 0.487494730996288}
cost:
  base: 1.0
  gaussians:
  - center: [110.69, 9.68]
    height: 6.49
    sigma: [29.53, 27.17]
    correlation: -0.33
  - center: [107.54, 68.4]
    height: 5.43
    sigma: [11.3, 14.63]
    correlation: -0.19
  - center: [23.2, 37.52]
    height: 12.28
    sigma: [27.93, 22.61]
    correlation: -0.42
  - center: [133.89, 147.45]
    height: 18.16
    sigma: [25.2, 21.66]
    correlation: 0.3
  - center: [122.11, 192.45]
    height: 3.63
    sigma: [19.12, 9.8]
    correlation: 0.01
  - center: [86.91, 121.9]
    height: 5.0
    sigma: [15.35, 12.71]
    correlation: 0.36
keepouts:
- - [139.69, 24.84]
  - [157.62, 24.23]
  - [147.35, 38.32]
- - [170.93, 141.63]
  - [187.81, 156.11]
  - [166.96, 162.28]
objective: {makespan_weight: 0.0}
