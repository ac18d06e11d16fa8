name: v4-wp20-s0
size: [200.0, 200.0]
units: {distance: mi, time: h}
vehicles:
- id: uav1
  start: [58.83, 92.18]
  heading: 343.3
  speed: 133.9
  turn_radius: 1.09
- id: uav2
  start: [165.97, 48.17]
  heading: 201.9
  speed: 127.3
  turn_radius: 1.11
- id: uav3
  start: [44.96, 162.5]
  heading: 55.9
  speed: 132.4
  turn_radius: 1.35
- id: uav4
  start: [24.67, 158.25]
  heading: 146.5
  speed: 129.1
  turn_radius: 1.14
waypoints:
- id: w1
  center: [70.77, 130.78]
  radius: 1.49
  window: [0.3078, null]
  heading: [292.5, 358.8]
  forbidden_vehicles: []
- id: w2
  center: [39.12, 119.47]
  radius: 2.66
  window: [1.5049, null]
  heading: [356.0, 29.7]
  forbidden_vehicles: []
- id: w3
  center: [176.24, 145.36]
  radius: 1.81
  window: [0.9711, null]
  heading: [159.8, 322.7]
  forbidden_vehicles: []
- id: w4
  center: [131.12, 165.0]
  radius: 1.55
  window: [0.639, null]
  heading: [221.3, 18.2]
  forbidden_vehicles: []
- id: w5
  center: [102.39, 172.17]
  radius: 1.44
  window: [0.033, 1.1188]
  heading: [309.8, 48.7]
  forbidden_vehicles: []
- id: w6
  center: [151.59, 125.86]
  radius: 1.57
  window: [0.847, 1.8097]
  heading: [100.6, 249.1]
  forbidden_vehicles: []
- id: w7
  center: [119.95, 121.29]
  radius: 2.44
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w8
  center: [170.5, 100.34]
  radius: 1.73
  window: [0.2411, 0.821]
  heading: [37.2, 206.8]
  forbidden_vehicles: []
- id: w9
  center: [28.72, 101.82]
  radius: 2.47
  window: [0.4519, 0.9791]
  heading: [0.0, 360.0]
  forbidden_vehicles: [uav1, uav3]
- id: w10
  center: [45.71, 75.25]
  radius: 0.64
  window: [1.4701, 1.5269]
  heading: [106.0, 191.3]
  forbidden_vehicles: []
- id: w11
  center: [76.09, 176.89]
  radius: 2.88
  window: [0.0, 0.8729]
  heading: [306.4, 18.4]
  forbidden_vehicles: []
- id: w12
  center: [35.91, 44.62]
  radius: 1.83
  window: [0.7546, 1.4442]
  heading: [325.9, 28.6]
  forbidden_vehicles: []
- id: w13
  center: [30.47, 150.22]
  radius: 2.09
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w14
  center: [130.36, 107.61]
  radius: 1.73
  window: [1.4892, null]
  heading: [177.4, 296.2]
  forbidden_vehicles: []
- id: w15
  center: [66.28, 98.64]
  radius: 1.5
  window: [0.0, 0.6242]
  heading: [319.4, 114.6]
  forbidden_vehicles: []
- id: w16
  center: [159.94, 123.12]
  radius: 1.58
  window: [0.7305, 1.0698]
  heading: [198.4, 243.8]
  forbidden_vehicles: []
- id: w17
  center: [98.13, 121.35]
  radius: 2.3
  window: [0.1884, 1.4477]
  heading: [320.7, 50.8]
  forbidden_vehicles: []
- id: w18
  center: [170.12, 69.88]
  radius: 1.68
  window: [0.2729, 0.3346]
  heading: [78.8, 186.6]
  forbidden_vehicles: []
- id: w19
  center: [141.11, 158.33]
  radius: 0.95
  window: [2.7215, 2.8103]
  heading: [350.7, 128.1]
  forbidden_vehicles: []
- id: w20
  center: [97.11, 142.99]
  radius: 1.67
  window: [2.1557, 2.8366]
  heading: [279.5, 66.8]
  forbidden_vehicles: []
relative:
- {from: w9, to: w8, min: -0.2247, max: null}
- {from: w8, to: w15, min: -0.6921, max: -0.0708}
- {from: w8, to: w2, min: 1.3751031151091309, max: 1.3751031151091309}
- {from: w9, to: w14, min: 1.0528204326280284, max: 1.0528204326280284}
cost:
  base: 1.0
  gaussians:
  - center: [189.22, 102.74]
    height: 12.23
    sigma: [14.06, 21.03]
    correlation: 0.51
  - center: [6.63, 122.47]
    height: 3.71
    sigma: [24.36, 9.05]
    correlation: -0.57
  - center: [62.45, 21.23]
    height: 18.52
    sigma: [6.15, 12.38]
    correlation: 0.48
  - center: [1.76, 108.56]
    height: 2.96
    sigma: [9.9, 20.2]
    correlation: -0.31
  - center: [99.48, 178.17]
    height: 9.21
    sigma: [8.78, 27.3]
    correlation: 0.36
  - center: [179.73, 109.93]
    height: 4.53
    sigma: [29.02, 15.02]
    correlation: -0.18
keepouts:
- - [126.2, 24.58]
  - [102.76, 24.15]
  - [124.26, 8.25]
- - [151.63, 81.26]
  - [142.98, 69.02]
  - [154.72, 70.45]
objective: {makespan_weight: 0.0}
