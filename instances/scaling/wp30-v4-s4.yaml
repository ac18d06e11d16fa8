name: wp30-v4-s4
size: [200.0, 200.0]
units: {distance: mi, time: h}
vehicles:
- id: uav1
  start: [62.66, 149.56]
  heading: 227.7
  speed: 105.6
  turn_radius: 1.3
- id: uav2
  start: [60.48, 65.28]
  heading: 151.3
  speed: 140.5
  turn_radius: 1.22
- id: uav3
  start: [54.57, 92.18]
  heading: 95.3
  speed: 118.8
  turn_radius: 1.1
- id: uav4
  start: [183.15, 70.45]
  heading: 34.0
  speed: 148.0
  turn_radius: 1.29
waypoints:
- id: w1
  center: [57.89, 33.04]
  radius: 2.45
  window: [0.8114, 1.3669]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w2
  center: [23.8, 120.09]
  radius: 2.82
  window: [0.4647, 0.9637]
  heading: [293.9, 83.8]
  forbidden_vehicles: []
- id: w3
  center: [138.97, 98.65]
  radius: 1.57
  window: [0.0, 1.0336]
  heading: [18.0, 191.6]
  forbidden_vehicles: [uav2, uav3]
- id: w4
  center: [86.08, 123.33]
  radius: 2.66
  window: [0.0, null]
  heading: [335.8, 30.3]
  forbidden_vehicles: []
- id: w5
  center: [175.96, 96.37]
  radius: 1.85
  window: [1.8563, 1.975]
  heading: [177.0, 303.7]
  forbidden_vehicles: []
- id: w6
  center: [79.14, 57.47]
  radius: 0.8
  window: [2.4749, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w7
  center: [100.58, 160.57]
  radius: 2.29
  window: [1.9668, 3.0508]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w8
  center: [171.86, 55.58]
  radius: 2.46
  window: [0.0, null]
  heading: [241.6, 54.9]
  forbidden_vehicles: [uav1, uav3]
- id: w9
  center: [23.9, 128.87]
  radius: 1.65
  window: [0.0, null]
  heading: [171.7, 267.6]
  forbidden_vehicles: []
- id: w10
  center: [122.21, 73.71]
  radius: 0.9
  window: [1.4825, 2.3423]
  heading: [241.9, 54.1]
  forbidden_vehicles: []
- id: w11
  center: [178.35, 173.34]
  radius: 2.39
  window: [0.3431, 1.7764]
  heading: [350.9, 99.4]
  forbidden_vehicles: []
- id: w12
  center: [154.62, 149.3]
  radius: 2.42
  window: [0.2824, 1.3633]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w13
  center: [61.03, 169.58]
  radius: 1.6
  window: [1.3716, 1.4696]
  heading: [267.4, 58.0]
  forbidden_vehicles: []
- id: w14
  center: [75.89, 61.85]
  radius: 2.06
  window: [0.0, 1.0767]
  heading: [218.5, 344.2]
  forbidden_vehicles: [uav4]
- id: w15
  center: [143.86, 126.03]
  radius: 2.49
  window: [1.2018, 2.4865]
  heading: [338.6, 24.6]
  forbidden_vehicles: [uav2]
- id: w16
  center: [100.18, 157.72]
  radius: 0.9
  window: [1.5248, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w17
  center: [91.14, 94.26]
  radius: 2.11
  window: [0.0, null]
  heading: [276.9, 60.6]
  forbidden_vehicles: []
- id: w18
  center: [123.5, 126.5]
  radius: 2.23
  window: [1.1935, 1.8222]
  heading: [0.0, 360.0]
  forbidden_vehicles: [uav3]
- id: w19
  center: [107.15, 108.02]
  radius: 2.99
  window: [0.4288, 0.5001]
  heading: [294.8, 79.2]
  forbidden_vehicles: []
- id: w20
  center: [38.67, 35.17]
  radius: 2.22
  window: [0.8443, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w21
  center: [113.97, 101.55]
  radius: 1.97
  window: [2.627, null]
  heading: [192.5, 269.4]
  forbidden_vehicles: []
- id: w22
  center: [177.29, 142.79]
  radius: 1.0
  window: [1.4019, 2.129]
  heading: [205.9, 306.7]
  forbidden_vehicles: []
- id: w23
  center: [42.13, 143.08]
  radius: 1.27
  window: [0.918, null]
  heading: [116.8, 295.6]
  forbidden_vehicles: []
- id: w24
  center: [177.55, 170.11]
  radius: 1.71
  window: [1.2042, null]
  heading: [209.0, 285.3]
  forbidden_vehicles: []
- id: w25
  center: [146.88, 145.57]
  radius: 1.77
  window: [2.0295, 2.1437]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w26
  center: [103.39, 113.74]
  radius: 1.96
  window: [0.0, null]
  heading: [108.2, 177.3]
  forbidden_vehicles: []
- id: w27
  center: [90.33, 45.88]
  radius: 1.15
  window: [0.2088, null]
  heading: [286.7, 26.1]
  forbidden_vehicles: []
- id: w28
  center: [67.58, 48.18]
  radius: 2.24
  window: [1.0162, 2.1714]
  heading: [354.3, 33.6]
  forbidden_vehicles: []
- id: w29
  center: [170.49, 77.29]
  radius: 2.37
  window: [2.3059, 2.854]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w30
  center: [134.45, 125.71]
  radius: 1.15
  window: [1.9427, null]
  heading: [198.9, 288.5]
  forbidden_vehicles: []
relative:
- {from: w19, to: w16, min: 0.6085, max: null}
- {from: w23, to: w26, min: -0.6545, max: -0.3658}
- {from: w9, to: w5, min: 1.1165, max: null}
- {from: w6, to: w30, min: null, max: -0.08}
cost:
  base: 1.0
  gaussians:
  - center: [154.18, 151.83]
    height: 2.78
    sigma: [20.51, 14.61]
    correlation: -0.3
  - center: [92.72, 164.4]
    height: 14.2
    sigma: [14.53, 28.43]
    correlation: 0.54
  - center: [197.71, 28.88]
    height: 7.64
    sigma: [29.18, 19.14]
    correlation: 0.16
  - center: [153.08, 167.17]
    height: 5.1
    sigma: [9.5, 11.46]
    correlation: -0.45
  - center: [153.32, 110.46]
    height: 6.96
    sigma: [8.21, 13.4]
    correlation: 0.48
  - center: [159.25, 148.23]
    height: 17.3
    sigma: [18.32, 25.14]
    correlation: -0.01
keepouts:
- - [15.37, 62.04]
  - [29.62, 64.02]
  - [21.63, 74.86]
- - [132.22, 41.03]
  - [146.72, 31.69]
  - [144.84, 48.85]
objective: {makespan_weight: 0.0}
