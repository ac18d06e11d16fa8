name: v1-wp20-s1
size: [200.0, 200.0]
units: {distance: mi, time: h}
vehicles:
- id: uav1
  start: [54.29, 53.13]
  heading: 229.3
  speed: 122.8
  turn_radius: 1.22
waypoints:
- id: w1
  center: [122.72, 179.71]
  radius: 2.52
  window: [6.0979, null]
  heading: [189.8, 231.6]
  forbidden_vehicles: []
- id: w2
  center: [122.61, 20.31]
  radius: 2.49
  window: [0.0, 2.021]
  heading: [290.5, 93.3]
  forbidden_vehicles: []
- id: w3
  center: [101.11, 20.52]
  radius: 1.73
  window: [1.8474, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w4
  center: [132.95, 26.09]
  radius: 1.83
  window: [3.1639, 3.3374]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w5
  center: [47.79, 40.8]
  radius: 2.46
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w6
  center: [164.81, 65.39]
  radius: 0.89
  window: [5.5567, null]
  heading: [51.9, 207.4]
  forbidden_vehicles: []
- id: w7
  center: [87.97, 145.05]
  radius: 1.94
  window: [0.0, null]
  heading: [250.3, 53.1]
  forbidden_vehicles: []
- id: w8
  center: [94.66, 76.63]
  radius: 2.9
  window: [3.0209, 4.9832]
  heading: [126.6, 279.2]
  forbidden_vehicles: []
- id: w9
  center: [45.9, 90.28]
  radius: 2.67
  window: [0.0, null]
  heading: [62.5, 195.4]
  forbidden_vehicles: []
- id: w10
  center: [96.15, 91.66]
  radius: 1.12
  window: [0.0, null]
  heading: [86.9, 149.8]
  forbidden_vehicles: []
- id: w11
  center: [175.09, 43.57]
  radius: 2.79
  window: [3.4867, 3.7573]
  heading: [282.0, 101.7]
  forbidden_vehicles: []
- id: w12
  center: [103.8, 71.78]
  radius: 2.27
  window: [1.1118, 1.2841]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w13
  center: [114.0, 123.04]
  radius: 0.53
  window: [7.0599, 10.0846]
  heading: [288.3, 356.4]
  forbidden_vehicles: []
- id: w14
  center: [174.93, 92.35]
  radius: 2.37
  window: [8.4046, 10.9078]
  heading: [61.1, 162.2]
  forbidden_vehicles: []
- id: w15
  center: [130.74, 67.5]
  radius: 1.52
  window: [4.197, 6.2648]
  heading: [235.9, 9.6]
  forbidden_vehicles: []
- id: w16
  center: [80.25, 82.07]
  radius: 1.24
  window: [3.2529, 5.9284]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w17
  center: [48.02, 18.79]
  radius: 2.07
  window: [0.5883, null]
  heading: [257.1, 37.3]
  forbidden_vehicles: []
- id: w18
  center: [139.53, 64.86]
  radius: 2.26
  window: [3.8858, 4.2147]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w19
  center: [168.72, 74.17]
  radius: 2.51
  window: [8.4094, 8.7906]
  heading: [268.3, 346.8]
  forbidden_vehicles: []
- id: w20
  center: [146.1, 129.58]
  radius: 1.28
  window: [4.7713, 7.4736]
  heading: [20.7, 171.6]
  forbidden_vehicles: []
relative:
- {from: w18, to: w4, min: -2.9866, max: null}
- {from: w19, to: w15, min: -3.852, max: null}
- {from: w5, to: w9, min: 1.2634, max: null}
- {from: w15, to: w7, min: 0.2154, max: 4.0848}
cost:
  base: 1.0
  gaussians:
  - center: [7.94, 87.45]
    height: 7.14
    sigma: [15.15, 28.8]
    correlation: 0.38
  - center: [180.48, 93.43]
    height: 16.18
    sigma: [13.96, 28.58]
    correlation: -0.51
  - center: [54.17, 62.17]
    height: 10.11
    sigma: [16.6, 24.17]
    correlation: 0.12
  - center: [76.19, 74.52]
    height: 7.71
    sigma: [15.33, 15.62]
    correlation: -0.48
  - center: [164.48, 197.06]
    height: 4.86
    sigma: [27.08, 20.24]
    correlation: 0.3
  - center: [16.46, 129.12]
    height: 15.14
    sigma: [6.65, 18.83]
    correlation: 0.57
keepouts:
- - [17.02, 137.83]
  - [37.15, 128.15]
  - [32.07, 152.44]
- - [57.55, 118.12]
  - [51.38, 134.99]
  - [43.16, 126.25]
objective: {makespan_weight: 0.0}
