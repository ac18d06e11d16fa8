name: example
size: [200.0, 200.0]
units: {distance: mi, time: h}
vehicles:
- id: uav1
  start: [55.75, 125.98]
  heading: 174.3
  speed: 100.2
  turn_radius: 1.44
- id: uav2
  start: [168.75, 103.61]
  heading: 347.1
  speed: 139.4
  turn_radius: 1.44
waypoints:
- id: w1
  center: [123.36, 123.04]
  radius: 2.98
  window: [0.1817, null]
  heading: [150.9, 198.3]
- id: w2
  center: [80.16, 133.84]
  radius: 2.85
  window: [0.6443, 1.6783]
  forbidden_vehicles: [uav2]
- id: w3
  center: [149.02, 115.29]
  radius: 1.58
  window: [0.0, 0.5605]
  heading: [121.4, 201.6]
- id: w4
  center: [54.91, 85.01]
  radius: 2.7
  window: [0.3224, 1.3468]
  heading: [16.5, 90.1]
- id: w5
  center: [73.19, 137.16]
  radius: 2.26
  window: [0.4693, 1.3487]
  heading: [110.6, 186.1]
- id: w6
  center: [58.67, 99.83]
  radius: 1.87
relative:
- {from: w5, to: w4, min: -0.6131}
- {from: w6, to: w1, min: 0.1092, max: 0.6366}
cost:
  base: 1.0
  gaussians:
  - center: [44.08, 46.59]
    height: 13.79
    sigma: [21.43, 28.31]
    correlation: 0.56
  - center: [105.24, 39.83]
    height: 19.14
    sigma: [24.47, 9.18]
    correlation: 0.11
  - center: [3.57, 0.38]
    height: 6.96
    sigma: [13.14, 26.45]
    correlation: 0.01
keepouts:
- - [23.11, 61.5]
  - [46.78, 60.88]
  - [31.35, 79.09]
