name: planted-v2-wp10-s3
size: [200.0, 200.0]
units: {distance: mi, time: h}
vehicles:
- id: uav1
  start: [151.82, 114.13]
  heading: 33.9
  speed: 104.3
  turn_radius: 1.12
- id: uav2
  start: [41.48, 140.35]
  heading: 40.9
  speed: 121.7
  turn_radius: 1.24
waypoints:
- id: w1
  center: [47.01, 112.92]
  radius: 0.63
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w2
  center: [177.27, 76.23]
  radius: 1.89
  window: [2.0568, 2.1359]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w3
  center: [140.45, 47.93]
  radius: 1.48
  window: [1.0769, 1.9261]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w4
  center: [83.32, 136.82]
  radius: 2.77
  window: [0.3202, 0.8798]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w5
  center: [120.52, 124.01]
  radius: 2.8
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w6
  center: [142.14, 130.21]
  radius: 2.55
  window: [1.4414, 2.136]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w7
  center: [108.46, 138.26]
  radius: 2.05
  window: [1.0318, 1.8636]
  heading: [0.0, 360.0]
  forbidden_vehicles: [uav2]
- id: w8
  center: [113.58, 46.94]
  radius: 0.92
  window: [1.1145, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w9
  center: [47.69, 57.47]
  radius: 1.11
  window: [0.4766, 1.1338]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w10
  center: [173.71, 108.62]
  radius: 0.82
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
relative:
- {from: w2, to: w5, min: -1.9015, max: null}
- {from: w10, to: w3, min: -1.0113634506250333, max: -1.0113634506250333}
- {from: w7, to: w1, min: -1.2748, max: -0.6491}
- {from: w4, to: w7, min: 0.4016, max: 1.1703}
cost:
  base: 1.0
  gaussians:
  - center: [99.04, 156.78]
    height: 11.29
    sigma: [9.84, 16.65]
    correlation: 0.45
  - center: [112.98, 192.96]
    height: 2.02
    sigma: [14.17, 24.46]
    correlation: 0.22
  - center: [112.2, 132.75]
    height: 17.78
    sigma: [22.41, 19.13]
    correlation: 0.07
  - center: [133.28, 64.78]
    height: 14.05
    sigma: [20.76, 24.86]
    correlation: -0.02
  - center: [5.4, 107.38]
    height: 17.44
    sigma: [21.36, 21.44]
    correlation: -0.13
  - center: [71.31, 143.78]
    height: 3.4
    sigma: [26.79, 27.03]
    correlation: 0.55
keepouts:
- - [73.0, 94.0]
  - [91.44, 95.61]
  - [80.92, 111.97]
- - [13.9, 183.04]
  - [13.71, 167.49]
  - [29.22, 170.88]
objective: {makespan_weight: 0.0}
