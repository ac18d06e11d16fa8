name: v4-wp20-s2
size: [200.0, 200.0]
units: {distance: mi, time: h}
vehicles:
- id: uav1
  start: [127.76, 61.6]
  heading: 120.4
  speed: 138.1
  turn_radius: 1.13
- id: uav2
  start: [111.92, 130.49]
  heading: 96.2
  speed: 129.4
  turn_radius: 1.29
- id: uav3
  start: [51.26, 71.88]
  heading: 70.5
  speed: 112.6
  turn_radius: 1.29
- id: uav4
  start: [173.54, 152.3]
  heading: 255.2
  speed: 112.2
  turn_radius: 1.01
waypoints:
- id: w1
  center: [90.59, 92.65]
  radius: 2.95
  window: [1.1173, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w2
  center: [117.78, 134.12]
  radius: 0.56
  window: [0.6234, 0.6523]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w3
  center: [100.34, 123.11]
  radius: 1.55
  window: [0.9153, 1.1487]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w4
  center: [94.84, 125.88]
  radius: 2.08
  window: [0.8597, 0.8876]
  heading: [125.8, 240.2]
  forbidden_vehicles: [uav1, uav2]
- id: w5
  center: [125.01, 129.71]
  radius: 2.21
  window: [0.1172, 0.176]
  heading: [279.3, 38.9]
  forbidden_vehicles: [uav4]
- id: w6
  center: [96.72, 74.03]
  radius: 1.81
  window: [0.5259, 0.5876]
  heading: [73.7, 200.4]
  forbidden_vehicles: [uav2, uav4]
- id: w7
  center: [147.04, 90.26]
  radius: 2.84
  window: [0.5858, null]
  heading: [126.1, 168.9]
  forbidden_vehicles: [uav1, uav4]
- id: w8
  center: [51.76, 93.2]
  radius: 1.65
  window: [1.8944, 1.9497]
  heading: [129.5, 256.0]
  forbidden_vehicles: []
- id: w9
  center: [101.47, 54.61]
  radius: 0.58
  window: [1.5829, null]
  heading: [222.3, 358.1]
  forbidden_vehicles: []
- id: w10
  center: [83.5, 84.96]
  radius: 1.08
  window: [1.138, 1.9198]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w11
  center: [20.35, 160.87]
  radius: 1.61
  window: [0.815, 1.4152]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w12
  center: [90.23, 108.42]
  radius: 1.51
  window: [1.1459, 1.7925]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w13
  center: [166.37, 151.22]
  radius: 1.38
  window: [0.0, null]
  heading: [178.6, 322.6]
  forbidden_vehicles: []
- id: w14
  center: [101.4, 104.91]
  radius: 2.08
  window: [1.088, 1.3758]
  heading: [254.7, 299.1]
  forbidden_vehicles: []
- id: w15
  center: [98.47, 90.17]
  radius: 2.28
  window: [0.174, 0.5854]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w16
  center: [44.51, 154.11]
  radius: 0.65
  window: [0.8969, 1.4233]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w17
  center: [41.03, 142.61]
  radius: 1.97
  window: [0.7486, 1.0702]
  heading: [74.4, 241.1]
  forbidden_vehicles: []
- id: w18
  center: [70.7, 69.04]
  radius: 2.1
  window: [0.0, 0.5015]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w19
  center: [81.01, 104.23]
  radius: 1.17
  window: [0.4375, 0.4709]
  heading: [85.6, 167.6]
  forbidden_vehicles: []
- id: w20
  center: [171.83, 94.58]
  radius: 2.48
  window: [0.0, null]
  heading: [259.0, 353.7]
  forbidden_vehicles: [uav1, uav3]
relative:
- {from: w4, to: w9, min: 0.7747065091964318, max: 0.7747065091964318}
- {from: w4, to: w16, min: null, max: 0.8733}
- {from: w5, to: w10, min: 1.4528289607209417, max: 1.4528289607209417}
- {from: w1, to: w11, min: -0.5294, max: 0.1795}
cost:
  base: 1.0
  gaussians:
  - center: [170.06, 152.46]
    height: 14.49
    sigma: [22.6, 27.28]
    correlation: 0.33
  - center: [51.9, 105.57]
    height: 2.32
    sigma: [8.36, 6.49]
    correlation: -0.37
  - center: [108.07, 129.49]
    height: 10.78
    sigma: [12.07, 15.71]
    correlation: 0.35
  - center: [124.18, 94.09]
    height: 12.53
    sigma: [10.03, 27.37]
    correlation: -0.13
  - center: [73.61, 64.54]
    height: 16.36
    sigma: [6.4, 14.67]
    correlation: -0.45
  - center: [21.82, 88.46]
    height: 14.14
    sigma: [23.35, 23.65]
    correlation: 0.03
keepouts:
- - [95.57, 174.78]
  - [105.0, 167.93]
  - [102.19, 178.96]
- - [16.53, 47.73]
  - [36.08, 56.24]
  - [20.46, 70.25]
objective: {makespan_weight: 0.0}
