name: mission-slack50-loose-s22
size: [200.0, 200.0]
units: {distance: mi, time: h}
vehicles:
- id: uav1
  start: [29.23, 126.35]
  heading: 165.4
  speed: 118.3
  turn_radius: 1.1
- id: uav2
  start: [157.96, 22.85]
  heading: 199.9
  speed: 149.4
  turn_radius: 1.43
- id: uav3
  start: [96.1, 70.68]
  heading: 77.9
  speed: 130.4
  turn_radius: 1.03
waypoints:
- id: w1
  center: [48.08, 121.1]
  radius: 2.73
  window: [0.0, 3.754]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w2
  center: [44.53, 84.99]
  radius: 0.62
  window: [1.3774, 3.1855]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w3
  center: [63.55, 127.81]
  radius: 1.03
  window: [1.9465, 5.8003]
  heading: [0.0, 360.0]
  forbidden_vehicles: [uav3]
- id: w4
  center: [75.59, 74.77]
  radius: 1.69
  window: [3.3397, 6.6428]
  heading: [0.0, 360.0]
  forbidden_vehicles: [uav2, uav3]
- id: w5
  center: [41.78, 164.67]
  radius: 2.18
  window: [0.0, 3.0782]
  heading: [258.2, 21.8]
  forbidden_vehicles: []
- id: w6
  center: [24.06, 78.28]
  radius: 1.19
  window: [2.9031, 3.2526]
  heading: [131.0, 252.6]
  forbidden_vehicles: [uav1, uav2]
- id: w7
  center: [85.66, 107.49]
  radius: 2.57
  window: [1.1336, 6.3284]
  heading: [293.1, 323.8]
  forbidden_vehicles: []
- id: w8
  center: [123.72, 122.42]
  radius: 2.27
  window: [3.8205, 4.1013]
  heading: [254.2, 63.6]
  forbidden_vehicles: []
- id: w9
  center: [80.68, 95.37]
  radius: 1.8
  window: [2.31, 4.1593]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w10
  center: [56.95, 86.69]
  radius: 3.0
  window: [3.4798, 8.4471]
  heading: [254.1, 35.8]
  forbidden_vehicles: [uav2, uav3]
- id: w11
  center: [59.14, 89.01]
  radius: 2.52
  window: [0.3474, 4.9442]
  heading: [355.4, 163.3]
  forbidden_vehicles: []
- id: w12
  center: [62.12, 22.61]
  radius: 2.74
  window: [0.2122, 0.622]
  heading: [158.7, 199.6]
  forbidden_vehicles: [uav2]
- id: w13
  center: [85.37, 118.86]
  radius: 1.12
  window: [0.0, 3.1415]
  heading: [21.0, 155.3]
  forbidden_vehicles: []
- id: w14
  center: [64.58, 55.89]
  radius: 1.23
  window: [0.0, 3.113]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w15
  center: [32.4, 109.03]
  radius: 2.25
  window: [0.4656, 4.5101]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w16
  center: [135.65, 53.67]
  radius: 0.85
  window: [0.0, 2.2852]
  heading: [92.9, 138.0]
  forbidden_vehicles: [uav3]
- id: w17
  center: [52.0, 42.14]
  radius: 1.05
  window: [0.1903, 4.5683]
  heading: [0.0, 360.0]
  forbidden_vehicles: [uav2, uav3]
- id: w18
  center: [34.11, 75.86]
  radius: 1.9
  window: [0.0, 1.5381]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w19
  center: [110.81, 85.11]
  radius: 2.79
  window: [2.2018, 5.8389]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w20
  center: [89.65, 116.86]
  radius: 1.61
  window: [2.3979, 6.9033]
  heading: [165.1, 209.0]
  forbidden_vehicles: []
- id: w21
  center: [144.84, 31.92]
  radius: 2.41
  window: [3.6406, 8.7115]
  heading: [297.9, 69.1]
  forbidden_vehicles: []
- id: w22
  center: [15.15, 94.99]
  radius: 0.95
  window: [0.0, 4.1817]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w23
  center: [151.44, 141.07]
  radius: 0.75
  window: [3.9871, 4.1747]
  heading: [0.0, 360.0]
  forbidden_vehicles: [uav3]
- id: w24
  center: [185.55, 46.43]
  radius: 1.86
  window: [4.4248, 9.6061]
  heading: [279.0, 91.7]
  forbidden_vehicles: []
- id: w25
  center: [48.31, 105.12]
  radius: 2.56
  window: [0.3137, 5.9881]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w26
  center: [39.89, 138.09]
  radius: 1.17
  window: [0.4281, 2.5659]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w27
  center: [84.43, 101.87]
  radius: 2.04
  window: [1.7733, 6.3428]
  heading: [324.3, 124.5]
  forbidden_vehicles: []
- id: w28
  center: [38.44, 85.52]
  radius: 0.57
  window: [0.5415, 3.505]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w29
  center: [63.34, 146.01]
  radius: 2.39
  window: [0.0, 3.214]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w30
  center: [55.77, 111.04]
  radius: 1.54
  window: [1.3746, 5.4486]
  heading: [312.1, 87.5]
  forbidden_vehicles: []
- id: w31
  center: [134.74, 146.42]
  radius: 0.96
  window: [3.0285, 6.0949]
  heading: [141.0, 274.0]
  forbidden_vehicles: []
- id: w32
  center: [56.85, 65.48]
  radius: 2.46
  window: [1.4838, 1.6374]
  heading: [109.8, 196.7]
  forbidden_vehicles: [uav1]
- id: w33
  center: [40.58, 110.88]
  radius: 0.8
  window: [0.0, 3.8853]
  heading: [65.1, 208.2]
  forbidden_vehicles: []
- id: w34
  center: [31.22, 110.81]
  radius: 2.39
  window: [0.0, 4.9586]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w35
  center: [55.52, 58.96]
  radius: 2.82
  window: [0.7258, 3.4294]
  heading: [231.1, 302.4]
  forbidden_vehicles: []
- id: w36
  center: [49.05, 82.52]
  radius: 0.93
  window: [0.4205, 4.8909]
  heading: [55.0, 183.1]
  forbidden_vehicles: []
- id: w37
  center: [38.95, 38.79]
  radius: 2.41
  window: [2.2027, 2.6494]
  heading: [283.1, 8.3]
  forbidden_vehicles: []
- id: w38
  center: [130.86, 127.03]
  radius: 1.91
  window: [3.7263, 4.0421]
  heading: [10.4, 45.0]
  forbidden_vehicles: [uav2, uav3]
- id: w39
  center: [53.77, 83.62]
  radius: 2.35
  window: [0.0, 4.9762]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w40
  center: [50.17, 43.43]
  radius: 2.87
  window: [0.0, 3.8179]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w41
  center: [108.22, 88.8]
  radius: 2.89
  window: [0.0, 3.5207]
  heading: [0.0, 360.0]
  forbidden_vehicles: [uav1, uav3]
relative:
- {from: w11, to: w25, min: -1.8106, max: null}
- {from: w36, to: w31, min: 0.1609, max: 3.9687}
- {from: w18, to: w20, min: null, max: 6.2853}
- {from: w37, to: w33, min: null, max: 0.0181}
- {from: w38, to: w37, min: -1.3761755235889872, max: -1.3761755235889872}
- {from: w7, to: w40, min: -5.8188, max: -2.096}
cost:
  base: 1.0
  gaussians:
  - center: [5.45, 176.61]
    height: 4.52
    sigma: [52.61, 55.42]
    correlation: -0.59
  - center: [119.04, 14.07]
    height: 4.62
    sigma: [58.41, 31.57]
    correlation: 0.45
  - center: [73.73, 132.83]
    height: 2.88
    sigma: [40.68, 52.52]
    correlation: -0.07
  - center: [156.72, 107.55]
    height: 3.24
    sigma: [52.39, 38.9]
    correlation: -0.29
  - center: [77.21, 74.01]
    height: 4.7
    sigma: [37.26, 35.56]
    correlation: 0.05
  - center: [165.39, 130.48]
    height: 4.03
    sigma: [47.55, 53.81]
    correlation: 0.33
  - center: [3.77, 184.81]
    height: 4.19
    sigma: [49.23, 35.97]
    correlation: -0.33
  - center: [54.04, 109.94]
    height: 1.27
    sigma: [33.71, 57.6]
    correlation: 0.17
  - center: [24.91, 61.81]
    height: 2.39
    sigma: [52.92, 39.58]
    correlation: 0.11
  - center: [118.06, 117.99]
    height: 2.8
    sigma: [45.73, 52.26]
    correlation: -0.22
keepouts:
- - [141.36, 90.63]
  - [144.5, 82.41]
  - [155.31, 89.2]
- - [90.15, 144.5]
  - [92.77, 162.02]
  - [72.59, 156.57]
- - [138.77, 94.43]
  - [127.46, 89.39]
  - [141.86, 81.62]
- - [178.26, 131.57]
  - [167.97, 110.35]
  - [188.19, 110.99]
objective: {makespan_weight: 0.0}
