name: application-s2
size: [200.0, 200.0]
units: {distance: mi, time: h}
vehicles:
- id: uav1
  start: [44.7, 141.71]
  heading: 171.3
  speed: 129.1
  turn_radius: 1.29
- id: uav2
  start: [120.75, 167.83]
  heading: 355.4
  speed: 121.4
  turn_radius: 1.34
- id: uav3
  start: [133.63, 119.85]
  heading: 353.2
  speed: 126.4
  turn_radius: 1.24
waypoints:
- id: w1
  center: [122.82, 149.98]
  radius: 0.56
  window: [0.0, 4.5427]
  heading: [19.5, 252.5]
  forbidden_vehicles: []
- id: w2
  center: [23.06, 136.7]
  radius: 2.2
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w3
  center: [174.99, 108.36]
  radius: 1.87
  window: [0.0, 4.1837]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w4
  center: [55.01, 175.95]
  radius: 1.8
  window: [0.3544, 5.7805]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w5
  center: [113.74, 91.27]
  radius: 2.8
  window: [2.4964, 7.1852]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w6
  center: [130.79, 147.43]
  radius: 1.05
  window: [3.8622, null]
  heading: [43.6, 165.8]
  forbidden_vehicles: []
- id: w7
  center: [46.61, 52.35]
  radius: 1.42
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w8
  center: [162.24, 17.97]
  radius: 1.93
  window: [0.0, 5.6855]
  heading: [71.8, 210.7]
  forbidden_vehicles: [uav1, uav3]
- id: w9
  center: [65.62, 151.2]
  radius: 0.77
  window: [0.0, 2.6566]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w10
  center: [116.84, 112.91]
  radius: 2.16
  window: [0.0, null]
  heading: [41.4, 248.3]
  forbidden_vehicles: []
- id: w11
  center: [143.17, 126.95]
  radius: 2.31
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w12
  center: [141.57, 111.65]
  radius: 2.48
  window: [0.0, null]
  heading: [33.6, 239.3]
  forbidden_vehicles: [uav1]
- id: w13
  center: [124.31, 171.73]
  radius: 2.29
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: [uav2, uav3]
- id: w14
  center: [145.4, 89.59]
  radius: 1.84
  window: [1.8988, 6.1421]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w15
  center: [69.91, 98.86]
  radius: 1.1
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: [uav3]
- id: w16
  center: [180.3, 18.25]
  radius: 2.68
  window: [0.8419, 4.2754]
  heading: [80.5, 188.6]
  forbidden_vehicles: []
- id: w17
  center: [118.82, 125.36]
  radius: 0.53
  window: [0.8292, 5.9829]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w18
  center: [168.36, 68.74]
  radius: 1.75
  window: [0.0, 2.2635]
  heading: [222.5, 85.8]
  forbidden_vehicles: []
- id: w19
  center: [101.07, 92.85]
  radius: 2.92
  window: [4.369, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w20
  center: [57.02, 140.16]
  radius: 2.86
  window: [1.11, 7.5822]
  heading: [207.8, 35.9]
  forbidden_vehicles: []
- id: w21
  center: [154.66, 46.21]
  radius: 2.53
  window: [0.0306, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: [uav1, uav3]
- id: w22
  center: [73.94, 30.67]
  radius: 1.78
  window: [1.415, 6.8208]
  heading: [323.2, 193.4]
  forbidden_vehicles: []
- id: w23
  center: [179.17, 54.97]
  radius: 2.13
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w24
  center: [134.52, 145.44]
  radius: 2.0
  window: [1.3848, 4.7775]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w25
  center: [167.18, 49.14]
  radius: 1.45
  window: [0.8739, 2.8214]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w26
  center: [91.07, 74.83]
  radius: 1.38
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w27
  center: [89.81, 141.39]
  radius: 1.12
  window: [0.0, 4.0831]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w28
  center: [55.76, 25.89]
  radius: 2.63
  window: [0.0, null]
  heading: [242.1, 351.8]
  forbidden_vehicles: []
- id: w29
  center: [97.4, 172.46]
  radius: 2.98
  window: [0.0, null]
  heading: [286.4, 42.4]
  forbidden_vehicles: []
- id: w30
  center: [81.61, 49.97]
  radius: 1.53
  window: [4.3203, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w31
  center: [30.61, 110.75]
  radius: 1.85
  window: [0.0, 4.8986]
  heading: [220.1, 82.3]
  forbidden_vehicles: []
- id: w32
  center: [88.02, 163.4]
  radius: 0.55
  window: [0.0, null]
  heading: [47.9, 180.7]
  forbidden_vehicles: []
- id: w33
  center: [104.44, 166.19]
  radius: 2.32
  window: [0.8963, 3.5265]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w34
  center: [145.57, 57.61]
  radius: 2.57
  window: [0.0, 5.0781]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w35
  center: [139.98, 125.26]
  radius: 0.78
  window: [0.0, 3.9601]
  heading: [0.0, 360.0]
  forbidden_vehicles: [uav2, uav3]
- id: w36
  center: [142.31, 141.27]
  radius: 2.84
  window: [1.191, 8.294]
  heading: [273.3, 104.4]
  forbidden_vehicles: []
- id: w37
  center: [46.73, 55.1]
  radius: 1.89
  window: [0.0, null]
  heading: [102.5, 239.1]
  forbidden_vehicles: []
- id: w38
  center: [39.24, 192.35]
  radius: 2.0
  window: [1.405, 6.5868]
  heading: [255.0, 21.2]
  forbidden_vehicles: []
- id: w39
  center: [17.07, 156.38]
  radius: 2.53
  window: [0.0, 3.3774]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w40
  center: [50.59, 74.23]
  radius: 0.51
  window: [4.6872, 8.7582]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w41
  center: [128.36, 109.63]
  radius: 2.76
  window: [1.3488, 5.2146]
  heading: [255.3, 102.5]
  forbidden_vehicles: []
relative:
- {from: w3, to: w37, min: -0.0307, max: null}
- {from: w24, to: w37, min: -0.4286, max: null}
- {from: w17, to: w29, min: null, max: -0.6325}
- {from: w26, to: w29, min: -5.744, max: 1.3813}
cost:
  base: 1.0
  gaussians:
  - center: [3.68, 62.74]
    height: 3.69
    sigma: [28.53, 18.51]
    correlation: 0.35
  - center: [133.35, 121.63]
    height: 6.68
    sigma: [13.95, 21.61]
    correlation: 0.2
  - center: [73.58, 86.46]
    height: 3.03
    sigma: [17.39, 28.25]
    correlation: 0.42
  - center: [6.03, 194.1]
    height: 9.77
    sigma: [26.82, 17.92]
    correlation: 0.09
  - center: [91.03, 183.61]
    height: 12.84
    sigma: [6.62, 29.92]
    correlation: -0.53
  - center: [136.95, 1.51]
    height: 14.4
    sigma: [10.61, 12.09]
    correlation: 0.33
  - center: [79.59, 199.75]
    height: 12.68
    sigma: [29.9, 29.51]
    correlation: 0.21
  - center: [63.63, 108.26]
    height: 4.8
    sigma: [22.66, 10.57]
    correlation: -0.57
  - center: [78.5, 76.63]
    height: 16.42
    sigma: [9.02, 14.05]
    correlation: 0.07
keepouts:
- - [115.92, 38.31]
  - [108.84, 25.82]
  - [122.86, 26.41]
- - [80.35, 103.88]
  - [97.19, 114.3]
  - [81.73, 130.49]
objective: {makespan_weight: 0.0}
