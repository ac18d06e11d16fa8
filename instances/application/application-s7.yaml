name: application-s7
size: [200.0, 200.0]
units: {distance: mi, time: h}
vehicles:
- id: uav1
  start: [43.45, 95.78]
  heading: 22.8
  speed: 131.5
  turn_radius: 1.09
- id: uav2
  start: [75.4, 148.69]
  heading: 65.1
  speed: 139.0
  turn_radius: 1.12
- id: uav3
  start: [184.22, 142.3]
  heading: 170.3
  speed: 118.1
  turn_radius: 1.11
waypoints:
- id: w1
  center: [173.44, 114.19]
  radius: 1.29
  window: [3.1705, null]
  heading: [218.3, 2.1]
  forbidden_vehicles: []
- id: w2
  center: [66.56, 54.29]
  radius: 2.76
  window: [0.0, null]
  heading: [241.5, 16.8]
  forbidden_vehicles: []
- id: w3
  center: [66.24, 96.85]
  radius: 1.87
  window: [0.5579, 3.6877]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w4
  center: [167.44, 83.75]
  radius: 2.64
  window: [1.5002, 5.3713]
  heading: [262.1, 70.2]
  forbidden_vehicles: []
- id: w5
  center: [172.24, 96.98]
  radius: 2.28
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: [uav2]
- id: w6
  center: [34.52, 162.93]
  radius: 1.97
  window: [0.0, 3.8068]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w7
  center: [37.08, 84.61]
  radius: 2.74
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w8
  center: [49.75, 126.53]
  radius: 2.18
  window: [0.4223, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w9
  center: [74.38, 32.44]
  radius: 1.79
  window: [0.0, 4.6636]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w10
  center: [71.84, 48.68]
  radius: 1.43
  window: [1.9514, 5.3434]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w11
  center: [37.2, 131.89]
  radius: 1.24
  window: [0.0, null]
  heading: [98.6, 321.1]
  forbidden_vehicles: []
- id: w12
  center: [51.91, 165.16]
  radius: 1.79
  window: [0.0089, 1.8589]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w13
  center: [169.63, 171.39]
  radius: 2.56
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w14
  center: [68.43, 47.28]
  radius: 2.78
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w15
  center: [160.7, 57.15]
  radius: 1.26
  window: [0.0, 2.0028]
  heading: [341.5, 98.3]
  forbidden_vehicles: []
- id: w16
  center: [69.11, 151.12]
  radius: 1.66
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w17
  center: [166.45, 98.18]
  radius: 1.93
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w18
  center: [34.05, 74.08]
  radius: 0.87
  window: [0.0, null]
  heading: [181.5, 23.8]
  forbidden_vehicles: []
- id: w19
  center: [54.65, 97.26]
  radius: 0.54
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w20
  center: [180.8, 137.32]
  radius: 0.84
  window: [0.2515, 3.4205]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w21
  center: [176.18, 27.46]
  radius: 2.71
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w22
  center: [64.35, 146.86]
  radius: 2.82
  window: [2.8963, 6.851]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w23
  center: [160.3, 44.85]
  radius: 1.68
  window: [0.0, null]
  heading: [176.5, 21.4]
  forbidden_vehicles: []
- id: w24
  center: [158.85, 79.0]
  radius: 1.76
  window: [1.3746, 7.1624]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w25
  center: [64.81, 146.31]
  radius: 0.92
  window: [0.5885, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w26
  center: [177.08, 75.94]
  radius: 2.88
  window: [0.2319, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w27
  center: [67.24, 175.47]
  radius: 1.18
  window: [0.0, null]
  heading: [2.3, 158.2]
  forbidden_vehicles: []
- id: w28
  center: [154.34, 20.38]
  radius: 1.8
  window: [1.539, 5.0346]
  heading: [5.5, 138.6]
  forbidden_vehicles: []
- id: w29
  center: [28.15, 58.69]
  radius: 1.91
  window: [2.8672, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w30
  center: [177.31, 151.55]
  radius: 0.66
  window: [3.3012, 8.1551]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w31
  center: [164.16, 22.97]
  radius: 2.23
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w32
  center: [141.17, 30.04]
  radius: 2.46
  window: [2.9177, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w33
  center: [54.34, 123.85]
  radius: 1.75
  window: [2.8332, 6.3838]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w34
  center: [35.76, 43.86]
  radius: 0.83
  window: [0.1264, 4.171]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w35
  center: [65.68, 62.29]
  radius: 0.87
  window: [0.0, 3.486]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w36
  center: [175.96, 150.37]
  radius: 1.93
  window: [0.0, null]
  heading: [349.4, 188.0]
  forbidden_vehicles: []
- id: w37
  center: [164.6, 30.75]
  radius: 1.98
  window: [0.0, null]
  heading: [191.6, 328.9]
  forbidden_vehicles: [uav3]
- id: w38
  center: [40.82, 70.05]
  radius: 2.49
  window: [4.0467, null]
  heading: [39.6, 203.7]
  forbidden_vehicles: []
- id: w39
  center: [163.0, 114.89]
  radius: 1.66
  window: [1.6585, 7.164]
  heading: [268.2, 116.5]
  forbidden_vehicles: []
- id: w40
  center: [40.13, 179.0]
  radius: 1.36
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w41
  center: [122.21, 75.29]
  radius: 2.38
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
relative:
- {from: w35, to: w20, min: null, max: 2.1136}
- {from: w2, to: w37, min: null, max: 3.1312}
- {from: w26, to: w4, min: -2.9687, max: null}
- {from: w13, to: w5, min: null, max: -2.9171}
- {from: w31, to: w24, min: -5.0306, max: null}
- {from: w10, to: w27, min: null, max: 3.8866}
cost:
  base: 1.0
  gaussians:
  - center: [79.01, 185.73]
    height: 15.35
    sigma: [28.5, 19.63]
    correlation: 0.52
  - center: [92.5, 147.27]
    height: 17.25
    sigma: [25.4, 9.55]
    correlation: -0.44
  - center: [7.06, 111.14]
    height: 5.46
    sigma: [22.86, 10.44]
    correlation: -0.43
  - center: [159.69, 78.12]
    height: 17.08
    sigma: [8.59, 18.26]
    correlation: 0.23
  - center: [45.89, 179.43]
    height: 4.02
    sigma: [26.51, 16.05]
    correlation: -0.43
  - center: [30.4, 19.8]
    height: 9.49
    sigma: [19.96, 18.61]
    correlation: -0.47
  - center: [166.73, 12.27]
    height: 14.49
    sigma: [21.53, 19.08]
    correlation: -0.4
  - center: [131.32, 66.57]
    height: 3.32
    sigma: [27.48, 11.22]
    correlation: 0.0
  - center: [38.78, 4.61]
    height: 11.9
    sigma: [8.41, 10.78]
    correlation: -0.35
  - center: [47.66, 117.49]
    height: 11.57
    sigma: [28.35, 19.26]
    correlation: -0.4
keepouts:
- - [78.78, 88.73]
  - [104.39, 87.87]
  - [93.43, 111.28]
- - [113.58, 179.21]
  - [96.26, 166.86]
  - [110.96, 164.81]
- - [119.7, 120.32]
  - [133.02, 125.72]
  - [118.69, 137.27]
- - [99.11, 119.34]
  - [116.44, 98.54]
  - [123.78, 120.68]
objective: {makespan_weight: 0.0}
