name: mission-slack50-loose-s20
size: [200.0, 200.0]
units: {distance: mi, time: h}
vehicles:
- id: uav1
  start: [34.94, 103.89]
  heading: 147.3
  speed: 114.0
  turn_radius: 1.23
- id: uav2
  start: [183.64, 133.38]
  heading: 161.5
  speed: 103.6
  turn_radius: 1.05
- id: uav3
  start: [65.92, 26.61]
  heading: 18.9
  speed: 132.0
  turn_radius: 1.14
waypoints:
- id: w1
  center: [151.63, 45.39]
  radius: 2.98
  window: [0.0, 6.423]
  heading: [309.2, 12.7]
  forbidden_vehicles: []
- id: w2
  center: [80.02, 101.02]
  radius: 0.71
  window: [3.034, 7.147]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w3
  center: [36.39, 81.65]
  radius: 0.79
  window: [0.0, 3.553]
  heading: [17.5, 101.0]
  forbidden_vehicles: []
- id: w4
  center: [82.11, 110.91]
  radius: 2.91
  window: [0.378, 1.23]
  heading: [45.5, 163.8]
  forbidden_vehicles: [uav1, uav2]
- id: w5
  center: [112.55, 43.01]
  radius: 1.83
  window: [0.0, 5.375]
  heading: [138.4, 261.2]
  forbidden_vehicles: []
- id: w6
  center: [164.31, 80.06]
  radius: 2.89
  window: [0.0, 6.327]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w7
  center: [159.27, 20.88]
  radius: 0.85
  window: [0.0, 5.925]
  heading: [330.3, 6.6]
  forbidden_vehicles: []
- id: w8
  center: [24.8, 96.07]
  radius: 1.52
  window: [4.955, 9.129]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w9
  center: [99.21, 54.57]
  radius: 0.52
  window: [3.685, 11.295]
  heading: [333.0, 80.8]
  forbidden_vehicles: []
- id: w10
  center: [25.83, 94.57]
  radius: 2.77
  window: [8.688, 13.847]
  heading: [30.8, 103.6]
  forbidden_vehicles: []
- id: w11
  center: [158.08, 61.53]
  radius: 1.89
  window: [0.0, 6.807]
  heading: [116.0, 284.6]
  forbidden_vehicles: []
- id: w12
  center: [51.0, 56.6]
  radius: 1.38
  window: [0.0, 5.666]
  heading: [302.2, 112.1]
  forbidden_vehicles: []
- id: w13
  center: [115.13, 76.06]
  radius: 2.34
  window: [4.022, 10.317]
  heading: [150.7, 310.3]
  forbidden_vehicles: []
- id: w14
  center: [134.23, 77.08]
  radius: 2.59
  window: [8.17, 8.789]
  heading: [358.4, 86.9]
  forbidden_vehicles: []
- id: w15
  center: [53.27, 23.54]
  radius: 1.13
  window: [5.717, 10.68]
  heading: [328.6, 65.5]
  forbidden_vehicles: []
- id: w16
  center: [60.86, 154.83]
  radius: 1.11
  window: [2.728, 5.425]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w17
  center: [112.59, 53.61]
  radius: 1.13
  window: [4.108, 4.67]
  heading: [315.7, 50.2]
  forbidden_vehicles: []
- id: w18
  center: [46.73, 91.13]
  radius: 2.9
  window: [0.0, 6.913]
  heading: [223.3, 258.8]
  forbidden_vehicles: []
- id: w19
  center: [103.83, 39.99]
  radius: 1.14
  window: [1.81, 2.508]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w20
  center: [18.46, 154.38]
  radius: 0.61
  window: [4.926, 8.33]
  heading: [245.9, 281.9]
  forbidden_vehicles: []
- id: w21
  center: [37.58, 165.12]
  radius: 1.56
  window: [9.472, 12.857]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w22
  center: [159.2, 164.12]
  radius: 2.17
  window: [0.542, 0.803]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w23
  center: [20.25, 31.39]
  radius: 2.21
  window: [7.768, 14.487]
  heading: [0.0, 360.0]
  forbidden_vehicles: [uav1]
- id: w24
  center: [61.43, 106.2]
  radius: 0.79
  window: [0.0, 4.427]
  heading: [208.1, 242.6]
  forbidden_vehicles: []
- id: w25
  center: [52.65, 34.7]
  radius: 0.52
  window: [0.0, 6.279]
  heading: [22.0, 169.6]
  forbidden_vehicles: []
- id: w26
  center: [92.57, 146.77]
  radius: 2.91
  window: [0.0, 5.698]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w27
  center: [55.79, 67.02]
  radius: 2.13
  window: [0.0, 4.084]
  heading: [244.2, 325.8]
  forbidden_vehicles: []
- id: w28
  center: [83.06, 137.74]
  radius: 1.11
  window: [0.0, 4.96]
  heading: [228.4, 259.9]
  forbidden_vehicles: [uav1, uav2]
- id: w29
  center: [52.62, 113.78]
  radius: 1.05
  window: [0.81, 5.609]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w30
  center: [63.64, 41.48]
  radius: 0.84
  window: [1.593, 2.392]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w31
  center: [75.76, 141.55]
  radius: 2.52
  window: [0.0, 5.707]
  heading: [11.1, 69.2]
  forbidden_vehicles: []
- id: w32
  center: [26.64, 64.11]
  radius: 0.62
  window: [0.0, 6.83]
  heading: [224.4, 343.5]
  forbidden_vehicles: [uav2]
- id: w33
  center: [133.38, 36.2]
  radius: 0.92
  window: [3.403, 4.058]
  heading: [139.7, 305.3]
  forbidden_vehicles: []
- id: w34
  center: [74.54, 70.4]
  radius: 1.95
  window: [0.0, 6.008]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w35
  center: [77.31, 136.57]
  radius: 2.9
  window: [0.278, 9.845]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w36
  center: [57.09, 140.02]
  radius: 1.05
  window: [3.032, 7.642]
  heading: [150.4, 225.1]
  forbidden_vehicles: [uav1, uav3]
- id: w37
  center: [37.79, 79.31]
  radius: 0.77
  window: [0.0, 3.106]
  heading: [177.2, 253.0]
  forbidden_vehicles: [uav1, uav2]
- id: w38
  center: [128.27, 27.74]
  radius: 0.59
  window: [0.53, 7.291]
  heading: [302.9, 41.4]
  forbidden_vehicles: []
- id: w39
  center: [68.79, 111.02]
  radius: 2.22
  window: [0.0, 6.272]
  heading: [147.1, 319.6]
  forbidden_vehicles: []
- id: w40
  center: [53.11, 46.79]
  radius: 1.78
  window: [7.002, 11.584]
  heading: [120.5, 279.8]
  forbidden_vehicles: [uav1, uav3]
- id: w41
  center: [29.11, 58.31]
  radius: 2.73
  window: [4.543, 9.521]
  heading: [260.3, 306.9]
  forbidden_vehicles: []
relative:
- {from: w5, to: w20, min: 1.537, max: 7.98}
- {from: w26, to: w34, min: null, max: 1.905}
- {from: w23, to: w28, min: -9.195265356256463, max: -9.195265356256463}
- {from: w41, to: w9, min: 0.746, max: null}
- {from: w14, to: w7, min: -5.611944060190875, max: -5.611944060190875}
- {from: w35, to: w3, min: -6.958, max: null}
cost:
  base: 1.0
  gaussians:
  - center: [13.67, 151.56]
    height: 3.8
    sigma: [32.49, 55.14]
    correlation: 0.23
  - center: [56.91, 148.11]
    height: 1.67
    sigma: [47.1, 45.74]
    correlation: 0.32
  - center: [19.84, 55.16]
    height: 2.18
    sigma: [41.43, 44.22]
    correlation: 0.59
  - center: [39.65, 69.61]
    height: 2.36
    sigma: [36.72, 36.87]
    correlation: 0.43
  - center: [37.61, 39.37]
    height: 3.81
    sigma: [37.92, 37.21]
    correlation: 0.36
  - center: [194.83, 11.04]
    height: 2.84
    sigma: [31.07, 40.94]
    correlation: -0.18
  - center: [29.45, 182.29]
    height: 4.94
    sigma: [48.3, 55.92]
    correlation: -0.27
  - center: [192.22, 130.49]
    height: 4.59
    sigma: [30.47, 45.91]
    correlation: -0.04
  - center: [165.84, 172.12]
    height: 3.51
    sigma: [40.71, 36.08]
    correlation: 0.06
  - center: [61.36, 89.17]
    height: 2.87
    sigma: [50.1, 31.2]
    correlation: -0.44
keepouts:
- - [148.1, 156.38]
  - [146.32, 144.17]
  - [155.95, 147.94]
- - [123.12, 89.09]
  - [118.78, 102.9]
  - [109.86, 88.83]
- - [130.78, 135.8]
  - [141.61, 146.38]
  - [127.53, 149.74]
- - [128.26, 129.7]
  - [119.91, 137.02]
  - [116.47, 127.07]
objective: {makespan_weight: 0.0}
