name: mission-slack10-loose-s4
size: [200.0, 200.0]
units: {distance: mi, time: h}
vehicles:
- id: uav1
  start: [181.91, 27.9]
  heading: 218.6
  speed: 147.2
  turn_radius: 1.26
- id: uav2
  start: [44.02, 163.92]
  heading: 195.8
  speed: 118.8
  turn_radius: 1.4
- id: uav3
  start: [88.05, 149.7]
  heading: 354.3
  speed: 145.1
  turn_radius: 1.24
waypoints:
- id: w1
  center: [123.92, 129.65]
  radius: 2.9
  window: [3.828, 4.5787]
  heading: [282.0, 351.2]
  forbidden_vehicles: []
- id: w2
  center: [83.47, 135.3]
  radius: 2.06
  window: [2.1231, 2.565]
  heading: [91.2, 209.8]
  forbidden_vehicles: []
- id: w3
  center: [113.55, 172.32]
  radius: 1.12
  window: [1.0005, 1.7058]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w4
  center: [120.82, 163.58]
  radius: 2.11
  window: [1.6857, 2.3451]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w5
  center: [129.4, 26.71]
  radius: 0.51
  window: [1.321, 1.7839]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w6
  center: [104.11, 154.18]
  radius: 2.25
  window: [0.2312, 0.7201]
  heading: [0.0, 360.0]
  forbidden_vehicles: [uav1, uav3]
- id: w7
  center: [32.29, 173.12]
  radius: 2.38
  window: [3.141, 3.675]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w8
  center: [110.3, 162.89]
  radius: 2.8
  window: [3.6513, 4.2864]
  heading: [146.8, 224.5]
  forbidden_vehicles: [uav1, uav2]
- id: w9
  center: [177.91, 147.65]
  radius: 1.9
  window: [2.2072, 2.9392]
  heading: [74.3, 120.9]
  forbidden_vehicles: []
- id: w10
  center: [40.68, 122.53]
  radius: 1.49
  window: [4.2954, 4.5422]
  heading: [0.0, 360.0]
  forbidden_vehicles: [uav1]
- id: w11
  center: [65.74, 173.98]
  radius: 2.84
  window: [3.6056, 3.6857]
  heading: [62.5, 206.4]
  forbidden_vehicles: []
- id: w12
  center: [73.04, 151.43]
  radius: 1.05
  window: [3.054, 3.5488]
  heading: [346.6, 36.3]
  forbidden_vehicles: []
- id: w13
  center: [116.69, 165.09]
  radius: 2.04
  window: [3.3871, 3.9508]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w14
  center: [118.32, 155.24]
  radius: 1.57
  window: [5.1808, 5.8983]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w15
  center: [141.07, 42.99]
  radius: 1.24
  window: [0.9126, 1.0157]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w16
  center: [151.1, 166.61]
  radius: 1.5
  window: [0.3316, 1.0184]
  heading: [74.7, 164.2]
  forbidden_vehicles: []
- id: w17
  center: [97.91, 156.4]
  radius: 1.05
  window: [1.8104, 2.1814]
  heading: [0.0, 360.0]
  forbidden_vehicles: [uav3]
- id: w18
  center: [149.9, 26.36]
  radius: 1.35
  window: [1.1139, 2.0509]
  heading: [352.9, 65.7]
  forbidden_vehicles: []
- id: w19
  center: [151.14, 122.12]
  radius: 0.59
  window: [4.1881, 4.7389]
  heading: [308.3, 73.8]
  forbidden_vehicles: []
- id: w20
  center: [46.25, 143.75]
  radius: 2.58
  window: [2.9769, 3.0461]
  heading: [1.3, 149.3]
  forbidden_vehicles: [uav1]
- id: w21
  center: [108.34, 170.32]
  radius: 0.73
  window: [0.6959, 1.3889]
  heading: [182.9, 219.0]
  forbidden_vehicles: [uav2]
- id: w22
  center: [138.28, 148.9]
  radius: 2.16
  window: [0.6695, 1.0876]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w23
  center: [140.16, 151.09]
  radius: 2.26
  window: [2.1891, 2.6725]
  heading: [327.1, 120.2]
  forbidden_vehicles: []
- id: w24
  center: [71.92, 165.4]
  radius: 1.34
  window: [3.9505, 4.8099]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w25
  center: [132.84, 166.5]
  radius: 1.79
  window: [2.9026, 3.3967]
  heading: [146.8, 194.2]
  forbidden_vehicles: []
- id: w26
  center: [98.5, 142.91]
  radius: 2.1
  window: [4.4267, 5.045]
  heading: [0.0, 360.0]
  forbidden_vehicles: [uav3]
- id: w27
  center: [138.57, 105.14]
  radius: 0.53
  window: [2.0822, 2.5368]
  heading: [0.0, 360.0]
  forbidden_vehicles: [uav2, uav3]
- id: w28
  center: [44.75, 158.75]
  radius: 1.03
  window: [3.6496, 4.3907]
  heading: [142.0, 297.8]
  forbidden_vehicles: []
- id: w29
  center: [106.37, 148.33]
  radius: 1.88
  window: [1.7819, 2.6067]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w30
  center: [138.03, 59.74]
  radius: 2.63
  window: [0.6501, 1.0157]
  heading: [220.7, 12.1]
  forbidden_vehicles: []
- id: w31
  center: [78.81, 148.22]
  radius: 1.75
  window: [3.7299, 3.82]
  heading: [288.8, 348.3]
  forbidden_vehicles: []
- id: w32
  center: [104.31, 145.06]
  radius: 1.78
  window: [2.3741, 3.0914]
  heading: [82.6, 258.2]
  forbidden_vehicles: [uav3]
- id: w33
  center: [79.06, 175.75]
  radius: 1.4
  window: [2.8075, 3.4556]
  heading: [108.6, 283.0]
  forbidden_vehicles: []
- id: w34
  center: [139.38, 137.58]
  radius: 1.58
  window: [0.9979, 1.6597]
  heading: [110.9, 272.6]
  forbidden_vehicles: [uav1, uav3]
- id: w35
  center: [120.23, 25.0]
  radius: 2.57
  window: [0.2909, 0.6942]
  heading: [103.1, 223.3]
  forbidden_vehicles: []
- id: w36
  center: [166.58, 127.57]
  radius: 1.04
  window: [0.8023, 1.8071]
  heading: [95.4, 245.5]
  forbidden_vehicles: []
- id: w37
  center: [95.56, 175.36]
  radius: 2.98
  window: [2.9976, 3.6896]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w38
  center: [100.23, 164.45]
  radius: 1.83
  window: [4.6716, 4.7379]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w39
  center: [156.31, 81.97]
  radius: 2.95
  window: [1.9811, 2.5115]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w40
  center: [148.36, 149.0]
  radius: 1.31
  window: [5.0052, 5.748]
  heading: [65.4, 139.8]
  forbidden_vehicles: [uav1, uav3]
- id: w41
  center: [148.44, 150.87]
  radius: 2.56
  window: [0.0, 0.7453]
  heading: [296.6, 95.9]
  forbidden_vehicles: []
relative:
- {from: w16, to: w41, min: null, max: 0.0935}
- {from: w25, to: w8, min: 0.5641, max: null}
- {from: w24, to: w32, min: -2.1287, max: null}
- {from: w14, to: w8, min: null, max: -1.1262}
- {from: w21, to: w9, min: 1.3429, max: null}
- {from: w5, to: w6, min: -1.1683, max: null}
cost:
  base: 1.0
  gaussians:
  - center: [68.71, 52.4]
    height: 3.36
    sigma: [45.91, 57.57]
    correlation: -0.16
  - center: [29.26, 177.02]
    height: 4.85
    sigma: [46.96, 32.53]
    correlation: 0.02
  - center: [41.58, 72.42]
    height: 2.75
    sigma: [31.97, 45.75]
    correlation: 0.03
  - center: [53.83, 22.6]
    height: 3.44
    sigma: [50.32, 59.62]
    correlation: 0.15
  - center: [42.51, 41.93]
    height: 1.06
    sigma: [32.87, 54.81]
    correlation: -0.56
  - center: [93.79, 41.2]
    height: 3.6
    sigma: [53.75, 46.98]
    correlation: 0.25
  - center: [8.49, 20.38]
    height: 1.24
    sigma: [37.91, 30.67]
    correlation: 0.3
  - center: [170.89, 153.47]
    height: 2.07
    sigma: [42.58, 49.72]
    correlation: -0.39
  - center: [64.98, 139.78]
    height: 2.99
    sigma: [41.73, 36.86]
    correlation: 0.35
  - center: [63.82, 84.64]
    height: 3.24
    sigma: [35.82, 57.13]
    correlation: -0.22
keepouts:
- - [92.74, 114.52]
  - [93.24, 81.89]
  - [112.57, 102.37]
- - [155.63, 103.88]
  - [174.82, 89.62]
  - [176.55, 107.8]
- - [59.24, 42.59]
  - [57.51, 71.31]
  - [30.27, 49.2]
- - [73.63, 77.96]
  - [56.47, 89.02]
  - [57.95, 73.93]
objective: {makespan_weight: 0.0}
