name: planted-v1-wp12-s1
size: [200.0, 200.0]
units: {distance: mi, time: h}
vehicles:
- id: uav1
  start: [38.8, 177.17]
  heading: 112.3
  speed: 125.6
  turn_radius: 1.48
waypoints:
- id: w1
  center: [136.17, 51.28]
  radius: 2.24
  window: [3.8814, 5.6215]
  heading: [55.0, 211.1]
  forbidden_vehicles: []
- id: w2
  center: [150.61, 112.89]
  radius: 1.41
  window: [4.022, 4.128]
  heading: [230.8, 307.9]
  forbidden_vehicles: []
- id: w3
  center: [159.55, 67.37]
  radius: 2.93
  window: [1.8983, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w4
  center: [147.53, 158.71]
  radius: 1.75
  window: [3.2912, 4.5137]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w5
  center: [44.07, 140.09]
  radius: 1.24
  window: [1.2927, 1.4931]
  heading: [287.6, 84.7]
  forbidden_vehicles: []
- id: w6
  center: [162.15, 115.37]
  radius: 2.33
  window: [1.9546, 3.8131]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w7
  center: [78.1, 110.11]
  radius: 2.06
  window: [1.0933, 3.0648]
  heading: [193.0, 11.3]
  forbidden_vehicles: []
- id: w8
  center: [75.89, 71.9]
  radius: 1.4
  window: [4.5581, 5.6537]
  heading: [103.5, 279.4]
  forbidden_vehicles: []
- id: w9
  center: [30.42, 122.31]
  radius: 2.37
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w10
  center: [154.79, 49.85]
  radius: 1.16
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w11
  center: [130.99, 65.23]
  radius: 0.57
  window: [1.9288, 2.8415]
  heading: [254.3, 342.5]
  forbidden_vehicles: []
- id: w12
  center: [24.3, 120.84]
  radius: 2.01
  window: [0.0, null]
  heading: [222.1, 263.5]
  forbidden_vehicles: []
relative:
- {from: w7, to: w6, min: 0.4929, max: 1.45}
- {from: w5, to: w1, min: 3.1712, max: 4.7212}
- {from: w2, to: w9, min: -3.2517334761771406, max: -3.2517334761771406}
- {from: w3, to: w2, min: 1.3172198185526849, max: 1.3172198185526849}
cost:
  base: 1.0
  gaussians:
  - center: [26.83, 9.2]
    height: 5.15
    sigma: [10.6, 18.89]
    correlation: -0.06
  - center: [191.46, 190.83]
    height: 16.34
    sigma: [22.12, 26.28]
    correlation: 0.53
  - center: [4.52, 23.62]
    height: 8.48
    sigma: [8.25, 20.39]
    correlation: -0.29
  - center: [52.87, 57.67]
    height: 3.76
    sigma: [23.78, 21.62]
    correlation: 0.13
  - center: [6.81, 85.89]
    height: 14.33
    sigma: [9.75, 15.26]
    correlation: -0.58
  - center: [16.37, 43.29]
    height: 9.46
    sigma: [17.12, 27.23]
    correlation: -0.22
keepouts:
- - [76.12, 153.2]
  - [94.93, 146.31]
  - [87.56, 161.74]
- - [97.92, 51.68]
  - [82.38, 40.88]
  - [104.04, 36.16]
- - [137.65, 115.57]
  - [126.92, 109.85]
  - [142.18, 99.32]
objective: {makespan_weight: 0.0}
