name: mission-slack10-loose-s7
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
waypoints:
- id: w1
  center: [109.04, 45.42]
  radius: 2.26
  window: [6.8228, 7.7495]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w2
  center: [129.12, 45.35]
  radius: 2.17
  window: [2.0205, 2.7661]
  heading: [254.3, 68.1]
  forbidden_vehicles: []
- id: w3
  center: [82.99, 107.07]
  radius: 2.3
  window: [4.9901, 5.0837]
  heading: [0.0, 360.0]
  forbidden_vehicles: [uav1, uav3]
- id: w4
  center: [106.23, 61.71]
  radius: 2.08
  window: [4.3233, 4.8525]
  heading: [0.0, 360.0]
  forbidden_vehicles: [uav2, uav3]
- id: w5
  center: [87.19, 124.64]
  radius: 2.27
  window: [0.8817, 1.9998]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w6
  center: [71.71, 33.87]
  radius: 1.52
  window: [3.3151, 4.0918]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w7
  center: [73.07, 96.8]
  radius: 1.35
  window: [3.5774, 4.5763]
  heading: [0.0, 360.0]
  forbidden_vehicles: [uav2, uav3]
- id: w8
  center: [61.39, 41.27]
  radius: 2.65
  window: [3.6182, 4.6337]
  heading: [24.1, 81.7]
  forbidden_vehicles: []
- id: w9
  center: [118.64, 63.3]
  radius: 1.58
  window: [6.6734, 7.5112]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w10
  center: [187.18, 159.38]
  radius: 1.44
  window: [5.4642, 6.19]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w11
  center: [55.43, 76.77]
  radius: 1.74
  window: [2.1677, 3.2063]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w12
  center: [126.38, 22.86]
  radius: 1.43
  window: [1.2805, 2.4204]
  heading: [207.9, 348.0]
  forbidden_vehicles: []
- id: w13
  center: [77.8, 84.87]
  radius: 0.66
  window: [4.4699, 5.3427]
  heading: [36.8, 138.4]
  forbidden_vehicles: []
- id: w14
  center: [48.93, 41.28]
  radius: 1.01
  window: [0.3232, 0.7982]
  heading: [266.6, 52.5]
  forbidden_vehicles: [uav1]
- id: w15
  center: [93.51, 133.53]
  radius: 1.3
  window: [1.5795, 2.6042]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w16
  center: [98.27, 26.52]
  radius: 1.36
  window: [1.369, 1.9935]
  heading: [0.0, 360.0]
  forbidden_vehicles: [uav1, uav2]
- id: w17
  center: [69.53, 66.57]
  radius: 1.21
  window: [3.8795, 3.9453]
  heading: [277.0, 15.8]
  forbidden_vehicles: []
- id: w18
  center: [80.56, 128.08]
  radius: 2.48
  window: [0.3292, 1.3292]
  heading: [68.5, 237.2]
  forbidden_vehicles: []
- id: w19
  center: [93.41, 22.45]
  radius: 0.62
  window: [4.0739, 5.0351]
  heading: [0.0, 360.0]
  forbidden_vehicles: [uav1]
- id: w20
  center: [48.64, 82.65]
  radius: 0.58
  window: [0.2935, 1.3186]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w21
  center: [147.26, 105.63]
  radius: 2.88
  window: [5.0949, 5.8115]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w22
  center: [159.54, 126.55]
  radius: 2.63
  window: [5.4376, 5.4848]
  heading: [337.3, 74.6]
  forbidden_vehicles: []
- id: w23
  center: [70.75, 122.18]
  radius: 2.75
  window: [3.0149, 3.7589]
  heading: [35.1, 86.6]
  forbidden_vehicles: []
- id: w24
  center: [147.68, 65.78]
  radius: 1.03
  window: [2.4543, 3.2223]
  heading: [0.0, 360.0]
  forbidden_vehicles: [uav3]
- id: w25
  center: [80.42, 135.25]
  radius: 0.59
  window: [2.708, 2.7968]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w26
  center: [127.89, 150.36]
  radius: 2.07
  window: [0.0, 0.8644]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w27
  center: [125.97, 60.97]
  radius: 2.31
  window: [3.1851, 3.3107]
  heading: [160.9, 300.6]
  forbidden_vehicles: []
- id: w28
  center: [81.67, 51.46]
  radius: 2.65
  window: [4.1969, 4.6562]
  heading: [251.3, 307.4]
  forbidden_vehicles: []
- id: w29
  center: [108.25, 36.6]
  radius: 1.04
  window: [4.0932, 5.0036]
  heading: [19.8, 68.6]
  forbidden_vehicles: []
- id: w30
  center: [85.61, 161.61]
  radius: 2.51
  window: [3.0232, 3.8147]
  heading: [199.1, 284.6]
  forbidden_vehicles: [uav2, uav3]
- id: w31
  center: [114.45, 145.93]
  radius: 2.53
  window: [1.3206, 1.8174]
  heading: [26.3, 79.4]
  forbidden_vehicles: []
- id: w32
  center: [61.02, 136.33]
  radius: 2.88
  window: [2.7074, 3.7587]
  heading: [153.3, 303.8]
  forbidden_vehicles: [uav2]
- id: w33
  center: [95.56, 43.59]
  radius: 1.73
  window: [0.7986, 1.479]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w34
  center: [106.09, 43.02]
  radius: 1.18
  window: [1.1655, 1.8379]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w35
  center: [157.66, 117.43]
  radius: 0.75
  window: [5.7816, 6.6202]
  heading: [207.2, 266.1]
  forbidden_vehicles: []
- id: w36
  center: [50.03, 102.51]
  radius: 0.68
  window: [0.4886, 1.4591]
  heading: [239.9, 323.0]
  forbidden_vehicles: []
- id: w37
  center: [81.64, 85.7]
  radius: 0.79
  window: [2.1505, 2.9485]
  heading: [29.8, 128.3]
  forbidden_vehicles: []
- id: w38
  center: [86.84, 71.49]
  radius: 0.91
  window: [0.4572, 0.5061]
  heading: [115.9, 199.4]
  forbidden_vehicles: []
- id: w39
  center: [60.54, 91.61]
  radius: 0.58
  window: [2.1334, 3.0902]
  heading: [94.9, 258.0]
  forbidden_vehicles: []
- id: w40
  center: [82.96, 58.96]
  radius: 2.34
  window: [1.5792, 2.7543]
  heading: [26.0, 162.9]
  forbidden_vehicles: [uav2]
- id: w41
  center: [115.68, 35.4]
  radius: 2.24
  window: [2.6765, 2.7299]
  heading: [0.0, 360.0]
  forbidden_vehicles: [uav3]
relative:
- {from: w34, to: w14, min: -1.3671, max: null}
- {from: w41, to: w25, min: -0.1013, max: 0.6346}
- {from: w34, to: w2, min: -0.1449, max: 0.7885}
- {from: w24, to: w30, min: 0.3724, max: 1.3435}
- {from: w33, to: w2, min: null, max: 1.5246}
- {from: w12, to: w30, min: 1.8352587035262706, max: 1.8352587035262706}
cost:
  base: 1.0
  gaussians:
  - center: [12.21, 150.8]
    height: 3.26
    sigma: [50.16, 54.07]
    correlation: -0.32
  - center: [46.75, 55.58]
    height: 2.22
    sigma: [52.82, 41.23]
    correlation: -0.21
  - center: [127.26, 37.31]
    height: 1.43
    sigma: [50.91, 52.69]
    correlation: -0.24
  - center: [127.21, 6.82]
    height: 2.62
    sigma: [47.34, 37.6]
    correlation: -0.18
  - center: [121.91, 117.98]
    height: 1.62
    sigma: [51.2, 32.4]
    correlation: 0.56
  - center: [40.47, 50.71]
    height: 1.8
    sigma: [59.74, 38.6]
    correlation: 0.13
  - center: [198.13, 190.01]
    height: 1.17
    sigma: [45.64, 48.04]
    correlation: 0.24
  - center: [67.18, 65.58]
    height: 1.02
    sigma: [31.06, 46.5]
    correlation: -0.51
  - center: [40.5, 66.65]
    height: 1.28
    sigma: [30.93, 57.81]
    correlation: -0.08
  - center: [40.98, 141.69]
    height: 1.04
    sigma: [37.35, 58.82]
    correlation: 0.48
keepouts:
- - [103.75, 168.27]
  - [121.16, 171.53]
  - [109.86, 189.96]
- - [92.06, 83.46]
  - [112.79, 89.73]
  - [101.68, 111.24]
- - [54.58, 149.96]
  - [38.79, 160.2]
  - [36.18, 144.84]
- - [117.11, 116.5]
  - [125.23, 101.64]
  - [130.54, 115.73]
objective: {makespan_weight: 0.0}
