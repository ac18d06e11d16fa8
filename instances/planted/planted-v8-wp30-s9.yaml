name: planted-v8-wp30-s9
size: [200.0, 200.0]
units: {distance: mi, time: h}
vehicles:
- id: uav1
  start: [117.74, 147.74]
  heading: 257.8
  speed: 143.5
  turn_radius: 1.14
- id: uav2
  start: [171.94, 18.57]
  heading: 157.4
  speed: 145.8
  turn_radius: 1.43
- id: uav3
  start: [14.97, 156.87]
  heading: 354.0
  speed: 124.2
  turn_radius: 1.03
- id: uav4
  start: [135.32, 65.46]
  heading: 266.7
  speed: 139.2
  turn_radius: 1.16
- id: uav5
  start: [183.89, 183.63]
  heading: 317.8
  speed: 114.0
  turn_radius: 1.39
- id: uav6
  start: [109.37, 172.8]
  heading: 32.3
  speed: 145.6
  turn_radius: 1.35
- id: uav7
  start: [96.17, 150.37]
  heading: 70.2
  speed: 118.5
  turn_radius: 1.3
- id: uav8
  start: [179.6, 36.84]
  heading: 81.4
  speed: 103.1
  turn_radius: 1.06
waypoints:
- id: w1
  center: [136.19, 122.01]
  radius: 1.76
  window: [0.6595, 0.7756]
  heading: [135.1, 285.7]
  forbidden_vehicles: [uav3, uav8]
- id: w2
  center: [135.61, 175.99]
  radius: 1.7
  window: [2.9596, null]
  heading: [143.9, 241.9]
  forbidden_vehicles: []
- id: w3
  center: [184.42, 95.9]
  radius: 2.75
  window: [2.358, 2.4665]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w4
  center: [88.41, 112.9]
  radius: 2.5
  window: [0.0, null]
  heading: [55.2, 114.8]
  forbidden_vehicles: []
- id: w5
  center: [89.53, 88.7]
  radius: 1.38
  window: [0.912, 1.0344]
  heading: [50.9, 195.0]
  forbidden_vehicles: []
- id: w6
  center: [36.7, 129.7]
  radius: 2.28
  window: [0.2545, null]
  heading: [194.2, 286.7]
  forbidden_vehicles: [uav2, uav6]
- id: w7
  center: [178.6, 52.65]
  radius: 1.41
  window: [1.0615, null]
  heading: [329.5, 32.7]
  forbidden_vehicles: []
- id: w8
  center: [125.12, 67.72]
  radius: 1.35
  window: [0.0, null]
  heading: [292.5, 76.1]
  forbidden_vehicles: [uav4, uav7]
- id: w9
  center: [108.85, 97.63]
  radius: 1.99
  window: [0.2317, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: [uav3, uav6]
- id: w10
  center: [101.81, 130.53]
  radius: 1.68
  window: [0.2114, 0.3253]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w11
  center: [55.5, 114.86]
  radius: 0.5
  window: [0.2956, null]
  heading: [293.3, 4.4]
  forbidden_vehicles: []
- id: w12
  center: [64.19, 147.06]
  radius: 1.34
  window: [0.0, 1.0097]
  heading: [90.6, 225.1]
  forbidden_vehicles: []
- id: w13
  center: [40.79, 149.58]
  radius: 1.09
  window: [0.0828, 1.3429]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w14
  center: [143.91, 68.04]
  radius: 0.73
  window: [0.0, 0.6665]
  heading: [109.8, 273.9]
  forbidden_vehicles: []
- id: w15
  center: [101.23, 74.26]
  radius: 1.68
  window: [0.9076, null]
  heading: [289.5, 326.5]
  forbidden_vehicles: []
- id: w16
  center: [157.41, 29.27]
  radius: 0.65
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: [uav4, uav8]
- id: w17
  center: [117.42, 83.43]
  radius: 1.58
  window: [0.0, null]
  heading: [54.1, 175.6]
  forbidden_vehicles: []
- id: w18
  center: [68.88, 88.3]
  radius: 2.66
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w19
  center: [16.89, 49.15]
  radius: 2.34
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: [uav3]
- id: w20
  center: [99.94, 78.27]
  radius: 1.09
  window: [0.398, null]
  heading: [338.5, 74.8]
  forbidden_vehicles: []
- id: w21
  center: [155.94, 143.8]
  radius: 2.17
  window: [0.3617, 0.4692]
  heading: [196.8, 247.5]
  forbidden_vehicles: [uav1, uav6]
- id: w22
  center: [41.59, 130.72]
  radius: 1.23
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w23
  center: [120.77, 102.58]
  radius: 2.47
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w24
  center: [84.79, 122.05]
  radius: 2.35
  window: [0.0816, null]
  heading: [99.0, 198.8]
  forbidden_vehicles: []
- id: w25
  center: [176.5, 179.87]
  radius: 1.18
  window: [2.7233, null]
  heading: [57.0, 104.6]
  forbidden_vehicles: []
- id: w26
  center: [20.89, 66.63]
  radius: 2.19
  window: [0.674, 1.6031]
  heading: [219.3, 310.7]
  forbidden_vehicles: [uav2]
- id: w27
  center: [97.64, 165.1]
  radius: 1.96
  window: [0.0, 0.587]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w28
  center: [26.12, 148.41]
  radius: 1.49
  window: [0.1325, 1.3678]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w29
  center: [179.25, 144.6]
  radius: 0.77
  window: [2.612, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w30
  center: [69.02, 130.48]
  radius: 1.41
  window: [1.3025, null]
  heading: [87.0, 157.1]
  forbidden_vehicles: [uav5, uav6]
relative:
- {from: w13, to: w5, min: -0.4061, max: 1.0904}
- {from: w13, to: w20, min: -0.3907, max: 0.6465}
- {from: w2, to: w1, min: -2.8134648679073235, max: -2.8134648679073235}
- {from: w30, to: w11, min: -1.6721, max: null}
- {from: w8, to: w12, min: -1.0601567562872316, max: -1.0601567562872316}
- {from: w16, to: w4, min: 0.0907, max: 1.3234}
- {from: w6, to: w12, min: -0.9611, max: -0.3623}
- {from: w19, to: w9, min: -1.2347, max: null}
cost:
  base: 1.0
  gaussians:
  - center: [180.43, 177.93]
    height: 4.38
    sigma: [25.87, 15.6]
    correlation: 0.33
  - center: [131.02, 7.7]
    height: 5.68
    sigma: [28.71, 8.73]
    correlation: 0.08
  - center: [127.96, 188.17]
    height: 6.42
    sigma: [21.25, 11.17]
    correlation: -0.18
  - center: [170.7, 51.32]
    height: 16.18
    sigma: [26.94, 17.49]
    correlation: -0.12
  - center: [176.31, 79.14]
    height: 19.57
    sigma: [11.2, 18.54]
    correlation: 0.02
  - center: [68.15, 36.63]
    height: 7.88
    sigma: [11.45, 12.79]
    correlation: -0.54
keepouts:
- - [59.92, 35.63]
  - [73.37, 49.43]
  - [60.87, 58.49]
- - [136.47, 99.26]
  - [154.07, 103.75]
  - [145.51, 115.98]
objective: {makespan_weight: 0.0}
