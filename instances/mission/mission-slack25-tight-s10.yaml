name: mission-slack25-tight-s10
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
waypoints:
- id: w1
  center: [171.36, 114.52]
  radius: 2.72
  window: [0.8692, 3.0504]
  heading: [102.4, 241.1]
  forbidden_vehicles: []
- id: w2
  center: [183.21, 92.09]
  radius: 0.72
  window: [1.9489, 3.7105]
  heading: [54.1, 174.5]
  forbidden_vehicles: []
- id: w3
  center: [114.38, 46.73]
  radius: 2.62
  window: [0.0, 1.8506]
  heading: [162.5, 239.2]
  forbidden_vehicles: []
- id: w4
  center: [169.39, 65.41]
  radius: 2.97
  window: [2.9351, 3.117]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w5
  center: [109.34, 71.97]
  radius: 2.78
  window: [0.4829, 2.5163]
  heading: [9.8, 180.5]
  forbidden_vehicles: []
- id: w6
  center: [140.02, 66.75]
  radius: 0.84
  window: [1.983, 3.3658]
  heading: [0.0, 360.0]
  forbidden_vehicles: [uav1]
- id: w7
  center: [175.16, 140.58]
  radius: 2.58
  window: [3.2367, 3.453]
  heading: [0.0, 360.0]
  forbidden_vehicles: [uav2]
- id: w8
  center: [157.27, 117.67]
  radius: 1.03
  window: [2.1033, 3.5019]
  heading: [0.0, 360.0]
  forbidden_vehicles: [uav2, uav3]
- id: w9
  center: [128.38, 34.9]
  radius: 0.84
  window: [4.0637, 5.5816]
  heading: [301.7, 89.1]
  forbidden_vehicles: []
- id: w10
  center: [174.96, 106.7]
  radius: 1.26
  window: [1.5498, 3.3987]
  heading: [23.7, 145.4]
  forbidden_vehicles: []
- id: w11
  center: [164.66, 145.17]
  radius: 0.82
  window: [3.2722, 4.2104]
  heading: [0.0, 360.0]
  forbidden_vehicles: [uav2]
- id: w12
  center: [165.7, 98.94]
  radius: 2.86
  window: [1.8206, 3.8475]
  heading: [0.0, 360.0]
  forbidden_vehicles: [uav1, uav3]
- id: w13
  center: [56.62, 109.42]
  radius: 0.96
  window: [4.2236, 4.4311]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w14
  center: [127.81, 59.56]
  radius: 2.72
  window: [1.92, 3.6489]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w15
  center: [156.4, 51.19]
  radius: 0.79
  window: [2.4733, 5.2911]
  heading: [216.5, 25.5]
  forbidden_vehicles: []
- id: w16
  center: [139.03, 141.1]
  radius: 1.34
  window: [0.8234, 2.737]
  heading: [275.7, 19.6]
  forbidden_vehicles: []
- id: w17
  center: [155.85, 10.03]
  radius: 0.86
  window: [2.8606, 4.1911]
  heading: [246.3, 43.8]
  forbidden_vehicles: [uav2]
- id: w18
  center: [123.86, 187.57]
  radius: 1.54
  window: [1.3307, 2.9105]
  heading: [263.4, 5.3]
  forbidden_vehicles: []
- id: w19
  center: [88.3, 29.08]
  radius: 2.35
  window: [3.9498, 5.9712]
  heading: [323.5, 48.5]
  forbidden_vehicles: []
- id: w20
  center: [124.62, 87.21]
  radius: 1.48
  window: [3.3956, 4.942]
  heading: [86.9, 209.5]
  forbidden_vehicles: []
- id: w21
  center: [103.28, 78.08]
  radius: 0.62
  window: [5.3875, 6.6796]
  heading: [93.8, 163.4]
  forbidden_vehicles: [uav3]
- id: w22
  center: [112.5, 85.33]
  radius: 0.57
  window: [1.4489, 2.4356]
  heading: [34.7, 202.3]
  forbidden_vehicles: []
- id: w23
  center: [85.24, 82.34]
  radius: 1.47
  window: [4.066, 5.7639]
  heading: [322.1, 2.8]
  forbidden_vehicles: []
- id: w24
  center: [118.67, 33.85]
  radius: 0.67
  window: [0.8537, 2.7528]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w25
  center: [142.14, 128.84]
  radius: 1.81
  window: [0.4877, 2.4869]
  heading: [17.7, 123.7]
  forbidden_vehicles: []
- id: w26
  center: [121.68, 34.19]
  radius: 2.42
  window: [0.0, 2.0841]
  heading: [39.4, 84.1]
  forbidden_vehicles: []
- id: w27
  center: [133.77, 42.72]
  radius: 0.7
  window: [4.363, 4.4257]
  heading: [0.0, 360.0]
  forbidden_vehicles: [uav2, uav3]
- id: w28
  center: [144.16, 35.45]
  radius: 2.3
  window: [3.6546, 4.3852]
  heading: [63.5, 180.1]
  forbidden_vehicles: []
- id: w29
  center: [123.91, 69.44]
  radius: 2.33
  window: [0.1967, 1.7368]
  heading: [154.4, 277.1]
  forbidden_vehicles: []
- id: w30
  center: [50.12, 105.74]
  radius: 2.0
  window: [3.4872, 5.404]
  heading: [257.9, 334.8]
  forbidden_vehicles: []
- id: w31
  center: [160.65, 41.01]
  radius: 1.57
  window: [5.2737, 5.5036]
  heading: [13.7, 153.5]
  forbidden_vehicles: [uav2]
- id: w32
  center: [94.58, 87.83]
  radius: 2.76
  window: [3.1961, 5.3506]
  heading: [175.1, 351.9]
  forbidden_vehicles: []
- id: w33
  center: [146.56, 65.64]
  radius: 2.65
  window: [0.0, 2.6167]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w34
  center: [136.17, 153.24]
  radius: 1.73
  window: [1.6731, 2.9016]
  heading: [0.0, 360.0]
  forbidden_vehicles: [uav2]
- id: w35
  center: [129.43, 103.95]
  radius: 2.65
  window: [2.3497, 3.9812]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w36
  center: [125.54, 42.55]
  radius: 1.01
  window: [0.0, 1.9797]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w37
  center: [155.3, 90.85]
  radius: 2.48
  window: [2.9858, 5.2934]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w38
  center: [157.64, 89.8]
  radius: 1.28
  window: [0.2209, 1.7519]
  heading: [34.5, 122.6]
  forbidden_vehicles: []
- id: w39
  center: [129.16, 146.45]
  radius: 2.98
  window: [0.0, 1.5437]
  heading: [237.9, 285.7]
  forbidden_vehicles: []
- id: w40
  center: [126.54, 100.1]
  radius: 2.26
  window: [0.1716, 1.6152]
  heading: [188.6, 350.9]
  forbidden_vehicles: []
- id: w41
  center: [117.21, 21.36]
  radius: 1.48
  window: [0.0, 1.7854]
  heading: [88.4, 244.1]
  forbidden_vehicles: []
relative:
- {from: w29, to: w37, min: null, max: 4.2233}
- {from: w14, to: w8, min: null, max: 0.6803}
- {from: w18, to: w33, min: -0.7690739557365929, max: -0.7690739557365929}
- {from: w6, to: w29, min: -1.622187597692768, max: -1.622187597692768}
- {from: w24, to: w19, min: 2.0958, max: 4.0341}
- {from: w39, to: w27, min: 3.9280009646493412, max: 3.9280009646493412}
cost:
  base: 1.0
  gaussians:
  - center: [199.54, 0.93]
    height: 34.04
    sigma: [4.14, 6.43]
    correlation: 0.13
  - center: [15.39, 120.84]
    height: 13.61
    sigma: [8.75, 9.33]
    correlation: -0.39
  - center: [96.77, 75.1]
    height: 18.44
    sigma: [4.68, 7.11]
    correlation: -0.08
  - center: [197.96, 42.25]
    height: 28.66
    sigma: [8.4, 11.85]
    correlation: 0.08
  - center: [134.29, 34.16]
    height: 37.92
    sigma: [6.91, 4.45]
    correlation: -0.49
  - center: [37.82, 47.15]
    height: 21.99
    sigma: [6.3, 5.4]
    correlation: 0.17
  - center: [13.97, 147.55]
    height: 39.91
    sigma: [5.44, 5.78]
    correlation: -0.46
  - center: [91.82, 4.29]
    height: 16.36
    sigma: [4.45, 6.59]
    correlation: 0.56
  - center: [110.85, 173.8]
    height: 15.29
    sigma: [7.18, 4.61]
    correlation: -0.32
  - center: [105.89, 50.78]
    height: 27.36
    sigma: [8.22, 11.18]
    correlation: 0.24
keepouts:
- - [65.33, 73.12]
  - [62.04, 54.32]
  - [82.32, 66.08]
- - [35.53, 47.83]
  - [43.97, 33.8]
  - [52.5, 42.14]
- - [82.61, 107.48]
  - [102.47, 111.97]
  - [83.81, 121.76]
- - [79.68, 151.98]
  - [91.99, 145.83]
  - [92.18, 162.86]
objective: {makespan_weight: 0.0}
