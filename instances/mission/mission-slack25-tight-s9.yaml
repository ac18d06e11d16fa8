name: mission-slack25-tight-s9
size: [200.0, 200.0]
units: {distance: mi, time: h}
vehicles:
- id: uav1
  start: [117.74, 147.74]
  heading: 257.8
  speed: 143.5
  turn_radius: 1.14
- id: uav2
  start: [171.94, 18.57]
  heading: 157.4
  speed: 145.8
  turn_radius: 1.43
- id: uav3
  start: [14.97, 156.87]
  heading: 354.0
  speed: 124.2
  turn_radius: 1.03
waypoints:
- id: w1
  center: [63.9, 116.42]
  radius: 1.64
  window: [5.2519, 8.5686]
  heading: [216.2, 289.9]
  forbidden_vehicles: []
- id: w2
  center: [135.06, 103.02]
  radius: 2.66
  window: [1.925, 4.3668]
  heading: [48.1, 215.3]
  forbidden_vehicles: []
- id: w3
  center: [108.41, 125.39]
  radius: 1.21
  window: [2.7589, 2.9455]
  heading: [356.9, 93.3]
  forbidden_vehicles: []
- id: w4
  center: [31.74, 137.01]
  radius: 2.05
  window: [1.2053, 1.3677]
  heading: [303.0, 354.0]
  forbidden_vehicles: []
- id: w5
  center: [52.09, 91.76]
  radius: 1.11
  window: [1.6162, 3.818]
  heading: [0.0, 360.0]
  forbidden_vehicles: [uav1]
- id: w6
  center: [58.1, 159.26]
  radius: 2.88
  window: [0.0, 2.0264]
  heading: [305.9, 21.7]
  forbidden_vehicles: []
- id: w7
  center: [84.65, 146.06]
  radius: 1.84
  window: [4.5254, 5.8829]
  heading: [182.2, 316.0]
  forbidden_vehicles: []
- id: w8
  center: [120.06, 160.91]
  radius: 1.05
  window: [0.1818, 3.0417]
  heading: [0.0, 360.0]
  forbidden_vehicles: [uav2]
- id: w9
  center: [91.0, 137.12]
  radius: 1.1
  window: [4.0599, 6.1394]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w10
  center: [55.1, 105.01]
  radius: 2.92
  window: [5.9572, 8.8236]
  heading: [37.1, 185.3]
  forbidden_vehicles: []
- id: w11
  center: [80.95, 169.31]
  radius: 2.7
  window: [2.9347, 5.4454]
  heading: [299.7, 17.5]
  forbidden_vehicles: []
- id: w12
  center: [51.95, 145.88]
  radius: 1.01
  window: [0.762, 2.3365]
  heading: [0.0, 360.0]
  forbidden_vehicles: [uav1, uav3]
- id: w13
  center: [92.71, 119.57]
  radius: 2.61
  window: [0.3102, 3.1826]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w14
  center: [38.47, 106.74]
  radius: 1.17
  window: [0.8077, 2.7877]
  heading: [231.8, 264.0]
  forbidden_vehicles: []
- id: w15
  center: [81.13, 120.27]
  radius: 1.79
  window: [1.1095, 4.3117]
  heading: [282.6, 63.0]
  forbidden_vehicles: []
- id: w16
  center: [53.74, 140.15]
  radius: 1.73
  window: [2.6962, 4.8707]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w17
  center: [78.24, 114.17]
  radius: 0.87
  window: [0.0743, 1.9949]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w18
  center: [54.17, 130.77]
  radius: 0.57
  window: [0.0, 1.2517]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w19
  center: [82.79, 170.28]
  radius: 1.27
  window: [6.1316, 9.3804]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w20
  center: [110.16, 41.95]
  radius: 2.16
  window: [3.035, 4.4073]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w21
  center: [88.58, 77.71]
  radius: 2.57
  window: [0.6867, 0.9192]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w22
  center: [103.5, 121.13]
  radius: 1.46
  window: [0.865, 2.575]
  heading: [202.2, 264.6]
  forbidden_vehicles: []
- id: w23
  center: [137.63, 174.93]
  radius: 1.68
  window: [1.1359, 1.4015]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w24
  center: [81.59, 159.13]
  radius: 0.6
  window: [6.3233, 6.585]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w25
  center: [80.24, 65.84]
  radius: 2.09
  window: [1.6466, 4.0201]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w26
  center: [65.19, 161.56]
  radius: 1.5
  window: [5.4169, 7.3211]
  heading: [25.5, 106.8]
  forbidden_vehicles: []
- id: w27
  center: [45.04, 101.19]
  radius: 1.07
  window: [1.172, 3.8927]
  heading: [30.7, 98.0]
  forbidden_vehicles: [uav1]
- id: w28
  center: [81.69, 116.38]
  radius: 0.9
  window: [0.144, 1.56]
  heading: [0.0, 360.0]
  forbidden_vehicles: [uav2]
- id: w29
  center: [150.05, 102.05]
  radius: 1.51
  window: [0.4123, 2.7334]
  heading: [250.9, 51.7]
  forbidden_vehicles: []
- id: w30
  center: [129.62, 35.92]
  radius: 2.46
  window: [0.0, 1.4528]
  heading: [85.2, 229.2]
  forbidden_vehicles: []
- id: w31
  center: [102.42, 144.39]
  radius: 0.85
  window: [3.2188, 4.7171]
  heading: [219.8, 263.0]
  forbidden_vehicles: []
- id: w32
  center: [62.35, 69.08]
  radius: 2.17
  window: [2.6782, 2.9141]
  heading: [100.9, 169.4]
  forbidden_vehicles: []
- id: w33
  center: [41.88, 178.62]
  radius: 1.04
  window: [2.2297, 4.5615]
  heading: [290.4, 29.9]
  forbidden_vehicles: []
- id: w34
  center: [85.87, 73.24]
  radius: 1.37
  window: [2.4187, 5.5701]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w35
  center: [111.28, 85.84]
  radius: 1.25
  window: [1.6285, 4.6864]
  heading: [208.6, 295.9]
  forbidden_vehicles: []
- id: w36
  center: [77.82, 160.56]
  radius: 2.23
  window: [0.5245, 0.7648]
  heading: [296.9, 96.1]
  forbidden_vehicles: []
- id: w37
  center: [88.3, 91.03]
  radius: 1.61
  window: [1.4886, 4.3639]
  heading: [107.7, 209.0]
  forbidden_vehicles: [uav1]
- id: w38
  center: [33.68, 139.91]
  radius: 1.25
  window: [3.3471, 3.5675]
  heading: [54.0, 144.8]
  forbidden_vehicles: []
- id: w39
  center: [38.83, 116.89]
  radius: 1.26
  window: [5.484, 5.8226]
  heading: [153.9, 278.0]
  forbidden_vehicles: [uav2]
- id: w40
  center: [80.81, 89.55]
  radius: 1.16
  window: [3.1617, 5.0233]
  heading: [251.5, 61.9]
  forbidden_vehicles: []
- id: w41
  center: [104.99, 170.37]
  radius: 1.6
  window: [3.8743, 6.1122]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
relative:
- {from: w14, to: w10, min: 5.370008363654571, max: 5.370008363654571}
- {from: w39, to: w19, min: 1.0544, max: 3.3056}
- {from: w35, to: w3, min: -0.29701446904823703, max: -0.29701446904823703}
- {from: w24, to: w21, min: null, max: -3.9248}
- {from: w2, to: w8, min: -0.8785383245540936, max: -0.8785383245540936}
- {from: w26, to: w3, min: null, max: -1.5272}
cost:
  base: 1.0
  gaussians:
  - center: [40.26, 186.06]
    height: 16.57
    sigma: [8.3, 12.0]
    correlation: -0.43
  - center: [51.39, 99.19]
    height: 19.2
    sigma: [8.98, 8.27]
    correlation: 0.26
  - center: [190.97, 174.63]
    height: 38.12
    sigma: [9.13, 4.58]
    correlation: -0.38
  - center: [176.21, 25.08]
    height: 17.31
    sigma: [8.66, 5.46]
    correlation: 0.59
  - center: [1.11, 118.79]
    height: 39.22
    sigma: [4.19, 5.97]
    correlation: -0.41
  - center: [26.5, 188.92]
    height: 33.01
    sigma: [7.44, 9.87]
    correlation: -0.39
  - center: [192.05, 106.59]
    height: 21.19
    sigma: [9.16, 10.04]
    correlation: 0.15
  - center: [137.78, 173.45]
    height: 28.11
    sigma: [11.41, 8.51]
    correlation: 0.36
  - center: [112.15, 117.11]
    height: 19.65
    sigma: [10.57, 8.16]
    correlation: -0.01
  - center: [100.64, 177.41]
    height: 25.72
    sigma: [10.38, 7.81]
    correlation: -0.41
keepouts:
- - [139.9, 80.77]
  - [137.51, 56.22]
  - [160.99, 73.22]
- - [173.6, 125.37]
  - [164.59, 144.81]
  - [159.12, 126.19]
- - [41.95, 48.71]
  - [12.23, 42.28]
  - [29.46, 21.23]
- - [136.39, 66.8]
  - [149.12, 65.29]
  - [140.01, 80.58]
objective: {makespan_weight: 0.0}
