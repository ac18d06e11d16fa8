name: application-s9
size: [200.0, 200.0]
units: {distance: mi, time: h}
vehicles:
- id: uav1
  start: [33.72, 103.92]
  heading: 352.1
  speed: 143.5
  turn_radius: 1.32
- id: uav2
  start: [58.4, 85.08]
  heading: 168.6
  speed: 140.7
  turn_radius: 1.34
- id: uav3
  start: [32.54, 74.81]
  heading: 326.4
  speed: 128.0
  turn_radius: 1.48
waypoints:
- id: w1
  center: [115.58, 69.74]
  radius: 2.37
  window: [0.0, 5.5686]
  heading: [0.0, 360.0]
  forbidden_vehicles: [uav2]
- id: w2
  center: [119.03, 76.73]
  radius: 2.98
  window: [2.0434, 5.658]
  heading: [90.7, 262.9]
  forbidden_vehicles: []
- id: w3
  center: [73.5, 94.14]
  radius: 0.66
  window: [0.909, 5.9727]
  heading: [0.0, 360.0]
  forbidden_vehicles: [uav2, uav3]
- id: w4
  center: [96.2, 88.63]
  radius: 0.56
  window: [0.0, null]
  heading: [231.1, 7.1]
  forbidden_vehicles: []
- id: w5
  center: [75.85, 113.08]
  radius: 1.24
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w6
  center: [41.79, 118.3]
  radius: 1.17
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w7
  center: [45.62, 111.46]
  radius: 2.18
  window: [3.2502, 5.0693]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w8
  center: [82.26, 50.69]
  radius: 0.81
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w9
  center: [73.68, 100.24]
  radius: 1.11
  window: [1.102, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w10
  center: [49.6, 75.57]
  radius: 2.62
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w11
  center: [147.82, 81.5]
  radius: 1.23
  window: [0.0, 4.1278]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w12
  center: [137.15, 77.91]
  radius: 2.76
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w13
  center: [42.95, 113.91]
  radius: 2.55
  window: [0.0, 2.2503]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w14
  center: [61.3, 167.21]
  radius: 2.61
  window: [0.3543, 5.1374]
  heading: [4.2, 233.4]
  forbidden_vehicles: []
- id: w15
  center: [173.16, 120.49]
  radius: 2.82
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w16
  center: [52.39, 87.63]
  radius: 0.87
  window: [1.7045, 7.7828]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w17
  center: [91.74, 56.24]
  radius: 2.45
  window: [0.8552, null]
  heading: [354.5, 220.0]
  forbidden_vehicles: [uav1]
- id: w18
  center: [162.52, 105.89]
  radius: 1.97
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w19
  center: [60.53, 49.44]
  radius: 1.52
  window: [0.0926, 3.9962]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w20
  center: [18.94, 103.33]
  radius: 2.1
  window: [0.0, 5.4611]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w21
  center: [80.34, 148.09]
  radius: 1.83
  window: [3.5024, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w22
  center: [129.19, 63.39]
  radius: 0.63
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w23
  center: [157.79, 90.82]
  radius: 0.51
  window: [0.0, 4.0394]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w24
  center: [105.22, 67.11]
  radius: 1.55
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w25
  center: [18.57, 132.24]
  radius: 1.99
  window: [0.0, null]
  heading: [278.5, 116.2]
  forbidden_vehicles: []
- id: w26
  center: [69.27, 162.78]
  radius: 2.07
  window: [0.0, null]
  heading: [104.7, 261.8]
  forbidden_vehicles: []
- id: w27
  center: [54.01, 162.54]
  radius: 1.97
  window: [2.1404, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w28
  center: [104.06, 82.06]
  radius: 2.69
  window: [5.6841, 8.1788]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w29
  center: [74.97, 110.18]
  radius: 2.43
  window: [2.422, 9.1334]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w30
  center: [56.61, 66.85]
  radius: 2.51
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w31
  center: [77.12, 139.26]
  radius: 1.07
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w32
  center: [20.94, 48.8]
  radius: 1.6
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w33
  center: [10.87, 174.61]
  radius: 0.86
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w34
  center: [112.6, 112.69]
  radius: 1.31
  window: [2.1345, 6.6825]
  heading: [95.1, 258.7]
  forbidden_vehicles: []
- id: w35
  center: [61.4, 37.59]
  radius: 1.44
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w36
  center: [29.77, 63.35]
  radius: 1.56
  window: [0.0, 4.9654]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w37
  center: [90.29, 35.36]
  radius: 1.9
  window: [0.3383, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: [uav2, uav3]
- id: w38
  center: [75.65, 53.17]
  radius: 2.72
  window: [2.3247, 6.8008]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w39
  center: [76.85, 56.46]
  radius: 0.93
  window: [2.2147, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w40
  center: [42.85, 134.09]
  radius: 1.99
  window: [0.0, null]
  heading: [243.2, 3.7]
  forbidden_vehicles: []
- id: w41
  center: [100.49, 69.15]
  radius: 2.64
  window: [0.4456, null]
  heading: [193.6, 35.7]
  forbidden_vehicles: []
relative:
- {from: w20, to: w1, min: null, max: 3.8386}
- {from: w28, to: w40, min: -7.2462, max: -1.1171}
- {from: w8, to: w2, min: null, max: 4.2035}
- {from: w40, to: w8, min: -1.9493, max: -0.1863}
cost:
  base: 1.0
  gaussians:
  - center: [139.76, 125.95]
    height: 8.69
    sigma: [23.52, 28.87]
    correlation: 0.54
  - center: [85.27, 94.92]
    height: 8.56
    sigma: [11.47, 15.11]
    correlation: -0.45
  - center: [177.65, 141.34]
    height: 19.79
    sigma: [13.8, 27.56]
    correlation: 0.13
  - center: [196.43, 140.42]
    height: 10.14
    sigma: [6.77, 11.12]
    correlation: 0.13
  - center: [49.27, 47.98]
    height: 12.14
    sigma: [25.71, 28.85]
    correlation: -0.17
  - center: [25.94, 188.29]
    height: 19.92
    sigma: [14.19, 12.83]
    correlation: -0.56
  - center: [62.51, 144.23]
    height: 14.06
    sigma: [20.81, 15.38]
    correlation: -0.09
  - center: [110.58, 154.91]
    height: 16.57
    sigma: [18.37, 21.65]
    correlation: -0.17
  - center: [167.73, 197.31]
    height: 18.19
    sigma: [24.19, 9.54]
    correlation: 0.11
  - center: [109.59, 49.36]
    height: 17.62
    sigma: [13.65, 28.16]
    correlation: 0.28
  - center: [100.24, 115.04]
    height: 4.09
    sigma: [20.56, 20.29]
    correlation: -0.06
keepouts:
- - [150.23, 36.42]
  - [158.1, 27.08]
  - [159.05, 37.94]
- - [130.98, 140.18]
  - [150.75, 155.54]
  - [129.01, 161.05]
objective: {makespan_weight: 0.0}
