name: wp10-v4-s3
size: [200.0, 200.0]
units: {distance: mi, time: h}
vehicles:
- id: uav1
  start: [150.39, 113.03]
  heading: 354.4
  speed: 111.6
  turn_radius: 1.19
- id: uav2
  start: [34.29, 81.99]
  heading: 339.4
  speed: 132.9
  turn_radius: 1.14
- id: uav3
  start: [185.74, 103.35]
  heading: 321.5
  speed: 143.0
  turn_radius: 1.05
- id: uav4
  start: [180.86, 21.87]
  heading: 22.9
  speed: 103.5
  turn_radius: 1.17
waypoints:
- id: w1
  center: [45.09, 42.99]
  radius: 1.59
  window: [0.0, 0.8475]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w2
  center: [170.71, 83.08]
  radius: 2.8
  window: [0.0, null]
  heading: [319.0, 115.7]
  forbidden_vehicles: [uav1, uav2]
- id: w3
  center: [38.23, 52.54]
  radius: 0.63
  window: [1.0488, 1.5753]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w4
  center: [45.4, 33.09]
  radius: 2.53
  window: [1.6073, 2.2537]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w5
  center: [41.82, 72.65]
  radius: 1.66
  window: [0.38, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: [uav4]
- id: w6
  center: [181.03, 41.8]
  radius: 2.11
  window: [0.1809, 0.2557]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w7
  center: [124.23, 95.42]
  radius: 1.22
  window: [0.2632, 0.3689]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w8
  center: [170.47, 103.18]
  radius: 1.54
  window: [0.0981, 0.1776]
  heading: [159.4, 206.5]
  forbidden_vehicles: []
- id: w9
  center: [118.08, 32.72]
  radius: 2.66
  window: [2.3775, 2.4595]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w10
  center: [61.46, 63.75]
  radius: 2.85
  window: [0.6334, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
relative:
- {from: w6, to: w3, min: 0.4357, max: null}
- {from: w8, to: w4, min: 1.6509683674585227, max: 1.6509683674585227}
- {from: w4, to: w7, min: -1.4531989340782254, max: -1.4531989340782254}
- {from: w5, to: w6, min: -0.6632, max: null}
cost:
  base: 1.0
  gaussians:
  - center: [170.11, 78.14]
    height: 4.47
    sigma: [24.43, 27.24]
    correlation: 0.04
  - center: [132.08, 123.0]
    height: 8.19
    sigma: [18.11, 26.03]
    correlation: 0.02
  - center: [192.71, 64.34]
    height: 7.01
    sigma: [18.2, 27.11]
    correlation: -0.59
  - center: [2.21, 123.98]
    height: 19.8
    sigma: [16.1, 16.26]
    correlation: -0.45
  - center: [151.84, 191.27]
    height: 5.2
    sigma: [12.8, 21.75]
    correlation: -0.54
  - center: [53.74, 165.62]
    height: 8.91
    sigma: [29.08, 19.22]
    correlation: -0.42
keepouts:
- - [83.95, 105.1]
  - [87.46, 130.98]
  - [67.75, 123.94]
- - [144.56, 84.24]
  - [145.32, 68.04]
  - [159.28, 74.01]
objective: {makespan_weight: 0.0}
