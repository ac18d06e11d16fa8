name: v1-wp20-s0
size: [200.0, 200.0]
units: {distance: mi, time: h}
vehicles:
- id: uav1
  start: [174.09, 36.94]
  heading: 72.8
  speed: 113.9
  turn_radius: 1.14
waypoints:
- id: w1
  center: [24.8, 22.34]
  radius: 1.43
  window: [3.9257, 5.8314]
  heading: [194.1, 296.7]
  forbidden_vehicles: []
- id: w2
  center: [117.12, 132.03]
  radius: 1.0
  window: [2.6914, 4.8452]
  heading: [145.0, 202.7]
  forbidden_vehicles: []
- id: w3
  center: [140.98, 174.36]
  radius: 0.88
  window: [0.0, null]
  heading: [182.3, 240.0]
  forbidden_vehicles: []
- id: w4
  center: [87.53, 148.3]
  radius: 1.37
  window: [3.2507, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w5
  center: [67.02, 113.36]
  radius: 1.24
  window: [0.0, null]
  heading: [29.6, 84.6]
  forbidden_vehicles: []
- id: w6
  center: [130.82, 162.15]
  radius: 2.29
  window: [6.6086, 6.8309]
  heading: [280.7, 71.6]
  forbidden_vehicles: []
- id: w7
  center: [85.24, 151.18]
  radius: 1.74
  window: [6.0111, 6.2648]
  heading: [40.2, 173.2]
  forbidden_vehicles: []
- id: w8
  center: [140.3, 39.32]
  radius: 0.56
  window: [0.0, 2.8181]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w9
  center: [115.51, 55.22]
  radius: 2.57
  window: [0.0, null]
  heading: [337.1, 152.2]
  forbidden_vehicles: []
- id: w10
  center: [124.66, 45.58]
  radius: 2.8
  window: [0.0, null]
  heading: [89.6, 224.4]
  forbidden_vehicles: []
- id: w11
  center: [64.45, 96.08]
  radius: 2.05
  window: [3.9875, 4.1737]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w12
  center: [95.11, 27.8]
  radius: 2.97
  window: [0.2435, 2.4564]
  heading: [262.1, 60.8]
  forbidden_vehicles: []
- id: w13
  center: [147.36, 47.61]
  radius: 2.1
  window: [0.3113, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w14
  center: [52.76, 85.88]
  radius: 1.76
  window: [4.8383, null]
  heading: [23.3, 122.4]
  forbidden_vehicles: []
- id: w15
  center: [37.63, 59.28]
  radius: 1.75
  window: [5.1447, 5.3731]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w16
  center: [153.0, 150.4]
  radius: 1.21
  window: [5.1981, 8.1806]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w17
  center: [97.07, 32.06]
  radius: 1.31
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w18
  center: [173.69, 184.97]
  radius: 1.36
  window: [7.1581, null]
  heading: [9.2, 112.1]
  forbidden_vehicles: []
- id: w19
  center: [49.71, 69.13]
  radius: 1.25
  window: [3.1908, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w20
  center: [119.93, 112.56]
  radius: 0.65
  window: [2.8653, 3.0407]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
relative:
- {from: w3, to: w13, min: null, max: -5.5231}
- {from: w14, to: w8, min: -4.104897432306115, max: -4.104897432306115}
- {from: w6, to: w17, min: null, max: -5.6823}
- {from: w4, to: w11, min: 0.523460865955856, max: 0.523460865955856}
cost:
  base: 1.0
  gaussians:
  - center: [101.34, 38.25]
    height: 5.03
    sigma: [14.51, 17.98]
    correlation: -0.1
  - center: [84.14, 59.96]
    height: 3.44
    sigma: [14.66, 25.81]
    correlation: 0.47
  - center: [24.7, 182.7]
    height: 10.3
    sigma: [25.79, 28.75]
    correlation: 0.06
  - center: [112.67, 183.93]
    height: 3.66
    sigma: [25.83, 27.72]
    correlation: -0.07
  - center: [98.63, 107.92]
    height: 5.88
    sigma: [7.68, 7.76]
    correlation: 0.48
  - center: [187.84, 109.11]
    height: 5.24
    sigma: [17.13, 14.64]
    correlation: 0.56
keepouts:
- - [85.67, 111.16]
  - [101.84, 106.54]
  - [100.98, 120.89]
- - [58.93, 55.7]
  - [64.0, 38.61]
  - [79.03, 52.38]
objective: {makespan_weight: 0.0}
