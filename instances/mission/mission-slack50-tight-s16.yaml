name: mission-slack50-tight-s16
size: [200.0, 200.0]
units: {distance: mi, time: h}
vehicles:
- id: uav1
  start: [30.18, 73.87]
  heading: 223.7
  speed: 128.3
  turn_radius: 1.22
- id: uav2
  start: [160.9, 21.62]
  heading: 288.9
  speed: 101.1
  turn_radius: 1.44
- id: uav3
  start: [40.66, 132.96]
  heading: 345.1
  speed: 109.2
  turn_radius: 1.35
waypoints:
- id: w1
  center: [92.7, 66.64]
  radius: 2.33
  window: [0.1152, 5.5171]
  heading: [0.0, 360.0]
  forbidden_vehicles: [uav2, uav3]
- id: w2
  center: [71.38, 95.05]
  radius: 1.88
  window: [2.0808, 8.0483]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w3
  center: [164.43, 87.54]
  radius: 2.49
  window: [0.0, 4.6517]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w4
  center: [165.58, 100.73]
  radius: 2.65
  window: [5.6408, 10.1837]
  heading: [99.9, 254.5]
  forbidden_vehicles: []
- id: w5
  center: [96.06, 15.82]
  radius: 1.57
  window: [0.0, 3.3594]
  heading: [133.6, 270.9]
  forbidden_vehicles: []
- id: w6
  center: [47.97, 30.09]
  radius: 0.58
  window: [0.0, 2.3434]
  heading: [241.4, 33.4]
  forbidden_vehicles: [uav1, uav2]
- id: w7
  center: [39.87, 80.03]
  radius: 2.29
  window: [0.1942, 6.0385]
  heading: [0.0, 360.0]
  forbidden_vehicles: [uav1, uav2]
- id: w8
  center: [130.21, 19.99]
  radius: 1.99
  window: [0.0, 1.2606]
  heading: [158.2, 313.7]
  forbidden_vehicles: [uav1]
- id: w9
  center: [85.85, 15.93]
  radius: 2.01
  window: [1.6084, 2.0878]
  heading: [329.7, 25.1]
  forbidden_vehicles: []
- id: w10
  center: [61.75, 91.95]
  radius: 2.97
  window: [1.9299, 6.3438]
  heading: [0.0, 360.0]
  forbidden_vehicles: [uav3]
- id: w11
  center: [121.38, 140.37]
  radius: 2.73
  window: [5.2899, 10.0682]
  heading: [117.8, 149.8]
  forbidden_vehicles: []
- id: w12
  center: [44.79, 85.05]
  radius: 2.98
  window: [0.0, 2.3733]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w13
  center: [26.93, 83.84]
  radius: 2.31
  window: [2.2383, 5.6727]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w14
  center: [100.57, 128.87]
  radius: 2.25
  window: [5.3819, 5.8248]
  heading: [31.7, 146.2]
  forbidden_vehicles: []
- id: w15
  center: [92.3, 66.52]
  radius: 0.56
  window: [3.0543, 5.5266]
  heading: [0.0, 360.0]
  forbidden_vehicles: [uav1]
- id: w16
  center: [147.02, 59.93]
  radius: 1.5
  window: [4.1013, 7.5069]
  heading: [183.5, 291.9]
  forbidden_vehicles: []
- id: w17
  center: [79.49, 91.93]
  radius: 1.67
  window: [1.7128, 7.8054]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w18
  center: [74.93, 111.73]
  radius: 0.78
  window: [5.2017, 5.7199]
  heading: [287.2, 17.4]
  forbidden_vehicles: []
- id: w19
  center: [96.47, 37.5]
  radius: 1.94
  window: [0.0077, 4.8695]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w20
  center: [118.55, 78.49]
  radius: 0.64
  window: [1.2068, 6.5631]
  heading: [84.6, 208.6]
  forbidden_vehicles: []
- id: w21
  center: [126.5, 55.04]
  radius: 0.55
  window: [0.0, 4.7217]
  heading: [2.6, 70.3]
  forbidden_vehicles: []
- id: w22
  center: [98.18, 88.29]
  radius: 1.78
  window: [1.6758, 5.7944]
  heading: [104.6, 177.0]
  forbidden_vehicles: []
- id: w23
  center: [90.03, 27.4]
  radius: 2.14
  window: [0.4464, 5.083]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w24
  center: [154.1, 85.49]
  radius: 1.64
  window: [3.5502, 8.2092]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w25
  center: [115.96, 98.28]
  radius: 2.61
  window: [1.7919, 6.2116]
  heading: [327.6, 101.2]
  forbidden_vehicles: []
- id: w26
  center: [33.02, 23.47]
  radius: 2.69
  window: [0.3995, 2.2993]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w27
  center: [108.04, 53.05]
  radius: 2.06
  window: [0.0, 4.2874]
  heading: [19.1, 115.8]
  forbidden_vehicles: []
- id: w28
  center: [137.68, 61.39]
  radius: 2.51
  window: [3.0704, 5.8615]
  heading: [314.1, 127.8]
  forbidden_vehicles: []
- id: w29
  center: [84.89, 46.82]
  radius: 1.37
  window: [1.2739, 5.4727]
  heading: [267.9, 48.7]
  forbidden_vehicles: []
- id: w30
  center: [126.34, 79.2]
  radius: 1.86
  window: [1.1225, 1.6415]
  heading: [77.6, 218.3]
  forbidden_vehicles: [uav2, uav3]
- id: w31
  center: [139.98, 61.65]
  radius: 1.92
  window: [2.1095, 2.5368]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w32
  center: [60.87, 59.26]
  radius: 1.35
  window: [0.0, 4.988]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w33
  center: [120.69, 96.67]
  radius: 0.56
  window: [4.7292, 7.4424]
  heading: [278.6, 1.7]
  forbidden_vehicles: [uav2]
- id: w34
  center: [148.14, 91.84]
  radius: 2.91
  window: [2.3547, 4.5257]
  heading: [170.0, 329.9]
  forbidden_vehicles: []
- id: w35
  center: [50.1, 84.38]
  radius: 1.02
  window: [3.4904, 3.9532]
  heading: [308.3, 65.7]
  forbidden_vehicles: []
- id: w36
  center: [126.43, 89.42]
  radius: 2.8
  window: [2.5182, 2.8298]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w37
  center: [73.27, 33.97]
  radius: 1.45
  window: [0.0, 4.0321]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w38
  center: [59.55, 45.36]
  radius: 0.57
  window: [0.894, 6.6394]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w39
  center: [121.69, 86.24]
  radius: 1.73
  window: [0.0318, 4.1804]
  heading: [254.1, 292.0]
  forbidden_vehicles: []
- id: w40
  center: [70.62, 36.09]
  radius: 0.65
  window: [3.248, 5.6601]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w41
  center: [40.58, 116.12]
  radius: 2.16
  window: [4.6273, 5.143]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
relative:
- {from: w20, to: w12, min: -3.7384826728481113, max: -3.7384826728481113}
- {from: w31, to: w17, min: 1.4038, max: null}
- {from: w29, to: w40, min: -0.9098, max: null}
- {from: w31, to: w39, min: null, max: 2.969}
- {from: w2, to: w4, min: null, max: 4.1228}
- {from: w23, to: w34, min: -1.8011, max: null}
cost:
  base: 1.0
  gaussians:
  - center: [18.43, 178.43]
    height: 11.26
    sigma: [4.5, 10.76]
    correlation: 0.21
  - center: [111.93, 156.43]
    height: 37.94
    sigma: [10.73, 7.61]
    correlation: 0.47
  - center: [135.73, 12.32]
    height: 14.91
    sigma: [8.96, 8.12]
    correlation: -0.05
  - center: [165.25, 64.69]
    height: 39.78
    sigma: [4.55, 10.52]
    correlation: 0.13
  - center: [40.4, 176.87]
    height: 24.01
    sigma: [5.0, 6.15]
    correlation: -0.21
  - center: [130.41, 56.72]
    height: 13.96
    sigma: [8.26, 9.47]
    correlation: 0.41
  - center: [48.21, 167.97]
    height: 38.87
    sigma: [11.63, 10.09]
    correlation: -0.46
  - center: [117.9, 99.84]
    height: 12.2
    sigma: [9.84, 11.07]
    correlation: -0.45
  - center: [166.61, 136.94]
    height: 38.82
    sigma: [10.7, 10.76]
    correlation: 0.32
  - center: [199.84, 169.22]
    height: 38.96
    sigma: [8.49, 10.19]
    correlation: -0.44
keepouts:
- - [171.05, 133.4]
  - [175.19, 118.27]
  - [183.81, 128.14]
- - [78.54, 135.51]
  - [92.44, 146.04]
  - [75.17, 148.78]
- - [189.88, 156.83]
  - [177.06, 175.35]
  - [166.02, 146.01]
- - [28.67, 179.68]
  - [11.52, 177.66]
  - [22.8, 160.49]
objective: {makespan_weight: 0.0}
