name: mission-slack10-tight-s0
size: [200.0, 200.0]
units: {distance: mi, time: h}
vehicles:
- id: uav1
  start: [21.05, 16.84]
  heading: 292.8
  speed: 131.8
  turn_radius: 1.13
- id: uav2
  start: [139.47, 107.5]
  heading: 336.6
  speed: 145.6
  turn_radius: 1.3
- id: uav3
  start: [161.47, 19.78]
  heading: 262.7
  speed: 140.8
  turn_radius: 1.0
waypoints:
- id: w1
  center: [145.86, 102.33]
  radius: 2.86
  window: [6.0451, 6.1328]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w2
  center: [157.74, 94.27]
  radius: 1.06
  window: [1.1904, 2.2454]
  heading: [0.0, 360.0]
  forbidden_vehicles: [uav2]
- id: w3
  center: [144.2, 163.79]
  radius: 1.94
  window: [4.1006, 4.804]
  heading: [0.0, 360.0]
  forbidden_vehicles: [uav1]
- id: w4
  center: [107.62, 106.54]
  radius: 2.29
  window: [4.3526, 5.4325]
  heading: [58.8, 127.4]
  forbidden_vehicles: [uav1]
- id: w5
  center: [73.9, 50.43]
  radius: 0.98
  window: [0.3991, 1.0374]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w6
  center: [142.84, 137.1]
  radius: 2.31
  window: [1.5819, 2.1298]
  heading: [77.2, 249.1]
  forbidden_vehicles: []
- id: w7
  center: [176.84, 76.46]
  radius: 2.56
  window: [0.9834, 2.126]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w8
  center: [123.3, 167.75]
  radius: 2.78
  window: [2.2116, 2.7851]
  heading: [235.1, 295.5]
  forbidden_vehicles: [uav1, uav3]
- id: w9
  center: [132.46, 71.31]
  radius: 1.31
  window: [3.6171, 4.3304]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w10
  center: [110.58, 139.75]
  radius: 2.95
  window: [1.9919, 3.219]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w11
  center: [170.24, 107.99]
  radius: 1.82
  window: [7.0318, 7.1232]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w12
  center: [133.12, 120.89]
  radius: 0.77
  window: [4.1083, 5.1161]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w13
  center: [120.09, 35.46]
  radius: 1.66
  window: [0.577, 1.3649]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w14
  center: [54.57, 132.03]
  radius: 1.83
  window: [2.67, 3.1879]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w15
  center: [179.25, 130.57]
  radius: 2.19
  window: [1.2528, 2.286]
  heading: [315.9, 117.5]
  forbidden_vehicles: [uav2, uav3]
- id: w16
  center: [157.6, 75.57]
  radius: 2.47
  window: [3.5384, 3.6416]
  heading: [76.2, 117.6]
  forbidden_vehicles: [uav1, uav3]
- id: w17
  center: [118.88, 65.13]
  radius: 2.43
  window: [4.7568, 5.4013]
  heading: [214.8, 324.0]
  forbidden_vehicles: []
- id: w18
  center: [106.57, 71.3]
  radius: 2.19
  window: [0.8673, 1.6785]
  heading: [334.8, 86.8]
  forbidden_vehicles: []
- id: w19
  center: [155.95, 54.65]
  radius: 1.46
  window: [2.5809, 3.3875]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w20
  center: [150.1, 107.67]
  radius: 1.15
  window: [1.6635, 1.7978]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w21
  center: [150.07, 169.29]
  radius: 1.79
  window: [1.7915, 2.8528]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w22
  center: [149.19, 145.78]
  radius: 0.96
  window: [2.2708, 2.3246]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w23
  center: [155.73, 133.83]
  radius: 1.31
  window: [2.1615, 3.3546]
  heading: [265.1, 318.1]
  forbidden_vehicles: []
- id: w24
  center: [95.33, 69.07]
  radius: 1.78
  window: [4.3768, 5.1267]
  heading: [39.5, 177.9]
  forbidden_vehicles: []
- id: w25
  center: [62.64, 124.11]
  radius: 2.33
  window: [3.2261, 3.9132]
  heading: [349.8, 117.5]
  forbidden_vehicles: []
- id: w26
  center: [148.14, 61.85]
  radius: 1.18
  window: [0.8531, 1.7397]
  heading: [67.3, 115.7]
  forbidden_vehicles: []
- id: w27
  center: [104.92, 35.75]
  radius: 0.91
  window: [0.0168, 0.6907]
  heading: [142.6, 206.2]
  forbidden_vehicles: []
- id: w28
  center: [144.91, 135.22]
  radius: 1.54
  window: [5.3252, 6.0303]
  heading: [168.4, 308.8]
  forbidden_vehicles: []
- id: w29
  center: [143.56, 94.54]
  radius: 0.83
  window: [2.5058, 3.5637]
  heading: [216.4, 359.8]
  forbidden_vehicles: []
- id: w30
  center: [162.66, 94.59]
  radius: 1.29
  window: [2.9954, 3.1029]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w31
  center: [90.28, 63.68]
  radius: 1.97
  window: [0.4542, 0.5168]
  heading: [196.0, 243.9]
  forbidden_vehicles: []
- id: w32
  center: [156.46, 32.21]
  radius: 1.44
  window: [0.987, 1.0957]
  heading: [335.6, 26.2]
  forbidden_vehicles: []
- id: w33
  center: [143.73, 175.0]
  radius: 0.91
  window: [5.0049, 5.8688]
  heading: [0.0, 360.0]
  forbidden_vehicles: [uav1, uav3]
- id: w34
  center: [77.93, 29.35]
  radius: 2.33
  window: [3.7512, 4.5291]
  heading: [147.9, 298.9]
  forbidden_vehicles: []
- id: w35
  center: [29.76, 112.66]
  radius: 2.0
  window: [2.9703, 3.7467]
  heading: [235.5, 29.0]
  forbidden_vehicles: []
- id: w36
  center: [51.25, 32.25]
  radius: 2.72
  window: [0.4592, 1.5189]
  heading: [194.2, 341.5]
  forbidden_vehicles: [uav1]
- id: w37
  center: [54.13, 18.21]
  radius: 1.45
  window: [0.0, 0.6633]
  heading: [0.0, 360.0]
  forbidden_vehicles: [uav3]
- id: w38
  center: [170.78, 69.71]
  radius: 0.57
  window: [6.0555, 6.9771]
  heading: [289.0, 67.9]
  forbidden_vehicles: [uav3]
- id: w39
  center: [134.23, 27.3]
  radius: 2.34
  window: [0.6362, 1.1342]
  heading: [269.6, 67.5]
  forbidden_vehicles: []
- id: w40
  center: [89.13, 139.7]
  radius: 2.39
  window: [3.1989, 3.9645]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w41
  center: [170.87, 43.28]
  radius: 1.75
  window: [3.3905, 3.4846]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
relative:
- {from: w7, to: w10, min: 0.5464, max: null}
- {from: w3, to: w20, min: -2.7147, max: -2.1457}
- {from: w40, to: w15, min: -2.4378, max: -1.2798}
- {from: w17, to: w23, min: -2.8795, max: -1.9646}
- {from: w29, to: w13, min: -2.1201, max: null}
- {from: w26, to: w12, min: 3.1411416905231055, max: 3.1411416905231055}
cost:
  base: 1.0
  gaussians:
  - center: [156.42, 54.34]
    height: 26.97
    sigma: [9.17, 5.6]
    correlation: -0.56
  - center: [197.41, 163.48]
    height: 13.71
    sigma: [10.78, 6.07]
    correlation: -0.3
  - center: [154.52, 151.47]
    height: 35.38
    sigma: [5.09, 9.98]
    correlation: -0.04
  - center: [65.18, 146.86]
    height: 35.35
    sigma: [6.58, 5.24]
    correlation: 0.59
  - center: [183.84, 57.97]
    height: 34.43
    sigma: [4.72, 11.3]
    correlation: 0.33
  - center: [39.37, 59.14]
    height: 27.87
    sigma: [6.85, 9.89]
    correlation: 0.11
  - center: [41.41, 122.02]
    height: 10.42
    sigma: [4.89, 5.29]
    correlation: -0.18
  - center: [2.38, 185.98]
    height: 17.19
    sigma: [6.17, 7.01]
    correlation: 0.53
  - center: [70.36, 86.23]
    height: 18.96
    sigma: [11.81, 6.92]
    correlation: -0.5
  - center: [131.6, 143.32]
    height: 21.17
    sigma: [5.69, 7.27]
    correlation: -0.07
keepouts:
- - [45.91, 166.69]
  - [37.28, 151.69]
  - [60.32, 156.96]
- - [76.53, 162.94]
  - [94.31, 179.94]
  - [69.68, 190.49]
- - [83.0, 89.94]
  - [70.16, 113.37]
  - [57.26, 90.92]
- - [50.22, 103.92]
  - [33.02, 90.27]
  - [54.6, 85.12]
objective: {makespan_weight: 0.0}
