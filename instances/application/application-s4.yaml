name: application-s4
size: [200.0, 200.0]
units: {distance: mi, time: h}
vehicles:
- id: uav1
  start: [149.58, 14.33]
  heading: 134.6
  speed: 112.4
  turn_radius: 1.47
- id: uav2
  start: [69.04, 152.37]
  heading: 303.0
  speed: 103.5
  turn_radius: 1.5
- id: uav3
  start: [100.1, 66.78]
  heading: 43.0
  speed: 111.9
  turn_radius: 1.02
waypoints:
- id: w1
  center: [60.3, 77.41]
  radius: 2.04
  window: [2.3465, 5.4689]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w2
  center: [82.08, 116.5]
  radius: 0.85
  window: [0.0, 2.6022]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w3
  center: [77.4, 86.94]
  radius: 1.03
  window: [0.0, null]
  heading: [263.3, 142.6]
  forbidden_vehicles: []
- id: w4
  center: [133.42, 61.84]
  radius: 2.9
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w5
  center: [36.22, 31.97]
  radius: 1.85
  window: [2.5943, 6.1658]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w6
  center: [109.9, 67.39]
  radius: 1.49
  window: [1.7059, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w7
  center: [98.32, 28.64]
  radius: 1.4
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: [uav2]
- id: w8
  center: [111.44, 83.88]
  radius: 0.97
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w9
  center: [26.38, 37.77]
  radius: 0.54
  window: [0.0, 4.4976]
  heading: [0.0, 360.0]
  forbidden_vehicles: [uav1, uav3]
- id: w10
  center: [65.53, 42.62]
  radius: 2.49
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w11
  center: [31.73, 65.27]
  radius: 1.42
  window: [0.0, 5.4455]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w12
  center: [71.71, 81.41]
  radius: 1.92
  window: [0.0, 5.4743]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w13
  center: [130.47, 44.42]
  radius: 2.18
  window: [4.7593, 7.6467]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w14
  center: [108.19, 52.79]
  radius: 0.89
  window: [0.4381, 6.0191]
  heading: [334.8, 208.5]
  forbidden_vehicles: []
- id: w15
  center: [62.62, 38.05]
  radius: 0.99
  window: [2.795, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w16
  center: [97.09, 99.16]
  radius: 0.9
  window: [0.0, 5.7086]
  heading: [111.0, 322.6]
  forbidden_vehicles: []
- id: w17
  center: [108.62, 124.08]
  radius: 2.93
  window: [4.0731, 8.6951]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w18
  center: [59.16, 176.79]
  radius: 2.06
  window: [0.0, 3.1944]
  heading: [124.7, 338.5]
  forbidden_vehicles: []
- id: w19
  center: [54.51, 53.93]
  radius: 2.88
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w20
  center: [51.41, 105.46]
  radius: 1.2
  window: [0.0, null]
  heading: [201.0, 41.4]
  forbidden_vehicles: []
- id: w21
  center: [68.01, 156.21]
  radius: 2.7
  window: [3.8701, 10.0121]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w22
  center: [16.72, 65.52]
  radius: 1.97
  window: [2.1047, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w23
  center: [127.34, 37.92]
  radius: 1.3
  window: [0.0, 6.5072]
  heading: [274.0, 68.1]
  forbidden_vehicles: []
- id: w24
  center: [108.04, 139.13]
  radius: 0.72
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w25
  center: [56.57, 73.94]
  radius: 0.56
  window: [0.0, 3.6514]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w26
  center: [54.52, 67.87]
  radius: 0.9
  window: [3.6169, 7.5542]
  heading: [286.9, 109.4]
  forbidden_vehicles: []
- id: w27
  center: [102.9, 50.06]
  radius: 2.75
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w28
  center: [110.31, 49.86]
  radius: 2.48
  window: [2.6778, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w29
  center: [54.73, 21.97]
  radius: 1.17
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w30
  center: [89.83, 35.95]
  radius: 2.26
  window: [3.2841, 8.3328]
  heading: [169.5, 313.0]
  forbidden_vehicles: []
- id: w31
  center: [90.32, 64.35]
  radius: 2.15
  window: [1.8947, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w32
  center: [125.49, 38.82]
  radius: 1.27
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w33
  center: [38.44, 58.92]
  radius: 1.89
  window: [0.183, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w34
  center: [116.44, 40.85]
  radius: 2.44
  window: [0.0, null]
  heading: [77.0, 241.6]
  forbidden_vehicles: []
- id: w35
  center: [87.91, 33.81]
  radius: 2.41
  window: [3.3822, 7.5894]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w36
  center: [89.57, 30.08]
  radius: 0.9
  window: [0.0, 2.8899]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w37
  center: [158.48, 29.33]
  radius: 1.94
  window: [0.0, 4.7926]
  heading: [25.7, 149.7]
  forbidden_vehicles: []
- id: w38
  center: [82.38, 128.9]
  radius: 0.74
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w39
  center: [126.33, 106.0]
  radius: 1.36
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w40
  center: [50.82, 138.25]
  radius: 2.24
  window: [3.0149, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w41
  center: [43.0, 78.02]
  radius: 2.44
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
relative:
- {from: w2, to: w38, min: null, max: 2.5665}
- {from: w5, to: w41, min: -6.4508, max: null}
- {from: w35, to: w11, min: null, max: 0.4508}
cost:
  base: 1.0
  gaussians:
  - center: [25.79, 98.19]
    height: 12.76
    sigma: [18.59, 29.65]
    correlation: 0.38
  - center: [191.53, 194.83]
    height: 7.58
    sigma: [20.17, 28.18]
    correlation: 0.59
  - center: [101.37, 63.21]
    height: 2.17
    sigma: [22.48, 9.33]
    correlation: -0.35
  - center: [75.26, 69.55]
    height: 6.81
    sigma: [10.31, 29.07]
    correlation: -0.1
  - center: [196.25, 61.98]
    height: 17.48
    sigma: [27.21, 6.67]
    correlation: -0.08
  - center: [86.04, 75.55]
    height: 5.91
    sigma: [19.37, 27.5]
    correlation: -0.3
  - center: [88.65, 57.02]
    height: 6.06
    sigma: [16.34, 6.55]
    correlation: 0.57
  - center: [8.93, 64.75]
    height: 11.74
    sigma: [18.98, 16.77]
    correlation: 0.43
  - center: [55.07, 149.64]
    height: 11.23
    sigma: [6.84, 11.57]
    correlation: 0.48
  - center: [187.91, 186.38]
    height: 17.98
    sigma: [15.21, 19.79]
    correlation: 0.12
keepouts:
- - [126.8, 157.37]
  - [143.54, 143.19]
  - [147.11, 170.44]
- - [124.2, 139.85]
  - [134.73, 143.07]
  - [123.1, 151.43]
- - [183.02, 80.88]
  - [176.19, 92.99]
  - [169.08, 80.37]
objective: {makespan_weight: 0.0}
