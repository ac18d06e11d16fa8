name: mission-slack50-loose-s21
size: [200.0, 200.0]
units: {distance: mi, time: h}
vehicles:
- id: uav1
  start: [136.09, 29.32]
  heading: 227.1
  speed: 139.1
  turn_radius: 1.3
- id: uav2
  start: [33.33, 178.82]
  heading: 243.4
  speed: 149.0
  turn_radius: 1.21
- id: uav3
  start: [184.75, 50.03]
  heading: 307.4
  speed: 109.9
  turn_radius: 1.34
waypoints:
- id: w1
  center: [174.47, 129.69]
  radius: 1.42
  window: [0.0, 2.7218]
  heading: [190.5, 299.4]
  forbidden_vehicles: [uav3]
- id: w2
  center: [84.04, 185.4]
  radius: 0.64
  window: [0.0, 2.1896]
  heading: [0.0, 360.0]
  forbidden_vehicles: [uav1, uav3]
- id: w3
  center: [182.25, 61.15]
  radius: 1.88
  window: [0.3071, 4.0043]
  heading: [81.3, 187.8]
  forbidden_vehicles: []
- id: w4
  center: [159.8, 67.3]
  radius: 0.84
  window: [1.452, 6.1438]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w5
  center: [64.29, 163.63]
  radius: 2.98
  window: [1.066, 6.0801]
  heading: [237.6, 329.2]
  forbidden_vehicles: []
- id: w6
  center: [161.28, 98.29]
  radius: 1.16
  window: [0.0, 3.1074]
  heading: [72.5, 146.4]
  forbidden_vehicles: []
- id: w7
  center: [99.31, 103.69]
  radius: 1.89
  window: [1.7929, 3.8329]
  heading: [115.8, 237.2]
  forbidden_vehicles: []
- id: w8
  center: [149.97, 78.15]
  radius: 1.74
  window: [1.2949, 4.2097]
  heading: [120.6, 202.9]
  forbidden_vehicles: []
- id: w9
  center: [14.71, 116.67]
  radius: 1.98
  window: [3.7657, 8.3499]
  heading: [249.0, 284.7]
  forbidden_vehicles: []
- id: w10
  center: [159.22, 45.29]
  radius: 0.61
  window: [0.2582, 0.4877]
  heading: [13.5, 193.0]
  forbidden_vehicles: []
- id: w11
  center: [41.18, 56.39]
  radius: 1.25
  window: [5.3594, 7.4777]
  heading: [257.4, 39.2]
  forbidden_vehicles: [uav2]
- id: w12
  center: [58.81, 129.97]
  radius: 1.91
  window: [2.2031, 5.7869]
  heading: [237.8, 273.8]
  forbidden_vehicles: []
- id: w13
  center: [37.62, 144.78]
  radius: 1.28
  window: [2.2796, 2.5814]
  heading: [250.5, 10.2]
  forbidden_vehicles: []
- id: w14
  center: [35.38, 92.7]
  radius: 2.31
  window: [0.0517, 4.2686]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w15
  center: [76.76, 110.36]
  radius: 1.0
  window: [0.9228, 4.4363]
  heading: [307.6, 114.2]
  forbidden_vehicles: []
- id: w16
  center: [154.56, 22.6]
  radius: 1.8
  window: [0.0, 3.4436]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w17
  center: [34.3, 126.67]
  radius: 1.08
  window: [1.1353, 4.9924]
  heading: [0.0, 360.0]
  forbidden_vehicles: [uav1]
- id: w18
  center: [33.68, 130.64]
  radius: 2.97
  window: [3.1391, 6.1382]
  heading: [91.2, 229.7]
  forbidden_vehicles: []
- id: w19
  center: [52.92, 164.86]
  radius: 0.78
  window: [0.4115, 4.7928]
  heading: [181.8, 229.4]
  forbidden_vehicles: []
- id: w20
  center: [23.52, 15.21]
  radius: 1.33
  window: [3.144, 6.8429]
  heading: [109.0, 210.5]
  forbidden_vehicles: []
- id: w21
  center: [40.77, 60.59]
  radius: 2.04
  window: [0.0645, 2.6808]
  heading: [60.8, 209.0]
  forbidden_vehicles: []
- id: w22
  center: [30.44, 43.48]
  radius: 2.56
  window: [1.3076, 5.1322]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w23
  center: [89.84, 174.14]
  radius: 1.92
  window: [1.6982, 2.1505]
  heading: [113.6, 214.5]
  forbidden_vehicles: []
- id: w24
  center: [28.45, 172.6]
  radius: 1.14
  window: [0.4, 6.3325]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w25
  center: [110.61, 185.11]
  radius: 1.02
  window: [0.0, 1.3311]
  heading: [0.0, 360.0]
  forbidden_vehicles: [uav1, uav3]
- id: w26
  center: [136.02, 95.04]
  radius: 1.65
  window: [2.9051, 7.0653]
  heading: [9.1, 179.8]
  forbidden_vehicles: []
- id: w27
  center: [108.4, 29.48]
  radius: 0.72
  window: [0.0, 3.2593]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w28
  center: [126.52, 175.32]
  radius: 2.03
  window: [0.0, 2.4795]
  heading: [251.4, 25.1]
  forbidden_vehicles: []
- id: w29
  center: [30.51, 152.39]
  radius: 2.85
  window: [1.6038, 5.1377]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w30
  center: [135.24, 95.38]
  radius: 0.73
  window: [2.3004, 5.1272]
  heading: [293.3, 325.1]
  forbidden_vehicles: []
- id: w31
  center: [94.63, 108.2]
  radius: 2.13
  window: [2.5169, 6.3669]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w32
  center: [40.77, 20.11]
  radius: 2.27
  window: [4.4964, 4.8347]
  heading: [249.2, 42.0]
  forbidden_vehicles: [uav1]
- id: w33
  center: [164.98, 70.9]
  radius: 2.22
  window: [1.7881, 6.754]
  heading: [128.2, 214.9]
  forbidden_vehicles: []
- id: w34
  center: [50.3, 21.99]
  radius: 0.68
  window: [3.1356, 3.5202]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w35
  center: [106.0, 15.52]
  radius: 1.79
  window: [0.977, 5.4963]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w36
  center: [121.62, 183.64]
  radius: 1.04
  window: [0.0, 2.1542]
  heading: [80.5, 226.4]
  forbidden_vehicles: []
- id: w37
  center: [50.28, 168.22]
  radius: 0.92
  window: [1.4674, 4.3017]
  heading: [323.8, 72.5]
  forbidden_vehicles: [uav1]
- id: w38
  center: [139.68, 173.93]
  radius: 1.65
  window: [0.5393, 3.4764]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w39
  center: [45.71, 39.53]
  radius: 0.76
  window: [0.0, 3.4345]
  heading: [111.1, 188.3]
  forbidden_vehicles: []
- id: w40
  center: [70.31, 14.19]
  radius: 2.84
  window: [3.9171, 4.3548]
  heading: [102.6, 270.6]
  forbidden_vehicles: []
- id: w41
  center: [167.21, 164.31]
  radius: 0.65
  window: [0.0, 3.9294]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
relative:
- {from: w1, to: w40, min: 2.0005, max: 4.1657}
- {from: w18, to: w7, min: -2.643208597010365, max: -2.643208597010365}
- {from: w13, to: w14, min: -2.0078, max: null}
- {from: w35, to: w8, min: null, max: -0.4383}
- {from: w38, to: w41, min: -2.5943, max: -0.1153}
- {from: w27, to: w13, min: 1.6055877841403174, max: 1.6055877841403174}
cost:
  base: 1.0
  gaussians:
  - center: [177.9, 79.7]
    height: 3.54
    sigma: [34.12, 31.31]
    correlation: 0.1
  - center: [89.29, 64.69]
    height: 3.47
    sigma: [51.58, 37.67]
    correlation: 0.39
  - center: [95.31, 196.41]
    height: 3.59
    sigma: [56.77, 35.76]
    correlation: -0.05
  - center: [4.21, 105.06]
    height: 4.26
    sigma: [55.43, 54.4]
    correlation: 0.11
  - center: [185.86, 133.96]
    height: 3.11
    sigma: [35.64, 50.81]
    correlation: 0.53
  - center: [19.88, 73.45]
    height: 4.38
    sigma: [48.09, 47.29]
    correlation: -0.01
  - center: [2.24, 125.17]
    height: 3.26
    sigma: [54.6, 47.38]
    correlation: 0.13
  - center: [123.55, 35.85]
    height: 2.76
    sigma: [53.02, 34.45]
    correlation: 0.42
  - center: [175.51, 62.28]
    height: 2.26
    sigma: [58.31, 37.86]
    correlation: 0.23
  - center: [140.1, 196.81]
    height: 2.1
    sigma: [51.26, 58.49]
    correlation: 0.53
keepouts:
- - [139.08, 52.26]
  - [129.03, 62.89]
  - [125.09, 52.94]
- - [84.75, 150.64]
  - [93.32, 128.4]
  - [105.86, 148.95]
- - [76.83, 48.52]
  - [90.38, 48.66]
  - [77.18, 59.66]
- - [75.62, 146.74]
  - [93.98, 152.51]
  - [84.5, 160.2]
objective: {makespan_weight: 0.0}
