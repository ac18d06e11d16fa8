name: planted-v2-wp6-s2
size: [200.0, 200.0]
units: {distance: mi, time: h}
vehicles:
- id: uav1
  start: [154.05, 29.81]
  heading: 216.0
  speed: 113.1
  turn_radius: 1.15
- id: uav2
  start: [23.49, 61.29]
  heading: 236.7
  speed: 136.4
  turn_radius: 1.09
waypoints:
- id: w1
  center: [94.42, 74.91]
  radius: 2.58
  window: [0.6648, 1.0623]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w2
  center: [66.47, 44.31]
  radius: 1.94
  window: [0.0, null]
  heading: [36.0, 72.4]
  forbidden_vehicles: []
- id: w3
  center: [42.68, 41.42]
  radius: 2.46
  window: [0.2887, 0.324]
  heading: [229.1, 46.5]
  forbidden_vehicles: []
- id: w4
  center: [125.83, 110.17]
  radius: 0.62
  window: [1.1603, 1.3206]
  heading: [15.4, 111.6]
  forbidden_vehicles: []
- id: w5
  center: [135.57, 61.22]
  radius: 1.21
  window: [0.3429, 0.3742]
  heading: [0.0, 360.0]
  forbidden_vehicles: [uav2]
- id: w6
  center: [118.35, 98.51]
  radius: 0.96
  window: [0.0, null]
  heading: [8.5, 185.1]
  forbidden_vehicles: [uav2]
relative:
- {from: w6, to: w5, min: null, max: -0.1111}
- {from: w1, to: w4, min: null, max: 0.6439}
- {from: w2, to: w6, min: 0.1361419956160067, max: 0.1361419956160067}
- {from: w1, to: w3, min: -0.634, max: null}
cost:
  base: 1.0
  gaussians:
  - center: [57.86, 21.1]
    height: 2.06
    sigma: [27.76, 22.1]
    correlation: -0.35
  - center: [51.56, 93.12]
    height: 16.73
    sigma: [8.82, 29.23]
    correlation: 0.53
  - center: [48.93, 128.16]
    height: 8.48
    sigma: [22.74, 8.09]
    correlation: -0.04
  - center: [117.7, 125.3]
    height: 14.47
    sigma: [27.39, 11.79]
    correlation: -0.42
  - center: [78.12, 113.77]
    height: 19.29
    sigma: [23.05, 23.72]
    correlation: 0.57
  - center: [53.55, 51.89]
    height: 9.61
    sigma: [13.09, 21.63]
    correlation: 0.54
keepouts:
- - [103.9, 34.53]
  - [120.61, 48.39]
  - [106.06, 52.01]
- - [75.63, 83.64]
  - [88.3, 111.84]
  - [66.0, 109.29]
objective: {makespan_weight: 0.0}
