name: wp20-v4-s1
size: [200.0, 200.0]
units: {distance: mi, time: h}
vehicles:
- id: uav1
  start: [172.12, 154.21]
  heading: 97.8
  speed: 102.3
  turn_radius: 1.39
- id: uav2
  start: [135.27, 57.02]
  heading: 125.6
  speed: 143.3
  turn_radius: 1.06
- id: uav3
  start: [114.18, 117.57]
  heading: 89.6
  speed: 124.8
  turn_radius: 1.49
- id: uav4
  start: [124.97, 25.78]
  heading: 74.8
  speed: 133.2
  turn_radius: 1.18
waypoints:
- id: w1
  center: [62.24, 23.39]
  radius: 1.16
  window: [0.0, null]
  heading: [151.1, 194.3]
  forbidden_vehicles: [uav2]
- id: w2
  center: [105.02, 119.71]
  radius: 1.68
  window: [0.6445, 1.6188]
  heading: [90.0, 219.2]
  forbidden_vehicles: []
- id: w3
  center: [55.68, 63.97]
  radius: 0.84
  window: [1.4295, null]
  heading: [193.6, 298.4]
  forbidden_vehicles: []
- id: w4
  center: [170.7, 145.21]
  radius: 1.76
  window: [1.9368, 2.5282]
  heading: [104.7, 268.6]
  forbidden_vehicles: [uav1]
- id: w5
  center: [91.55, 24.17]
  radius: 2.59
  window: [0.2572, 0.3331]
  heading: [167.1, 197.7]
  forbidden_vehicles: [uav1, uav3]
- id: w6
  center: [107.25, 109.76]
  radius: 0.81
  window: [0.4115, null]
  heading: [72.2, 232.8]
  forbidden_vehicles: []
- id: w7
  center: [80.01, 106.45]
  radius: 2.06
  window: [1.005, null]
  heading: [126.0, 257.4]
  forbidden_vehicles: []
- id: w8
  center: [90.73, 95.48]
  radius: 2.93
  window: [0.5243, 1.4442]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w9
  center: [43.17, 29.34]
  radius: 1.77
  window: [0.6491, null]
  heading: [342.9, 15.3]
  forbidden_vehicles: [uav1, uav2]
- id: w10
  center: [134.36, 63.66]
  radius: 1.48
  window: [0.4562, 0.9043]
  heading: [0.0, 360.0]
  forbidden_vehicles: [uav3, uav4]
- id: w11
  center: [55.49, 72.28]
  radius: 1.99
  window: [1.3561, 1.4642]
  heading: [183.0, 284.3]
  forbidden_vehicles: []
- id: w12
  center: [142.5, 135.14]
  radius: 2.19
  window: [0.296, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w13
  center: [139.22, 135.83]
  radius: 2.3
  window: [0.0, null]
  heading: [317.2, 91.7]
  forbidden_vehicles: []
- id: w14
  center: [141.96, 148.7]
  radius: 1.48
  window: [1.8177, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w15
  center: [101.01, 139.58]
  radius: 2.21
  window: [0.2287, 1.1689]
  heading: [137.8, 293.2]
  forbidden_vehicles: []
- id: w16
  center: [120.89, 87.3]
  radius: 1.87
  window: [0.8057, 0.8394]
  heading: [34.6, 149.9]
  forbidden_vehicles: [uav4]
- id: w17
  center: [93.3, 144.31]
  radius: 2.38
  window: [1.5972, 1.6785]
  heading: [305.5, 30.9]
  forbidden_vehicles: []
- id: w18
  center: [150.58, 25.05]
  radius: 1.65
  window: [0.0037, null]
  heading: [353.2, 24.7]
  forbidden_vehicles: []
- id: w19
  center: [49.95, 43.01]
  radius: 1.19
  window: [1.7689, 2.49]
  heading: [0.0, 360.0]
  forbidden_vehicles: [uav4]
- id: w20
  center: [49.77, 142.61]
  radius: 1.77
  window: [0.8419, null]
  heading: [282.1, 13.1]
  forbidden_vehicles: []
relative:
- {from: w4, to: w19, min: null, max: 0.2286}
- {from: w6, to: w5, min: null, max: -0.152}
- {from: w5, to: w20, min: 0.7373, max: null}
- {from: w20, to: w7, min: null, max: 0.6977}
cost:
  base: 1.0
  gaussians:
  - center: [71.7, 149.62]
    height: 4.94
    sigma: [17.26, 24.72]
    correlation: 0.13
  - center: [22.38, 6.14]
    height: 3.73
    sigma: [18.73, 10.14]
    correlation: 0.17
  - center: [11.9, 136.39]
    height: 13.23
    sigma: [15.08, 19.03]
    correlation: 0.58
  - center: [136.69, 2.72]
    height: 8.99
    sigma: [26.97, 25.45]
    correlation: -0.45
  - center: [144.7, 169.76]
    height: 15.48
    sigma: [12.63, 9.66]
    correlation: -0.1
  - center: [93.74, 160.97]
    height: 11.12
    sigma: [26.39, 18.53]
    correlation: 0.34
keepouts:
- - [146.34, 173.82]
  - [133.32, 172.88]
  - [136.9, 163.49]
- - [170.38, 105.3]
  - [157.45, 89.78]
  - [188.59, 87.43]
objective: {makespan_weight: 0.0}
