name: mission-slack25-loose-s15
size: [200.0, 200.0]
units: {distance: mi, time: h}
vehicles:
- id: uav1
  start: [73.24, 21.71]
  heading: 205.8
  speed: 134.6
  turn_radius: 1.41
- id: uav2
  start: [73.4, 92.61]
  heading: 351.3
  speed: 107.3
  turn_radius: 1.36
- id: uav3
  start: [109.48, 175.96]
  heading: 6.6
  speed: 139.1
  turn_radius: 1.42
waypoints:
- id: w1
  center: [117.49, 93.97]
  radius: 2.91
  window: [1.5029, 3.3155]
  heading: [0.0, 360.0]
  forbidden_vehicles: [uav2]
- id: w2
  center: [106.21, 18.34]
  radius: 2.58
  window: [4.131, 5.6874]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w3
  center: [57.42, 134.6]
  radius: 0.58
  window: [0.0, 1.1627]
  heading: [82.0, 125.2]
  forbidden_vehicles: [uav1, uav3]
- id: w4
  center: [116.55, 113.5]
  radius: 1.06
  window: [0.7325, 0.9031]
  heading: [25.9, 88.3]
  forbidden_vehicles: []
- id: w5
  center: [75.51, 116.43]
  radius: 1.93
  window: [0.27, 2.9766]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w6
  center: [113.27, 123.39]
  radius: 2.88
  window: [2.6035, 5.3455]
  heading: [203.8, 292.4]
  forbidden_vehicles: []
- id: w7
  center: [95.96, 122.53]
  radius: 0.63
  window: [0.6848, 2.2022]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w8
  center: [136.78, 132.83]
  radius: 1.17
  window: [1.641, 1.7995]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w9
  center: [80.04, 121.47]
  radius: 2.33
  window: [1.9759, 4.2263]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w10
  center: [97.1, 111.99]
  radius: 1.41
  window: [0.5747, 0.7316]
  heading: [200.1, 256.1]
  forbidden_vehicles: [uav1]
- id: w11
  center: [123.58, 116.7]
  radius: 1.97
  window: [0.0, 2.6045]
  heading: [169.2, 285.7]
  forbidden_vehicles: []
- id: w12
  center: [121.5, 72.52]
  radius: 0.97
  window: [1.5029, 4.4793]
  heading: [50.2, 201.5]
  forbidden_vehicles: []
- id: w13
  center: [59.29, 106.26]
  radius: 1.54
  window: [3.0525, 5.3319]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w14
  center: [85.43, 45.2]
  radius: 0.82
  window: [0.8567, 3.7449]
  heading: [218.0, 273.0]
  forbidden_vehicles: [uav1, uav2]
- id: w15
  center: [67.74, 105.41]
  radius: 0.97
  window: [1.0036, 1.2328]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w16
  center: [64.57, 133.61]
  radius: 1.11
  window: [1.2042, 3.1724]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w17
  center: [142.47, 152.14]
  radius: 2.76
  window: [0.9326, 3.843]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w18
  center: [116.14, 129.45]
  radius: 2.08
  window: [0.0, 1.6587]
  heading: [179.8, 264.2]
  forbidden_vehicles: []
- id: w19
  center: [76.41, 52.73]
  radius: 2.36
  window: [2.8011, 5.0023]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w20
  center: [101.47, 83.55]
  radius: 2.72
  window: [0.4312, 0.6107]
  heading: [326.5, 97.6]
  forbidden_vehicles: []
- id: w21
  center: [109.2, 82.1]
  radius: 0.62
  window: [2.7231, 4.7245]
  heading: [207.5, 253.3]
  forbidden_vehicles: []
- id: w22
  center: [169.2, 155.89]
  radius: 1.26
  window: [4.8248, 7.1876]
  heading: [353.5, 92.8]
  forbidden_vehicles: [uav1]
- id: w23
  center: [118.4, 150.49]
  radius: 1.54
  window: [2.3513, 3.5235]
  heading: [174.9, 309.4]
  forbidden_vehicles: []
- id: w24
  center: [62.2, 147.79]
  radius: 0.52
  window: [0.4191, 3.3784]
  heading: [111.9, 166.1]
  forbidden_vehicles: [uav2, uav3]
- id: w25
  center: [113.94, 81.47]
  radius: 2.0
  window: [3.1278, 5.4831]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w26
  center: [126.56, 167.92]
  radius: 2.36
  window: [2.916, 4.2984]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w27
  center: [85.22, 118.98]
  radius: 0.5
  window: [0.0562, 2.366]
  heading: [94.3, 185.5]
  forbidden_vehicles: []
- id: w28
  center: [88.81, 101.59]
  radius: 1.55
  window: [1.9736, 3.8344]
  heading: [240.1, 332.1]
  forbidden_vehicles: []
- id: w29
  center: [71.3, 109.43]
  radius: 0.61
  window: [5.6837, 5.9279]
  heading: [328.3, 147.2]
  forbidden_vehicles: []
- id: w30
  center: [153.53, 170.19]
  radius: 1.42
  window: [4.4066, 6.2069]
  heading: [245.6, 294.6]
  forbidden_vehicles: []
- id: w31
  center: [151.01, 126.95]
  radius: 2.87
  window: [5.5228, 5.6315]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w32
  center: [95.95, 46.21]
  radius: 0.5
  window: [3.9161, 6.8566]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w33
  center: [92.25, 127.19]
  radius: 0.78
  window: [6.0234, 8.3683]
  heading: [0.0, 360.0]
  forbidden_vehicles: [uav1]
- id: w34
  center: [138.48, 150.87]
  radius: 2.03
  window: [5.8953, 7.2734]
  heading: [119.2, 256.7]
  forbidden_vehicles: [uav1, uav3]
- id: w35
  center: [110.72, 144.48]
  radius: 2.94
  window: [2.7908, 5.0506]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w36
  center: [123.79, 121.24]
  radius: 2.78
  window: [2.4491, 4.1472]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w37
  center: [96.46, 50.71]
  radius: 0.59
  window: [1.5132, 3.9941]
  heading: [315.0, 109.6]
  forbidden_vehicles: []
- id: w38
  center: [74.66, 122.63]
  radius: 2.85
  window: [2.741, 5.1311]
  heading: [283.6, 86.0]
  forbidden_vehicles: []
- id: w39
  center: [56.8, 144.0]
  radius: 1.68
  window: [6.044, 6.2322]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w40
  center: [48.39, 165.51]
  radius: 2.43
  window: [0.0, 1.4574]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w41
  center: [113.02, 111.62]
  radius: 0.93
  window: [1.4446, 3.2841]
  heading: [0.0, 360.0]
  forbidden_vehicles: [uav1]
relative:
- {from: w14, to: w8, min: -0.7916644812832099, max: -0.7916644812832099}
- {from: w1, to: w10, min: -2.0365, max: -1.3369}
- {from: w3, to: w11, min: 0.7478043622021059, max: 0.7478043622021059}
- {from: w12, to: w3, min: -2.690280038884441, max: -2.690280038884441}
- {from: w41, to: w4, min: -2.2474, max: null}
- {from: w31, to: w39, min: 0.5390340233797231, max: 0.5390340233797231}
cost:
  base: 1.0
  gaussians:
  - center: [48.01, 3.46]
    height: 3.23
    sigma: [38.92, 49.18]
    correlation: 0.22
  - center: [28.05, 178.03]
    height: 2.88
    sigma: [50.06, 43.66]
    correlation: -0.0
  - center: [38.94, 0.92]
    height: 3.23
    sigma: [34.58, 30.11]
    correlation: 0.25
  - center: [128.42, 125.29]
    height: 4.52
    sigma: [58.54, 44.9]
    correlation: -0.4
  - center: [39.48, 97.87]
    height: 3.42
    sigma: [32.88, 49.13]
    correlation: -0.16
  - center: [148.36, 187.87]
    height: 1.21
    sigma: [42.83, 59.99]
    correlation: 0.24
  - center: [182.4, 146.87]
    height: 4.96
    sigma: [46.14, 49.35]
    correlation: 0.09
  - center: [90.45, 57.25]
    height: 3.17
    sigma: [36.12, 47.4]
    correlation: 0.07
  - center: [10.22, 142.12]
    height: 2.46
    sigma: [31.73, 47.53]
    correlation: 0.08
  - center: [181.96, 93.15]
    height: 1.47
    sigma: [42.07, 51.25]
    correlation: 0.3
keepouts:
- - [155.63, 78.09]
  - [169.7, 78.26]
  - [161.62, 92.1]
- - [142.91, 88.15]
  - [137.8, 72.08]
  - [153.63, 70.34]
- - [55.67, 62.66]
  - [41.03, 69.25]
  - [42.51, 54.35]
- - [73.11, 171.19]
  - [86.19, 144.57]
  - [99.36, 157.96]
objective: {makespan_weight: 0.0}
