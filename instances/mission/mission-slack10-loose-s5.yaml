name: mission-slack10-loose-s5
size: [200.0, 200.0]
units: {distance: mi, time: h}
vehicles:
- id: uav1
  start: [102.64, 63.16]
  heading: 19.4
  speed: 140.3
  turn_radius: 1.4
- id: uav2
  start: [21.79, 22.39]
  heading: 359.7
  speed: 119.2
  turn_radius: 1.2
- id: uav3
  start: [88.81, 181.56]
  heading: 323.2
  speed: 132.6
  turn_radius: 1.12
waypoints:
- id: w1
  center: [67.4, 129.06]
  radius: 2.54
  window: [2.272, 3.0791]
  heading: [218.8, 35.1]
  forbidden_vehicles: []
- id: w2
  center: [91.97, 65.91]
  radius: 1.93
  window: [2.8023, 3.508]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w3
  center: [55.42, 79.02]
  radius: 1.72
  window: [0.15, 0.7984]
  heading: [40.9, 98.4]
  forbidden_vehicles: []
- id: w4
  center: [62.8, 163.51]
  radius: 1.97
  window: [1.1424, 2.4564]
  heading: [61.3, 178.9]
  forbidden_vehicles: [uav1, uav3]
- id: w5
  center: [104.9, 107.34]
  radius: 1.8
  window: [1.2131, 1.3149]
  heading: [93.6, 162.0]
  forbidden_vehicles: []
- id: w6
  center: [48.78, 70.69]
  radius: 1.9
  window: [6.0805, 6.9455]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w7
  center: [44.53, 34.82]
  radius: 1.6
  window: [3.7065, 4.6706]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w8
  center: [43.85, 130.56]
  radius: 1.67
  window: [4.2746, 4.7761]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w9
  center: [77.07, 99.5]
  radius: 2.9
  window: [2.3622, 3.4566]
  heading: [256.6, 4.5]
  forbidden_vehicles: []
- id: w10
  center: [44.74, 99.4]
  radius: 1.96
  window: [0.6817, 0.7524]
  heading: [204.2, 260.0]
  forbidden_vehicles: []
- id: w11
  center: [59.22, 125.11]
  radius: 0.52
  window: [0.0463, 0.89]
  heading: [133.7, 273.2]
  forbidden_vehicles: []
- id: w12
  center: [58.81, 42.12]
  radius: 0.91
  window: [6.4458, 7.7536]
  heading: [9.0, 157.1]
  forbidden_vehicles: []
- id: w13
  center: [38.89, 87.71]
  radius: 0.77
  window: [0.5828, 0.7039]
  heading: [37.4, 201.6]
  forbidden_vehicles: [uav2]
- id: w14
  center: [77.32, 106.01]
  radius: 1.64
  window: [3.2864, 4.0154]
  heading: [12.0, 121.8]
  forbidden_vehicles: [uav3]
- id: w15
  center: [48.14, 184.19]
  radius: 2.44
  window: [1.8796, 2.5806]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w16
  center: [63.2, 53.34]
  radius: 1.67
  window: [5.5285, 5.6278]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w17
  center: [91.76, 130.08]
  radius: 1.83
  window: [2.0137, 2.6533]
  heading: [0.0, 360.0]
  forbidden_vehicles: [uav1, uav2]
- id: w18
  center: [48.85, 13.91]
  radius: 2.21
  window: [6.5613, 7.3153]
  heading: [0.0, 360.0]
  forbidden_vehicles: [uav1]
- id: w19
  center: [19.25, 23.19]
  radius: 2.67
  window: [3.1604, 4.2635]
  heading: [0.0, 360.0]
  forbidden_vehicles: [uav2]
- id: w20
  center: [68.08, 63.55]
  radius: 0.86
  window: [5.6913, 6.6489]
  heading: [118.8, 185.4]
  forbidden_vehicles: []
- id: w21
  center: [26.11, 50.22]
  radius: 1.55
  window: [4.8329, 5.5207]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w22
  center: [34.3, 71.7]
  radius: 0.99
  window: [3.0917, 4.0386]
  heading: [170.1, 339.2]
  forbidden_vehicles: []
- id: w23
  center: [16.58, 77.04]
  radius: 1.62
  window: [1.7017, 2.2676]
  heading: [250.9, 334.9]
  forbidden_vehicles: []
- id: w24
  center: [32.87, 84.13]
  radius: 0.88
  window: [4.3476, 5.0621]
  heading: [213.8, 312.8]
  forbidden_vehicles: [uav1]
- id: w25
  center: [24.98, 64.57]
  radius: 1.72
  window: [1.0445, 1.1366]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w26
  center: [102.88, 76.27]
  radius: 0.5
  window: [2.5054, 3.6221]
  heading: [0.0, 360.0]
  forbidden_vehicles: [uav3]
- id: w27
  center: [84.55, 63.54]
  radius: 1.89
  window: [0.0, 0.6303]
  heading: [126.1, 165.7]
  forbidden_vehicles: []
- id: w28
  center: [72.79, 55.89]
  radius: 1.08
  window: [4.2686, 5.1186]
  heading: [131.0, 288.3]
  forbidden_vehicles: [uav1, uav2]
- id: w29
  center: [20.63, 145.71]
  radius: 2.53
  window: [1.4009, 1.4392]
  heading: [240.0, 1.7]
  forbidden_vehicles: []
- id: w30
  center: [49.52, 111.88]
  radius: 1.72
  window: [2.5202, 3.5459]
  heading: [234.5, 283.5]
  forbidden_vehicles: []
- id: w31
  center: [70.83, 76.72]
  radius: 2.31
  window: [2.2154, 2.765]
  heading: [8.8, 180.5]
  forbidden_vehicles: []
- id: w32
  center: [83.97, 160.3]
  radius: 2.14
  window: [2.2519, 2.6409]
  heading: [77.5, 134.2]
  forbidden_vehicles: []
- id: w33
  center: [42.49, 60.34]
  radius: 1.04
  window: [1.9048, 2.9837]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w34
  center: [66.73, 156.45]
  radius: 0.87
  window: [2.6236, 3.1298]
  heading: [206.0, 329.3]
  forbidden_vehicles: []
- id: w35
  center: [87.81, 52.78]
  radius: 1.05
  window: [3.9947, 5.0193]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w36
  center: [65.96, 136.85]
  radius: 0.77
  window: [3.3446, 4.5461]
  heading: [89.2, 143.7]
  forbidden_vehicles: []
- id: w37
  center: [108.45, 90.94]
  radius: 1.71
  window: [1.2288, 2.0912]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w38
  center: [99.71, 97.01]
  radius: 1.39
  window: [0.9028, 1.26]
  heading: [241.4, 46.1]
  forbidden_vehicles: []
- id: w39
  center: [73.45, 83.94]
  radius: 2.5
  window: [6.8165, 7.9505]
  heading: [65.5, 102.2]
  forbidden_vehicles: []
- id: w40
  center: [56.98, 73.77]
  radius: 2.74
  window: [1.2661, 1.3881]
  heading: [349.6, 91.3]
  forbidden_vehicles: []
- id: w41
  center: [35.02, 135.16]
  radius: 1.18
  window: [0.5374, 1.4872]
  heading: [54.7, 101.1]
  forbidden_vehicles: []
relative:
- {from: w12, to: w38, min: -6.027875520623958, max: -6.027875520623958}
- {from: w33, to: w20, min: null, max: 4.0057}
- {from: w27, to: w33, min: null, max: 2.8073}
- {from: w27, to: w8, min: 4.1559, max: 4.3372}
- {from: w4, to: w24, min: 2.5523, max: null}
- {from: w33, to: w2, min: 0.8314, max: 1.4537}
cost:
  base: 1.0
  gaussians:
  - center: [5.9, 103.1]
    height: 2.47
    sigma: [42.8, 51.84]
    correlation: 0.41
  - center: [192.51, 155.95]
    height: 4.28
    sigma: [58.1, 41.54]
    correlation: -0.19
  - center: [5.55, 90.75]
    height: 1.23
    sigma: [36.42, 42.38]
    correlation: -0.11
  - center: [152.98, 92.72]
    height: 3.83
    sigma: [30.68, 51.63]
    correlation: 0.31
  - center: [2.51, 70.19]
    height: 3.55
    sigma: [34.12, 54.18]
    correlation: 0.57
  - center: [156.7, 123.92]
    height: 4.13
    sigma: [58.15, 58.66]
    correlation: -0.2
  - center: [129.46, 18.86]
    height: 4.66
    sigma: [31.74, 38.62]
    correlation: 0.09
  - center: [44.64, 84.22]
    height: 2.4
    sigma: [50.0, 45.54]
    correlation: 0.4
  - center: [124.23, 144.19]
    height: 1.06
    sigma: [50.27, 57.31]
    correlation: -0.44
  - center: [156.66, 156.94]
    height: 1.33
    sigma: [48.45, 39.34]
    correlation: -0.16
keepouts:
- - [146.77, 74.91]
  - [168.23, 81.2]
  - [152.22, 94.57]
- - [165.39, 41.02]
  - [168.64, 68.07]
  - [146.68, 53.91]
- - [170.64, 99.51]
  - [176.61, 112.18]
  - [163.58, 112.12]
- - [131.32, 112.21]
  - [135.3, 129.91]
  - [120.19, 122.17]
objective: {makespan_weight: 0.0}
