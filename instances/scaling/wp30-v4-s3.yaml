name: wp30-v4-s3
size: [200.0, 200.0]
units: {distance: mi, time: h}
vehicles:
- id: uav1
  start: [40.73, 55.37]
  heading: 124.6
  speed: 123.0
  turn_radius: 1.29
- id: uav2
  start: [72.3, 152.56]
  heading: 56.0
  speed: 122.2
  turn_radius: 1.4
- id: uav3
  start: [102.06, 17.56]
  heading: 56.1
  speed: 137.8
  turn_radius: 1.19
- id: uav4
  start: [118.74, 142.16]
  heading: 309.8
  speed: 128.6
  turn_radius: 1.03
waypoints:
- id: w1
  center: [43.34, 164.2]
  radius: 2.64
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: [uav2, uav4]
- id: w2
  center: [113.13, 75.71]
  radius: 1.45
  window: [0.1542, 1.3323]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w3
  center: [79.52, 167.16]
  radius: 1.57
  window: [1.0948, 1.1717]
  heading: [124.6, 231.0]
  forbidden_vehicles: []
- id: w4
  center: [58.71, 139.21]
  radius: 1.02
  window: [1.7583, null]
  heading: [295.4, 327.4]
  forbidden_vehicles: []
- id: w5
  center: [108.51, 77.94]
  radius: 1.89
  window: [2.2975, 2.8653]
  heading: [266.7, 74.0]
  forbidden_vehicles: []
- id: w6
  center: [69.78, 145.98]
  radius: 1.47
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w7
  center: [32.22, 171.93]
  radius: 2.42
  window: [1.319, null]
  heading: [281.1, 323.9]
  forbidden_vehicles: []
- id: w8
  center: [68.87, 41.26]
  radius: 0.6
  window: [0.0, 0.777]
  heading: [125.5, 240.2]
  forbidden_vehicles: []
- id: w9
  center: [84.86, 125.7]
  radius: 2.81
  window: [1.0116, null]
  heading: [338.0, 139.5]
  forbidden_vehicles: []
- id: w10
  center: [122.99, 173.66]
  radius: 1.88
  window: [2.6244, 2.7574]
  heading: [325.8, 45.9]
  forbidden_vehicles: [uav2]
- id: w11
  center: [128.66, 78.33]
  radius: 1.07
  window: [1.5656, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w12
  center: [81.11, 126.15]
  radius: 1.05
  window: [1.3507, 1.4387]
  heading: [231.3, 27.5]
  forbidden_vehicles: [uav1]
- id: w13
  center: [82.14, 118.42]
  radius: 1.58
  window: [1.0444, null]
  heading: [46.2, 145.4]
  forbidden_vehicles: [uav2, uav3]
- id: w14
  center: [82.6, 169.49]
  radius: 2.83
  window: [2.3242, 2.4453]
  heading: [344.8, 79.1]
  forbidden_vehicles: []
- id: w15
  center: [110.72, 140.66]
  radius: 2.37
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w16
  center: [57.08, 156.45]
  radius: 2.67
  window: [0.8541, 1.5847]
  heading: [101.8, 173.2]
  forbidden_vehicles: []
- id: w17
  center: [144.59, 19.51]
  radius: 0.6
  window: [1.1772, null]
  heading: [90.8, 191.5]
  forbidden_vehicles: []
- id: w18
  center: [65.84, 145.64]
  radius: 2.68
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w19
  center: [152.81, 168.18]
  radius: 1.1
  window: [2.8327, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w20
  center: [84.37, 52.79]
  radius: 1.04
  window: [2.3355, 3.0222]
  heading: [234.2, 49.8]
  forbidden_vehicles: []
- id: w21
  center: [31.38, 144.14]
  radius: 2.67
  window: [0.0, null]
  heading: [198.2, 341.1]
  forbidden_vehicles: []
- id: w22
  center: [106.13, 90.87]
  radius: 2.58
  window: [2.5781, null]
  heading: [105.4, 191.5]
  forbidden_vehicles: []
- id: w23
  center: [61.86, 91.28]
  radius: 0.92
  window: [2.1764, 2.2974]
  heading: [230.6, 315.9]
  forbidden_vehicles: []
- id: w24
  center: [76.63, 131.52]
  radius: 1.43
  window: [0.2449, 1.1587]
  heading: [0.0, 360.0]
  forbidden_vehicles: [uav3, uav4]
- id: w25
  center: [94.28, 102.53]
  radius: 1.71
  window: [0.0, null]
  heading: [275.6, 51.5]
  forbidden_vehicles: []
- id: w26
  center: [132.2, 46.3]
  radius: 2.21
  window: [2.6847, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w27
  center: [133.32, 33.37]
  radius: 0.82
  window: [0.5627, null]
  heading: [271.8, 357.7]
  forbidden_vehicles: []
- id: w28
  center: [54.57, 85.96]
  radius: 1.53
  window: [0.0, 0.9566]
  heading: [38.3, 202.3]
  forbidden_vehicles: []
- id: w29
  center: [115.39, 110.05]
  radius: 1.95
  window: [0.0, null]
  heading: [206.0, 6.0]
  forbidden_vehicles: []
- id: w30
  center: [71.55, 97.69]
  radius: 2.69
  window: [0.2506, null]
  heading: [47.1, 192.5]
  forbidden_vehicles: []
relative:
- {from: w9, to: w28, min: null, max: -0.581}
- {from: w22, to: w19, min: -0.5546, max: null}
- {from: w19, to: w17, min: null, max: -1.1556}
- {from: w12, to: w22, min: 1.7486168721234496, max: 1.7486168721234496}
cost:
  base: 1.0
  gaussians:
  - center: [61.12, 33.32]
    height: 15.5
    sigma: [17.58, 9.39]
    correlation: -0.19
  - center: [27.82, 73.97]
    height: 4.13
    sigma: [18.67, 29.65]
    correlation: 0.35
  - center: [126.35, 70.84]
    height: 2.18
    sigma: [28.2, 21.48]
    correlation: -0.13
  - center: [162.97, 98.18]
    height: 11.18
    sigma: [27.18, 16.05]
    correlation: 0.08
  - center: [75.71, 197.8]
    height: 18.37
    sigma: [24.69, 6.83]
    correlation: 0.39
  - center: [83.1, 142.69]
    height: 6.47
    sigma: [18.2, 25.12]
    correlation: -0.53
keepouts:
- - [41.84, 104.93]
  - [30.8, 118.65]
  - [18.3, 105.51]
- - [190.33, 27.2]
  - [173.73, 39.32]
  - [169.6, 18.25]
objective: {makespan_weight: 0.0}
