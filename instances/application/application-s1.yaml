name: application-s1
size: [200.0, 200.0]
units: {distance: mi, time: h}
vehicles:
- id: uav1
  start: [122.93, 168.25]
  heading: 218.8
  speed: 142.7
  turn_radius: 1.3
- id: uav2
  start: [18.07, 21.62]
  heading: 185.2
  speed: 144.7
  turn_radius: 1.15
- id: uav3
  start: [17.07, 60.28]
  heading: 18.2
  speed: 147.9
  turn_radius: 1.23
waypoints:
- id: w1
  center: [69.88, 112.09]
  radius: 0.98
  window: [2.4382, 7.8993]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w2
  center: [63.64, 46.74]
  radius: 1.87
  window: [0.7675, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w3
  center: [171.76, 58.61]
  radius: 1.73
  window: [0.6032, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w4
  center: [46.79, 111.07]
  radius: 0.75
  window: [5.2881, 7.9943]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w5
  center: [59.75, 53.7]
  radius: 2.36
  window: [0.0, 2.7915]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w6
  center: [179.21, 140.6]
  radius: 2.68
  window: [0.0, null]
  heading: [314.8, 191.7]
  forbidden_vehicles: [uav1, uav2]
- id: w7
  center: [137.46, 121.79]
  radius: 2.94
  window: [2.1588, 6.1056]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w8
  center: [30.75, 85.3]
  radius: 1.75
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w9
  center: [150.2, 137.14]
  radius: 1.57
  window: [0.0, null]
  heading: [95.6, 294.3]
  forbidden_vehicles: []
- id: w10
  center: [74.12, 105.67]
  radius: 0.61
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w11
  center: [53.04, 118.05]
  radius: 2.2
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w12
  center: [121.42, 59.63]
  radius: 2.69
  window: [3.1197, null]
  heading: [205.4, 64.7]
  forbidden_vehicles: []
- id: w13
  center: [82.79, 83.6]
  radius: 2.91
  window: [0.1255, 5.5551]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w14
  center: [121.96, 123.51]
  radius: 2.97
  window: [3.0076, 6.0942]
  heading: [89.5, 308.1]
  forbidden_vehicles: [uav2]
- id: w15
  center: [64.19, 60.67]
  radius: 1.4
  window: [0.0, 4.9907]
  heading: [181.0, 352.6]
  forbidden_vehicles: []
- id: w16
  center: [76.85, 95.08]
  radius: 1.74
  window: [0.0, null]
  heading: [278.6, 41.8]
  forbidden_vehicles: []
- id: w17
  center: [99.14, 76.4]
  radius: 1.13
  window: [0.0, 1.8868]
  heading: [0.0, 360.0]
  forbidden_vehicles: [uav1]
- id: w18
  center: [93.53, 175.37]
  radius: 2.42
  window: [0.0, 3.4872]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w19
  center: [148.93, 41.1]
  radius: 2.43
  window: [3.4735, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: [uav1, uav3]
- id: w20
  center: [71.89, 64.73]
  radius: 2.46
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: [uav1, uav3]
- id: w21
  center: [184.15, 15.98]
  radius: 2.68
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w22
  center: [44.87, 112.67]
  radius: 0.56
  window: [1.4033, null]
  heading: [340.0, 204.5]
  forbidden_vehicles: []
- id: w23
  center: [127.77, 71.26]
  radius: 1.19
  window: [0.0, 4.7239]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w24
  center: [172.68, 85.89]
  radius: 0.79
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w25
  center: [33.48, 117.36]
  radius: 2.66
  window: [0.0, null]
  heading: [311.4, 152.5]
  forbidden_vehicles: [uav1]
- id: w26
  center: [50.14, 153.99]
  radius: 0.86
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w27
  center: [163.6, 110.04]
  radius: 0.52
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w28
  center: [56.16, 143.56]
  radius: 0.99
  window: [1.5667, 6.2791]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w29
  center: [100.49, 135.47]
  radius: 1.71
  window: [0.0, null]
  heading: [50.4, 258.7]
  forbidden_vehicles: []
- id: w30
  center: [88.11, 68.46]
  radius: 1.35
  window: [0.0, 2.9154]
  heading: [340.3, 118.7]
  forbidden_vehicles: []
- id: w31
  center: [136.15, 106.1]
  radius: 2.07
  window: [0.0, 1.899]
  heading: [301.8, 103.0]
  forbidden_vehicles: []
- id: w32
  center: [77.0, 14.21]
  radius: 1.84
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w33
  center: [147.16, 100.43]
  radius: 0.97
  window: [0.0, 2.8599]
  heading: [349.3, 120.1]
  forbidden_vehicles: []
- id: w34
  center: [55.72, 128.51]
  radius: 0.84
  window: [0.7815, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w35
  center: [103.25, 130.96]
  radius: 0.62
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: [uav1, uav2]
- id: w36
  center: [53.47, 66.13]
  radius: 2.11
  window: [0.0, 5.1439]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w37
  center: [118.7, 102.75]
  radius: 1.14
  window: [3.0353, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w38
  center: [85.07, 54.52]
  radius: 2.16
  window: [0.0712, null]
  heading: [28.8, 241.4]
  forbidden_vehicles: []
- id: w39
  center: [40.28, 107.04]
  radius: 2.94
  window: [0.2125, 3.9362]
  heading: [0.0, 360.0]
  forbidden_vehicles: [uav2]
- id: w40
  center: [121.53, 116.57]
  radius: 2.96
  window: [4.2637, 7.1298]
  heading: [124.4, 1.8]
  forbidden_vehicles: []
- id: w41
  center: [103.81, 155.93]
  radius: 0.83
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
relative:
- {from: w15, to: w1, min: null, max: 4.2558}
- {from: w31, to: w38, min: null, max: 6.135}
- {from: w37, to: w22, min: -6.0465, max: -2.5888}
- {from: w13, to: w9, min: null, max: 0.1871}
cost:
  base: 1.0
  gaussians:
  - center: [7.9, 118.88]
    height: 17.87
    sigma: [20.93, 29.9]
    correlation: 0.15
  - center: [76.05, 37.1]
    height: 19.73
    sigma: [26.63, 17.2]
    correlation: -0.19
  - center: [139.18, 3.83]
    height: 16.49
    sigma: [18.83, 10.96]
    correlation: -0.02
  - center: [86.58, 176.46]
    height: 13.52
    sigma: [19.97, 20.88]
    correlation: 0.42
  - center: [121.8, 78.04]
    height: 12.44
    sigma: [18.8, 12.36]
    correlation: -0.57
  - center: [0.74, 197.93]
    height: 19.76
    sigma: [15.09, 28.67]
    correlation: 0.51
  - center: [128.77, 98.2]
    height: 12.75
    sigma: [29.57, 29.03]
    correlation: -0.58
  - center: [30.69, 25.82]
    height: 3.96
    sigma: [27.66, 7.39]
    correlation: -0.19
  - center: [39.34, 85.86]
    height: 2.52
    sigma: [11.32, 21.99]
    correlation: 0.13
keepouts:
- - [112.98, 25.9]
  - [119.0, 9.14]
  - [132.78, 26.66]
- - [152.72, 161.79]
  - [148.75, 149.29]
  - [163.18, 156.26]
objective: {makespan_weight: 0.0}
