name: planted-v1-wp5-s0
size: [200.0, 200.0]
units: {distance: mi, time: h}
vehicles:
- id: uav1
  start: [21.05, 16.84]
  heading: 292.8
  speed: 131.8
  turn_radius: 1.13
waypoints:
- id: w1
  center: [117.9, 112.5]
  radius: 1.48
  window: [0.9812, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w2
  center: [46.25, 35.81]
  radius: 1.1
  window: [0.1264, 0.4905]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w3
  center: [85.53, 77.65]
  radius: 1.08
  window: [0.6882, 0.7271]
  heading: [12.4, 143.3]
  forbidden_vehicles: []
- id: w4
  center: [137.03, 131.55]
  radius: 2.86
  window: [0.8725, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w5
  center: [171.83, 168.36]
  radius: 1.75
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
relative:
- {from: w1, to: w3, min: -0.5379, max: null}
- {from: w4, to: w5, min: 0.0879, max: null}
- {from: w2, to: w4, min: 1.000078715237715, max: 1.000078715237715}
- {from: w5, to: w2, min: -1.4743, max: -0.9923}
cost:
  base: 1.0
  gaussians:
  - center: [177.99, 164.47]
    height: 10.64
    sigma: [11.58, 25.25]
    correlation: 0.51
  - center: [53.23, 107.79]
    height: 9.97
    sigma: [28.34, 6.97]
    correlation: 0.28
  - center: [122.87, 5.67]
    height: 14.95
    sigma: [6.38, 24.19]
    correlation: 0.02
  - center: [185.82, 13.22]
    height: 17.14
    sigma: [7.6, 14.26]
    correlation: -0.08
  - center: [193.21, 112.45]
    height: 6.66
    sigma: [11.8, 27.31]
    correlation: -0.33
  - center: [24.91, 57.67]
    height: 12.55
    sigma: [19.3, 25.43]
    correlation: 0.07
keepouts:
- - [153.43, 108.02]
  - [172.19, 102.51]
  - [174.75, 129.2]
- - [45.91, 166.69]
  - [37.28, 151.69]
  - [60.32, 156.96]
objective: {makespan_weight: 0.0}
