name: mission-slack25-tight-s11
size: [200.0, 200.0]
units: {distance: mi, time: h}
vehicles:
- id: uav1
  start: [117.46, 18.93]
  heading: 53.3
  speed: 106.4
  turn_radius: 1.25
- id: uav2
  start: [36.32, 177.11]
  heading: 223.9
  speed: 146.4
  turn_radius: 1.04
- id: uav3
  start: [128.01, 61.35]
  heading: 49.7
  speed: 118.4
  turn_radius: 1.26
waypoints:
- id: w1
  center: [75.69, 158.21]
  radius: 2.5
  window: [0.7719, 3.8439]
  heading: [240.2, 2.9]
  forbidden_vehicles: [uav2]
- id: w2
  center: [60.46, 147.25]
  radius: 1.88
  window: [0.5762, 2.636]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w3
  center: [39.75, 76.26]
  radius: 1.31
  window: [1.8652, 3.8839]
  heading: [153.6, 221.7]
  forbidden_vehicles: []
- id: w4
  center: [101.4, 139.55]
  radius: 2.67
  window: [3.0977, 3.4089]
  heading: [345.1, 121.6]
  forbidden_vehicles: []
- id: w5
  center: [45.75, 88.46]
  radius: 2.09
  window: [1.1896, 3.8312]
  heading: [218.1, 10.9]
  forbidden_vehicles: []
- id: w6
  center: [95.96, 101.26]
  radius: 2.91
  window: [0.7049, 2.0775]
  heading: [158.6, 191.5]
  forbidden_vehicles: []
- id: w7
  center: [107.41, 126.71]
  radius: 2.07
  window: [4.8154, 6.8083]
  heading: [124.7, 197.6]
  forbidden_vehicles: []
- id: w8
  center: [68.51, 52.38]
  radius: 1.31
  window: [3.3211, 5.2087]
  heading: [292.0, 330.7]
  forbidden_vehicles: []
- id: w9
  center: [92.21, 89.35]
  radius: 2.32
  window: [1.9024, 3.6749]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w10
  center: [42.97, 88.09]
  radius: 1.12
  window: [2.6507, 6.0032]
  heading: [113.7, 261.7]
  forbidden_vehicles: []
- id: w11
  center: [71.3, 112.48]
  radius: 2.95
  window: [5.8397, 8.3498]
  heading: [0.0, 360.0]
  forbidden_vehicles: [uav1, uav2]
- id: w12
  center: [41.24, 86.53]
  radius: 2.8
  window: [2.4536, 4.4916]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w13
  center: [47.33, 186.52]
  radius: 2.69
  window: [0.5306, 3.1037]
  heading: [0.0, 360.0]
  forbidden_vehicles: [uav2]
- id: w14
  center: [80.21, 115.19]
  radius: 1.88
  window: [4.1073, 5.5911]
  heading: [42.8, 143.2]
  forbidden_vehicles: []
- id: w15
  center: [101.85, 139.02]
  radius: 2.7
  window: [2.6117, 4.853]
  heading: [212.0, 21.1]
  forbidden_vehicles: []
- id: w16
  center: [105.06, 166.03]
  radius: 0.61
  window: [3.3495, 3.6632]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w17
  center: [89.47, 111.31]
  radius: 2.79
  window: [1.2209, 1.4662]
  heading: [64.9, 170.1]
  forbidden_vehicles: [uav1]
- id: w18
  center: [82.12, 80.46]
  radius: 1.99
  window: [0.91, 3.8289]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w19
  center: [19.05, 59.11]
  radius: 0.7
  window: [1.7127, 4.177]
  heading: [3.4, 117.8]
  forbidden_vehicles: [uav1]
- id: w20
  center: [97.04, 135.95]
  radius: 1.27
  window: [2.4488, 2.6666]
  heading: [0.0, 360.0]
  forbidden_vehicles: [uav2]
- id: w21
  center: [100.19, 129.95]
  radius: 0.98
  window: [2.1664, 2.2975]
  heading: [211.5, 338.7]
  forbidden_vehicles: [uav1]
- id: w22
  center: [100.88, 42.21]
  radius: 1.16
  window: [0.0, 1.1544]
  heading: [145.8, 186.0]
  forbidden_vehicles: []
- id: w23
  center: [100.1, 153.73]
  radius: 2.21
  window: [0.5843, 2.811]
  heading: [0.0, 360.0]
  forbidden_vehicles: [uav1]
- id: w24
  center: [97.21, 93.43]
  radius: 1.91
  window: [0.0394, 2.6334]
  heading: [0.0, 360.0]
  forbidden_vehicles: [uav1, uav3]
- id: w25
  center: [89.62, 161.14]
  radius: 1.4
  window: [2.6614, 5.4283]
  heading: [33.0, 125.7]
  forbidden_vehicles: []
- id: w26
  center: [41.9, 94.09]
  radius: 2.6
  window: [0.6078, 2.4738]
  heading: [161.6, 208.2]
  forbidden_vehicles: []
- id: w27
  center: [56.07, 107.25]
  radius: 1.37
  window: [3.2544, 4.6881]
  heading: [97.4, 254.6]
  forbidden_vehicles: []
- id: w28
  center: [76.71, 111.05]
  radius: 2.68
  window: [0.0, 1.7852]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w29
  center: [94.76, 70.02]
  radius: 2.33
  window: [0.0, 1.0932]
  heading: [54.8, 152.7]
  forbidden_vehicles: []
- id: w30
  center: [93.03, 91.1]
  radius: 2.6
  window: [5.2846, 5.4142]
  heading: [26.5, 109.2]
  forbidden_vehicles: []
- id: w31
  center: [80.19, 101.05]
  radius: 1.95
  window: [2.0133, 4.469]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w32
  center: [89.63, 103.29]
  radius: 1.59
  window: [3.7699, 5.9069]
  heading: [238.7, 41.4]
  forbidden_vehicles: []
- id: w33
  center: [126.44, 151.11]
  radius: 1.85
  window: [0.5341, 0.8012]
  heading: [314.4, 29.7]
  forbidden_vehicles: []
- id: w34
  center: [61.24, 98.32]
  radius: 1.84
  window: [4.094, 4.397]
  heading: [317.2, 37.2]
  forbidden_vehicles: []
- id: w35
  center: [85.32, 81.37]
  radius: 0.8
  window: [1.0411, 1.2353]
  heading: [348.5, 107.2]
  forbidden_vehicles: [uav1]
- id: w36
  center: [100.96, 66.29]
  radius: 0.7
  window: [5.5612, 5.7009]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w37
  center: [52.26, 80.17]
  radius: 2.35
  window: [2.9444, 4.383]
  heading: [193.6, 347.4]
  forbidden_vehicles: []
- id: w38
  center: [57.69, 152.8]
  radius: 1.92
  window: [5.766, 7.6261]
  heading: [227.3, 34.0]
  forbidden_vehicles: []
- id: w39
  center: [62.95, 157.97]
  radius: 1.08
  window: [4.9251, 7.2831]
  heading: [123.9, 250.3]
  forbidden_vehicles: []
- id: w40
  center: [87.9, 156.49]
  radius: 1.63
  window: [0.0, 1.1587]
  heading: [320.4, 80.1]
  forbidden_vehicles: []
- id: w41
  center: [51.5, 105.45]
  radius: 1.62
  window: [2.8825, 4.7653]
  heading: [9.7, 129.2]
  forbidden_vehicles: []
relative:
- {from: w25, to: w24, min: -4.0409, max: -2.2683}
- {from: w31, to: w25, min: 0.9505783540905313, max: 0.9505783540905313}
- {from: w17, to: w40, min: null, max: -0.7334}
- {from: w15, to: w22, min: -4.9965, max: null}
- {from: w31, to: w24, min: null, max: -0.6334}
- {from: w26, to: w1, min: null, max: 1.3413}
cost:
  base: 1.0
  gaussians:
  - center: [1.22, 172.81]
    height: 33.96
    sigma: [6.99, 8.3]
    correlation: 0.03
  - center: [195.93, 8.74]
    height: 18.93
    sigma: [7.26, 10.3]
    correlation: 0.28
  - center: [84.67, 2.34]
    height: 29.44
    sigma: [7.25, 4.93]
    correlation: 0.16
  - center: [88.98, 61.28]
    height: 18.07
    sigma: [8.17, 5.98]
    correlation: -0.13
  - center: [188.39, 95.55]
    height: 17.6
    sigma: [8.17, 11.34]
    correlation: 0.44
  - center: [135.45, 179.81]
    height: 32.7
    sigma: [9.44, 7.42]
    correlation: -0.42
  - center: [146.41, 126.85]
    height: 39.04
    sigma: [6.57, 11.01]
    correlation: -0.34
  - center: [189.25, 199.16]
    height: 11.42
    sigma: [6.6, 11.99]
    correlation: 0.56
  - center: [134.13, 26.9]
    height: 10.2
    sigma: [5.99, 11.56]
    correlation: 0.37
  - center: [85.7, 152.25]
    height: 37.07
    sigma: [6.4, 11.0]
    correlation: -0.28
keepouts:
- - [152.3, 114.67]
  - [154.93, 134.8]
  - [135.67, 128.49]
- - [47.87, 122.95]
  - [46.16, 135.01]
  - [34.4, 123.8]
- - [58.47, 17.88]
  - [54.89, 38.89]
  - [40.42, 29.84]
- - [140.78, 110.94]
  - [122.72, 87.44]
  - [145.58, 88.23]
objective: {makespan_weight: 0.0}
