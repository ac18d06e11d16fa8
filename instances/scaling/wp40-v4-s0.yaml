name: wp40-v4-s0
size: [200.0, 200.0]
units: {distance: mi, time: h}
vehicles:
- id: uav1
  start: [45.89, 38.64]
  heading: 176.9
  speed: 138.9
  turn_radius: 1.37
- id: uav2
  start: [134.55, 81.64]
  heading: 346.5
  speed: 142.7
  turn_radius: 1.34
- id: uav3
  start: [116.11, 166.43]
  heading: 259.3
  speed: 107.0
  turn_radius: 1.39
- id: uav4
  start: [111.75, 43.57]
  heading: 340.3
  speed: 118.3
  turn_radius: 1.42
waypoints:
- id: w1
  center: [156.29, 95.81]
  radius: 2.52
  window: [0.6231, 2.1356]
  heading: [350.7, 118.1]
  forbidden_vehicles: []
- id: w2
  center: [156.51, 125.15]
  radius: 2.85
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: [uav3, uav4]
- id: w3
  center: [163.93, 116.75]
  radius: 2.75
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w4
  center: [106.26, 85.85]
  radius: 2.95
  window: [2.8024, null]
  heading: [12.0, 68.8]
  forbidden_vehicles: []
- id: w5
  center: [166.59, 75.29]
  radius: 0.94
  window: [2.8915, 3.029]
  heading: [237.4, 291.3]
  forbidden_vehicles: []
- id: w6
  center: [92.36, 90.69]
  radius: 2.02
  window: [2.0718, 2.2406]
  heading: [123.7, 232.7]
  forbidden_vehicles: []
- id: w7
  center: [155.08, 43.2]
  radius: 1.33
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w8
  center: [89.58, 37.19]
  radius: 2.14
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w9
  center: [179.7, 141.24]
  radius: 1.31
  window: [0.7482, 2.774]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w10
  center: [89.79, 84.38]
  radius: 1.96
  window: [0.0, null]
  heading: [137.7, 298.5]
  forbidden_vehicles: []
- id: w11
  center: [141.11, 65.53]
  radius: 2.66
  window: [1.8425, 2.8946]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w12
  center: [141.88, 53.43]
  radius: 2.09
  window: [3.0437, null]
  heading: [32.1, 113.5]
  forbidden_vehicles: []
- id: w13
  center: [54.82, 21.48]
  radius: 2.21
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w14
  center: [174.56, 172.51]
  radius: 1.66
  window: [2.8528, 2.933]
  heading: [16.2, 143.4]
  forbidden_vehicles: []
- id: w15
  center: [103.24, 125.82]
  radius: 1.49
  window: [0.0, 0.7817]
  heading: [179.4, 323.4]
  forbidden_vehicles: []
- id: w16
  center: [151.48, 59.16]
  radius: 1.56
  window: [1.5494, 2.677]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w17
  center: [150.83, 89.47]
  radius: 1.03
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w18
  center: [159.4, 71.25]
  radius: 2.6
  window: [3.6303, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w19
  center: [112.4, 52.9]
  radius: 1.81
  window: [2.4952, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w20
  center: [111.26, 26.28]
  radius: 1.98
  window: [0.2823, null]
  heading: [41.2, 97.2]
  forbidden_vehicles: []
- id: w21
  center: [34.5, 32.83]
  radius: 1.87
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: [uav4]
- id: w22
  center: [93.32, 81.05]
  radius: 1.07
  window: [0.0, 2.5663]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w23
  center: [157.4, 118.6]
  radius: 1.03
  window: [4.0462, 4.2078]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w24
  center: [143.46, 122.99]
  radius: 2.02
  window: [3.0481, 5.0232]
  heading: [0.0, 360.0]
  forbidden_vehicles: [uav3, uav4]
- id: w25
  center: [45.03, 58.13]
  radius: 0.71
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w26
  center: [144.14, 121.59]
  radius: 1.65
  window: [1.1129, 2.3086]
  heading: [155.1, 236.7]
  forbidden_vehicles: []
- id: w27
  center: [155.7, 40.58]
  radius: 1.92
  window: [3.2748, 3.4205]
  heading: [236.2, 298.7]
  forbidden_vehicles: []
- id: w28
  center: [111.15, 45.46]
  radius: 0.63
  window: [0.0, null]
  heading: [310.7, 97.4]
  forbidden_vehicles: [uav4]
- id: w29
  center: [56.3, 97.97]
  radius: 1.47
  window: [0.6302, 0.787]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w30
  center: [126.4, 37.65]
  radius: 0.69
  window: [0.6943, 3.2563]
  heading: [295.6, 91.0]
  forbidden_vehicles: []
- id: w31
  center: [188.59, 32.66]
  radius: 2.15
  window: [1.2398, 2.4693]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w32
  center: [62.39, 61.02]
  radius: 1.32
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w33
  center: [78.21, 41.29]
  radius: 2.11
  window: [0.0, null]
  heading: [224.8, 35.1]
  forbidden_vehicles: []
- id: w34
  center: [187.37, 51.96]
  radius: 2.48
  window: [1.0921, 2.9764]
  heading: [79.5, 179.6]
  forbidden_vehicles: []
- id: w35
  center: [154.59, 151.92]
  radius: 2.44
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w36
  center: [136.11, 65.79]
  radius: 1.63
  window: [0.3944, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: [uav4]
- id: w37
  center: [174.23, 185.0]
  radius: 2.51
  window: [3.6561, 5.7037]
  heading: [84.3, 155.9]
  forbidden_vehicles: []
- id: w38
  center: [163.65, 147.79]
  radius: 1.75
  window: [4.4151, 6.0153]
  heading: [207.5, 23.9]
  forbidden_vehicles: []
- id: w39
  center: [83.35, 20.39]
  radius: 1.74
  window: [1.3481, 1.4854]
  heading: [255.8, 24.0]
  forbidden_vehicles: [uav4]
- id: w40
  center: [93.37, 66.72]
  radius: 2.4
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: [uav2]
relative:
- {from: w34, to: w27, min: null, max: 1.9254}
- {from: w7, to: w12, min: 0.5397, max: 2.5228}
- {from: w10, to: w11, min: 1.7246162355776025, max: 1.7246162355776025}
- {from: w14, to: w23, min: null, max: 1.9058}
cost:
  base: 1.0
  gaussians:
  - center: [108.12, 37.99]
    height: 2.84
    sigma: [22.01, 25.51]
    correlation: -0.28
  - center: [14.95, 196.08]
    height: 16.79
    sigma: [11.4, 26.58]
    correlation: 0.43
  - center: [146.38, 75.08]
    height: 11.08
    sigma: [25.38, 26.44]
    correlation: 0.32
  - center: [133.87, 88.49]
    height: 3.68
    sigma: [7.11, 8.52]
    correlation: 0.31
  - center: [162.03, 187.42]
    height: 17.05
    sigma: [12.9, 19.44]
    correlation: -0.23
  - center: [74.27, 165.67]
    height: 3.62
    sigma: [28.63, 22.66]
    correlation: 0.06
keepouts:
- - [94.69, 128.5]
  - [78.66, 127.96]
  - [85.45, 113.38]
- - [62.91, 158.84]
  - [62.7, 177.06]
  - [34.82, 165.56]
objective: {makespan_weight: 0.0}
