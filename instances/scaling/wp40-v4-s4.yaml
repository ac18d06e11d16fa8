name: wp40-v4-s4
size: [200.0, 200.0]
units: {distance: mi, time: h}
vehicles:
- id: uav1
  start: [63.44, 49.39]
  heading: 195.5
  speed: 116.1
  turn_radius: 1.25
- id: uav2
  start: [133.7, 41.36]
  heading: 156.4
  speed: 141.9
  turn_radius: 1.29
- id: uav3
  start: [32.14, 164.71]
  heading: 93.0
  speed: 132.3
  turn_radius: 1.39
- id: uav4
  start: [182.94, 93.85]
  heading: 13.3
  speed: 139.5
  turn_radius: 1.28
waypoints:
- id: w1
  center: [146.22, 60.96]
  radius: 1.77
  window: [0.2803, 1.679]
  heading: [295.1, 74.0]
  forbidden_vehicles: []
- id: w2
  center: [44.83, 66.48]
  radius: 1.67
  window: [4.2516, 4.4435]
  heading: [86.4, 156.0]
  forbidden_vehicles: []
- id: w3
  center: [72.74, 147.53]
  radius: 2.77
  window: [0.4192, 1.7392]
  heading: [0.0, 360.0]
  forbidden_vehicles: [uav2]
- id: w4
  center: [73.36, 141.95]
  radius: 2.6
  window: [0.187, null]
  heading: [153.5, 202.3]
  forbidden_vehicles: []
- id: w5
  center: [89.92, 57.69]
  radius: 1.48
  window: [3.9173, 4.0688]
  heading: [98.3, 181.9]
  forbidden_vehicles: []
- id: w6
  center: [150.55, 166.14]
  radius: 2.57
  window: [0.0, 1.6632]
  heading: [68.5, 175.9]
  forbidden_vehicles: []
- id: w7
  center: [85.65, 40.95]
  radius: 2.31
  window: [2.0123, null]
  heading: [298.0, 67.1]
  forbidden_vehicles: []
- id: w8
  center: [62.69, 39.63]
  radius: 1.46
  window: [1.0965, null]
  heading: [78.4, 181.5]
  forbidden_vehicles: [uav4]
- id: w9
  center: [169.06, 125.92]
  radius: 2.56
  window: [0.2829, 0.3983]
  heading: [57.6, 192.4]
  forbidden_vehicles: []
- id: w10
  center: [67.56, 155.08]
  radius: 0.75
  window: [3.1178, 3.242]
  heading: [0.0, 360.0]
  forbidden_vehicles: [uav2, uav4]
- id: w11
  center: [156.04, 49.0]
  radius: 1.35
  window: [3.4799, 3.5706]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w12
  center: [136.44, 41.56]
  radius: 0.92
  window: [2.3159, 3.8007]
  heading: [281.0, 45.9]
  forbidden_vehicles: []
- id: w13
  center: [151.35, 188.03]
  radius: 2.95
  window: [1.9283, 2.8764]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w14
  center: [67.81, 160.18]
  radius: 1.53
  window: [1.8726, 2.7866]
  heading: [119.1, 213.3]
  forbidden_vehicles: [uav2, uav4]
- id: w15
  center: [22.2, 151.12]
  radius: 2.86
  window: [2.0547, 3.5784]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w16
  center: [82.94, 153.62]
  radius: 0.93
  window: [0.0, null]
  heading: [329.7, 112.9]
  forbidden_vehicles: []
- id: w17
  center: [156.01, 135.75]
  radius: 1.58
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w18
  center: [159.05, 54.26]
  radius: 0.82
  window: [0.6432, null]
  heading: [219.0, 9.2]
  forbidden_vehicles: []
- id: w19
  center: [119.45, 168.06]
  radius: 2.89
  window: [1.4425, 2.4616]
  heading: [0.0, 360.0]
  forbidden_vehicles: [uav1]
- id: w20
  center: [43.5, 151.22]
  radius: 1.91
  window: [0.0, null]
  heading: [303.9, 1.3]
  forbidden_vehicles: []
- id: w21
  center: [37.08, 108.27]
  radius: 0.51
  window: [2.5841, 2.7363]
  heading: [79.8, 159.3]
  forbidden_vehicles: []
- id: w22
  center: [90.71, 37.99]
  radius: 2.35
  window: [1.6911, 1.8164]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w23
  center: [41.1, 158.1]
  radius: 1.37
  window: [2.2395, null]
  heading: [158.4, 233.3]
  forbidden_vehicles: [uav1, uav2]
- id: w24
  center: [103.54, 65.67]
  radius: 1.61
  window: [1.5943, 2.8506]
  heading: [0.0, 360.0]
  forbidden_vehicles: [uav3, uav4]
- id: w25
  center: [168.12, 101.78]
  radius: 1.18
  window: [1.1584, 1.3074]
  heading: [0.0, 360.0]
  forbidden_vehicles: [uav3, uav4]
- id: w26
  center: [94.91, 154.42]
  radius: 0.87
  window: [0.1563, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w27
  center: [114.82, 161.87]
  radius: 0.5
  window: [0.7923, null]
  heading: [166.8, 216.1]
  forbidden_vehicles: []
- id: w28
  center: [100.27, 185.96]
  radius: 2.08
  window: [2.0251, 3.5859]
  heading: [0.0, 360.0]
  forbidden_vehicles: [uav1, uav2]
- id: w29
  center: [107.67, 174.31]
  radius: 0.61
  window: [1.5618, 2.1696]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w30
  center: [132.04, 55.03]
  radius: 0.99
  window: [0.0, null]
  heading: [102.6, 227.6]
  forbidden_vehicles: [uav3]
- id: w31
  center: [153.16, 75.64]
  radius: 0.76
  window: [1.2736, 2.9068]
  heading: [71.0, 152.2]
  forbidden_vehicles: []
- id: w32
  center: [122.64, 143.49]
  radius: 2.07
  window: [3.2328, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w33
  center: [71.38, 167.67]
  radius: 1.55
  window: [0.0, null]
  heading: [14.3, 151.5]
  forbidden_vehicles: [uav1, uav2]
- id: w34
  center: [163.36, 87.31]
  radius: 2.73
  window: [0.5774, null]
  heading: [49.2, 85.1]
  forbidden_vehicles: []
- id: w35
  center: [160.87, 181.36]
  radius: 1.8
  window: [0.0, null]
  heading: [231.6, 41.2]
  forbidden_vehicles: []
- id: w36
  center: [95.39, 50.68]
  radius: 0.91
  window: [0.0, null]
  heading: [316.5, 72.1]
  forbidden_vehicles: []
- id: w37
  center: [109.48, 164.84]
  radius: 0.53
  window: [3.0386, 3.2083]
  heading: [292.9, 65.0]
  forbidden_vehicles: []
- id: w38
  center: [164.0, 109.22]
  radius: 2.96
  window: [3.9246, null]
  heading: [264.9, 318.4]
  forbidden_vehicles: []
- id: w39
  center: [151.86, 36.07]
  radius: 0.81
  window: [0.0599, 0.8158]
  heading: [262.0, 55.6]
  forbidden_vehicles: []
- id: w40
  center: [72.6, 176.95]
  radius: 1.39
  window: [2.3008, 3.6391]
  heading: [284.6, 11.7]
  forbidden_vehicles: []
relative:
- {from: w8, to: w18, min: -0.7032, max: 0.5947}
- {from: w2, to: w9, min: null, max: -3.7307}
- {from: w12, to: w34, min: -3.1437, max: null}
- {from: w36, to: w31, min: 1.2139, max: 2.4181}
cost:
  base: 1.0
  gaussians:
  - center: [54.38, 54.69]
    height: 12.99
    sigma: [29.53, 26.94]
    correlation: 0.56
  - center: [23.01, 18.19]
    height: 8.68
    sigma: [15.37, 26.19]
    correlation: 0.22
  - center: [95.04, 7.59]
    height: 9.6
    sigma: [15.76, 7.19]
    correlation: -0.08
  - center: [78.61, 117.35]
    height: 3.16
    sigma: [27.85, 27.64]
    correlation: -0.08
  - center: [187.73, 133.14]
    height: 8.27
    sigma: [19.27, 9.3]
    correlation: -0.07
  - center: [142.35, 65.03]
    height: 10.76
    sigma: [12.9, 26.53]
    correlation: -0.16
keepouts:
- - [69.83, 91.79]
  - [83.78, 76.58]
  - [92.1, 97.78]
- - [129.63, 110.32]
  - [116.65, 123.54]
  - [113.53, 106.43]
objective: {makespan_weight: 0.0}
