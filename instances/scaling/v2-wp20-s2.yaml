name: v2-wp20-s2
size: [200.0, 200.0]
units: {distance: mi, time: h}
vehicles:
- id: uav1
  start: [77.14, 48.56]
  heading: 319.7
  speed: 137.9
  turn_radius: 1.17
- id: uav2
  start: [66.52, 29.12]
  heading: 117.0
  speed: 120.5
  turn_radius: 1.29
waypoints:
- id: w1
  center: [91.38, 107.91]
  radius: 1.76
  window: [1.7044, 1.8236]
  heading: [0.0, 360.0]
  forbidden_vehicles: [uav1]
- id: w2
  center: [63.62, 127.54]
  radius: 2.34
  window: [2.3183, null]
  heading: [298.7, 62.2]
  forbidden_vehicles: []
- id: w3
  center: [112.76, 121.08]
  radius: 1.41
  window: [3.9944, 4.1782]
  heading: [139.8, 269.3]
  forbidden_vehicles: [uav1]
- id: w4
  center: [64.55, 22.44]
  radius: 2.68
  window: [0.0567, null]
  heading: [142.8, 284.4]
  forbidden_vehicles: []
- id: w5
  center: [54.66, 129.56]
  radius: 0.93
  window: [2.0636, 2.2319]
  heading: [137.2, 175.8]
  forbidden_vehicles: []
- id: w6
  center: [141.88, 149.09]
  radius: 2.85
  window: [3.1773, 4.2612]
  heading: [356.9, 144.2]
  forbidden_vehicles: [uav1]
- id: w7
  center: [168.34, 70.86]
  radius: 2.96
  window: [4.4724, null]
  heading: [291.7, 19.0]
  forbidden_vehicles: [uav1]
- id: w8
  center: [39.57, 21.21]
  radius: 2.06
  window: [0.0, null]
  heading: [341.2, 13.5]
  forbidden_vehicles: []
- id: w9
  center: [98.53, 37.76]
  radius: 0.54
  window: [2.2241, 2.3633]
  heading: [0.0, 360.0]
  forbidden_vehicles: [uav2]
- id: w10
  center: [132.24, 106.84]
  radius: 2.74
  window: [2.8957, 4.1159]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w11
  center: [172.43, 63.87]
  radius: 1.2
  window: [0.0, null]
  heading: [125.3, 157.4]
  forbidden_vehicles: []
- id: w12
  center: [79.71, 62.77]
  radius: 1.8
  window: [1.504, null]
  heading: [113.3, 183.1]
  forbidden_vehicles: []
- id: w13
  center: [69.53, 19.82]
  radius: 1.11
  window: [1.2057, 3.0629]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w14
  center: [125.67, 45.84]
  radius: 0.8
  window: [0.2112, 1.2078]
  heading: [306.6, 96.5]
  forbidden_vehicles: []
- id: w15
  center: [147.53, 86.8]
  radius: 1.03
  window: [3.3154, 5.5326]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w16
  center: [113.26, 40.67]
  radius: 1.05
  window: [0.198, 0.3433]
  heading: [281.3, 66.1]
  forbidden_vehicles: []
- id: w17
  center: [165.52, 37.3]
  radius: 2.36
  window: [4.8322, 6.4918]
  heading: [115.1, 195.8]
  forbidden_vehicles: []
- id: w18
  center: [101.33, 106.75]
  radius: 1.19
  window: [2.9001, 3.0382]
  heading: [223.9, 28.3]
  forbidden_vehicles: []
- id: w19
  center: [135.92, 24.55]
  radius: 1.58
  window: [0.0, 1.8136]
  heading: [167.0, 212.1]
  forbidden_vehicles: [uav2]
- id: w20
  center: [136.99, 83.41]
  radius: 0.63
  window: [0.948, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
relative:
- {from: w7, to: w9, min: -2.526912940305755, max: -2.526912940305755}
- {from: w3, to: w18, min: -1.1345666336982512, max: -1.1345666336982512}
- {from: w19, to: w9, min: 1.4961, max: 2.7357}
- {from: w5, to: w16, min: -2.2612, max: -1.4008}
cost:
  base: 1.0
  gaussians:
  - center: [186.64, 163.17]
    height: 10.26
    sigma: [8.84, 28.91]
    correlation: 0.16
  - center: [197.61, 160.63]
    height: 14.59
    sigma: [18.81, 17.3]
    correlation: -0.31
  - center: [143.22, 68.48]
    height: 16.61
    sigma: [27.07, 12.27]
    correlation: 0.11
  - center: [60.14, 158.66]
    height: 3.38
    sigma: [29.88, 17.24]
    correlation: 0.11
  - center: [31.12, 33.0]
    height: 5.99
    sigma: [29.15, 12.56]
    correlation: -0.24
  - center: [64.6, 51.24]
    height: 12.92
    sigma: [12.82, 18.47]
    correlation: -0.2
keepouts:
- - [81.97, 154.79]
  - [86.85, 179.64]
  - [54.59, 169.26]
- - [112.32, 57.76]
  - [126.16, 70.18]
  - [110.38, 72.52]
objective: {makespan_weight: 0.0}
