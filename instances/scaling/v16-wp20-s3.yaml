name: v16-wp20-s3
size: [200.0, 200.0]
units: {distance: mi, time: h}
vehicles:
- id: uav1
  start: [63.8, 159.65]
  heading: 20.5
  speed: 142.6
  turn_radius: 1.27
- id: uav2
  start: [127.46, 17.82]
  heading: 85.4
  speed: 118.0
  turn_radius: 1.27
- id: uav3
  start: [62.36, 128.38]
  heading: 266.7
  speed: 114.7
  turn_radius: 1.44
- id: uav4
  start: [105.57, 88.68]
  heading: 178.6
  speed: 123.6
  turn_radius: 1.47
- id: uav5
  start: [30.61, 167.72]
  heading: 335.0
  speed: 142.4
  turn_radius: 1.13
- id: uav6
  start: [23.03, 126.88]
  heading: 231.4
  speed: 139.2
  turn_radius: 1.09
- id: uav7
  start: [113.93, 67.82]
  heading: 163.7
  speed: 142.7
  turn_radius: 1.47
- id: uav8
  start: [32.32, 24.9]
  heading: 356.2
  speed: 111.4
  turn_radius: 1.15
- id: uav9
  start: [43.15, 154.09]
  heading: 203.7
  speed: 119.6
  turn_radius: 1.18
- id: uav10
  start: [181.17, 21.03]
  heading: 303.1
  speed: 139.4
  turn_radius: 1.34
- id: uav11
  start: [118.41, 174.77]
  heading: 302.4
  speed: 149.4
  turn_radius: 1.01
- id: uav12
  start: [104.31, 121.75]
  heading: 5.4
  speed: 149.3
  turn_radius: 1.15
- id: uav13
  start: [21.01, 120.97]
  heading: 290.2
  speed: 133.3
  turn_radius: 1.13
- id: uav14
  start: [50.37, 145.7]
  heading: 269.5
  speed: 128.0
  turn_radius: 1.06
- id: uav15
  start: [56.74, 150.59]
  heading: 82.2
  speed: 136.1
  turn_radius: 1.1
- id: uav16
  start: [156.07, 147.19]
  heading: 90.4
  speed: 136.6
  turn_radius: 1.41
waypoints:
- id: w1
  center: [27.87, 125.05]
  radius: 1.16
  window: [0.0, 0.33964]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w2
  center: [84.96, 127.04]
  radius: 0.85
  window: [0.16746, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w3
  center: [38.18, 27.24]
  radius: 1.65
  window: [0.11246, 0.13696]
  heading: [3.5, 145.3]
  forbidden_vehicles: []
- id: w4
  center: [162.29, 134.79]
  radius: 2.75
  window: [0.0, 0.20304]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w5
  center: [125.57, 116.49]
  radius: 1.08
  window: [0.89658, 0.91372]
  heading: [161.0, 307.7]
  forbidden_vehicles: []
- id: w6
  center: [126.12, 126.12]
  radius: 1.48
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w7
  center: [42.33, 120.63]
  radius: 1.12
  window: [0.16992, 0.20135]
  heading: [0.0, 360.0]
  forbidden_vehicles: [uav5]
- id: w8
  center: [107.91, 84.29]
  radius: 0.7
  window: [0.0, null]
  heading: [75.8, 217.8]
  forbidden_vehicles: []
- id: w9
  center: [121.4, 36.72]
  radius: 2.41
  window: [0.02819, null]
  heading: [52.2, 139.3]
  forbidden_vehicles: []
- id: w10
  center: [110.01, 78.67]
  radius: 2.4
  window: [0.0, 0.20112]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w11
  center: [105.47, 105.02]
  radius: 1.25
  window: [0.69088, 0.70128]
  heading: [252.4, 47.7]
  forbidden_vehicles: []
- id: w12
  center: [80.93, 140.72]
  radius: 0.6
  window: [0.15524, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w13
  center: [107.13, 129.01]
  radius: 0.7
  window: [0.0, 0.12194]
  heading: [0.0, 360.0]
  forbidden_vehicles: [uav11]
- id: w14
  center: [174.34, 138.21]
  radius: 0.68
  window: [0.53663, 0.5594]
  heading: [179.0, 294.4]
  forbidden_vehicles: []
- id: w15
  center: [161.82, 27.14]
  radius: 2.01
  window: [0.0, 0.40088]
  heading: [76.6, 172.3]
  forbidden_vehicles: []
- id: w16
  center: [152.4, 159.76]
  radius: 2.97
  window: [0.14645, 0.40025]
  heading: [312.9, 125.1]
  forbidden_vehicles: []
- id: w17
  center: [106.01, 129.45]
  radius: 1.45
  window: [0.53159, 0.77372]
  heading: [139.8, 171.0]
  forbidden_vehicles: []
- id: w18
  center: [114.85, 116.57]
  radius: 1.63
  window: [0.19615, 0.51196]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w19
  center: [64.16, 132.79]
  radius: 1.1
  window: [0.26699, 0.29512]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w20
  center: [106.6, 98.66]
  radius: 2.63
  window: [0.07208, 0.10714]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
relative:
- {from: w5, to: w1, min: -0.7756816615444394, max: -0.7756816615444394}
- {from: w6, to: w14, min: -0.04803, max: null}
- {from: w16, to: w19, min: -0.00475, max: null}
- {from: w13, to: w20, min: -0.10812, max: 0.19043}
cost:
  base: 1.0
  gaussians:
  - center: [15.0, 113.97]
    height: 5.75
    sigma: [21.27, 19.86]
    correlation: -0.27
  - center: [18.0, 47.41]
    height: 13.7
    sigma: [16.09, 7.28]
    correlation: -0.26
  - center: [121.83, 174.19]
    height: 19.74
    sigma: [16.87, 9.8]
    correlation: -0.3
  - center: [45.54, 180.11]
    height: 3.16
    sigma: [20.18, 22.15]
    correlation: -0.39
  - center: [158.56, 50.01]
    height: 8.74
    sigma: [29.9, 22.58]
    correlation: -0.4
  - center: [51.74, 78.17]
    height: 8.18
    sigma: [14.26, 6.39]
    correlation: 0.32
keepouts:
- - [45.93, 93.47]
  - [30.71, 82.87]
  - [52.58, 66.87]
- - [82.78, 60.36]
  - [71.46, 59.97]
  - [76.2, 52.0]
objective: {makespan_weight: 0.0}
