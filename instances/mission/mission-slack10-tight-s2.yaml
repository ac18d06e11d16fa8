name: mission-slack10-tight-s2
size: [200.0, 200.0]
units: {distance: mi, time: h}
vehicles:
- id: uav1
  start: [154.05, 29.81]
  heading: 216.0
  speed: 113.1
  turn_radius: 1.15
- id: uav2
  start: [23.49, 61.29]
  heading: 236.7
  speed: 136.4
  turn_radius: 1.09
- id: uav3
  start: [88.41, 129.12]
  heading: 152.2
  speed: 128.1
  turn_radius: 1.08
waypoints:
- id: w1
  center: [95.46, 127.1]
  radius: 1.87
  window: [2.2601, 3.1665]
  heading: [228.9, 307.8]
  forbidden_vehicles: []
- id: w2
  center: [99.18, 129.12]
  radius: 2.34
  window: [3.4408, 3.5424]
  heading: [163.9, 223.5]
  forbidden_vehicles: []
- id: w3
  center: [163.95, 167.97]
  radius: 2.36
  window: [1.9531, 2.862]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w4
  center: [99.97, 80.21]
  radius: 1.18
  window: [3.5935, 4.3785]
  heading: [0.0, 360.0]
  forbidden_vehicles: [uav2]
- id: w5
  center: [121.68, 101.91]
  radius: 2.57
  window: [1.6612, 1.7484]
  heading: [0.0, 360.0]
  forbidden_vehicles: [uav1]
- id: w6
  center: [116.67, 41.61]
  radius: 2.57
  window: [6.0912, 6.6861]
  heading: [302.4, 345.4]
  forbidden_vehicles: [uav1, uav3]
- id: w7
  center: [112.57, 96.55]
  radius: 2.63
  window: [2.9632, 3.4427]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w8
  center: [42.59, 102.06]
  radius: 1.2
  window: [0.1922, 1.0061]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w9
  center: [136.33, 118.2]
  radius: 0.71
  window: [0.4925, 1.0928]
  heading: [0.0, 360.0]
  forbidden_vehicles: [uav1]
- id: w10
  center: [24.64, 93.52]
  radius: 2.73
  window: [1.2101, 1.9218]
  heading: [32.4, 112.7]
  forbidden_vehicles: []
- id: w11
  center: [115.73, 99.61]
  radius: 2.83
  window: [1.0717, 1.8437]
  heading: [24.0, 169.2]
  forbidden_vehicles: []
- id: w12
  center: [58.48, 43.57]
  radius: 0.61
  window: [5.5596, 6.2622]
  heading: [339.5, 52.8]
  forbidden_vehicles: []
- id: w13
  center: [90.48, 66.25]
  radius: 0.74
  window: [0.4814, 1.4937]
  heading: [43.3, 96.6]
  forbidden_vehicles: []
- id: w14
  center: [50.01, 105.05]
  radius: 2.78
  window: [3.9901, 4.7406]
  heading: [285.3, 337.2]
  forbidden_vehicles: []
- id: w15
  center: [112.45, 17.68]
  radius: 2.66
  window: [0.0, 0.9168]
  heading: [161.3, 215.6]
  forbidden_vehicles: []
- id: w16
  center: [144.67, 125.13]
  radius: 2.44
  window: [1.1988, 1.9578]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w17
  center: [176.03, 153.73]
  radius: 2.46
  window: [0.8688, 1.5326]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w18
  center: [55.08, 49.5]
  radius: 2.84
  window: [4.3753, 5.0949]
  heading: [35.5, 190.7]
  forbidden_vehicles: [uav2, uav3]
- id: w19
  center: [137.55, 132.81]
  radius: 2.41
  window: [1.3986, 1.9383]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w20
  center: [93.99, 73.37]
  radius: 1.6
  window: [4.7386, 4.8481]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w21
  center: [29.58, 48.04]
  radius: 2.66
  window: [1.1741, 1.2716]
  heading: [58.3, 105.1]
  forbidden_vehicles: []
- id: w22
  center: [122.14, 54.09]
  radius: 0.77
  window: [4.4604, 5.5047]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w23
  center: [91.02, 76.02]
  radius: 2.44
  window: [2.1837, 2.8545]
  heading: [327.8, 65.2]
  forbidden_vehicles: []
- id: w24
  center: [95.39, 74.05]
  radius: 2.01
  window: [1.4036, 2.5929]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w25
  center: [161.29, 148.2]
  radius: 2.42
  window: [2.2412, 3.2997]
  heading: [115.9, 220.2]
  forbidden_vehicles: []
- id: w26
  center: [87.82, 83.83]
  radius: 2.62
  window: [2.8603, 3.7594]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w27
  center: [34.18, 89.93]
  radius: 1.98
  window: [3.5926, 4.2789]
  heading: [44.1, 175.8]
  forbidden_vehicles: []
- id: w28
  center: [125.27, 113.46]
  radius: 0.98
  window: [3.3833, 3.4577]
  heading: [145.3, 309.7]
  forbidden_vehicles: []
- id: w29
  center: [77.38, 133.09]
  radius: 2.16
  window: [3.4595, 4.0664]
  heading: [141.7, 218.3]
  forbidden_vehicles: []
- id: w30
  center: [119.13, 125.13]
  radius: 2.08
  window: [0.0917, 0.7313]
  heading: [293.9, 22.9]
  forbidden_vehicles: []
- id: w31
  center: [145.12, 126.76]
  radius: 1.04
  window: [2.9887, 3.061]
  heading: [0.0, 360.0]
  forbidden_vehicles: [uav2]
- id: w32
  center: [31.05, 130.46]
  radius: 2.64
  window: [3.5945, 4.3093]
  heading: [249.8, 8.7]
  forbidden_vehicles: []
- id: w33
  center: [153.33, 151.74]
  radius: 2.98
  window: [2.6944, 3.1942]
  heading: [130.7, 245.5]
  forbidden_vehicles: []
- id: w34
  center: [70.33, 41.47]
  radius: 1.0
  window: [4.2054, 4.279]
  heading: [177.9, 304.2]
  forbidden_vehicles: []
- id: w35
  center: [30.84, 161.51]
  radius: 1.77
  window: [1.8645, 2.3561]
  heading: [329.7, 89.5]
  forbidden_vehicles: [uav1]
- id: w36
  center: [116.79, 102.06]
  radius: 2.82
  window: [2.688, 2.7343]
  heading: [268.9, 77.7]
  forbidden_vehicles: []
- id: w37
  center: [159.85, 163.89]
  radius: 1.87
  window: [1.6413, 2.5534]
  heading: [330.2, 103.3]
  forbidden_vehicles: [uav2]
- id: w38
  center: [62.93, 180.77]
  radius: 2.09
  window: [1.9255, 2.8147]
  heading: [4.8, 76.6]
  forbidden_vehicles: []
- id: w39
  center: [76.25, 45.89]
  radius: 0.73
  window: [5.1213, 5.8955]
  heading: [149.5, 210.6]
  forbidden_vehicles: [uav1]
- id: w40
  center: [43.03, 95.74]
  radius: 1.97
  window: [0.4986, 1.3968]
  heading: [236.9, 326.1]
  forbidden_vehicles: [uav1, uav3]
- id: w41
  center: [100.58, 27.55]
  radius: 1.63
  window: [0.4486, 0.8914]
  heading: [71.1, 232.7]
  forbidden_vehicles: [uav3]
relative:
- {from: w39, to: w26, min: -2.7269, max: null}
- {from: w39, to: w32, min: -1.9359, max: -1.0624}
- {from: w11, to: w37, min: null, max: 0.9504}
- {from: w30, to: w28, min: 3.120483375912329, max: 3.120483375912329}
- {from: w20, to: w12, min: 0.5783, max: null}
- {from: w21, to: w19, min: 0.0399, max: null}
cost:
  base: 1.0
  gaussians:
  - center: [127.14, 30.08]
    height: 23.57
    sigma: [11.03, 9.06]
    correlation: -0.52
  - center: [100.42, 93.38]
    height: 24.62
    sigma: [7.32, 10.51]
    correlation: 0.04
  - center: [171.66, 190.7]
    height: 36.86
    sigma: [10.16, 4.17]
    correlation: -0.6
  - center: [34.31, 103.43]
    height: 18.98
    sigma: [5.06, 11.41]
    correlation: -0.08
  - center: [39.75, 102.31]
    height: 39.45
    sigma: [9.78, 11.4]
    correlation: -0.46
  - center: [148.21, 67.51]
    height: 20.81
    sigma: [7.65, 7.7]
    correlation: 0.35
  - center: [59.15, 92.29]
    height: 22.99
    sigma: [8.98, 8.47]
    correlation: -0.54
  - center: [170.79, 128.51]
    height: 14.56
    sigma: [7.97, 11.2]
    correlation: 0.46
  - center: [80.73, 47.65]
    height: 38.55
    sigma: [9.88, 9.31]
    correlation: -0.11
  - center: [173.04, 38.58]
    height: 34.84
    sigma: [10.4, 8.18]
    correlation: -0.16
keepouts:
- - [114.17, 184.38]
  - [119.02, 159.47]
  - [131.12, 181.31]
- - [178.29, 99.23]
  - [153.67, 96.28]
  - [173.7, 82.61]
- - [83.25, 106.08]
  - [65.09, 108.07]
  - [77.19, 96.23]
- - [168.0, 123.18]
  - [171.31, 100.97]
  - [186.12, 116.34]
objective: {makespan_weight: 0.0}
