name: application-s0
size: [200.0, 200.0]
units: {distance: mi, time: h}
vehicles:
- id: uav1
  start: [121.08, 152.45]
  heading: 266.0
  speed: 107.3
  turn_radius: 1.35
- id: uav2
  start: [71.74, 18.23]
  heading: 326.1
  speed: 130.8
  turn_radius: 1.06
- id: uav3
  start: [15.44, 132.71]
  heading: 69.5
  speed: 101.6
  turn_radius: 1.44
waypoints:
- id: w1
  center: [108.57, 89.73]
  radius: 2.29
  window: [3.7158, 8.0896]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w2
  center: [39.25, 98.71]
  radius: 2.87
  window: [0.0, 6.5553]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w3
  center: [117.76, 161.51]
  radius: 0.64
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: [uav3]
- id: w4
  center: [124.04, 91.15]
  radius: 1.6
  window: [1.2461, null]
  heading: [142.7, 280.4]
  forbidden_vehicles: []
- id: w5
  center: [113.3, 30.21]
  radius: 2.91
  window: [0.0, null]
  heading: [171.0, 271.7]
  forbidden_vehicles: []
- id: w6
  center: [76.31, 105.22]
  radius: 1.55
  window: [2.4242, null]
  heading: [101.3, 250.2]
  forbidden_vehicles: []
- id: w7
  center: [82.47, 140.82]
  radius: 2.64
  window: [0.2139, 5.8047]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w8
  center: [120.54, 60.52]
  radius: 2.37
  window: [0.4467, 3.0695]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w9
  center: [32.48, 81.25]
  radius: 0.64
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w10
  center: [146.21, 127.27]
  radius: 1.35
  window: [0.245, 3.4874]
  heading: [0.0, 360.0]
  forbidden_vehicles: [uav1, uav2]
- id: w11
  center: [91.5, 162.18]
  radius: 0.8
  window: [0.0, 1.8368]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w12
  center: [92.82, 110.0]
  radius: 1.89
  window: [0.9317, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w13
  center: [46.33, 128.05]
  radius: 2.94
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w14
  center: [134.15, 95.48]
  radius: 1.72
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w15
  center: [88.36, 73.66]
  radius: 1.16
  window: [1.5448, 6.9365]
  heading: [301.0, 71.6]
  forbidden_vehicles: []
- id: w16
  center: [123.47, 78.05]
  radius: 0.78
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: [uav3]
- id: w17
  center: [140.21, 77.22]
  radius: 2.99
  window: [0.6956, 6.7418]
  heading: [263.8, 101.0]
  forbidden_vehicles: []
- id: w18
  center: [113.93, 97.53]
  radius: 0.89
  window: [0.0, null]
  heading: [59.2, 173.9]
  forbidden_vehicles: []
- id: w19
  center: [51.33, 127.55]
  radius: 1.96
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w20
  center: [50.64, 74.89]
  radius: 2.98
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w21
  center: [110.39, 74.73]
  radius: 0.76
  window: [0.0, null]
  heading: [317.0, 149.2]
  forbidden_vehicles: []
- id: w22
  center: [120.92, 59.1]
  radius: 1.3
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: [uav2]
- id: w23
  center: [108.9, 107.35]
  radius: 0.62
  window: [0.0, 3.6712]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w24
  center: [159.48, 111.68]
  radius: 2.32
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w25
  center: [82.51, 131.83]
  radius: 1.46
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w26
  center: [141.41, 148.93]
  radius: 0.55
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w27
  center: [75.78, 59.96]
  radius: 0.79
  window: [4.727, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w28
  center: [73.37, 94.15]
  radius: 1.1
  window: [1.1863, 5.4403]
  heading: [58.3, 245.4]
  forbidden_vehicles: []
- id: w29
  center: [144.0, 70.48]
  radius: 2.96
  window: [0.0, null]
  heading: [259.3, 91.9]
  forbidden_vehicles: []
- id: w30
  center: [24.83, 118.47]
  radius: 1.78
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w31
  center: [49.87, 44.15]
  radius: 0.73
  window: [2.6782, 7.3497]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w32
  center: [159.28, 89.36]
  radius: 1.11
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w33
  center: [175.62, 146.28]
  radius: 2.74
  window: [1.367, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: [uav2, uav3]
- id: w34
  center: [118.69, 76.6]
  radius: 1.36
  window: [0.0, 4.707]
  heading: [157.2, 345.1]
  forbidden_vehicles: [uav2]
- id: w35
  center: [66.73, 70.05]
  radius: 1.78
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w36
  center: [78.02, 122.68]
  radius: 2.93
  window: [3.2467, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w37
  center: [151.11, 103.07]
  radius: 1.12
  window: [2.919, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w38
  center: [84.42, 130.01]
  radius: 0.52
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w39
  center: [63.52, 117.59]
  radius: 1.53
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w40
  center: [61.41, 74.0]
  radius: 1.51
  window: [2.2234, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w41
  center: [101.33, 80.49]
  radius: 1.96
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
relative:
- {from: w35, to: w20, min: 1.7552, max: null}
- {from: w39, to: w10, min: -4.0044, max: -0.6148}
- {from: w20, to: w32, min: -5.3491, max: null}
cost:
  base: 1.0
  gaussians:
  - center: [157.3, 9.68]
    height: 12.29
    sigma: [16.02, 16.41]
    correlation: -0.59
  - center: [160.14, 182.41]
    height: 4.58
    sigma: [27.35, 29.33]
    correlation: 0.25
  - center: [82.1, 158.8]
    height: 6.18
    sigma: [19.13, 6.66]
    correlation: -0.23
  - center: [190.01, 196.86]
    height: 4.73
    sigma: [20.28, 13.85]
    correlation: -0.59
  - center: [136.35, 153.4]
    height: 18.82
    sigma: [29.89, 12.63]
    correlation: 0.15
  - center: [147.1, 70.05]
    height: 13.25
    sigma: [11.98, 19.55]
    correlation: 0.06
  - center: [124.08, 156.54]
    height: 10.74
    sigma: [24.68, 12.2]
    correlation: 0.08
  - center: [183.56, 199.12]
    height: 19.36
    sigma: [21.31, 14.1]
    correlation: 0.53
  - center: [59.24, 107.89]
    height: 6.08
    sigma: [20.5, 12.67]
    correlation: 0.29
  - center: [10.74, 4.4]
    height: 15.43
    sigma: [13.24, 16.75]
    correlation: 0.35
  - center: [68.7, 142.64]
    height: 11.76
    sigma: [12.3, 18.68]
    correlation: 0.45
  - center: [17.39, 108.05]
    height: 4.17
    sigma: [22.47, 26.12]
    correlation: -0.44
keepouts:
- - [173.65, 177.01]
  - [150.3, 185.25]
  - [158.05, 161.34]
- - [19.26, 167.24]
  - [29.72, 151.28]
  - [38.43, 170.5]
- - [160.75, 47.17]
  - [165.92, 59.69]
  - [148.33, 53.94]
- - [40.0, 178.76]
  - [25.36, 167.55]
  - [39.89, 160.28]
objective: {makespan_weight: 0.0}
