name: mission-slack25-loose-s12
size: [200.0, 200.0]
units: {distance: mi, time: h}
vehicles:
- id: uav1
  start: [46.56, 44.84]
  heading: 126.0
  speed: 112.5
  turn_radius: 1.47
- id: uav2
  start: [33.79, 168.17]
  heading: 308.9
  speed: 111.5
  turn_radius: 1.34
- id: uav3
  start: [32.38, 58.37]
  heading: 150.1
  speed: 100.1
  turn_radius: 1.27
waypoints:
- id: w1
  center: [46.91, 35.23]
  radius: 2.49
  window: [2.728, 5.476]
  heading: [168.9, 303.3]
  forbidden_vehicles: []
- id: w2
  center: [136.88, 58.06]
  radius: 1.86
  window: [2.639, 2.916]
  heading: [0.0, 360.0]
  forbidden_vehicles: [uav2]
- id: w3
  center: [25.68, 165.6]
  radius: 2.4
  window: [0.944, 4.436]
  heading: [44.3, 133.6]
  forbidden_vehicles: []
- id: w4
  center: [25.41, 48.59]
  radius: 2.87
  window: [4.048, 4.304]
  heading: [23.8, 157.8]
  forbidden_vehicles: [uav2, uav3]
- id: w5
  center: [81.09, 103.96]
  radius: 0.96
  window: [8.731, 11.764]
  heading: [166.2, 320.4]
  forbidden_vehicles: []
- id: w6
  center: [20.03, 60.25]
  radius: 0.68
  window: [0.933, 2.994]
  heading: [0.0, 360.0]
  forbidden_vehicles: [uav1]
- id: w7
  center: [45.2, 71.94]
  radius: 2.76
  window: [9.418, 11.121]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w8
  center: [53.73, 22.08]
  radius: 1.07
  window: [0.0, 4.301]
  heading: [196.1, 250.4]
  forbidden_vehicles: []
- id: w9
  center: [156.81, 44.87]
  radius: 2.15
  window: [6.358, 6.63]
  heading: [187.5, 354.0]
  forbidden_vehicles: []
- id: w10
  center: [50.84, 101.31]
  radius: 1.98
  window: [2.308, 5.705]
  heading: [269.3, 348.1]
  forbidden_vehicles: []
- id: w11
  center: [16.42, 90.85]
  radius: 0.95
  window: [2.554, 2.739]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w12
  center: [59.56, 93.15]
  radius: 1.84
  window: [0.33, 2.299]
  heading: [62.4, 215.4]
  forbidden_vehicles: []
- id: w13
  center: [80.1, 73.25]
  radius: 2.9
  window: [0.523, 0.769]
  heading: [36.9, 90.6]
  forbidden_vehicles: []
- id: w14
  center: [53.13, 133.31]
  radius: 2.53
  window: [3.629, 7.341]
  heading: [36.1, 129.6]
  forbidden_vehicles: [uav2, uav3]
- id: w15
  center: [60.12, 65.57]
  radius: 1.78
  window: [2.988, 5.56]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w16
  center: [44.12, 96.79]
  radius: 1.36
  window: [2.68, 6.719]
  heading: [72.6, 115.9]
  forbidden_vehicles: []
- id: w17
  center: [64.04, 100.84]
  radius: 2.72
  window: [3.942, 8.314]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w18
  center: [97.82, 93.05]
  radius: 2.41
  window: [0.0, 2.038]
  heading: [223.9, 346.5]
  forbidden_vehicles: []
- id: w19
  center: [87.56, 105.68]
  radius: 0.95
  window: [0.0, 2.574]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w20
  center: [52.16, 126.95]
  radius: 2.9
  window: [1.776, 5.055]
  heading: [337.7, 127.2]
  forbidden_vehicles: []
- id: w21
  center: [92.61, 61.83]
  radius: 2.31
  window: [4.283, 9.208]
  heading: [289.1, 8.4]
  forbidden_vehicles: []
- id: w22
  center: [31.64, 156.52]
  radius: 1.49
  window: [6.913, 9.173]
  heading: [60.9, 131.1]
  forbidden_vehicles: []
- id: w23
  center: [83.06, 44.92]
  radius: 0.89
  window: [2.48, 4.979]
  heading: [0.0, 360.0]
  forbidden_vehicles: [uav2]
- id: w24
  center: [65.29, 93.65]
  radius: 1.74
  window: [0.396, 2.881]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w25
  center: [77.6, 45.34]
  radius: 2.5
  window: [0.906, 3.064]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w26
  center: [40.86, 44.92]
  radius: 1.11
  window: [1.498, 3.376]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w27
  center: [46.42, 83.18]
  radius: 1.78
  window: [0.414, 4.164]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w28
  center: [133.36, 68.36]
  radius: 1.62
  window: [3.928, 6.755]
  heading: [0.0, 360.0]
  forbidden_vehicles: [uav2, uav3]
- id: w29
  center: [48.75, 124.18]
  radius: 1.76
  window: [4.31, 8.144]
  heading: [251.6, 324.2]
  forbidden_vehicles: []
- id: w30
  center: [96.35, 48.31]
  radius: 2.04
  window: [0.0, 2.3]
  heading: [16.2, 52.9]
  forbidden_vehicles: [uav3]
- id: w31
  center: [170.97, 44.06]
  radius: 2.1
  window: [4.895, 7.502]
  heading: [53.0, 173.3]
  forbidden_vehicles: []
- id: w32
  center: [20.57, 138.51]
  radius: 2.89
  window: [1.238, 4.922]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w33
  center: [40.24, 98.24]
  radius: 2.8
  window: [6.856, 8.913]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w34
  center: [44.64, 112.88]
  radius: 2.72
  window: [3.094, 6.536]
  heading: [53.3, 86.7]
  forbidden_vehicles: []
- id: w35
  center: [38.01, 127.49]
  radius: 2.44
  window: [0.0, 3.461]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w36
  center: [93.56, 104.55]
  radius: 2.81
  window: [3.709, 7.769]
  heading: [222.2, 6.7]
  forbidden_vehicles: []
- id: w37
  center: [49.0, 169.02]
  radius: 2.21
  window: [6.887, 10.977]
  heading: [298.9, 331.6]
  forbidden_vehicles: []
- id: w38
  center: [61.13, 78.92]
  radius: 2.67
  window: [5.642, 8.093]
  heading: [102.0, 271.8]
  forbidden_vehicles: []
- id: w39
  center: [124.77, 77.9]
  radius: 1.48
  window: [2.26, 2.485]
  heading: [309.2, 19.3]
  forbidden_vehicles: []
- id: w40
  center: [83.3, 101.95]
  radius: 1.02
  window: [0.0, 2.946]
  heading: [318.1, 71.4]
  forbidden_vehicles: []
- id: w41
  center: [60.38, 138.06]
  radius: 1.14
  window: [0.0, 2.403]
  heading: [296.3, 342.2]
  forbidden_vehicles: [uav1, uav3]
relative:
- {from: w9, to: w4, min: -3.524, max: -1.655}
- {from: w3, to: w22, min: 3.428, max: null}
- {from: w34, to: w39, min: null, max: -0.088}
- {from: w37, to: w6, min: null, max: -4.575}
- {from: w17, to: w1, min: null, max: -1.855}
- {from: w10, to: w31, min: 2.7675923132485547, max: 2.7675923132485547}
cost:
  base: 1.0
  gaussians:
  - center: [186.24, 33.4]
    height: 2.92
    sigma: [35.58, 51.83]
    correlation: 0.21
  - center: [61.68, 33.4]
    height: 4.77
    sigma: [50.13, 48.09]
    correlation: 0.25
  - center: [1.76, 20.6]
    height: 4.41
    sigma: [40.39, 52.44]
    correlation: 0.47
  - center: [189.03, 197.63]
    height: 4.54
    sigma: [38.65, 53.4]
    correlation: 0.27
  - center: [82.33, 165.83]
    height: 2.72
    sigma: [35.03, 47.62]
    correlation: -0.45
  - center: [188.74, 19.11]
    height: 2.2
    sigma: [41.36, 33.43]
    correlation: -0.11
  - center: [90.95, 4.37]
    height: 1.31
    sigma: [45.04, 38.99]
    correlation: 0.41
  - center: [7.53, 185.16]
    height: 1.47
    sigma: [31.45, 45.31]
    correlation: 0.5
  - center: [121.61, 38.08]
    height: 3.35
    sigma: [45.27, 31.51]
    correlation: 0.06
  - center: [160.51, 155.42]
    height: 2.31
    sigma: [38.76, 42.43]
    correlation: 0.06
keepouts:
- - [158.1, 136.05]
  - [171.14, 107.1]
  - [181.62, 126.64]
- - [151.07, 35.13]
  - [129.99, 27.54]
  - [151.94, 7.3]
- - [121.29, 111.75]
  - [142.83, 106.49]
  - [135.64, 132.18]
- - [109.05, 138.26]
  - [93.48, 161.04]
  - [87.01, 137.1]
objective: {makespan_weight: 0.0}
