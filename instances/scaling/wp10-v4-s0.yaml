name: wp10-v4-s0
size: [200.0, 200.0]
units: {distance: mi, time: h}
vehicles:
- id: uav1
  start: [41.87, 33.47]
  heading: 198.7
  speed: 121.3
  turn_radius: 1.39
- id: uav2
  start: [150.93, 40.26]
  heading: 332.5
  speed: 126.1
  turn_radius: 1.07
- id: uav3
  start: [158.09, 158.66]
  heading: 10.1
  speed: 111.0
  turn_radius: 1.14
- id: uav4
  start: [183.47, 175.63]
  heading: 318.9
  speed: 144.2
  turn_radius: 1.1
waypoints:
- id: w1
  center: [182.03, 139.91]
  radius: 1.41
  window: [0.0, null]
  heading: [225.4, 274.7]
  forbidden_vehicles: [uav2, uav3]
- id: w2
  center: [43.53, 100.25]
  radius: 2.9
  window: [1.2087, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w3
  center: [106.69, 73.09]
  radius: 2.7
  window: [0.3878, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w4
  center: [87.51, 51.92]
  radius: 2.29
  window: [0.4077, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w5
  center: [117.58, 132.44]
  radius: 0.87
  window: [0.0, null]
  heading: [244.0, 322.7]
  forbidden_vehicles: []
- id: w6
  center: [140.7, 151.73]
  radius: 2.76
  window: [0.2233, 0.6575]
  heading: [147.0, 198.3]
  forbidden_vehicles: []
- id: w7
  center: [53.16, 43.12]
  radius: 1.05
  window: [0.0528, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w8
  center: [65.91, 86.57]
  radius: 1.18
  window: [1.1328, 1.1778]
  heading: [120.9, 203.5]
  forbidden_vehicles: []
- id: w9
  center: [111.51, 46.85]
  radius: 2.6
  window: [0.0, null]
  heading: [154.2, 188.7]
  forbidden_vehicles: [uav1]
- id: w10
  center: [41.05, 81.69]
  radius: 2.89
  window: [0.969, 1.2227]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
relative:
- {from: w8, to: w3, min: -0.8211, max: null}
- {from: w1, to: w5, min: 0.3608583367253793, max: 0.3608583367253793}
- {from: w8, to: w6, min: -0.8534147704369276, max: -0.8534147704369276}
- {from: w5, to: w2, min: 0.6932, max: null}
cost:
  base: 1.0
  gaussians:
  - center: [168.19, 117.35]
    height: 15.22
    sigma: [28.04, 29.75]
    correlation: -0.27
  - center: [1.35, 136.42]
    height: 5.64
    sigma: [26.35, 23.35]
    correlation: 0.2
  - center: [6.01, 187.19]
    height: 12.4
    sigma: [29.1, 21.98]
    correlation: 0.36
  - center: [116.74, 179.51]
    height: 10.52
    sigma: [20.76, 13.05]
    correlation: -0.52
  - center: [87.5, 172.72]
    height: 10.11
    sigma: [28.28, 13.68]
    correlation: -0.5
  - center: [20.66, 145.24]
    height: 11.34
    sigma: [7.85, 20.96]
    correlation: -0.31
keepouts:
- - [76.52, 136.03]
  - [95.21, 124.77]
  - [94.04, 142.6]
- - [56.44, 15.6]
  - [73.12, 21.55]
  - [62.29, 32.42]
objective: {makespan_weight: 0.0}
