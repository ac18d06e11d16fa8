name: v8-wp20-s4
size: [200.0, 200.0]
units: {distance: mi, time: h}
vehicles:
- id: uav1
  start: [61.85, 90.42]
  heading: 306.0
  speed: 142.0
  turn_radius: 1.04
- id: uav2
  start: [147.01, 141.73]
  heading: 150.9
  speed: 103.9
  turn_radius: 1.37
- id: uav3
  start: [99.59, 65.84]
  heading: 258.5
  speed: 100.0
  turn_radius: 1.14
- id: uav4
  start: [143.94, 107.16]
  heading: 305.3
  speed: 134.3
  turn_radius: 1.19
- id: uav5
  start: [96.74, 16.26]
  heading: 8.9
  speed: 148.5
  turn_radius: 1.34
- id: uav6
  start: [173.81, 81.01]
  heading: 193.1
  speed: 114.6
  turn_radius: 1.29
- id: uav7
  start: [29.38, 35.46]
  heading: 50.1
  speed: 104.5
  turn_radius: 1.09
- id: uav8
  start: [27.18, 51.33]
  heading: 162.3
  speed: 116.8
  turn_radius: 1.46
waypoints:
- id: w1
  center: [112.25, 89.3]
  radius: 2.28
  window: [0.0, null]
  heading: [336.1, 83.2]
  forbidden_vehicles: []
- id: w2
  center: [57.24, 63.04]
  radius: 1.94
  window: [0.0919, 0.6577]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w3
  center: [106.15, 117.91]
  radius: 2.49
  window: [0.5237, null]
  heading: [242.5, 280.8]
  forbidden_vehicles: []
- id: w4
  center: [103.89, 130.38]
  radius: 0.74
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w5
  center: [130.39, 104.98]
  radius: 1.24
  window: [1.1613, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w6
  center: [115.8, 100.4]
  radius: 0.96
  window: [0.0732, null]
  heading: [12.6, 181.8]
  forbidden_vehicles: []
- id: w7
  center: [154.24, 95.9]
  radius: 2.89
  window: [0.194, 0.2559]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w8
  center: [135.68, 105.92]
  radius: 2.45
  window: [0.0, null]
  heading: [284.9, 335.8]
  forbidden_vehicles: []
- id: w9
  center: [46.42, 46.76]
  radius: 1.07
  window: [0.154, 0.2174]
  heading: [0.0, 360.0]
  forbidden_vehicles: [uav4, uav6]
- id: w10
  center: [173.5, 127.27]
  radius: 0.75
  window: [1.4746, 2.0386]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w11
  center: [104.89, 76.89]
  radius: 1.82
  window: [0.87, 1.3778]
  heading: [224.2, 283.8]
  forbidden_vehicles: []
- id: w12
  center: [86.14, 63.48]
  radius: 2.57
  window: [0.6989, null]
  heading: [214.7, 278.7]
  forbidden_vehicles: [uav3]
- id: w13
  center: [92.57, 127.81]
  radius: 2.81
  window: [0.7485, 1.3633]
  heading: [271.4, 340.0]
  forbidden_vehicles: []
- id: w14
  center: [150.74, 88.99]
  radius: 2.86
  window: [0.8938, 1.3886]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w15
  center: [164.54, 109.92]
  radius: 2.3
  window: [0.0, 0.432]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w16
  center: [134.91, 132.04]
  radius: 1.68
  window: [0.1553, 0.2171]
  heading: [147.1, 247.4]
  forbidden_vehicles: []
- id: w17
  center: [95.33, 92.44]
  radius: 2.64
  window: [0.1644, null]
  heading: [270.7, 80.7]
  forbidden_vehicles: []
- id: w18
  center: [103.83, 88.24]
  radius: 0.8
  window: [0.4001, 0.9195]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w19
  center: [113.25, 79.62]
  radius: 1.31
  window: [0.7721, 0.8288]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w20
  center: [93.75, 8.56]
  radius: 0.79
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
relative:
- {from: w9, to: w3, min: 0.2151, max: 0.7573}
- {from: w19, to: w10, min: null, max: 1.2614}
- {from: w9, to: w19, min: 0.2962, max: null}
- {from: w15, to: w1, min: -0.0232, max: null}
cost:
  base: 1.0
  gaussians:
  - center: [171.38, 70.48]
    height: 10.9
    sigma: [24.57, 24.34]
    correlation: 0.12
  - center: [183.23, 116.97]
    height: 15.78
    sigma: [23.09, 11.03]
    correlation: 0.48
  - center: [108.4, 72.23]
    height: 9.44
    sigma: [25.16, 20.76]
    correlation: 0.12
  - center: [165.41, 192.45]
    height: 2.35
    sigma: [9.46, 6.9]
    correlation: -0.57
  - center: [194.76, 13.63]
    height: 17.14
    sigma: [18.37, 17.7]
    correlation: 0.56
  - center: [8.73, 54.36]
    height: 18.32
    sigma: [11.48, 22.54]
    correlation: 0.28
keepouts:
- - [26.57, 170.17]
  - [45.08, 155.59]
  - [50.52, 174.23]
- - [82.64, 164.28]
  - [95.29, 169.93]
  - [85.9, 177.54]
objective: {makespan_weight: 0.0}
