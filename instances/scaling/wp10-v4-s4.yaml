name: wp10-v4-s4
size: [200.0, 200.0]
units: {distance: mi, time: h}
vehicles:
- id: uav1
  start: [121.41, 164.59]
  heading: 94.8
  speed: 133.3
  turn_radius: 1.47
- id: uav2
  start: [111.39, 178.3]
  heading: 215.5
  speed: 118.2
  turn_radius: 1.18
- id: uav3
  start: [68.56, 113.16]
  heading: 356.2
  speed: 136.7
  turn_radius: 1.34
- id: uav4
  start: [182.67, 115.93]
  heading: 37.8
  speed: 129.4
  turn_radius: 1.25
waypoints:
- id: w1
  center: [75.12, 145.46]
  radius: 1.78
  window: [0.1981, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: [uav4]
- id: w2
  center: [98.84, 70.97]
  radius: 0.91
  window: [0.7962, 0.8368]
  heading: [169.8, 328.9]
  forbidden_vehicles: []
- id: w3
  center: [143.59, 114.98]
  radius: 1.23
  window: [0.8263, null]
  heading: [150.1, 282.4]
  forbidden_vehicles: []
- id: w4
  center: [176.23, 155.31]
  radius: 2.47
  window: [0.4132, 0.4482]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w5
  center: [73.2, 84.7]
  radius: 0.54
  window: [0.9908, 1.2324]
  heading: [305.6, 354.3]
  forbidden_vehicles: []
- id: w6
  center: [62.21, 111.69]
  radius: 1.1
  window: [0.7658, 0.8113]
  heading: [176.5, 342.9]
  forbidden_vehicles: []
- id: w7
  center: [69.97, 142.44]
  radius: 1.24
  window: [0.3311, null]
  heading: [229.7, 272.3]
  forbidden_vehicles: []
- id: w8
  center: [65.04, 50.76]
  radius: 2.83
  window: [1.0818, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w9
  center: [135.77, 166.54]
  radius: 1.22
  window: [0.0, 0.2722]
  heading: [278.5, 96.2]
  forbidden_vehicles: [uav3, uav4]
- id: w10
  center: [155.21, 106.45]
  radius: 1.32
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
relative:
- {from: w9, to: w6, min: 0.5776, max: null}
- {from: w5, to: w6, min: null, max: -0.0509}
- {from: w4, to: w9, min: -0.4052, max: null}
- {from: w4, to: w3, min: 0.3714, max: null}
cost:
  base: 1.0
  gaussians:
  - center: [125.04, 125.29]
    height: 11.39
    sigma: [7.24, 28.65]
    correlation: -0.07
  - center: [143.69, 39.6]
    height: 14.01
    sigma: [23.83, 25.11]
    correlation: -0.24
  - center: [51.31, 20.45]
    height: 4.56
    sigma: [22.13, 22.38]
    correlation: 0.24
  - center: [2.24, 32.46]
    height: 8.14
    sigma: [7.09, 19.35]
    correlation: 0.55
  - center: [152.58, 177.94]
    height: 18.53
    sigma: [12.71, 29.43]
    correlation: -0.33
  - center: [15.43, 70.53]
    height: 2.64
    sigma: [27.63, 6.97]
    correlation: -0.58
keepouts:
- - [147.7, 31.22]
  - [162.11, 31.72]
  - [152.89, 45.29]
- - [22.45, 49.35]
  - [38.0, 71.04]
  - [13.21, 78.46]
objective: {makespan_weight: 0.0}
