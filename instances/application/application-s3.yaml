name: application-s3
size: [200.0, 200.0]
units: {distance: mi, time: h}
vehicles:
- id: uav1
  start: [64.18, 114.72]
  heading: 41.2
  speed: 140.1
  turn_radius: 1.07
- id: uav2
  start: [114.86, 70.14]
  heading: 306.8
  speed: 106.3
  turn_radius: 1.2
- id: uav3
  start: [90.08, 28.61]
  heading: 318.1
  speed: 128.2
  turn_radius: 1.11
waypoints:
- id: w1
  center: [30.06, 72.94]
  radius: 0.67
  window: [3.5056, 6.0761]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w2
  center: [112.6, 164.75]
  radius: 1.38
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: [uav2, uav3]
- id: w3
  center: [90.06, 76.59]
  radius: 0.72
  window: [2.1257, 6.0753]
  heading: [122.7, 257.2]
  forbidden_vehicles: []
- id: w4
  center: [82.8, 103.5]
  radius: 2.17
  window: [2.313, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w5
  center: [93.63, 110.04]
  radius: 1.64
  window: [0.0, 4.0537]
  heading: [16.8, 181.7]
  forbidden_vehicles: [uav1]
- id: w6
  center: [65.73, 100.01]
  radius: 2.3
  window: [0.4603, 4.746]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w7
  center: [27.7, 130.37]
  radius: 0.64
  window: [0.1805, 4.7158]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w8
  center: [60.41, 149.4]
  radius: 1.04
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w9
  center: [91.18, 134.96]
  radius: 1.15
  window: [0.0, 2.4083]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w10
  center: [84.92, 118.92]
  radius: 1.86
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: [uav1]
- id: w11
  center: [183.35, 148.31]
  radius: 2.29
  window: [1.3329, 7.8395]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w12
  center: [70.32, 68.17]
  radius: 2.64
  window: [4.6758, 8.8622]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w13
  center: [52.13, 142.33]
  radius: 0.54
  window: [1.7691, 4.5741]
  heading: [245.2, 31.4]
  forbidden_vehicles: []
- id: w14
  center: [132.0, 141.32]
  radius: 0.71
  window: [1.3655, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w15
  center: [74.53, 145.72]
  radius: 1.46
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w16
  center: [168.31, 146.09]
  radius: 1.87
  window: [1.3884, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w17
  center: [170.85, 78.72]
  radius: 2.21
  window: [0.0, null]
  heading: [296.7, 34.6]
  forbidden_vehicles: []
- id: w18
  center: [32.05, 30.81]
  radius: 2.22
  window: [3.3198, 7.8946]
  heading: [213.2, 41.5]
  forbidden_vehicles: []
- id: w19
  center: [124.95, 135.25]
  radius: 2.01
  window: [4.2909, 8.3083]
  heading: [319.4, 113.0]
  forbidden_vehicles: []
- id: w20
  center: [119.61, 66.3]
  radius: 0.53
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w21
  center: [41.8, 115.03]
  radius: 0.76
  window: [2.9225, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w22
  center: [113.4, 150.59]
  radius: 0.6
  window: [0.3625, 2.1163]
  heading: [194.7, 41.0]
  forbidden_vehicles: []
- id: w23
  center: [95.8, 68.85]
  radius: 1.32
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w24
  center: [173.9, 74.01]
  radius: 2.15
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w25
  center: [85.34, 65.47]
  radius: 1.02
  window: [2.404, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w26
  center: [111.05, 104.7]
  radius: 1.67
  window: [0.0, 5.5721]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w27
  center: [74.95, 135.42]
  radius: 2.08
  window: [0.9004, 5.525]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w28
  center: [30.38, 53.2]
  radius: 1.25
  window: [2.4402, 7.2001]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w29
  center: [153.76, 158.55]
  radius: 2.65
  window: [0.0, 4.977]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w30
  center: [156.5, 146.84]
  radius: 0.61
  window: [3.2499, null]
  heading: [271.3, 64.8]
  forbidden_vehicles: []
- id: w31
  center: [171.86, 51.41]
  radius: 1.86
  window: [1.98, 4.8005]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w32
  center: [116.28, 145.13]
  radius: 1.38
  window: [0.6636, 6.698]
  heading: [305.4, 71.1]
  forbidden_vehicles: []
- id: w33
  center: [65.89, 161.68]
  radius: 2.79
  window: [1.1554, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w34
  center: [62.18, 159.15]
  radius: 1.48
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w35
  center: [89.44, 91.69]
  radius: 2.83
  window: [2.1539, 8.2116]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w36
  center: [139.97, 50.89]
  radius: 0.51
  window: [0.4901, 6.8254]
  heading: [140.2, 320.5]
  forbidden_vehicles: []
- id: w37
  center: [107.81, 75.85]
  radius: 2.49
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w38
  center: [123.1, 171.11]
  radius: 1.28
  window: [0.0, null]
  heading: [182.5, 288.2]
  forbidden_vehicles: []
- id: w39
  center: [111.19, 111.2]
  radius: 1.68
  window: [0.0, null]
  heading: [169.5, 3.4]
  forbidden_vehicles: []
- id: w40
  center: [81.42, 73.19]
  radius: 2.96
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: [uav2]
- id: w41
  center: [146.3, 72.66]
  radius: 1.48
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
relative:
- {from: w35, to: w22, min: null, max: -0.9502}
- {from: w14, to: w6, min: -3.3037, max: 2.5455}
- {from: w25, to: w7, min: null, max: -0.2513}
- {from: w31, to: w19, min: null, max: 4.7577}
cost:
  base: 1.0
  gaussians:
  - center: [59.05, 33.14]
    height: 11.14
    sigma: [8.58, 20.82]
    correlation: -0.58
  - center: [155.58, 56.82]
    height: 5.45
    sigma: [28.04, 14.06]
    correlation: 0.49
  - center: [197.09, 69.23]
    height: 13.15
    sigma: [15.45, 21.03]
    correlation: -0.47
  - center: [185.39, 126.6]
    height: 8.6
    sigma: [23.15, 17.5]
    correlation: 0.23
  - center: [1.37, 55.94]
    height: 13.1
    sigma: [28.07, 10.93]
    correlation: 0.39
  - center: [52.65, 166.81]
    height: 13.29
    sigma: [7.83, 23.76]
    correlation: 0.3
  - center: [129.71, 184.35]
    height: 13.35
    sigma: [8.05, 12.49]
    correlation: 0.17
  - center: [186.13, 64.42]
    height: 14.06
    sigma: [24.55, 16.8]
    correlation: -0.44
  - center: [133.59, 121.71]
    height: 4.34
    sigma: [6.41, 6.24]
    correlation: 0.03
  - center: [77.69, 40.6]
    height: 14.98
    sigma: [26.28, 24.64]
    correlation: -0.35
  - center: [54.81, 168.21]
    height: 7.76
    sigma: [10.33, 21.06]
    correlation: 0.11
  - center: [143.0, 86.92]
    height: 17.79
    sigma: [10.93, 8.78]
    correlation: 0.17
keepouts:
- - [133.39, 102.96]
  - [146.07, 85.65]
  - [156.98, 106.74]
- - [131.83, 42.47]
  - [125.85, 15.76]
  - [153.39, 26.74]
objective: {makespan_weight: 0.0}
