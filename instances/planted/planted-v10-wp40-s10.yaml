name: planted-v10-wp40-s10
size: [200.0, 200.0]
units: {distance: mi, time: h}
vehicles:
- id: uav1
  start: [156.49, 39.68]
  heading: 184.6
  speed: 147.8
  turn_radius: 1.1
- id: uav2
  start: [158.78, 87.19]
  heading: 344.5
  speed: 106.8
  turn_radius: 1.34
- id: uav3
  start: [113.03, 143.57]
  heading: 297.8
  speed: 141.3
  turn_radius: 1.17
- id: uav4
  start: [142.24, 37.97]
  heading: 326.4
  speed: 146.7
  turn_radius: 1.07
- id: uav5
  start: [66.69, 180.81]
  heading: 186.4
  speed: 111.3
  turn_radius: 1.43
- id: uav6
  start: [118.21, 71.41]
  heading: 244.3
  speed: 116.1
  turn_radius: 1.14
- id: uav7
  start: [163.62, 117.26]
  heading: 94.3
  speed: 107.7
  turn_radius: 1.12
- id: uav8
  start: [56.81, 79.85]
  heading: 233.7
  speed: 107.5
  turn_radius: 1.07
- id: uav9
  start: [72.4, 39.55]
  heading: 164.5
  speed: 141.9
  turn_radius: 1.39
- id: uav10
  start: [78.2, 123.02]
  heading: 41.3
  speed: 121.9
  turn_radius: 1.29
waypoints:
- id: w1
  center: [75.28, 121.02]
  radius: 2.96
  window: [0.6547, null]
  heading: [142.7, 202.9]
  forbidden_vehicles: []
- id: w2
  center: [73.17, 21.98]
  radius: 0.53
  window: [0.3271, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w3
  center: [97.67, 47.62]
  radius: 1.25
  window: [0.167, 0.3033]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w4
  center: [157.61, 60.0]
  radius: 0.57
  window: [1.5016, null]
  heading: [54.3, 96.1]
  forbidden_vehicles: []
- id: w5
  center: [107.66, 126.89]
  radius: 1.1
  window: [0.4276, 0.5515]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w6
  center: [164.92, 86.64]
  radius: 2.24
  window: [0.5531, 0.7046]
  heading: [72.6, 148.1]
  forbidden_vehicles: [uav7]
- id: w7
  center: [77.64, 83.28]
  radius: 2.64
  window: [0.0, null]
  heading: [3.7, 63.3]
  forbidden_vehicles: []
- id: w8
  center: [170.13, 86.29]
  radius: 0.6
  window: [1.8896, 2.0455]
  heading: [279.2, 81.6]
  forbidden_vehicles: []
- id: w9
  center: [145.06, 108.4]
  radius: 2.37
  window: [0.4138, null]
  heading: [246.7, 19.1]
  forbidden_vehicles: []
- id: w10
  center: [166.77, 123.5]
  radius: 2.61
  window: [0.0, null]
  heading: [211.8, 281.6]
  forbidden_vehicles: []
- id: w11
  center: [141.31, 36.57]
  radius: 1.77
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: [uav2]
- id: w12
  center: [72.35, 167.66]
  radius: 0.79
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: [uav3, uav10]
- id: w13
  center: [142.46, 101.68]
  radius: 0.97
  window: [0.0, 1.0638]
  heading: [37.1, 118.7]
  forbidden_vehicles: []
- id: w14
  center: [114.52, 125.93]
  radius: 2.23
  window: [0.8249, 2.1033]
  heading: [249.4, 322.2]
  forbidden_vehicles: []
- id: w15
  center: [140.21, 110.82]
  radius: 1.7
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w16
  center: [99.34, 115.33]
  radius: 2.16
  window: [2.3648, 3.5032]
  heading: [0.0, 360.0]
  forbidden_vehicles: [uav3]
- id: w17
  center: [177.57, 89.45]
  radius: 2.08
  window: [3.8047, null]
  heading: [357.8, 40.3]
  forbidden_vehicles: []
- id: w18
  center: [105.23, 125.47]
  radius: 0.91
  window: [0.4894, 1.8439]
  heading: [0.0, 360.0]
  forbidden_vehicles: [uav9]
- id: w19
  center: [94.52, 82.72]
  radius: 2.12
  window: [2.9704, 3.1439]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w20
  center: [159.06, 102.95]
  radius: 1.47
  window: [1.6785, 2.9677]
  heading: [184.5, 225.1]
  forbidden_vehicles: []
- id: w21
  center: [130.07, 113.91]
  radius: 0.67
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w22
  center: [117.34, 138.33]
  radius: 1.81
  window: [0.0, null]
  heading: [36.2, 142.2]
  forbidden_vehicles: []
- id: w23
  center: [142.57, 41.54]
  radius: 2.42
  window: [1.4284, null]
  heading: [94.8, 139.5]
  forbidden_vehicles: []
- id: w24
  center: [155.11, 62.14]
  radius: 0.7
  window: [1.7764, 1.824]
  heading: [0.0, 360.0]
  forbidden_vehicles: [uav7, uav9]
- id: w25
  center: [129.81, 68.01]
  radius: 1.69
  window: [0.2153, 0.2647]
  heading: [39.5, 128.8]
  forbidden_vehicles: []
- id: w26
  center: [101.61, 130.91]
  radius: 1.13
  window: [0.1806, 1.3915]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w27
  center: [163.96, 59.68]
  radius: 2.95
  window: [3.3455, 5.3982]
  heading: [199.2, 297.9]
  forbidden_vehicles: []
- id: w28
  center: [117.03, 118.8]
  radius: 1.9
  window: [0.0548, null]
  heading: [281.3, 25.4]
  forbidden_vehicles: []
- id: w29
  center: [107.63, 105.58]
  radius: 0.95
  window: [0.0, null]
  heading: [64.3, 243.4]
  forbidden_vehicles: []
- id: w30
  center: [81.74, 132.33]
  radius: 0.7
  window: [2.1209, 4.0916]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w31
  center: [138.39, 53.68]
  radius: 2.82
  window: [0.8133, 1.7603]
  heading: [204.3, 284.8]
  forbidden_vehicles: [uav1, uav2]
- id: w32
  center: [107.9, 101.61]
  radius: 2.08
  window: [0.5851, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w33
  center: [95.49, 164.88]
  radius: 1.75
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w34
  center: [105.65, 62.31]
  radius: 1.48
  window: [2.2588, null]
  heading: [229.5, 306.4]
  forbidden_vehicles: []
- id: w35
  center: [129.44, 53.96]
  radius: 2.55
  window: [0.137, 1.0962]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w36
  center: [100.93, 125.99]
  radius: 1.96
  window: [1.7364, null]
  heading: [176.6, 293.4]
  forbidden_vehicles: []
- id: w37
  center: [119.28, 176.89]
  radius: 0.87
  window: [1.3908, 2.3074]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w38
  center: [158.76, 129.23]
  radius: 2.4
  window: [1.0037, 1.1631]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w39
  center: [146.98, 88.33]
  radius: 2.59
  window: [0.0, null]
  heading: [122.9, 279.9]
  forbidden_vehicles: []
- id: w40
  center: [173.39, 152.2]
  radius: 1.53
  window: [0.1019, 1.4232]
  heading: [211.1, 277.0]
  forbidden_vehicles: []
relative:
- {from: w3, to: w20, min: 1.8996, max: null}
- {from: w40, to: w1, min: -0.2376, max: null}
- {from: w8, to: w11, min: null, max: -1.6522}
- {from: w15, to: w36, min: 0.9842, max: 2.0056}
cost:
  base: 1.0
  gaussians:
  - center: [56.25, 17.05]
    height: 8.99
    sigma: [16.5, 29.76]
    correlation: -0.35
  - center: [124.41, 110.05]
    height: 19.66
    sigma: [19.69, 22.11]
    correlation: -0.4
  - center: [186.12, 72.73]
    height: 3.01
    sigma: [8.25, 10.54]
    correlation: -0.32
  - center: [79.93, 57.58]
    height: 5.14
    sigma: [21.47, 7.68]
    correlation: 0.29
  - center: [199.41, 35.9]
    height: 6.02
    sigma: [8.77, 17.02]
    correlation: -0.57
  - center: [42.39, 11.16]
    height: 7.82
    sigma: [29.17, 19.3]
    correlation: 0.44
keepouts:
- - [45.06, 40.46]
  - [35.44, 51.74]
  - [28.81, 39.27]
- - [47.44, 160.22]
  - [48.34, 135.09]
  - [66.19, 144.93]
objective: {makespan_weight: 0.0}
