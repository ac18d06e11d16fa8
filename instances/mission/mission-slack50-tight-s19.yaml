name: mission-slack50-tight-s19
size: [200.0, 200.0]
units: {distance: mi, time: h}
vehicles:
- id: uav1
  start: [61.11, 24.33]
  heading: 111.8
  speed: 121.0
  turn_radius: 1.46
- id: uav2
  start: [106.66, 67.61]
  heading: 329.9
  speed: 135.9
  turn_radius: 1.39
- id: uav3
  start: [84.47, 119.48]
  heading: 256.9
  speed: 146.4
  turn_radius: 1.22
waypoints:
- id: w1
  center: [124.47, 178.4]
  radius: 2.19
  window: [0.0157, 6.9717]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w2
  center: [110.73, 67.41]
  radius: 1.29
  window: [0.0, 4.9452]
  heading: [99.9, 177.7]
  forbidden_vehicles: []
- id: w3
  center: [143.65, 148.3]
  radius: 2.29
  window: [0.4277, 6.6785]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w4
  center: [45.29, 32.1]
  radius: 0.53
  window: [0.0, 3.0822]
  heading: [214.4, 19.0]
  forbidden_vehicles: []
- id: w5
  center: [46.4, 49.6]
  radius: 2.86
  window: [0.0, 2.5328]
  heading: [0.0, 360.0]
  forbidden_vehicles: [uav3]
- id: w6
  center: [172.44, 101.17]
  radius: 2.62
  window: [1.273, 5.0477]
  heading: [61.6, 154.8]
  forbidden_vehicles: []
- id: w7
  center: [50.24, 28.11]
  radius: 2.96
  window: [0.1119, 5.4721]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w8
  center: [83.98, 44.72]
  radius: 1.44
  window: [1.6506, 2.078]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w9
  center: [60.65, 155.68]
  radius: 1.7
  window: [3.0098, 7.2547]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w10
  center: [104.5, 52.6]
  radius: 1.99
  window: [0.0, 3.5423]
  heading: [312.8, 39.6]
  forbidden_vehicles: []
- id: w11
  center: [151.2, 169.68]
  radius: 1.7
  window: [0.0, 2.0124]
  heading: [314.9, 113.3]
  forbidden_vehicles: []
- id: w12
  center: [91.93, 162.25]
  radius: 2.51
  window: [4.4752, 7.1433]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w13
  center: [172.06, 118.61]
  radius: 1.51
  window: [0.7838, 7.2234]
  heading: [253.4, 326.8]
  forbidden_vehicles: []
- id: w14
  center: [36.98, 181.66]
  radius: 2.61
  window: [3.2173, 8.7447]
  heading: [266.5, 82.8]
  forbidden_vehicles: [uav2, uav3]
- id: w15
  center: [135.23, 52.06]
  radius: 0.7
  window: [1.3557, 7.0082]
  heading: [350.6, 65.3]
  forbidden_vehicles: []
- id: w16
  center: [65.88, 30.85]
  radius: 0.89
  window: [0.0, 4.5601]
  heading: [323.1, 14.7]
  forbidden_vehicles: []
- id: w17
  center: [136.94, 153.82]
  radius: 0.86
  window: [3.4384, 3.8696]
  heading: [243.9, 342.6]
  forbidden_vehicles: [uav2]
- id: w18
  center: [177.99, 124.23]
  radius: 0.91
  window: [5.3426, 8.4875]
  heading: [141.2, 191.1]
  forbidden_vehicles: []
- id: w19
  center: [36.78, 155.6]
  radius: 1.06
  window: [3.5545, 6.2932]
  heading: [64.3, 169.5]
  forbidden_vehicles: []
- id: w20
  center: [80.11, 126.15]
  radius: 2.24
  window: [5.826, 9.9408]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w21
  center: [152.32, 26.32]
  radius: 2.11
  window: [0.0, 4.6163]
  heading: [0.0, 360.0]
  forbidden_vehicles: [uav1, uav3]
- id: w22
  center: [147.59, 52.82]
  radius: 2.97
  window: [1.5588, 4.968]
  heading: [37.0, 151.1]
  forbidden_vehicles: []
- id: w23
  center: [160.59, 125.1]
  radius: 1.6
  window: [0.1646, 4.6176]
  heading: [260.2, 348.7]
  forbidden_vehicles: []
- id: w24
  center: [101.81, 163.99]
  radius: 1.84
  window: [0.0713, 0.7744]
  heading: [23.7, 76.5]
  forbidden_vehicles: []
- id: w25
  center: [109.61, 43.88]
  radius: 1.39
  window: [0.0, 1.636]
  heading: [257.2, 64.3]
  forbidden_vehicles: []
- id: w26
  center: [13.29, 27.33]
  radius: 1.79
  window: [0.0, 6.0316]
  heading: [332.0, 118.6]
  forbidden_vehicles: []
- id: w27
  center: [98.24, 27.39]
  radius: 2.47
  window: [0.0, 2.3277]
  heading: [153.6, 195.2]
  forbidden_vehicles: []
- id: w28
  center: [171.17, 51.06]
  radius: 1.23
  window: [0.5107, 4.2291]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w29
  center: [129.97, 126.47]
  radius: 1.12
  window: [0.8254, 6.8571]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w30
  center: [158.06, 135.61]
  radius: 2.77
  window: [5.5289, 8.8353]
  heading: [329.6, 57.0]
  forbidden_vehicles: []
- id: w31
  center: [59.79, 44.94]
  radius: 0.69
  window: [0.0, 3.7884]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w32
  center: [78.12, 153.96]
  radius: 1.74
  window: [4.69, 5.1042]
  heading: [50.7, 191.7]
  forbidden_vehicles: [uav2, uav3]
- id: w33
  center: [129.24, 124.64]
  radius: 2.36
  window: [5.3636, 10.5941]
  heading: [133.2, 187.0]
  forbidden_vehicles: []
- id: w34
  center: [113.01, 49.46]
  radius: 0.77
  window: [0.0, 2.7314]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w35
  center: [176.47, 14.01]
  radius: 2.7
  window: [1.5351, 2.2442]
  heading: [285.8, 320.7]
  forbidden_vehicles: []
- id: w36
  center: [129.37, 130.62]
  radius: 2.88
  window: [4.3111, 4.835]
  heading: [47.4, 203.9]
  forbidden_vehicles: [uav2, uav3]
- id: w37
  center: [164.08, 99.97]
  radius: 2.1
  window: [2.1237, 5.9069]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w38
  center: [77.35, 39.82]
  radius: 0.68
  window: [0.0, 6.2744]
  heading: [272.7, 57.8]
  forbidden_vehicles: [uav2, uav3]
- id: w39
  center: [74.43, 141.4]
  radius: 1.91
  window: [2.4118, 6.0544]
  heading: [138.5, 243.4]
  forbidden_vehicles: []
- id: w40
  center: [33.9, 34.04]
  radius: 1.9
  window: [0.8546, 5.7941]
  heading: [226.8, 332.6]
  forbidden_vehicles: [uav2, uav3]
- id: w41
  center: [182.82, 37.36]
  radius: 0.65
  window: [0.0, 3.4785]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
relative:
- {from: w9, to: w30, min: null, max: 3.798}
- {from: w11, to: w12, min: null, max: 6.5499}
- {from: w12, to: w32, min: null, max: 2.0666}
- {from: w15, to: w39, min: -1.8213, max: 4.7648}
- {from: w10, to: w22, min: -1.1862, max: null}
- {from: w28, to: w30, min: 5.048859194679643, max: 5.048859194679643}
cost:
  base: 1.0
  gaussians:
  - center: [85.78, 180.11]
    height: 10.37
    sigma: [6.23, 8.53]
    correlation: -0.52
  - center: [179.22, 14.41]
    height: 18.9
    sigma: [4.28, 10.53]
    correlation: -0.33
  - center: [1.31, 85.69]
    height: 37.04
    sigma: [6.05, 8.82]
    correlation: -0.19
  - center: [57.98, 139.23]
    height: 12.51
    sigma: [11.16, 9.7]
    correlation: 0.45
  - center: [41.87, 18.49]
    height: 33.59
    sigma: [9.91, 7.33]
    correlation: -0.43
  - center: [37.61, 157.94]
    height: 39.68
    sigma: [5.23, 7.82]
    correlation: 0.25
  - center: [173.43, 173.99]
    height: 14.04
    sigma: [5.19, 9.28]
    correlation: 0.05
  - center: [78.55, 128.13]
    height: 36.96
    sigma: [7.75, 6.16]
    correlation: 0.15
  - center: [17.89, 82.99]
    height: 16.81
    sigma: [5.6, 9.88]
    correlation: -0.04
  - center: [6.69, 158.4]
    height: 35.88
    sigma: [4.04, 10.2]
    correlation: 0.2
keepouts:
- - [135.18, 82.75]
  - [130.68, 107.04]
  - [114.2, 90.26]
- - [30.66, 105.72]
  - [19.59, 105.3]
  - [24.97, 94.76]
- - [62.39, 68.22]
  - [59.87, 94.79]
  - [38.7, 84.42]
- - [109.71, 99.12]
  - [101.65, 104.86]
  - [99.02, 93.92]
objective: {makespan_weight: 0.0}
