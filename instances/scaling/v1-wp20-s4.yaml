name: v1-wp20-s4
size: [200.0, 200.0]
units: {distance: mi, time: h}
vehicles:
- id: uav1
  start: [15.51, 156.86]
  heading: 246.1
  speed: 135.9
  turn_radius: 1.49
waypoints:
- id: w1
  center: [119.47, 117.05]
  radius: 2.54
  window: [0.0, null]
  heading: [298.9, 52.3]
  forbidden_vehicles: []
- id: w2
  center: [167.52, 82.55]
  radius: 2.52
  window: [0.0, null]
  heading: [204.3, 341.1]
  forbidden_vehicles: []
- id: w3
  center: [75.47, 127.76]
  radius: 2.3
  window: [0.0, null]
  heading: [113.5, 193.4]
  forbidden_vehicles: []
- id: w4
  center: [112.46, 78.8]
  radius: 2.14
  window: [5.8759, 9.4607]
  heading: [229.9, 0.2]
  forbidden_vehicles: []
- id: w5
  center: [67.97, 28.06]
  radius: 2.04
  window: [2.5341, 5.8674]
  heading: [261.7, 304.8]
  forbidden_vehicles: []
- id: w6
  center: [77.53, 37.85]
  radius: 1.11
  window: [1.9118, 2.233]
  heading: [144.2, 306.2]
  forbidden_vehicles: []
- id: w7
  center: [23.41, 72.64]
  radius: 0.88
  window: [2.9194, 4.6201]
  heading: [354.7, 132.6]
  forbidden_vehicles: []
- id: w8
  center: [72.73, 64.86]
  radius: 1.25
  window: [0.0, null]
  heading: [97.9, 246.9]
  forbidden_vehicles: []
- id: w9
  center: [71.14, 130.61]
  radius: 2.82
  window: [0.0, 0.9356]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w10
  center: [115.0, 112.12]
  radius: 2.94
  window: [5.5812, 5.6777]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w11
  center: [67.17, 49.26]
  radius: 0.68
  window: [2.5541, 2.7798]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w12
  center: [84.72, 126.1]
  radius: 2.84
  window: [0.0, null]
  heading: [319.3, 104.4]
  forbidden_vehicles: []
- id: w13
  center: [138.71, 94.71]
  radius: 2.94
  window: [0.9263, 1.182]
  heading: [319.6, 354.9]
  forbidden_vehicles: []
- id: w14
  center: [82.62, 55.92]
  radius: 1.93
  window: [2.7964, 2.9071]
  heading: [338.0, 141.7]
  forbidden_vehicles: []
- id: w15
  center: [91.76, 110.65]
  radius: 2.81
  window: [5.859, 8.7135]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w16
  center: [49.68, 135.95]
  radius: 2.57
  window: [5.9711, 7.5442]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w17
  center: [89.05, 29.25]
  radius: 2.18
  window: [4.0801, 5.9421]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w18
  center: [22.72, 59.31]
  radius: 0.54
  window: [1.9257, 4.4057]
  heading: [127.3, 260.1]
  forbidden_vehicles: []
- id: w19
  center: [106.75, 50.23]
  radius: 1.57
  window: [1.6619, 1.9066]
  heading: [152.7, 265.7]
  forbidden_vehicles: []
- id: w20
  center: [141.07, 85.78]
  radius: 2.05
  window: [5.0644, 5.2552]
  heading: [321.9, 112.8]
  forbidden_vehicles: []
relative:
- {from: w18, to: w15, min: 2.2875, max: 5.3102}
- {from: w17, to: w1, min: null, max: 3.8968}
- {from: w5, to: w16, min: 1.1553, max: null}
- {from: w16, to: w17, min: null, max: 0.1411}
cost:
  base: 1.0
  gaussians:
  - center: [38.84, 175.15]
    height: 3.14
    sigma: [10.53, 17.16]
    correlation: 0.15
  - center: [71.02, 179.46]
    height: 3.92
    sigma: [25.77, 8.5]
    correlation: 0.14
  - center: [182.89, 171.06]
    height: 7.06
    sigma: [18.34, 15.51]
    correlation: 0.47
  - center: [169.45, 0.39]
    height: 2.83
    sigma: [18.22, 15.42]
    correlation: 0.35
  - center: [4.56, 139.15]
    height: 10.63
    sigma: [8.68, 26.1]
    correlation: -0.33
  - center: [62.78, 191.94]
    height: 4.23
    sigma: [21.94, 24.43]
    correlation: 0.06
keepouts:
- - [175.03, 157.75]
  - [172.78, 168.51]
  - [164.85, 160.3]
- - [50.2, 111.3]
  - [56.35, 89.76]
  - [72.07, 104.03]
objective: {makespan_weight: 0.0}
