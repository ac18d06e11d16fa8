name: v1-wp20-s2
size: [200.0, 200.0]
units: {distance: mi, time: h}
vehicles:
- id: uav1
  start: [72.39, 117.76]
  heading: 215.2
  speed: 121.5
  turn_radius: 1.11
waypoints:
- id: w1
  center: [62.87, 170.23]
  radius: 2.93
  window: [0.0, 2.3278]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w2
  center: [37.03, 148.59]
  radius: 2.87
  window: [1.2045, 1.4111]
  heading: [131.0, 242.2]
  forbidden_vehicles: []
- id: w3
  center: [159.01, 141.29]
  radius: 2.41
  window: [1.8907, null]
  heading: [176.7, 249.3]
  forbidden_vehicles: []
- id: w4
  center: [134.01, 144.37]
  radius: 0.89
  window: [6.7733, 7.0251]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w5
  center: [113.97, 45.94]
  radius: 0.88
  window: [4.653, 7.5957]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w6
  center: [155.33, 126.56]
  radius: 2.76
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w7
  center: [123.32, 104.46]
  radius: 0.82
  window: [0.5873, 3.5073]
  heading: [14.3, 48.0]
  forbidden_vehicles: []
- id: w8
  center: [93.32, 60.56]
  radius: 1.51
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w9
  center: [152.63, 130.28]
  radius: 2.59
  window: [1.1679, 4.5841]
  heading: [308.2, 104.6]
  forbidden_vehicles: []
- id: w10
  center: [134.86, 127.12]
  radius: 1.72
  window: [6.0287, 8.1254]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w11
  center: [119.78, 90.21]
  radius: 1.24
  window: [3.4237, 5.9393]
  heading: [192.3, 239.0]
  forbidden_vehicles: []
- id: w12
  center: [131.86, 151.35]
  radius: 1.42
  window: [3.7249, 4.8892]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w13
  center: [66.67, 166.44]
  radius: 1.54
  window: [0.7053, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w14
  center: [124.29, 73.83]
  radius: 2.5
  window: [4.5019, 7.4237]
  heading: [36.5, 114.8]
  forbidden_vehicles: []
- id: w15
  center: [58.59, 114.14]
  radius: 2.9
  window: [1.1629, 2.821]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w16
  center: [77.54, 96.45]
  radius: 2.44
  window: [0.0, null]
  heading: [228.1, 47.2]
  forbidden_vehicles: []
- id: w17
  center: [141.46, 119.11]
  radius: 0.85
  window: [3.322, 3.486]
  heading: [136.2, 311.5]
  forbidden_vehicles: []
- id: w18
  center: [72.47, 39.59]
  radius: 0.62
  window: [4.2883, null]
  heading: [155.1, 294.4]
  forbidden_vehicles: []
- id: w19
  center: [136.74, 63.04]
  radius: 2.66
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w20
  center: [115.69, 98.58]
  radius: 2.01
  window: [2.8177, 4.5913]
  heading: [353.2, 133.7]
  forbidden_vehicles: []
relative:
- {from: w16, to: w2, min: -0.5927875319245688, max: -0.5927875319245688}
- {from: w4, to: w15, min: -6.1835, max: -3.9532}
- {from: w10, to: w12, min: null, max: -1.9228}
- {from: w14, to: w2, min: -5.4749, max: -3.249}
cost:
  base: 1.0
  gaussians:
  - center: [136.28, 26.48]
    height: 17.01
    sigma: [15.76, 13.65]
    correlation: -0.58
  - center: [145.36, 153.92]
    height: 15.33
    sigma: [20.56, 18.33]
    correlation: -0.05
  - center: [198.49, 19.05]
    height: 11.57
    sigma: [18.7, 14.19]
    correlation: -0.42
  - center: [12.37, 149.24]
    height: 3.04
    sigma: [24.67, 20.0]
    correlation: 0.48
  - center: [130.81, 22.67]
    height: 18.19
    sigma: [28.1, 27.5]
    correlation: 0.11
  - center: [61.98, 122.06]
    height: 11.0
    sigma: [12.58, 20.44]
    correlation: -0.56
keepouts:
- - [104.71, 150.06]
  - [83.98, 142.8]
  - [99.52, 136.55]
- - [25.34, 96.26]
  - [32.29, 62.59]
  - [46.2, 80.96]
objective: {makespan_weight: 0.0}
