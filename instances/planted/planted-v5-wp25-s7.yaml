name: planted-v5-wp25-s7
size: [200.0, 200.0]
units: {distance: mi, time: h}
vehicles:
- id: uav1
  start: [147.42, 52.74]
  heading: 108.1
  speed: 131.3
  turn_radius: 1.45
- id: uav2
  start: [155.25, 151.1]
  heading: 168.5
  speed: 143.7
  turn_radius: 1.0
- id: uav3
  start: [57.84, 90.55]
  heading: 181.6
  speed: 115.2
  turn_radius: 1.14
- id: uav4
  start: [150.34, 121.01]
  heading: 356.0
  speed: 127.7
  turn_radius: 1.5
- id: uav5
  start: [119.36, 21.56]
  heading: 12.8
  speed: 110.8
  turn_radius: 1.08
waypoints:
- id: w1
  center: [55.63, 105.77]
  radius: 2.58
  window: [1.7298, 2.3639]
  heading: [14.9, 113.6]
  forbidden_vehicles: []
- id: w2
  center: [126.63, 118.77]
  radius: 1.95
  window: [0.3934, null]
  heading: [103.0, 145.3]
  forbidden_vehicles: []
- id: w3
  center: [92.61, 153.82]
  radius: 1.27
  window: [2.0335, 2.1535]
  heading: [184.3, 321.0]
  forbidden_vehicles: []
- id: w4
  center: [48.31, 46.35]
  radius: 2.44
  window: [0.549, 1.2625]
  heading: [0.0, 360.0]
  forbidden_vehicles: [uav2, uav3]
- id: w5
  center: [64.98, 112.15]
  radius: 2.37
  window: [0.148, 0.2762]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w6
  center: [61.33, 175.58]
  radius: 2.85
  window: [0.5975, 1.4709]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w7
  center: [42.73, 127.76]
  radius: 2.3
  window: [2.4049, 3.3126]
  heading: [161.1, 249.3]
  forbidden_vehicles: []
- id: w8
  center: [42.16, 35.0]
  radius: 1.45
  window: [0.697, 1.6182]
  heading: [0.0, 360.0]
  forbidden_vehicles: [uav3, uav4]
- id: w9
  center: [75.09, 74.14]
  radius: 2.8
  window: [0.0, null]
  heading: [247.4, 344.4]
  forbidden_vehicles: [uav2, uav4]
- id: w10
  center: [38.78, 109.56]
  radius: 2.42
  window: [2.8003, 2.8746]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w11
  center: [150.87, 102.99]
  radius: 0.64
  window: [0.0, null]
  heading: [259.4, 308.3]
  forbidden_vehicles: []
- id: w12
  center: [36.21, 47.43]
  radius: 0.81
  window: [1.1121, 2.0038]
  heading: [84.6, 193.8]
  forbidden_vehicles: []
- id: w13
  center: [151.27, 161.03]
  radius: 2.07
  window: [0.0, null]
  heading: [48.7, 95.8]
  forbidden_vehicles: []
- id: w14
  center: [99.95, 52.02]
  radius: 1.08
  window: [0.0, 1.1367]
  heading: [139.0, 216.4]
  forbidden_vehicles: [uav4]
- id: w15
  center: [37.9, 92.92]
  radius: 1.66
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w16
  center: [85.63, 147.73]
  radius: 2.34
  window: [0.3784, null]
  heading: [351.8, 71.3]
  forbidden_vehicles: [uav2]
- id: w17
  center: [115.22, 162.3]
  radius: 0.73
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w18
  center: [75.05, 164.52]
  radius: 2.88
  window: [0.3436, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w19
  center: [96.4, 153.13]
  radius: 1.88
  window: [1.9036, null]
  heading: [75.1, 166.6]
  forbidden_vehicles: []
- id: w20
  center: [85.99, 130.3]
  radius: 2.33
  window: [0.2469, 1.2166]
  heading: [137.8, 262.6]
  forbidden_vehicles: [uav3, uav5]
- id: w21
  center: [132.12, 80.99]
  radius: 0.99
  window: [0.0, 1.1753]
  heading: [7.1, 158.3]
  forbidden_vehicles: []
- id: w22
  center: [146.42, 182.62]
  radius: 2.55
  window: [0.9911, 1.9493]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w23
  center: [129.3, 120.01]
  radius: 1.67
  window: [0.8729, 1.998]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w24
  center: [143.45, 157.19]
  radius: 1.62
  window: [0.0, 1.0838]
  heading: [121.9, 251.7]
  forbidden_vehicles: []
- id: w25
  center: [139.22, 117.02]
  radius: 1.55
  window: [0.432, 1.7034]
  heading: [39.9, 137.1]
  forbidden_vehicles: []
relative:
- {from: w1, to: w25, min: -1.4057, max: -0.4226}
- {from: w2, to: w6, min: -0.1075, max: null}
- {from: w23, to: w4, min: -0.8262322507475355, max: -0.8262322507475355}
- {from: w5, to: w10, min: 2.2086, max: 3.2623}
cost:
  base: 1.0
  gaussians:
  - center: [91.61, 74.67]
    height: 11.83
    sigma: [10.83, 13.6]
    correlation: 0.25
  - center: [154.1, 11.34]
    height: 15.19
    sigma: [25.62, 16.68]
    correlation: -0.53
  - center: [136.58, 49.23]
    height: 13.58
    sigma: [15.04, 21.29]
    correlation: -0.29
  - center: [95.31, 104.93]
    height: 13.36
    sigma: [10.88, 29.09]
    correlation: -0.25
  - center: [61.2, 51.26]
    height: 3.21
    sigma: [16.15, 24.52]
    correlation: 0.25
  - center: [39.11, 27.39]
    height: 7.79
    sigma: [24.44, 17.71]
    correlation: 0.51
keepouts:
- - [92.06, 83.46]
  - [112.79, 89.73]
  - [101.68, 111.24]
- - [54.58, 149.96]
  - [38.79, 160.2]
  - [36.18, 144.84]
objective: {makespan_weight: 10.0}
