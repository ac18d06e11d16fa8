name: v4-wp20-s4
size: [200.0, 200.0]
units: {distance: mi, time: h}
vehicles:
- id: uav1
  start: [39.63, 141.14]
  heading: 135.7
  speed: 105.0
  turn_radius: 1.12
- id: uav2
  start: [182.46, 63.47]
  heading: 305.4
  speed: 120.5
  turn_radius: 1.27
- id: uav3
  start: [123.87, 27.42]
  heading: 62.9
  speed: 102.2
  turn_radius: 1.1
- id: uav4
  start: [44.41, 123.85]
  heading: 52.8
  speed: 106.9
  turn_radius: 1.17
waypoints:
- id: w1
  center: [167.02, 69.27]
  radius: 2.06
  window: [0.0, null]
  heading: [80.4, 197.7]
  forbidden_vehicles: []
- id: w2
  center: [53.96, 119.37]
  radius: 0.72
  window: [2.1698, 2.4328]
  heading: [46.5, 184.1]
  forbidden_vehicles: []
- id: w3
  center: [162.57, 37.8]
  radius: 2.72
  window: [0.0, 0.5424]
  heading: [275.8, 69.4]
  forbidden_vehicles: [uav2]
- id: w4
  center: [83.21, 116.98]
  radius: 1.13
  window: [1.6196, 1.7136]
  heading: [22.0, 80.0]
  forbidden_vehicles: []
- id: w5
  center: [154.76, 61.79]
  radius: 1.12
  window: [0.1002, 0.5213]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w6
  center: [49.13, 49.74]
  radius: 1.95
  window: [1.9016, 2.8886]
  heading: [184.7, 253.2]
  forbidden_vehicles: [uav4]
- id: w7
  center: [42.88, 100.46]
  radius: 0.58
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w8
  center: [85.18, 104.03]
  radius: 2.47
  window: [1.7103, 2.5235]
  heading: [108.3, 268.2]
  forbidden_vehicles: []
- id: w9
  center: [76.9, 152.66]
  radius: 2.87
  window: [0.3114, null]
  heading: [214.3, 264.6]
  forbidden_vehicles: []
- id: w10
  center: [28.02, 67.07]
  radius: 1.61
  window: [0.0, null]
  heading: [229.3, 326.0]
  forbidden_vehicles: []
- id: w11
  center: [103.48, 99.7]
  radius: 1.13
  window: [1.1694, null]
  heading: [49.0, 225.2]
  forbidden_vehicles: []
- id: w12
  center: [96.11, 71.77]
  radius: 1.0
  window: [0.6028, 1.5314]
  heading: [337.8, 50.2]
  forbidden_vehicles: []
- id: w13
  center: [54.01, 111.26]
  radius: 0.58
  window: [1.2353, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w14
  center: [30.03, 87.72]
  radius: 1.82
  window: [0.0, null]
  heading: [35.8, 101.0]
  forbidden_vehicles: []
- id: w15
  center: [24.83, 150.38]
  radius: 2.45
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w16
  center: [62.79, 61.04]
  radius: 1.39
  window: [0.0, null]
  heading: [1.0, 58.2]
  forbidden_vehicles: [uav1]
- id: w17
  center: [111.09, 61.18]
  radius: 1.78
  window: [0.4787, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w18
  center: [68.27, 92.9]
  radius: 0.93
  window: [1.3777, 1.4563]
  heading: [351.3, 152.8]
  forbidden_vehicles: []
- id: w19
  center: [130.42, 90.06]
  radius: 2.5
  window: [1.0522, 1.7681]
  heading: [0.0, 360.0]
  forbidden_vehicles: [uav2]
- id: w20
  center: [57.19, 60.11]
  radius: 1.3
  window: [0.8601, null]
  heading: [168.3, 235.5]
  forbidden_vehicles: []
relative:
- {from: w19, to: w5, min: null, max: -0.7021}
- {from: w10, to: w17, min: -1.2411774430116518, max: -1.2411774430116518}
- {from: w19, to: w1, min: -0.6611332144466338, max: -0.6611332144466338}
- {from: w15, to: w9, min: 0.1892, max: 1.1255}
cost:
  base: 1.0
  gaussians:
  - center: [115.57, 144.21]
    height: 7.12
    sigma: [25.7, 24.3]
    correlation: -0.31
  - center: [3.28, 149.13]
    height: 16.02
    sigma: [11.51, 13.41]
    correlation: 0.11
  - center: [96.04, 62.78]
    height: 2.11
    sigma: [10.84, 22.15]
    correlation: -0.55
  - center: [51.56, 194.48]
    height: 17.08
    sigma: [25.16, 10.81]
    correlation: 0.37
  - center: [173.48, 181.97]
    height: 19.6
    sigma: [26.42, 12.65]
    correlation: -0.34
  - center: [147.42, 85.34]
    height: 14.75
    sigma: [15.77, 10.5]
    correlation: -0.15
keepouts:
- - [155.33, 166.68]
  - [177.33, 169.32]
  - [157.9, 180.67]
- - [81.19, 40.14]
  - [70.94, 16.44]
  - [92.27, 22.48]
objective: {makespan_weight: 0.0}
