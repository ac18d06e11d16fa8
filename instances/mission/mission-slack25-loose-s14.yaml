name: mission-slack25-loose-s14
size: [200.0, 200.0]
units: {distance: mi, time: h}
vehicles:
- id: uav1
  start: [134.87, 161.94]
  heading: 230.9
  speed: 141.5
  turn_radius: 1.18
- id: uav2
  start: [137.21, 94.35]
  heading: 206.1
  speed: 127.4
  turn_radius: 1.38
- id: uav3
  start: [125.26, 140.6]
  heading: 143.6
  speed: 137.3
  turn_radius: 1.03
waypoints:
- id: w1
  center: [127.22, 151.84]
  radius: 0.84
  window: [0.3186, 0.4831]
  heading: [104.2, 211.0]
  forbidden_vehicles: []
- id: w2
  center: [27.98, 173.51]
  radius: 0.82
  window: [0.3069, 2.245]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w3
  center: [138.12, 119.69]
  radius: 2.47
  window: [1.1395, 2.8621]
  heading: [85.5, 165.5]
  forbidden_vehicles: []
- id: w4
  center: [143.84, 98.92]
  radius: 1.92
  window: [4.5156, 6.2469]
  heading: [270.4, 43.3]
  forbidden_vehicles: []
- id: w5
  center: [152.17, 96.92]
  radius: 2.59
  window: [1.4805, 3.3381]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w6
  center: [140.63, 124.14]
  radius: 0.91
  window: [4.9114, 6.976]
  heading: [343.5, 113.5]
  forbidden_vehicles: []
- id: w7
  center: [72.34, 91.29]
  radius: 0.91
  window: [0.7629, 2.8289]
  heading: [349.5, 20.0]
  forbidden_vehicles: []
- id: w8
  center: [63.67, 170.92]
  radius: 1.03
  window: [3.5721, 3.6458]
  heading: [339.0, 68.1]
  forbidden_vehicles: []
- id: w9
  center: [107.26, 173.22]
  radius: 2.58
  window: [2.6275, 4.7169]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w10
  center: [91.51, 155.7]
  radius: 0.9
  window: [1.6459, 3.3914]
  heading: [109.9, 253.5]
  forbidden_vehicles: [uav2]
- id: w11
  center: [51.55, 181.61]
  radius: 2.68
  window: [3.2332, 3.4229]
  heading: [98.7, 248.5]
  forbidden_vehicles: []
- id: w12
  center: [116.46, 85.51]
  radius: 1.15
  window: [0.7256, 2.7099]
  heading: [0.0, 360.0]
  forbidden_vehicles: [uav1, uav3]
- id: w13
  center: [165.96, 141.52]
  radius: 2.36
  window: [0.0, 1.3988]
  heading: [288.8, 66.9]
  forbidden_vehicles: []
- id: w14
  center: [119.81, 127.0]
  radius: 2.35
  window: [0.0, 1.6384]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w15
  center: [149.85, 115.02]
  radius: 1.46
  window: [0.4519, 0.6387]
  heading: [0.0, 360.0]
  forbidden_vehicles: [uav1, uav2]
- id: w16
  center: [143.22, 100.84]
  radius: 2.74
  window: [0.4958, 2.974]
  heading: [217.0, 256.0]
  forbidden_vehicles: []
- id: w17
  center: [155.95, 114.99]
  radius: 1.43
  window: [3.0356, 4.8003]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w18
  center: [126.62, 154.81]
  radius: 2.01
  window: [2.1731, 4.0846]
  heading: [136.2, 277.8]
  forbidden_vehicles: []
- id: w19
  center: [115.45, 75.6]
  radius: 1.95
  window: [5.7615, 6.5423]
  heading: [24.5, 71.1]
  forbidden_vehicles: []
- id: w20
  center: [117.61, 132.15]
  radius: 0.95
  window: [1.2267, 3.9392]
  heading: [341.5, 97.8]
  forbidden_vehicles: []
- id: w21
  center: [112.99, 130.45]
  radius: 1.3
  window: [2.1754, 2.4422]
  heading: [136.6, 170.6]
  forbidden_vehicles: [uav2]
- id: w22
  center: [45.06, 97.6]
  radius: 2.67
  window: [1.0724, 2.4896]
  heading: [223.2, 291.8]
  forbidden_vehicles: []
- id: w23
  center: [162.82, 114.56]
  radius: 2.37
  window: [5.2944, 5.4953]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w24
  center: [104.62, 95.91]
  radius: 0.81
  window: [4.5511, 4.7252]
  heading: [74.7, 235.6]
  forbidden_vehicles: []
- id: w25
  center: [134.14, 151.67]
  radius: 1.36
  window: [2.7618, 5.5124]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w26
  center: [34.31, 170.71]
  radius: 1.84
  window: [2.0797, 4.6078]
  heading: [104.4, 235.9]
  forbidden_vehicles: []
- id: w27
  center: [119.52, 127.03]
  radius: 2.21
  window: [2.3801, 4.9807]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w28
  center: [156.74, 97.94]
  radius: 2.73
  window: [0.0, 2.3984]
  heading: [96.6, 235.5]
  forbidden_vehicles: []
- id: w29
  center: [154.09, 78.63]
  radius: 0.83
  window: [1.7634, 4.0712]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w30
  center: [137.01, 131.39]
  radius: 0.58
  window: [0.9059, 2.8456]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w31
  center: [167.28, 127.74]
  radius: 1.59
  window: [0.7453, 2.5373]
  heading: [0.0, 360.0]
  forbidden_vehicles: [uav1, uav3]
- id: w32
  center: [128.38, 99.85]
  radius: 2.65
  window: [2.6107, 4.4804]
  heading: [0.3, 175.2]
  forbidden_vehicles: []
- id: w33
  center: [59.16, 174.57]
  radius: 1.58
  window: [0.0, 1.5745]
  heading: [96.6, 254.6]
  forbidden_vehicles: [uav2, uav3]
- id: w34
  center: [137.64, 126.21]
  radius: 0.82
  window: [3.138, 5.1428]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w35
  center: [31.46, 156.31]
  radius: 1.3
  window: [0.6602, 2.0709]
  heading: [0.0, 360.0]
  forbidden_vehicles: [uav3]
- id: w36
  center: [121.03, 94.14]
  radius: 2.17
  window: [1.126, 3.0294]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w37
  center: [113.16, 155.12]
  radius: 1.22
  window: [1.0937, 2.4548]
  heading: [196.9, 3.3]
  forbidden_vehicles: []
- id: w38
  center: [146.15, 110.5]
  radius: 1.32
  window: [4.2054, 6.5004]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w39
  center: [160.59, 100.99]
  radius: 1.33
  window: [4.7524, 5.8464]
  heading: [56.8, 96.0]
  forbidden_vehicles: []
- id: w40
  center: [127.46, 131.51]
  radius: 2.6
  window: [0.5254, 2.3309]
  heading: [351.8, 150.6]
  forbidden_vehicles: [uav1]
- id: w41
  center: [79.02, 163.12]
  radius: 2.15
  window: [2.1026, 3.427]
  heading: [92.8, 187.9]
  forbidden_vehicles: [uav1, uav3]
relative:
- {from: w20, to: w6, min: 3.870880558763297, max: 3.870880558763297}
- {from: w5, to: w14, min: -2.4875366012764264, max: -2.4875366012764264}
- {from: w25, to: w8, min: -2.0682, max: -0.3451}
- {from: w35, to: w18, min: 0.681, max: 2.5908}
- {from: w30, to: w3, min: -0.1911, max: null}
- {from: w20, to: w24, min: 1.0943, max: null}
cost:
  base: 1.0
  gaussians:
  - center: [22.26, 107.03]
    height: 2.15
    sigma: [36.3, 49.79]
    correlation: -0.47
  - center: [20.99, 130.69]
    height: 1.26
    sigma: [59.89, 40.12]
    correlation: -0.1
  - center: [22.83, 151.58]
    height: 4.08
    sigma: [43.67, 55.25]
    correlation: 0.58
  - center: [75.06, 128.35]
    height: 1.03
    sigma: [58.65, 55.82]
    correlation: -0.28
  - center: [80.65, 32.52]
    height: 4.05
    sigma: [43.47, 39.31]
    correlation: 0.36
  - center: [56.03, 69.5]
    height: 3.25
    sigma: [59.0, 32.97]
    correlation: -0.16
  - center: [162.26, 16.46]
    height: 1.68
    sigma: [58.7, 30.43]
    correlation: -0.4
  - center: [141.97, 117.35]
    height: 4.6
    sigma: [45.23, 54.33]
    correlation: -0.05
  - center: [82.31, 53.17]
    height: 2.99
    sigma: [37.49, 56.14]
    correlation: 0.41
  - center: [51.44, 2.17]
    height: 3.4
    sigma: [51.85, 35.7]
    correlation: 0.29
keepouts:
- - [112.84, 52.44]
  - [93.24, 66.87]
  - [91.64, 46.73]
- - [39.53, 54.98]
  - [6.85, 41.89]
  - [36.16, 30.68]
- - [79.19, 135.37]
  - [80.04, 145.21]
  - [66.64, 139.06]
- - [65.13, 109.48]
  - [74.94, 125.55]
  - [60.52, 133.93]
objective: {makespan_weight: 0.0}
