name: v16-wp20-s4
size: [200.0, 200.0]
units: {distance: mi, time: h}
vehicles:
- id: uav1
  start: [77.86, 54.4]
  heading: 263.7
  speed: 100.9
  turn_radius: 1.01
- id: uav2
  start: [31.6, 156.37]
  heading: 44.7
  speed: 128.8
  turn_radius: 1.45
- id: uav3
  start: [35.47, 127.37]
  heading: 220.7
  speed: 123.3
  turn_radius: 1.37
- id: uav4
  start: [36.55, 115.08]
  heading: 223.3
  speed: 101.3
  turn_radius: 1.02
- id: uav5
  start: [93.58, 146.56]
  heading: 314.6
  speed: 108.0
  turn_radius: 1.1
- id: uav6
  start: [150.72, 167.3]
  heading: 275.5
  speed: 112.9
  turn_radius: 1.18
- id: uav7
  start: [84.2, 83.88]
  heading: 155.2
  speed: 146.3
  turn_radius: 1.22
- id: uav8
  start: [70.29, 64.16]
  heading: 146.1
  speed: 100.1
  turn_radius: 1.11
- id: uav9
  start: [73.14, 153.11]
  heading: 274.8
  speed: 129.8
  turn_radius: 1.04
- id: uav10
  start: [23.81, 156.08]
  heading: 101.8
  speed: 134.7
  turn_radius: 1.14
- id: uav11
  start: [110.56, 98.98]
  heading: 267.8
  speed: 134.3
  turn_radius: 1.46
- id: uav12
  start: [88.35, 48.85]
  heading: 342.8
  speed: 141.1
  turn_radius: 1.24
- id: uav13
  start: [135.94, 35.39]
  heading: 318.7
  speed: 102.8
  turn_radius: 1.04
- id: uav14
  start: [25.17, 44.44]
  heading: 14.8
  speed: 140.2
  turn_radius: 1.18
- id: uav15
  start: [97.22, 56.63]
  heading: 28.4
  speed: 132.6
  turn_radius: 1.19
- id: uav16
  start: [38.53, 24.2]
  heading: 70.3
  speed: 103.8
  turn_radius: 1.11
waypoints:
- id: w1
  center: [174.82, 166.81]
  radius: 1.49
  window: [0.14699, 0.35276]
  heading: [0.0, 360.0]
  forbidden_vehicles: [uav8, uav10]
- id: w2
  center: [70.87, 60.97]
  radius: 0.66
  window: [0.13071, 0.15862]
  heading: [0.0, 360.0]
  forbidden_vehicles: [uav8, uav11]
- id: w3
  center: [55.8, 43.67]
  radius: 1.26
  window: [0.16025, 0.33876]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w4
  center: [163.27, 67.14]
  radius: 0.61
  window: [0.36708, 0.68586]
  heading: [272.6, 33.4]
  forbidden_vehicles: []
- id: w5
  center: [107.25, 29.54]
  radius: 1.73
  window: [0.59695, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w6
  center: [73.15, 79.22]
  radius: 2.33
  window: [0.06095, 0.37399]
  heading: [352.0, 101.0]
  forbidden_vehicles: []
- id: w7
  center: [12.8, 166.04]
  radius: 1.17
  window: [0.0, null]
  heading: [265.2, 302.4]
  forbidden_vehicles: []
- id: w8
  center: [54.01, 115.47]
  radius: 1.74
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w9
  center: [44.81, 122.18]
  radius: 1.74
  window: [0.52285, 0.56173]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w10
  center: [35.24, 122.65]
  radius: 1.68
  window: [0.26091, 0.29938]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w11
  center: [90.73, 64.66]
  radius: 2.98
  window: [0.0, 0.22291]
  heading: [204.6, 252.3]
  forbidden_vehicles: []
- id: w12
  center: [35.49, 157.46]
  radius: 1.33
  window: [0.13323, 0.47572]
  heading: [334.6, 146.7]
  forbidden_vehicles: [uav7, uav12]
- id: w13
  center: [42.22, 36.58]
  radius: 2.83
  window: [0.94268, 0.97336]
  heading: [181.7, 308.2]
  forbidden_vehicles: []
- id: w14
  center: [76.46, 75.12]
  radius: 0.56
  window: [0.07371, 0.09426]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w15
  center: [70.48, 27.06]
  radius: 1.08
  window: [0.1362, 0.42358]
  heading: [349.0, 100.3]
  forbidden_vehicles: []
- id: w16
  center: [79.96, 143.69]
  radius: 2.42
  window: [0.0, null]
  heading: [215.2, 342.0]
  forbidden_vehicles: []
- id: w17
  center: [37.45, 97.95]
  radius: 2.35
  window: [0.32148, 0.54397]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w18
  center: [82.87, 118.0]
  radius: 0.7
  window: [0.47439, 0.65277]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w19
  center: [128.94, 86.63]
  radius: 1.07
  window: [0.14822, 0.17588]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w20
  center: [39.93, 19.31]
  radius: 0.83
  window: [0.34601, 0.68929]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
relative:
- {from: w20, to: w4, min: -0.08235241942370208, max: -0.08235241942370208}
- {from: w4, to: w5, min: 0.02306, max: null}
- {from: w20, to: w5, min: 0.12074163524035952, max: 0.12074163524035952}
- {from: w11, to: w2, min: null, max: 0.14579}
cost:
  base: 1.0
  gaussians:
  - center: [97.28, 90.67]
    height: 16.76
    sigma: [28.27, 13.76]
    correlation: -0.3
  - center: [193.24, 140.62]
    height: 14.3
    sigma: [8.88, 27.74]
    correlation: -0.13
  - center: [162.0, 62.69]
    height: 16.12
    sigma: [11.28, 20.53]
    correlation: -0.26
  - center: [1.1, 67.96]
    height: 18.17
    sigma: [15.29, 16.22]
    correlation: 0.13
  - center: [169.9, 148.03]
    height: 13.01
    sigma: [16.09, 18.79]
    correlation: 0.53
  - center: [122.53, 80.37]
    height: 9.31
    sigma: [23.13, 10.1]
    correlation: 0.1
keepouts:
- - [124.07, 158.82]
  - [119.99, 141.75]
  - [144.6, 142.11]
- - [154.43, 110.87]
  - [173.23, 97.51]
  - [177.32, 114.32]
objective: {makespan_weight: 0.0}
