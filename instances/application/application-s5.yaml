name: application-s5
size: [200.0, 200.0]
units: {distance: mi, time: h}
vehicles:
- id: uav1
  start: [183.01, 183.54]
  heading: 192.2
  speed: 104.3
  turn_radius: 1.42
- id: uav2
  start: [57.15, 124.5]
  heading: 117.8
  speed: 129.4
  turn_radius: 1.21
- id: uav3
  start: [134.32, 161.65]
  heading: 95.1
  speed: 132.6
  turn_radius: 1.38
waypoints:
- id: w1
  center: [65.12, 33.8]
  radius: 2.2
  window: [4.4405, 12.0136]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w2
  center: [40.44, 101.63]
  radius: 2.73
  window: [0.0, null]
  heading: [305.7, 112.8]
  forbidden_vehicles: []
- id: w3
  center: [69.87, 129.05]
  radius: 0.8
  window: [1.8448, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w4
  center: [101.36, 98.9]
  radius: 1.91
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w5
  center: [87.88, 19.7]
  radius: 1.47
  window: [0.0, 5.167]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w6
  center: [83.72, 155.6]
  radius: 2.82
  window: [0.0, 3.1952]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w7
  center: [169.91, 50.42]
  radius: 1.49
  window: [0.0, null]
  heading: [233.5, 64.2]
  forbidden_vehicles: []
- id: w8
  center: [120.0, 45.99]
  radius: 1.34
  window: [0.0, 6.584]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w9
  center: [56.43, 150.61]
  radius: 1.39
  window: [1.3292, 6.7365]
  heading: [0.0, 360.0]
  forbidden_vehicles: [uav2]
- id: w10
  center: [135.75, 36.91]
  radius: 0.78
  window: [0.0, 3.2244]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w11
  center: [74.2, 93.33]
  radius: 1.47
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w12
  center: [33.3, 97.59]
  radius: 1.59
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w13
  center: [25.49, 170.77]
  radius: 0.57
  window: [4.5851, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w14
  center: [98.05, 65.71]
  radius: 2.51
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w15
  center: [60.79, 42.54]
  radius: 0.62
  window: [3.1538, null]
  heading: [218.7, 334.7]
  forbidden_vehicles: []
- id: w16
  center: [27.22, 92.57]
  radius: 2.56
  window: [0.0, 5.8966]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w17
  center: [82.06, 120.45]
  radius: 0.91
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w18
  center: [87.57, 63.31]
  radius: 1.86
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w19
  center: [31.25, 75.83]
  radius: 1.77
  window: [3.8746, 8.9766]
  heading: [278.3, 45.8]
  forbidden_vehicles: []
- id: w20
  center: [65.7, 170.94]
  radius: 2.62
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: [uav2]
- id: w21
  center: [69.98, 110.22]
  radius: 2.71
  window: [0.0, 3.9912]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w22
  center: [83.81, 27.2]
  radius: 2.64
  window: [1.5564, 6.1578]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w23
  center: [132.32, 77.57]
  radius: 0.97
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w24
  center: [123.85, 161.94]
  radius: 1.55
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w25
  center: [69.51, 131.43]
  radius: 0.92
  window: [0.2552, 6.1648]
  heading: [167.9, 10.7]
  forbidden_vehicles: [uav3]
- id: w26
  center: [65.1, 173.15]
  radius: 1.68
  window: [0.4805, null]
  heading: [30.7, 194.7]
  forbidden_vehicles: []
- id: w27
  center: [45.87, 145.3]
  radius: 0.87
  window: [0.0, null]
  heading: [174.8, 349.6]
  forbidden_vehicles: []
- id: w28
  center: [25.41, 147.55]
  radius: 2.18
  window: [5.2491, 10.5796]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w29
  center: [47.63, 145.01]
  radius: 0.55
  window: [1.4365, 4.121]
  heading: [38.4, 135.3]
  forbidden_vehicles: []
- id: w30
  center: [61.82, 121.81]
  radius: 1.85
  window: [0.8228, 5.2847]
  heading: [44.3, 157.7]
  forbidden_vehicles: []
- id: w31
  center: [130.33, 18.61]
  radius: 1.82
  window: [0.0, 7.867]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w32
  center: [96.78, 30.63]
  radius: 0.73
  window: [3.7758, 6.4216]
  heading: [69.3, 200.6]
  forbidden_vehicles: []
- id: w33
  center: [60.98, 129.37]
  radius: 2.9
  window: [0.0, 2.9585]
  heading: [0.0, 360.0]
  forbidden_vehicles: [uav2]
- id: w34
  center: [77.54, 128.58]
  radius: 2.36
  window: [0.3056, 6.5926]
  heading: [23.4, 130.0]
  forbidden_vehicles: []
- id: w35
  center: [62.36, 51.84]
  radius: 2.58
  window: [1.1883, 9.1621]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w36
  center: [80.49, 145.69]
  radius: 2.51
  window: [0.0, null]
  heading: [50.8, 168.5]
  forbidden_vehicles: []
- id: w37
  center: [54.67, 141.81]
  radius: 1.16
  window: [0.9259, 5.5752]
  heading: [258.7, 61.5]
  forbidden_vehicles: []
- id: w38
  center: [51.62, 156.38]
  radius: 2.51
  window: [0.0, 3.6586]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w39
  center: [91.33, 88.18]
  radius: 1.76
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w40
  center: [79.07, 112.96]
  radius: 1.97
  window: [1.2334, 6.8797]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w41
  center: [84.54, 66.58]
  radius: 0.92
  window: [0.0, 4.6022]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
relative:
- {from: w36, to: w25, min: -1.6733, max: 3.69}
- {from: w36, to: w24, min: null, max: -2.8492}
- {from: w40, to: w14, min: -3.4566, max: 1.9641}
- {from: w25, to: w34, min: null, max: 0.3796}
cost:
  base: 1.0
  gaussians:
  - center: [75.63, 69.38]
    height: 19.48
    sigma: [17.97, 15.96]
    correlation: -0.56
  - center: [48.26, 22.93]
    height: 5.81
    sigma: [28.7, 21.99]
    correlation: -0.28
  - center: [191.54, 166.83]
    height: 2.91
    sigma: [29.48, 17.12]
    correlation: 0.51
  - center: [141.15, 69.3]
    height: 19.47
    sigma: [12.98, 16.57]
    correlation: 0.06
  - center: [118.0, 179.33]
    height: 17.62
    sigma: [20.2, 10.88]
    correlation: 0.46
  - center: [12.9, 41.23]
    height: 19.11
    sigma: [11.42, 6.47]
    correlation: 0.44
  - center: [58.9, 109.86]
    height: 8.18
    sigma: [14.36, 19.01]
    correlation: 0.1
  - center: [132.41, 128.83]
    height: 19.92
    sigma: [20.74, 10.2]
    correlation: 0.25
  - center: [153.84, 11.27]
    height: 6.98
    sigma: [20.55, 15.39]
    correlation: 0.47
  - center: [36.75, 40.78]
    height: 5.39
    sigma: [23.93, 29.63]
    correlation: -0.17
  - center: [75.62, 154.32]
    height: 18.27
    sigma: [7.06, 22.43]
    correlation: -0.42
keepouts:
- - [179.94, 109.74]
  - [175.49, 125.26]
  - [162.74, 112.28]
- - [125.76, 97.28]
  - [132.05, 115.82]
  - [109.93, 112.63]
objective: {makespan_weight: 0.0}
