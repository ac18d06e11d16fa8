name: mission-slack25-tight-s8
size: [200.0, 200.0]
units: {distance: mi, time: h}
vehicles:
- id: uav1
  start: [68.82, 149.63]
  heading: 313.2
  speed: 116.3
  turn_radius: 1.49
- id: uav2
  start: [78.11, 32.4]
  heading: 172.4
  speed: 119.6
  turn_radius: 1.22
- id: uav3
  start: [45.77, 47.34]
  heading: 293.0
  speed: 112.1
  turn_radius: 1.13
waypoints:
- id: w1
  center: [162.25, 72.16]
  radius: 1.57
  window: [0.6993, 3.24]
  heading: [93.0, 154.9]
  forbidden_vehicles: [uav1]
- id: w2
  center: [126.15, 60.93]
  radius: 1.84
  window: [0.3203, 2.226]
  heading: [359.2, 72.5]
  forbidden_vehicles: []
- id: w3
  center: [105.26, 51.77]
  radius: 2.77
  window: [1.0472, 2.1629]
  heading: [173.5, 275.9]
  forbidden_vehicles: []
- id: w4
  center: [91.69, 147.04]
  radius: 1.72
  window: [1.554, 4.3476]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w5
  center: [142.28, 136.14]
  radius: 1.45
  window: [2.8129, 3.0588]
  heading: [0.0, 360.0]
  forbidden_vehicles: [uav2]
- id: w6
  center: [118.9, 56.63]
  radius: 0.84
  window: [3.9407, 6.4501]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w7
  center: [37.66, 39.13]
  radius: 1.67
  window: [5.1796, 5.4755]
  heading: [108.9, 239.5]
  forbidden_vehicles: []
- id: w8
  center: [154.57, 120.34]
  radius: 1.53
  window: [1.1901, 4.3579]
  heading: [246.6, 350.9]
  forbidden_vehicles: []
- id: w9
  center: [49.4, 143.36]
  radius: 1.9
  window: [2.6247, 4.6613]
  heading: [335.1, 14.7]
  forbidden_vehicles: []
- id: w10
  center: [108.33, 134.88]
  radius: 2.48
  window: [3.9892, 4.9763]
  heading: [337.7, 60.4]
  forbidden_vehicles: []
- id: w11
  center: [48.97, 31.86]
  radius: 2.46
  window: [5.8449, 5.9906]
  heading: [313.8, 26.8]
  forbidden_vehicles: []
- id: w12
  center: [103.26, 89.34]
  radius: 1.37
  window: [5.2689, 7.9926]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w13
  center: [159.16, 67.4]
  radius: 1.27
  window: [0.0, 1.7925]
  heading: [330.2, 107.2]
  forbidden_vehicles: []
- id: w14
  center: [106.5, 90.66]
  radius: 1.0
  window: [7.7361, 8.0076]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w15
  center: [139.11, 77.05]
  radius: 1.97
  window: [2.5891, 5.5664]
  heading: [133.3, 216.9]
  forbidden_vehicles: []
- id: w16
  center: [102.38, 46.53]
  radius: 1.47
  window: [5.4729, 5.7151]
  heading: [201.2, 284.8]
  forbidden_vehicles: [uav2, uav3]
- id: w17
  center: [76.79, 53.59]
  radius: 0.89
  window: [0.0, 2.1201]
  heading: [264.0, 68.6]
  forbidden_vehicles: []
- id: w18
  center: [160.48, 87.85]
  radius: 2.59
  window: [2.6707, 5.1559]
  heading: [302.5, 20.1]
  forbidden_vehicles: []
- id: w19
  center: [117.24, 79.67]
  radius: 1.14
  window: [4.4357, 6.4035]
  heading: [216.0, 276.3]
  forbidden_vehicles: []
- id: w20
  center: [66.5, 151.26]
  radius: 2.23
  window: [1.87, 4.4096]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w21
  center: [133.83, 114.04]
  radius: 0.82
  window: [3.1828, 6.8045]
  heading: [216.0, 254.8]
  forbidden_vehicles: [uav2]
- id: w22
  center: [116.12, 56.43]
  radius: 1.49
  window: [0.0, 2.351]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w23
  center: [50.71, 52.25]
  radius: 2.32
  window: [0.0, 2.2061]
  heading: [296.0, 115.2]
  forbidden_vehicles: []
- id: w24
  center: [86.32, 125.28]
  radius: 1.55
  window: [0.3736, 0.6265]
  heading: [0.0, 360.0]
  forbidden_vehicles: [uav2, uav3]
- id: w25
  center: [118.55, 89.15]
  radius: 2.12
  window: [2.0583, 3.3847]
  heading: [27.3, 125.7]
  forbidden_vehicles: []
- id: w26
  center: [92.01, 55.27]
  radius: 2.99
  window: [5.2129, 7.2583]
  heading: [64.6, 112.3]
  forbidden_vehicles: []
- id: w27
  center: [91.34, 48.37]
  radius: 1.59
  window: [1.8306, 3.66]
  heading: [13.6, 44.9]
  forbidden_vehicles: []
- id: w28
  center: [152.49, 122.85]
  radius: 1.36
  window: [3.4741, 3.7784]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w29
  center: [183.53, 126.93]
  radius: 2.05
  window: [2.482, 2.7365]
  heading: [116.9, 148.5]
  forbidden_vehicles: []
- id: w30
  center: [175.72, 78.53]
  radius: 2.28
  window: [2.0055, 4.3161]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w31
  center: [147.27, 83.55]
  radius: 2.36
  window: [0.9833, 2.8416]
  heading: [120.5, 226.5]
  forbidden_vehicles: [uav1, uav3]
- id: w32
  center: [115.53, 77.4]
  radius: 2.74
  window: [0.0, 1.4554]
  heading: [251.8, 19.0]
  forbidden_vehicles: []
- id: w33
  center: [125.63, 121.73]
  radius: 1.53
  window: [5.797, 8.793]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w34
  center: [142.0, 137.35]
  radius: 2.59
  window: [1.0117, 2.8922]
  heading: [0.0, 360.0]
  forbidden_vehicles: [uav3]
- id: w35
  center: [119.1, 74.27]
  radius: 2.43
  window: [3.8065, 5.9424]
  heading: [0.0, 360.0]
  forbidden_vehicles: [uav1]
- id: w36
  center: [173.4, 67.74]
  radius: 0.88
  window: [1.1392, 2.5045]
  heading: [14.2, 91.0]
  forbidden_vehicles: []
- id: w37
  center: [119.11, 65.27]
  radius: 2.19
  window: [0.0, 2.0158]
  heading: [18.4, 167.3]
  forbidden_vehicles: []
- id: w38
  center: [141.04, 141.02]
  radius: 2.65
  window: [1.879, 4.3727]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w39
  center: [173.98, 45.49]
  radius: 2.57
  window: [1.7357, 1.8597]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w40
  center: [167.08, 76.97]
  radius: 0.85
  window: [3.891, 4.1497]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w41
  center: [145.26, 162.57]
  radius: 2.73
  window: [2.5754, 2.7688]
  heading: [246.1, 44.4]
  forbidden_vehicles: [uav1, uav3]
relative:
- {from: w9, to: w7, min: -0.4705, max: 2.7092}
- {from: w18, to: w34, min: null, max: 0.3402}
- {from: w19, to: w25, min: null, max: -1.8304}
- {from: w3, to: w29, min: null, max: 2.1464}
- {from: w2, to: w35, min: 1.7971, max: 4.973}
- {from: w19, to: w16, min: 0.32244307224207436, max: 0.32244307224207436}
cost:
  base: 1.0
  gaussians:
  - center: [128.09, 198.58]
    height: 31.77
    sigma: [4.04, 8.35]
    correlation: -0.45
  - center: [144.88, 19.51]
    height: 31.17
    sigma: [4.15, 9.76]
    correlation: 0.15
  - center: [146.71, 156.01]
    height: 26.11
    sigma: [11.12, 9.5]
    correlation: -0.11
  - center: [82.26, 75.3]
    height: 21.62
    sigma: [10.21, 4.42]
    correlation: -0.26
  - center: [173.75, 74.79]
    height: 32.2
    sigma: [5.67, 10.84]
    correlation: -0.49
  - center: [125.91, 22.6]
    height: 27.78
    sigma: [8.79, 5.23]
    correlation: -0.26
  - center: [16.28, 68.51]
    height: 14.61
    sigma: [5.21, 6.14]
    correlation: -0.39
  - center: [186.44, 151.85]
    height: 11.42
    sigma: [5.26, 11.45]
    correlation: 0.08
  - center: [90.65, 11.66]
    height: 11.87
    sigma: [7.36, 7.19]
    correlation: -0.16
  - center: [7.23, 55.27]
    height: 31.19
    sigma: [7.98, 6.84]
    correlation: 0.36
keepouts:
- - [40.82, 76.28]
  - [56.2, 78.91]
  - [48.45, 91.25]
- - [84.54, 78.44]
  - [80.78, 110.03]
  - [66.12, 94.79]
- - [111.69, 40.05]
  - [119.94, 22.98]
  - [130.11, 42.4]
- - [26.3, 143.17]
  - [24.84, 127.29]
  - [37.83, 130.42]
objective: {makespan_weight: 0.0}
