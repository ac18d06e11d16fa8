name: wp20-v4-s2
size: [200.0, 200.0]
units: {distance: mi, time: h}
vehicles:
- id: uav1
  start: [126.77, 39.76]
  heading: 163.5
  speed: 126.7
  turn_radius: 1.05
- id: uav2
  start: [148.04, 163.05]
  heading: 307.3
  speed: 148.1
  turn_radius: 1.15
- id: uav3
  start: [102.03, 105.16]
  heading: 335.1
  speed: 118.4
  turn_radius: 1.2
- id: uav4
  start: [104.91, 87.17]
  heading: 15.1
  speed: 118.2
  turn_radius: 1.14
waypoints:
- id: w1
  center: [85.64, 73.89]
  radius: 1.19
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: [uav1, uav2]
- id: w2
  center: [60.44, 118.3]
  radius: 1.87
  window: [1.912, 2.3952]
  heading: [222.7, 12.9]
  forbidden_vehicles: []
- id: w3
  center: [151.19, 155.71]
  radius: 1.64
  window: [2.0998, 2.209]
  heading: [36.8, 71.1]
  forbidden_vehicles: []
- id: w4
  center: [151.15, 105.88]
  radius: 2.41
  window: [1.3488, 1.4224]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w5
  center: [167.7, 68.05]
  radius: 1.7
  window: [0.0, null]
  heading: [27.5, 170.6]
  forbidden_vehicles: []
- id: w6
  center: [142.64, 31.13]
  radius: 2.71
  window: [0.4403, 1.0273]
  heading: [10.8, 60.5]
  forbidden_vehicles: []
- id: w7
  center: [88.83, 153.47]
  radius: 2.38
  window: [0.0, null]
  heading: [215.5, 280.8]
  forbidden_vehicles: [uav1, uav4]
- id: w8
  center: [50.68, 137.65]
  radius: 1.59
  window: [2.0409, 2.1181]
  heading: [193.0, 346.0]
  forbidden_vehicles: [uav2, uav4]
- id: w9
  center: [144.24, 106.85]
  radius: 1.11
  window: [1.7812, 1.8682]
  heading: [275.8, 34.2]
  forbidden_vehicles: []
- id: w10
  center: [113.15, 124.03]
  radius: 0.63
  window: [1.2743, 1.8618]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w11
  center: [127.63, 49.35]
  radius: 1.33
  window: [0.0949, 0.8487]
  heading: [216.7, 20.7]
  forbidden_vehicles: []
- id: w12
  center: [71.86, 97.67]
  radius: 1.59
  window: [0.8224, 1.3568]
  heading: [253.0, 314.3]
  forbidden_vehicles: []
- id: w13
  center: [122.64, 121.58]
  radius: 0.91
  window: [1.4951, null]
  heading: [306.6, 75.1]
  forbidden_vehicles: [uav1]
- id: w14
  center: [135.58, 92.77]
  radius: 0.77
  window: [0.0, null]
  heading: [42.0, 89.9]
  forbidden_vehicles: []
- id: w15
  center: [89.73, 108.2]
  radius: 1.6
  window: [0.3607, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w16
  center: [58.76, 138.47]
  radius: 1.02
  window: [0.5915, 0.6584]
  heading: [135.6, 310.9]
  forbidden_vehicles: []
- id: w17
  center: [88.09, 122.18]
  radius: 1.86
  window: [0.2345, 0.2921]
  heading: [84.8, 167.8]
  forbidden_vehicles: [uav1, uav2]
- id: w18
  center: [118.71, 159.9]
  radius: 2.17
  window: [0.2479, 0.3217]
  heading: [80.6, 258.3]
  forbidden_vehicles: [uav3, uav4]
- id: w19
  center: [131.07, 145.95]
  radius: 0.66
  window: [0.6164, 1.3301]
  heading: [0.0, 360.0]
  forbidden_vehicles: [uav2]
- id: w20
  center: [143.58, 131.68]
  radius: 1.0
  window: [0.2314, 1.184]
  heading: [61.2, 181.7]
  forbidden_vehicles: []
relative:
- {from: w7, to: w4, min: 0.8994448373220998, max: 0.8994448373220998}
- {from: w10, to: w18, min: -1.3467, max: -0.8288}
- {from: w18, to: w4, min: 0.7674, max: 1.2416}
- {from: w8, to: w2, min: -0.1376, max: 0.7285}
cost:
  base: 1.0
  gaussians:
  - center: [115.02, 82.92]
    height: 16.27
    sigma: [13.34, 14.74]
    correlation: 0.32
  - center: [141.75, 195.16]
    height: 19.07
    sigma: [10.35, 25.39]
    correlation: -0.32
  - center: [12.34, 51.49]
    height: 5.24
    sigma: [20.84, 26.3]
    correlation: -0.07
  - center: [184.71, 122.15]
    height: 3.93
    sigma: [23.12, 19.14]
    correlation: -0.36
  - center: [10.92, 47.01]
    height: 12.58
    sigma: [21.96, 6.67]
    correlation: -0.37
  - center: [26.87, 75.8]
    height: 17.15
    sigma: [21.12, 9.34]
    correlation: -0.27
keepouts:
- - [165.58, 134.35]
  - [180.18, 124.68]
  - [183.43, 153.51]
- - [17.18, 39.58]
  - [24.14, 30.82]
  - [29.14, 43.9]
objective: {makespan_weight: 0.0}
