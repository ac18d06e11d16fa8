name: wp30-v4-s0
size: [200.0, 200.0]
units: {distance: mi, time: h}
vehicles:
- id: uav1
  start: [87.26, 136.6]
  heading: 58.5
  speed: 127.1
  turn_radius: 1.07
- id: uav2
  start: [103.41, 129.79]
  heading: 329.3
  speed: 130.9
  turn_radius: 1.07
- id: uav3
  start: [152.0, 74.59]
  heading: 32.5
  speed: 133.0
  turn_radius: 1.12
- id: uav4
  start: [88.79, 93.64]
  heading: 16.7
  speed: 144.7
  turn_radius: 1.34
waypoints:
- id: w1
  center: [177.44, 144.05]
  radius: 0.5
  window: [1.6003, null]
  heading: [145.4, 265.6]
  forbidden_vehicles: [uav1, uav3]
- id: w2
  center: [151.48, 96.77]
  radius: 1.43
  window: [2.636, 2.8014]
  heading: [0.0, 360.0]
  forbidden_vehicles: [uav1, uav4]
- id: w3
  center: [134.89, 154.14]
  radius: 2.22
  window: [1.6548, 1.7842]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w4
  center: [159.67, 34.0]
  radius: 2.57
  window: [3.4684, 4.7137]
  heading: [318.9, 135.7]
  forbidden_vehicles: [uav3, uav4]
- id: w5
  center: [46.33, 150.13]
  radius: 0.67
  window: [0.0, null]
  heading: [99.2, 172.7]
  forbidden_vehicles: []
- id: w6
  center: [142.79, 44.3]
  radius: 2.0
  window: [3.1472, 4.4971]
  heading: [284.8, 97.2]
  forbidden_vehicles: [uav2, uav3]
- id: w7
  center: [78.73, 84.29]
  radius: 2.98
  window: [0.0, 0.8498]
  heading: [147.5, 204.4]
  forbidden_vehicles: []
- id: w8
  center: [86.92, 99.07]
  radius: 2.67
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w9
  center: [122.72, 121.35]
  radius: 1.55
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w10
  center: [92.93, 94.5]
  radius: 1.36
  window: [0.0, null]
  heading: [208.2, 311.9]
  forbidden_vehicles: []
- id: w11
  center: [17.98, 164.54]
  radius: 0.56
  window: [0.0, null]
  heading: [333.9, 4.5]
  forbidden_vehicles: []
- id: w12
  center: [110.45, 107.43]
  radius: 1.66
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w13
  center: [171.33, 161.63]
  radius: 1.32
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w14
  center: [138.38, 79.75]
  radius: 0.79
  window: [0.0, 0.436]
  heading: [48.3, 208.3]
  forbidden_vehicles: []
- id: w15
  center: [95.01, 127.86]
  radius: 2.62
  window: [3.7499, 3.8762]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w16
  center: [100.09, 105.13]
  radius: 2.3
  window: [1.2764, 2.4727]
  heading: [89.7, 131.2]
  forbidden_vehicles: []
- id: w17
  center: [62.98, 131.11]
  radius: 2.6
  window: [0.0, 1.0376]
  heading: [13.2, 185.7]
  forbidden_vehicles: []
- id: w18
  center: [60.9, 106.9]
  radius: 2.3
  window: [2.6932, 2.8056]
  heading: [246.7, 335.7]
  forbidden_vehicles: []
- id: w19
  center: [91.62, 145.63]
  radius: 2.41
  window: [2.2292, 2.3472]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w20
  center: [85.47, 88.33]
  radius: 2.21
  window: [2.435, 3.4289]
  heading: [279.9, 344.6]
  forbidden_vehicles: []
- id: w21
  center: [163.45, 168.95]
  radius: 0.91
  window: [0.9045, 2.2199]
  heading: [68.0, 215.0]
  forbidden_vehicles: []
- id: w22
  center: [48.9, 140.31]
  radius: 0.74
  window: [0.0, null]
  heading: [159.1, 269.8]
  forbidden_vehicles: []
- id: w23
  center: [134.2, 61.91]
  radius: 2.9
  window: [2.8989, 2.9745]
  heading: [207.8, 339.5]
  forbidden_vehicles: []
- id: w24
  center: [25.12, 95.17]
  radius: 1.36
  window: [0.9984, 1.0912]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w25
  center: [121.73, 54.88]
  radius: 1.97
  window: [0.6608, 2.1908]
  heading: [78.8, 132.9]
  forbidden_vehicles: []
- id: w26
  center: [71.52, 159.34]
  radius: 1.45
  window: [0.2777, 1.5255]
  heading: [0.0, 360.0]
  forbidden_vehicles: [uav1, uav3]
- id: w27
  center: [115.59, 157.66]
  radius: 2.97
  window: [1.588, 1.724]
  heading: [149.4, 244.7]
  forbidden_vehicles: []
- id: w28
  center: [165.27, 90.52]
  radius: 2.44
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w29
  center: [87.48, 129.72]
  radius: 2.66
  window: [1.431, null]
  heading: [56.0, 207.8]
  forbidden_vehicles: []
- id: w30
  center: [106.52, 95.47]
  radius: 2.68
  window: [3.458, 3.5355]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
relative:
- {from: w25, to: w24, min: -0.1915034923884651, max: -0.1915034923884651}
- {from: w15, to: w10, min: -3.1365, max: -2.1515}
- {from: w10, to: w8, min: -1.1659, max: 0.2678}
- {from: w24, to: w17, min: -0.666748073459134, max: -0.666748073459134}
cost:
  base: 1.0
  gaussians:
  - center: [120.57, 102.97]
    height: 13.87
    sigma: [25.15, 25.65]
    correlation: 0.28
  - center: [162.36, 102.73]
    height: 11.96
    sigma: [27.47, 21.06]
    correlation: -0.45
  - center: [131.17, 6.66]
    height: 10.21
    sigma: [13.68, 28.03]
    correlation: -0.05
  - center: [153.25, 156.33]
    height: 2.59
    sigma: [29.1, 24.6]
    correlation: 0.47
  - center: [177.59, 161.9]
    height: 17.97
    sigma: [16.54, 23.17]
    correlation: 0.41
  - center: [4.85, 97.11]
    height: 12.81
    sigma: [24.54, 20.86]
    correlation: -0.49
keepouts:
- - [45.71, 37.41]
  - [18.97, 32.7]
  - [26.98, 17.61]
- - [48.3, 48.23]
  - [47.88, 23.72]
  - [74.54, 37.87]
objective: {makespan_weight: 0.0}
