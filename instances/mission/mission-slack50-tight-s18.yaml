name: mission-slack50-tight-s18
size: [200.0, 200.0]
units: {distance: mi, time: h}
vehicles:
- id: uav1
  start: [62.3, 28.23]
  heading: 349.1
  speed: 120.0
  turn_radius: 1.36
- id: uav2
  start: [113.22, 95.76]
  heading: 44.1
  speed: 128.2
  turn_radius: 1.32
- id: uav3
  start: [170.07, 166.84]
  heading: 341.4
  speed: 115.7
  turn_radius: 1.37
waypoints:
- id: w1
  center: [98.85, 97.61]
  radius: 2.72
  window: [3.6323, 6.4033]
  heading: [103.1, 266.0]
  forbidden_vehicles: []
- id: w2
  center: [104.77, 132.97]
  radius: 1.99
  window: [3.0979, 3.5708]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w3
  center: [68.03, 55.59]
  radius: 2.44
  window: [0.4682, 3.7503]
  heading: [10.6, 54.4]
  forbidden_vehicles: []
- id: w4
  center: [156.41, 56.1]
  radius: 0.71
  window: [3.4395, 4.0247]
  heading: [84.0, 178.6]
  forbidden_vehicles: []
- id: w5
  center: [105.08, 93.24]
  radius: 2.4
  window: [3.0588, 7.1538]
  heading: [20.4, 175.0]
  forbidden_vehicles: []
- id: w6
  center: [110.15, 94.98]
  radius: 0.68
  window: [0.0, 4.4657]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w7
  center: [72.96, 174.88]
  radius: 2.74
  window: [0.1702, 2.3097]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w8
  center: [180.13, 75.09]
  radius: 0.82
  window: [3.4222, 7.6166]
  heading: [164.8, 195.0]
  forbidden_vehicles: []
- id: w9
  center: [136.7, 91.07]
  radius: 0.72
  window: [5.4192, 9.3347]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w10
  center: [61.56, 61.27]
  radius: 1.04
  window: [0.0, 1.6156]
  heading: [115.9, 239.0]
  forbidden_vehicles: []
- id: w11
  center: [74.48, 125.63]
  radius: 2.74
  window: [0.0, 2.5219]
  heading: [0.0, 360.0]
  forbidden_vehicles: [uav3]
- id: w12
  center: [107.44, 133.77]
  radius: 1.53
  window: [3.6631, 5.8954]
  heading: [0.0, 360.0]
  forbidden_vehicles: [uav1]
- id: w13
  center: [105.07, 34.85]
  radius: 1.91
  window: [0.8688, 5.8322]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w14
  center: [76.47, 76.65]
  radius: 1.12
  window: [0.0, 3.3796]
  heading: [70.1, 142.1]
  forbidden_vehicles: []
- id: w15
  center: [77.85, 108.34]
  radius: 1.91
  window: [3.5279, 7.3119]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w16
  center: [101.9, 86.84]
  radius: 0.93
  window: [6.197, 6.4692]
  heading: [275.7, 308.2]
  forbidden_vehicles: []
- id: w17
  center: [105.06, 76.39]
  radius: 0.86
  window: [4.3691, 8.137]
  heading: [107.6, 256.6]
  forbidden_vehicles: []
- id: w18
  center: [95.13, 111.95]
  radius: 2.73
  window: [0.7117, 6.3788]
  heading: [289.7, 59.8]
  forbidden_vehicles: [uav1]
- id: w19
  center: [88.84, 68.04]
  radius: 2.76
  window: [2.3108, 2.7101]
  heading: [0.0, 360.0]
  forbidden_vehicles: [uav2]
- id: w20
  center: [93.25, 92.0]
  radius: 2.45
  window: [0.5324, 5.9889]
  heading: [21.8, 170.5]
  forbidden_vehicles: []
- id: w21
  center: [91.17, 71.82]
  radius: 2.68
  window: [0.0, 3.1887]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w22
  center: [103.49, 180.8]
  radius: 2.65
  window: [0.4503, 0.777]
  heading: [145.3, 305.4]
  forbidden_vehicles: []
- id: w23
  center: [75.49, 141.4]
  radius: 1.68
  window: [1.7658, 2.108]
  heading: [210.7, 349.8]
  forbidden_vehicles: []
- id: w24
  center: [53.11, 177.93]
  radius: 1.29
  window: [0.0, 4.8389]
  heading: [264.2, 308.3]
  forbidden_vehicles: [uav1]
- id: w25
  center: [106.79, 103.69]
  radius: 1.55
  window: [5.8553, 6.2706]
  heading: [314.1, 20.7]
  forbidden_vehicles: []
- id: w26
  center: [140.86, 97.34]
  radius: 1.49
  window: [3.104, 4.9778]
  heading: [286.3, 91.5]
  forbidden_vehicles: []
- id: w27
  center: [82.24, 101.8]
  radius: 2.17
  window: [0.8009, 6.2769]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w28
  center: [144.2, 109.31]
  radius: 0.58
  window: [1.6432, 2.0794]
  heading: [0.0, 360.0]
  forbidden_vehicles: [uav1]
- id: w29
  center: [71.93, 77.02]
  radius: 2.39
  window: [0.9983, 6.9547]
  heading: [203.6, 357.2]
  forbidden_vehicles: []
- id: w30
  center: [138.43, 102.57]
  radius: 2.6
  window: [0.0, 3.3078]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w31
  center: [85.58, 114.18]
  radius: 0.69
  window: [0.0, 4.8551]
  heading: [82.6, 228.7]
  forbidden_vehicles: []
- id: w32
  center: [87.71, 123.75]
  radius: 2.26
  window: [0.0, 4.9918]
  heading: [221.1, 345.1]
  forbidden_vehicles: []
- id: w33
  center: [138.57, 86.75]
  radius: 0.84
  window: [3.7159, 6.0275]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w34
  center: [135.53, 23.31]
  radius: 2.6
  window: [0.813, 4.3948]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w35
  center: [63.21, 182.34]
  radius: 1.84
  window: [0.1362, 3.4221]
  heading: [117.1, 187.7]
  forbidden_vehicles: []
- id: w36
  center: [103.82, 28.11]
  radius: 1.89
  window: [3.8867, 9.8983]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w37
  center: [94.65, 130.09]
  radius: 1.2
  window: [3.3048, 8.2626]
  heading: [253.2, 13.1]
  forbidden_vehicles: [uav1, uav3]
- id: w38
  center: [70.4, 133.74]
  radius: 1.4
  window: [0.5342, 5.2332]
  heading: [143.0, 294.7]
  forbidden_vehicles: []
- id: w39
  center: [82.77, 186.91]
  radius: 0.53
  window: [3.8243, 7.577]
  heading: [215.4, 339.7]
  forbidden_vehicles: []
- id: w40
  center: [79.6, 30.64]
  radius: 1.44
  window: [0.1151, 0.4295]
  heading: [56.9, 125.0]
  forbidden_vehicles: []
- id: w41
  center: [123.44, 92.77]
  radius: 2.04
  window: [1.0406, 4.4238]
  heading: [196.5, 239.0]
  forbidden_vehicles: []
relative:
- {from: w10, to: w29, min: 1.2309, max: 4.0697}
- {from: w7, to: w39, min: 4.03198937871254, max: 4.03198937871254}
- {from: w15, to: w35, min: -4.862107881884928, max: -4.862107881884928}
- {from: w39, to: w37, min: 0.45541213613389786, max: 0.45541213613389786}
- {from: w8, to: w4, min: -3.1215, max: null}
- {from: w40, to: w36, min: 4.8605, max: 6.9751}
cost:
  base: 1.0
  gaussians:
  - center: [69.15, 197.48]
    height: 21.94
    sigma: [8.25, 9.85]
    correlation: -0.58
  - center: [136.76, 132.44]
    height: 12.43
    sigma: [4.6, 11.69]
    correlation: 0.1
  - center: [36.78, 54.31]
    height: 23.98
    sigma: [7.58, 4.21]
    correlation: 0.18
  - center: [185.86, 46.43]
    height: 18.66
    sigma: [8.68, 4.52]
    correlation: -0.24
  - center: [158.38, 192.42]
    height: 21.53
    sigma: [5.23, 6.9]
    correlation: -0.4
  - center: [163.75, 55.51]
    height: 28.7
    sigma: [4.37, 11.08]
    correlation: 0.35
  - center: [64.69, 196.79]
    height: 39.96
    sigma: [9.41, 10.39]
    correlation: -0.29
  - center: [21.87, 5.46]
    height: 24.92
    sigma: [9.58, 11.7]
    correlation: -0.45
  - center: [165.69, 120.0]
    height: 34.51
    sigma: [7.1, 4.08]
    correlation: -0.35
  - center: [113.81, 15.09]
    height: 30.56
    sigma: [8.79, 5.95]
    correlation: -0.01
keepouts:
- - [17.54, 129.92]
  - [38.58, 135.75]
  - [26.1, 153.52]
- - [32.61, 72.84]
  - [51.96, 79.42]
  - [36.2, 89.72]
- - [122.01, 161.81]
  - [114.14, 158.22]
  - [123.85, 148.54]
- - [139.02, 53.89]
  - [125.2, 58.19]
  - [129.56, 46.78]
objective: {makespan_weight: 0.0}
