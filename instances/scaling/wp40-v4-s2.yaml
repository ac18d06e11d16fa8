name: wp40-v4-s2
size: [200.0, 200.0]
units: {distance: mi, time: h}
vehicles:
- id: uav1
  start: [23.53, 94.51]
  heading: 332.3
  speed: 105.0
  turn_radius: 1.5
- id: uav2
  start: [51.98, 144.98]
  heading: 140.9
  speed: 108.6
  turn_radius: 1.19
- id: uav3
  start: [45.44, 147.49]
  heading: 69.7
  speed: 104.2
  turn_radius: 1.21
- id: uav4
  start: [41.34, 85.26]
  heading: 166.3
  speed: 107.4
  turn_radius: 1.27
waypoints:
- id: w1
  center: [90.52, 113.34]
  radius: 1.68
  window: [4.1269, 4.3299]
  heading: [221.5, 296.9]
  forbidden_vehicles: []
- id: w2
  center: [148.59, 70.2]
  radius: 2.99
  window: [2.2859, 2.3903]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w3
  center: [109.0, 135.34]
  radius: 2.85
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w4
  center: [88.42, 139.14]
  radius: 1.64
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w5
  center: [112.8, 179.01]
  radius: 1.76
  window: [0.375, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w6
  center: [112.91, 165.78]
  radius: 0.63
  window: [0.0, null]
  heading: [31.8, 177.9]
  forbidden_vehicles: []
- id: w7
  center: [102.92, 66.66]
  radius: 2.14
  window: [0.0, null]
  heading: [235.9, 281.1]
  forbidden_vehicles: []
- id: w8
  center: [145.67, 53.31]
  radius: 1.13
  window: [0.0, null]
  heading: [242.1, 37.8]
  forbidden_vehicles: []
- id: w9
  center: [96.79, 130.65]
  radius: 1.75
  window: [2.0247, null]
  heading: [90.7, 149.9]
  forbidden_vehicles: []
- id: w10
  center: [128.89, 81.88]
  radius: 0.78
  window: [0.0, null]
  heading: [157.7, 331.8]
  forbidden_vehicles: []
- id: w11
  center: [40.07, 87.29]
  radius: 2.55
  window: [4.5321, 4.6698]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w12
  center: [109.83, 98.09]
  radius: 2.54
  window: [1.2818, 1.4474]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w13
  center: [134.23, 77.33]
  radius: 1.78
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: [uav1]
- id: w14
  center: [23.71, 70.45]
  radius: 1.1
  window: [0.0, 1.4783]
  heading: [337.8, 69.2]
  forbidden_vehicles: []
- id: w15
  center: [39.33, 15.26]
  radius: 0.95
  window: [3.8755, 4.1054]
  heading: [49.2, 215.3]
  forbidden_vehicles: []
- id: w16
  center: [98.18, 98.47]
  radius: 1.94
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w17
  center: [88.04, 137.35]
  radius: 0.87
  window: [0.8925, null]
  heading: [269.1, 14.3]
  forbidden_vehicles: []
- id: w18
  center: [169.4, 16.4]
  radius: 1.8
  window: [3.107, 4.9825]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w19
  center: [124.02, 123.58]
  radius: 2.98
  window: [3.3614, 3.5754]
  heading: [0.0, 360.0]
  forbidden_vehicles: [uav1, uav3]
- id: w20
  center: [143.01, 63.33]
  radius: 2.73
  window: [6.0079, 7.7467]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w21
  center: [44.96, 61.48]
  radius: 1.52
  window: [0.0, null]
  heading: [249.2, 55.8]
  forbidden_vehicles: []
- id: w22
  center: [46.92, 145.86]
  radius: 2.83
  window: [4.7931, 6.3763]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w23
  center: [76.04, 162.14]
  radius: 1.26
  window: [0.0, 1.2003]
  heading: [354.9, 171.9]
  forbidden_vehicles: []
- id: w24
  center: [64.64, 101.68]
  radius: 2.14
  window: [0.3566, 2.3486]
  heading: [15.6, 50.2]
  forbidden_vehicles: [uav1, uav2]
- id: w25
  center: [41.17, 98.0]
  radius: 1.14
  window: [4.8165, 5.0483]
  heading: [102.3, 199.3]
  forbidden_vehicles: [uav1, uav4]
- id: w26
  center: [115.85, 116.14]
  radius: 1.19
  window: [0.0, null]
  heading: [226.4, 18.7]
  forbidden_vehicles: []
- id: w27
  center: [40.65, 133.55]
  radius: 0.54
  window: [4.4046, null]
  heading: [61.3, 195.8]
  forbidden_vehicles: []
- id: w28
  center: [144.31, 144.99]
  radius: 2.11
  window: [0.0, null]
  heading: [194.9, 290.1]
  forbidden_vehicles: [uav3]
- id: w29
  center: [98.6, 134.31]
  radius: 2.35
  window: [1.8986, 4.1844]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w30
  center: [88.05, 90.21]
  radius: 0.83
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w31
  center: [51.27, 95.81]
  radius: 1.19
  window: [0.0, 0.8074]
  heading: [346.0, 143.9]
  forbidden_vehicles: [uav4]
- id: w32
  center: [80.55, 61.09]
  radius: 2.02
  window: [4.2411, 6.2943]
  heading: [0.0, 360.0]
  forbidden_vehicles: [uav1, uav3]
- id: w33
  center: [146.05, 109.18]
  radius: 1.33
  window: [0.6714, 3.469]
  heading: [168.7, 316.0]
  forbidden_vehicles: []
- id: w34
  center: [115.82, 101.19]
  radius: 2.14
  window: [1.3695, null]
  heading: [97.0, 139.0]
  forbidden_vehicles: []
- id: w35
  center: [94.43, 154.81]
  radius: 2.63
  window: [2.0843, null]
  heading: [10.6, 69.0]
  forbidden_vehicles: []
- id: w36
  center: [77.52, 98.75]
  radius: 1.54
  window: [1.9237, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: [uav1]
- id: w37
  center: [113.15, 128.43]
  radius: 0.56
  window: [1.1902, 3.0008]
  heading: [106.0, 181.0]
  forbidden_vehicles: []
- id: w38
  center: [96.69, 99.74]
  radius: 0.6
  window: [0.0, 1.0824]
  heading: [329.6, 21.5]
  forbidden_vehicles: [uav3, uav4]
- id: w39
  center: [110.69, 157.01]
  radius: 1.78
  window: [1.8254, null]
  heading: [165.5, 226.0]
  forbidden_vehicles: []
- id: w40
  center: [59.08, 54.15]
  radius: 2.48
  window: [2.1429, 4.3307]
  heading: [166.9, 344.4]
  forbidden_vehicles: []
relative:
- {from: w20, to: w2, min: -4.042513539693114, max: -4.042513539693114}
- {from: w16, to: w22, min: 3.8793611468451097, max: 3.8793611468451097}
- {from: w10, to: w14, min: -3.0728039509341114, max: -3.0728039509341114}
- {from: w20, to: w38, min: -5.8027, max: null}
cost:
  base: 1.0
  gaussians:
  - center: [5.79, 158.61]
    height: 2.12
    sigma: [14.86, 16.86]
    correlation: 0.28
  - center: [121.61, 62.14]
    height: 13.5
    sigma: [23.08, 28.53]
    correlation: 0.45
  - center: [103.33, 25.66]
    height: 15.37
    sigma: [16.51, 21.92]
    correlation: -0.15
  - center: [146.8, 75.54]
    height: 16.18
    sigma: [18.44, 10.7]
    correlation: 0.43
  - center: [158.83, 199.42]
    height: 10.86
    sigma: [17.18, 22.04]
    correlation: -0.51
  - center: [127.65, 60.54]
    height: 19.92
    sigma: [24.72, 17.12]
    correlation: 0.27
keepouts:
- - [111.28, 17.65]
  - [110.68, 37.07]
  - [96.38, 24.34]
- - [178.86, 172.2]
  - [162.94, 173.63]
  - [165.68, 153.55]
objective: {makespan_weight: 0.0}
