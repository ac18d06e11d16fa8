name: v16-wp20-s1
size: [200.0, 200.0]
units: {distance: mi, time: h}
vehicles:
- id: uav1
  start: [68.75, 63.41]
  heading: 142.2
  speed: 128.9
  turn_radius: 1.5
- id: uav2
  start: [136.2, 92.85]
  heading: 139.2
  speed: 122.6
  turn_radius: 1.3
- id: uav3
  start: [50.72, 180.04]
  heading: 290.6
  speed: 100.1
  turn_radius: 1.06
- id: uav4
  start: [106.96, 102.92]
  heading: 37.0
  speed: 145.2
  turn_radius: 1.06
- id: uav5
  start: [131.85, 54.13]
  heading: 351.0
  speed: 105.0
  turn_radius: 1.05
- id: uav6
  start: [144.99, 129.86]
  heading: 280.8
  speed: 127.2
  turn_radius: 1.04
- id: uav7
  start: [97.37, 159.56]
  heading: 223.2
  speed: 149.8
  turn_radius: 1.28
- id: uav8
  start: [153.58, 85.8]
  heading: 229.5
  speed: 143.2
  turn_radius: 1.43
- id: uav9
  start: [156.0, 150.07]
  heading: 292.5
  speed: 113.3
  turn_radius: 1.13
- id: uav10
  start: [124.68, 42.9]
  heading: 259.2
  speed: 109.8
  turn_radius: 1.31
- id: uav11
  start: [159.16, 80.92]
  heading: 246.4
  speed: 117.0
  turn_radius: 1.42
- id: uav12
  start: [124.07, 64.29]
  heading: 57.4
  speed: 127.4
  turn_radius: 1.14
- id: uav13
  start: [42.0, 37.69]
  heading: 7.6
  speed: 126.3
  turn_radius: 1.44
- id: uav14
  start: [89.82, 129.02]
  heading: 176.3
  speed: 123.9
  turn_radius: 1.02
- id: uav15
  start: [126.96, 167.39]
  heading: 25.0
  speed: 146.1
  turn_radius: 1.45
- id: uav16
  start: [49.4, 22.3]
  heading: 72.5
  speed: 123.8
  turn_radius: 1.19
waypoints:
- id: w1
  center: [135.37, 63.47]
  radius: 2.56
  window: [0.0797, 0.1324]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w2
  center: [168.39, 108.24]
  radius: 0.71
  window: [0.1627, null]
  heading: [281.7, 69.6]
  forbidden_vehicles: [uav3, uav12]
- id: w3
  center: [142.97, 125.9]
  radius: 2.5
  window: [0.2304, 0.2664]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w4
  center: [72.51, 98.52]
  radius: 1.9
  window: [0.3563, 0.7787]
  heading: [208.8, 345.3]
  forbidden_vehicles: [uav1, uav9]
- id: w5
  center: [95.84, 174.83]
  radius: 0.6
  window: [1.3515, 1.6891]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w6
  center: [108.97, 34.04]
  radius: 1.92
  window: [0.3304, null]
  heading: [318.4, 9.5]
  forbidden_vehicles: []
- id: w7
  center: [132.39, 145.53]
  radius: 1.54
  window: [0.0, 0.4808]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w8
  center: [119.15, 104.15]
  radius: 2.32
  window: [0.6457, 0.6781]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w9
  center: [53.01, 40.06]
  radius: 2.3
  window: [0.0687, 0.4862]
  heading: [233.4, 7.6]
  forbidden_vehicles: [uav15]
- id: w10
  center: [99.81, 155.4]
  radius: 2.33
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: [uav10, uav12]
- id: w11
  center: [139.43, 135.85]
  radius: 2.83
  window: [0.0098, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w12
  center: [86.3, 178.89]
  radius: 1.85
  window: [0.0057, 0.508]
  heading: [0.0, 360.0]
  forbidden_vehicles: [uav10]
- id: w13
  center: [129.18, 93.19]
  radius: 0.88
  window: [0.5111, 0.5721]
  heading: [213.3, 356.6]
  forbidden_vehicles: []
- id: w14
  center: [147.69, 45.71]
  radius: 2.34
  window: [0.659, 1.2133]
  heading: [89.9, 239.7]
  forbidden_vehicles: []
- id: w15
  center: [130.81, 104.72]
  radius: 0.75
  window: [0.1718, null]
  heading: [61.2, 190.5]
  forbidden_vehicles: []
- id: w16
  center: [120.42, 60.15]
  radius: 2.72
  window: [0.0892, 0.359]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w17
  center: [99.29, 108.77]
  radius: 0.78
  window: [0.0, 0.2943]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w18
  center: [112.44, 112.73]
  radius: 1.92
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w19
  center: [68.55, 135.07]
  radius: 1.14
  window: [0.0, 0.5701]
  heading: [204.6, 282.8]
  forbidden_vehicles: []
- id: w20
  center: [61.67, 36.65]
  radius: 1.64
  window: [0.1476, 0.178]
  heading: [268.9, 70.6]
  forbidden_vehicles: [uav7]
relative:
- {from: w4, to: w15, min: null, max: 0.1048}
- {from: w16, to: w19, min: -0.2886, max: 0.328}
- {from: w17, to: w5, min: 1.0774, max: null}
- {from: w13, to: w19, min: -0.501, max: -0.0922}
cost:
  base: 1.0
  gaussians:
  - center: [112.8, 72.68]
    height: 3.69
    sigma: [27.3, 25.03]
    correlation: -0.39
  - center: [32.41, 35.15]
    height: 6.29
    sigma: [22.14, 11.54]
    correlation: 0.29
  - center: [13.36, 19.29]
    height: 16.72
    sigma: [20.15, 16.45]
    correlation: 0.51
  - center: [58.81, 104.72]
    height: 11.4
    sigma: [27.36, 28.18]
    correlation: 0.53
  - center: [165.49, 141.66]
    height: 17.42
    sigma: [10.28, 21.91]
    correlation: -0.26
  - center: [119.45, 5.32]
    height: 5.94
    sigma: [8.87, 13.09]
    correlation: -0.09
keepouts:
- - [43.68, 132.47]
  - [26.51, 119.52]
  - [46.09, 110.19]
- - [17.31, 152.15]
  - [31.8, 145.41]
  - [24.44, 158.66]
objective: {makespan_weight: 0.0}
