name: mission-slack50-loose-s23
size: [200.0, 200.0]
units: {distance: mi, time: h}
vehicles:
- id: uav1
  start: [36.13, 33.56]
  heading: 235.2
  speed: 134.7
  turn_radius: 1.32
- id: uav2
  start: [51.5, 137.25]
  heading: 169.5
  speed: 142.7
  turn_radius: 1.1
- id: uav3
  start: [24.98, 92.2]
  heading: 108.5
  speed: 120.8
  turn_radius: 1.17
waypoints:
- id: w1
  center: [133.34, 51.75]
  radius: 2.18
  window: [6.549, 7.0805]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w2
  center: [40.58, 103.26]
  radius: 2.66
  window: [3.1813, 6.7961]
  heading: [48.9, 185.6]
  forbidden_vehicles: []
- id: w3
  center: [140.21, 54.89]
  radius: 2.55
  window: [0.0, 6.3008]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w4
  center: [78.63, 158.47]
  radius: 1.19
  window: [5.4649, 5.8226]
  heading: [272.3, 338.1]
  forbidden_vehicles: []
- id: w5
  center: [125.19, 81.57]
  radius: 1.51
  window: [0.9281, 4.126]
  heading: [25.6, 184.8]
  forbidden_vehicles: []
- id: w6
  center: [98.94, 180.13]
  radius: 1.03
  window: [4.0634, 8.8219]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w7
  center: [63.05, 131.2]
  radius: 1.85
  window: [0.0, 2.5911]
  heading: [334.7, 142.0]
  forbidden_vehicles: []
- id: w8
  center: [34.14, 99.72]
  radius: 1.6
  window: [0.0, 2.0413]
  heading: [349.3, 153.6]
  forbidden_vehicles: []
- id: w9
  center: [74.84, 83.65]
  radius: 0.65
  window: [6.9351, 7.4441]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w10
  center: [134.21, 48.67]
  radius: 0.56
  window: [2.2285, 6.1844]
  heading: [264.0, 12.0]
  forbidden_vehicles: [uav1]
- id: w11
  center: [132.8, 184.11]
  radius: 1.37
  window: [3.7245, 7.3509]
  heading: [0.0, 360.0]
  forbidden_vehicles: [uav3]
- id: w12
  center: [115.36, 61.73]
  radius: 2.27
  window: [3.5663, 4.2389]
  heading: [120.1, 230.8]
  forbidden_vehicles: []
- id: w13
  center: [68.76, 87.41]
  radius: 1.13
  window: [3.3806, 5.918]
  heading: [115.7, 161.6]
  forbidden_vehicles: []
- id: w14
  center: [122.66, 94.02]
  radius: 1.3
  window: [3.4169, 8.7927]
  heading: [154.5, 327.2]
  forbidden_vehicles: []
- id: w15
  center: [140.55, 61.68]
  radius: 1.58
  window: [0.0, 2.027]
  heading: [0.0, 360.0]
  forbidden_vehicles: [uav1]
- id: w16
  center: [87.6, 76.81]
  radius: 2.58
  window: [0.3785, 0.7706]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w17
  center: [152.92, 52.56]
  radius: 1.66
  window: [4.0717, 10.1137]
  heading: [0.0, 360.0]
  forbidden_vehicles: [uav1, uav2]
- id: w18
  center: [148.77, 102.41]
  radius: 2.69
  window: [1.3673, 4.3683]
  heading: [159.9, 251.4]
  forbidden_vehicles: []
- id: w19
  center: [151.84, 51.84]
  radius: 1.85
  window: [4.8328, 8.1804]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w20
  center: [125.14, 86.15]
  radius: 1.78
  window: [4.9588, 8.0359]
  heading: [255.2, 359.3]
  forbidden_vehicles: []
- id: w21
  center: [99.65, 73.49]
  radius: 1.36
  window: [0.0, 2.6191]
  heading: [308.6, 92.1]
  forbidden_vehicles: []
- id: w22
  center: [182.65, 139.4]
  radius: 2.79
  window: [0.382, 3.2732]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w23
  center: [176.49, 101.0]
  radius: 1.18
  window: [0.0, 2.9625]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w24
  center: [49.27, 165.15]
  radius: 2.85
  window: [0.9135, 4.8341]
  heading: [0.0, 360.0]
  forbidden_vehicles: [uav2, uav3]
- id: w25
  center: [41.32, 187.59]
  radius: 0.75
  window: [0.9427, 6.0984]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w26
  center: [64.18, 71.69]
  radius: 1.23
  window: [5.862, 10.4352]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w27
  center: [134.4, 104.25]
  radius: 1.35
  window: [0.3594, 4.7291]
  heading: [0.0, 360.0]
  forbidden_vehicles: [uav1, uav2]
- id: w28
  center: [106.89, 182.14]
  radius: 2.8
  window: [0.0, 3.6347]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w29
  center: [69.0, 135.46]
  radius: 0.95
  window: [4.8969, 5.3339]
  heading: [328.1, 93.3]
  forbidden_vehicles: []
- id: w30
  center: [103.49, 178.76]
  radius: 2.61
  window: [0.0, 3.6481]
  heading: [279.6, 4.6]
  forbidden_vehicles: []
- id: w31
  center: [86.57, 144.99]
  radius: 1.92
  window: [0.0, 5.5833]
  heading: [0.0, 360.0]
  forbidden_vehicles: [uav3]
- id: w32
  center: [113.1, 145.11]
  radius: 2.83
  window: [0.0, 4.2084]
  heading: [17.6, 186.1]
  forbidden_vehicles: [uav1, uav2]
- id: w33
  center: [116.65, 132.93]
  radius: 2.17
  window: [1.6034, 3.7666]
  heading: [268.1, 302.5]
  forbidden_vehicles: []
- id: w34
  center: [56.99, 178.9]
  radius: 0.81
  window: [0.0, 2.9177]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w35
  center: [109.65, 126.27]
  radius: 2.02
  window: [5.4941, 5.8537]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w36
  center: [113.83, 130.07]
  radius: 0.72
  window: [0.0, 4.2427]
  heading: [305.2, 119.7]
  forbidden_vehicles: []
- id: w37
  center: [151.32, 108.34]
  radius: 1.17
  window: [0.8097, 1.1219]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w38
  center: [168.48, 51.39]
  radius: 0.99
  window: [0.0, 3.8527]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w39
  center: [72.23, 185.95]
  radius: 1.6
  window: [3.0027, 7.8644]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w40
  center: [42.22, 96.09]
  radius: 0.95
  window: [6.4598, 8.9262]
  heading: [104.1, 184.8]
  forbidden_vehicles: []
- id: w41
  center: [67.86, 154.9]
  radius: 1.88
  window: [0.25, 4.967]
  heading: [235.2, 47.3]
  forbidden_vehicles: []
relative:
- {from: w9, to: w5, min: -4.340810011337306, max: -4.340810011337306}
- {from: w3, to: w16, min: null, max: 0.2821}
- {from: w12, to: w4, min: 1.8124335393471585, max: 1.8124335393471585}
- {from: w20, to: w9, min: -1.2477, max: 1.9611}
- {from: w10, to: w40, min: 4.000791972966384, max: 4.000791972966384}
- {from: w23, to: w1, min: 5.081627944074311, max: 5.081627944074311}
cost:
  base: 1.0
  gaussians:
  - center: [6.17, 29.89]
    height: 3.54
    sigma: [40.5, 55.21]
    correlation: -0.54
  - center: [17.65, 140.47]
    height: 3.97
    sigma: [47.65, 53.45]
    correlation: 0.43
  - center: [104.97, 142.93]
    height: 3.42
    sigma: [33.29, 50.97]
    correlation: 0.39
  - center: [40.01, 130.68]
    height: 2.71
    sigma: [44.77, 49.1]
    correlation: -0.45
  - center: [191.68, 1.0]
    height: 4.75
    sigma: [47.42, 41.61]
    correlation: 0.15
  - center: [100.02, 80.62]
    height: 4.17
    sigma: [31.18, 31.83]
    correlation: -0.37
  - center: [93.43, 51.26]
    height: 1.07
    sigma: [46.29, 51.08]
    correlation: 0.13
  - center: [25.05, 142.26]
    height: 3.07
    sigma: [50.4, 32.54]
    correlation: 0.51
  - center: [86.62, 197.76]
    height: 2.12
    sigma: [33.12, 47.5]
    correlation: -0.59
  - center: [110.84, 84.46]
    height: 3.5
    sigma: [31.6, 47.03]
    correlation: -0.59
keepouts:
- - [76.75, 98.29]
  - [95.36, 104.6]
  - [74.11, 120.0]
- - [16.41, 143.84]
  - [31.44, 153.37]
  - [17.46, 160.07]
- - [143.92, 150.56]
  - [125.23, 150.18]
  - [136.84, 133.41]
- - [101.31, 40.17]
  - [99.52, 13.9]
  - [117.44, 24.24]
objective: {makespan_weight: 0.0}
