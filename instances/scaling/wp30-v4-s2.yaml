name: wp30-v4-s2
size: [200.0, 200.0]
units: {distance: mi, time: h}
vehicles:
- id: uav1
  start: [67.56, 49.62]
  heading: 165.3
  speed: 134.2
  turn_radius: 1.33
- id: uav2
  start: [82.34, 106.12]
  heading: 253.5
  speed: 137.1
  turn_radius: 1.3
- id: uav3
  start: [50.74, 160.18]
  heading: 88.9
  speed: 135.4
  turn_radius: 1.16
- id: uav4
  start: [90.68, 48.12]
  heading: 176.9
  speed: 109.5
  turn_radius: 1.16
waypoints:
- id: w1
  center: [66.3, 108.53]
  radius: 1.78
  window: [0.0, null]
  heading: [65.8, 182.4]
  forbidden_vehicles: []
- id: w2
  center: [85.36, 105.87]
  radius: 1.12
  window: [1.4179, 3.3427]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w3
  center: [53.09, 38.64]
  radius: 1.95
  window: [0.9346, 2.7351]
  heading: [0.0, 360.0]
  forbidden_vehicles: [uav3]
- id: w4
  center: [80.01, 53.0]
  radius: 0.71
  window: [0.553, null]
  heading: [259.6, 33.0]
  forbidden_vehicles: []
- id: w5
  center: [100.17, 73.8]
  radius: 1.51
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w6
  center: [128.88, 32.66]
  radius: 2.78
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: [uav1]
- id: w7
  center: [118.5, 26.86]
  radius: 2.17
  window: [1.2095, 2.7157]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w8
  center: [36.6, 81.59]
  radius: 2.44
  window: [3.6695, null]
  heading: [301.2, 103.4]
  forbidden_vehicles: []
- id: w9
  center: [22.25, 165.48]
  radius: 1.67
  window: [0.5573, 2.6138]
  heading: [315.3, 350.1]
  forbidden_vehicles: []
- id: w10
  center: [22.97, 126.5]
  radius: 1.05
  window: [0.6405, 2.0106]
  heading: [209.5, 254.0]
  forbidden_vehicles: [uav1]
- id: w11
  center: [70.24, 139.89]
  radius: 0.5
  window: [0.0, null]
  heading: [268.2, 66.3]
  forbidden_vehicles: []
- id: w12
  center: [41.87, 157.08]
  radius: 1.15
  window: [0.1202, 1.1845]
  heading: [1.0, 180.5]
  forbidden_vehicles: []
- id: w13
  center: [149.99, 34.81]
  radius: 2.2
  window: [1.1992, 3.226]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w14
  center: [60.96, 124.97]
  radius: 1.45
  window: [3.7506, null]
  heading: [352.7, 87.7]
  forbidden_vehicles: []
- id: w15
  center: [15.14, 26.33]
  radius: 2.12
  window: [2.3325, 2.4426]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w16
  center: [62.39, 86.16]
  radius: 1.17
  window: [0.0, null]
  heading: [261.5, 329.8]
  forbidden_vehicles: []
- id: w17
  center: [89.84, 60.49]
  radius: 2.54
  window: [0.8168, 2.2421]
  heading: [284.8, 329.2]
  forbidden_vehicles: []
- id: w18
  center: [20.22, 133.17]
  radius: 0.54
  window: [0.3507, 1.0377]
  heading: [143.7, 204.2]
  forbidden_vehicles: []
- id: w19
  center: [52.34, 152.07]
  radius: 1.29
  window: [0.0, null]
  heading: [118.1, 252.3]
  forbidden_vehicles: []
- id: w20
  center: [51.5, 59.65]
  radius: 1.11
  window: [1.5261, 1.6171]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w21
  center: [46.3, 68.22]
  radius: 2.83
  window: [1.8962, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w22
  center: [51.32, 96.23]
  radius: 0.92
  window: [0.0, null]
  heading: [184.0, 289.6]
  forbidden_vehicles: []
- id: w23
  center: [28.73, 129.14]
  radius: 2.06
  window: [0.4642, 1.284]
  heading: [190.5, 334.7]
  forbidden_vehicles: []
- id: w24
  center: [52.55, 107.58]
  radius: 2.51
  window: [0.0, null]
  heading: [110.0, 150.2]
  forbidden_vehicles: []
- id: w25
  center: [55.17, 115.77]
  radius: 2.6
  window: [0.0, 1.9563]
  heading: [197.5, 7.0]
  forbidden_vehicles: []
- id: w26
  center: [45.84, 137.6]
  radius: 2.67
  window: [0.0, null]
  heading: [317.8, 124.0]
  forbidden_vehicles: []
- id: w27
  center: [56.03, 131.42]
  radius: 2.6
  window: [0.2124, 0.3228]
  heading: [198.5, 300.1]
  forbidden_vehicles: []
- id: w28
  center: [64.89, 75.55]
  radius: 2.45
  window: [1.2303, 1.404]
  heading: [249.1, 328.4]
  forbidden_vehicles: []
- id: w29
  center: [97.48, 57.36]
  radius: 1.97
  window: [2.5958, 2.7531]
  heading: [140.6, 232.8]
  forbidden_vehicles: []
- id: w30
  center: [57.45, 88.74]
  radius: 0.62
  window: [0.0, 0.9171]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
relative:
- {from: w12, to: w28, min: -0.3577, max: null}
- {from: w6, to: w11, min: -0.6234, max: 0.8955}
- {from: w18, to: w20, min: 0.2611, max: 1.6692}
- {from: w27, to: w19, min: 0.9312313961087539, max: 0.9312313961087539}
cost:
  base: 1.0
  gaussians:
  - center: [171.59, 175.34]
    height: 8.09
    sigma: [26.45, 8.06]
    correlation: -0.05
  - center: [76.49, 142.3]
    height: 13.81
    sigma: [15.78, 14.26]
    correlation: 0.32
  - center: [12.42, 187.62]
    height: 16.49
    sigma: [9.78, 13.62]
    correlation: -0.57
  - center: [105.9, 135.89]
    height: 6.06
    sigma: [25.35, 27.01]
    correlation: 0.06
  - center: [131.31, 136.12]
    height: 19.85
    sigma: [29.84, 11.07]
    correlation: 0.19
  - center: [53.64, 114.55]
    height: 9.7
    sigma: [13.16, 24.44]
    correlation: -0.21
keepouts:
- - [192.26, 104.63]
  - [164.8, 122.05]
  - [164.96, 101.13]
- - [128.27, 130.78]
  - [129.56, 114.94]
  - [145.28, 124.55]
objective: {makespan_weight: 0.0}
