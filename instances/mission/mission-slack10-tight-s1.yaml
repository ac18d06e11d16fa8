name: mission-slack10-tight-s1
size: [200.0, 200.0]
units: {distance: mi, time: h}
vehicles:
- id: uav1
  start: [38.8, 177.17]
  heading: 112.3
  speed: 125.6
  turn_radius: 1.48
- id: uav2
  start: [84.38, 108.53]
  heading: 9.9
  speed: 121.2
  turn_radius: 1.41
- id: uav3
  start: [70.71, 149.61]
  heading: 109.2
  speed: 137.7
  turn_radius: 1.27
waypoints:
- id: w1
  center: [113.97, 175.06]
  radius: 0.7
  window: [3.9108, 4.391]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w2
  center: [23.66, 89.66]
  radius: 0.82
  window: [1.7467, 1.8073]
  heading: [356.8, 101.0]
  forbidden_vehicles: []
- id: w3
  center: [84.7, 135.48]
  radius: 1.85
  window: [1.1425, 2.0238]
  heading: [99.2, 155.5]
  forbidden_vehicles: []
- id: w4
  center: [86.79, 126.03]
  radius: 2.06
  window: [0.7691, 1.3996]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w5
  center: [38.85, 137.37]
  radius: 2.16
  window: [2.1987, 2.8906]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w6
  center: [130.02, 155.05]
  radius: 1.38
  window: [2.4651, 2.5638]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w7
  center: [86.86, 155.89]
  radius: 2.86
  window: [4.4782, 4.5406]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w8
  center: [42.7, 137.95]
  radius: 0.75
  window: [3.4934, 4.359]
  heading: [280.0, 72.2]
  forbidden_vehicles: []
- id: w9
  center: [124.09, 141.05]
  radius: 1.22
  window: [2.0556, 2.7368]
  heading: [28.9, 107.3]
  forbidden_vehicles: []
- id: w10
  center: [104.99, 110.1]
  radius: 1.38
  window: [1.2777, 1.5659]
  heading: [4.9, 183.7]
  forbidden_vehicles: []
- id: w11
  center: [61.83, 110.98]
  radius: 0.62
  window: [3.0117, 3.705]
  heading: [347.6, 56.8]
  forbidden_vehicles: []
- id: w12
  center: [64.44, 155.92]
  radius: 0.89
  window: [2.374, 3.2622]
  heading: [275.6, 76.2]
  forbidden_vehicles: [uav1]
- id: w13
  center: [114.1, 90.21]
  radius: 0.84
  window: [0.9412, 1.0224]
  heading: [176.2, 343.9]
  forbidden_vehicles: []
- id: w14
  center: [36.18, 157.58]
  radius: 0.92
  window: [5.4563, 5.9929]
  heading: [250.7, 59.6]
  forbidden_vehicles: [uav2]
- id: w15
  center: [72.39, 109.92]
  radius: 1.49
  window: [3.0552, 4.051]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w16
  center: [58.76, 96.66]
  radius: 2.31
  window: [2.8572, 3.8589]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w17
  center: [68.84, 149.04]
  radius: 0.74
  window: [0.0894, 0.6308]
  heading: [254.6, 328.0]
  forbidden_vehicles: [uav2, uav3]
- id: w18
  center: [42.76, 176.38]
  radius: 1.28
  window: [0.1507, 0.7309]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w19
  center: [109.94, 152.47]
  radius: 2.68
  window: [3.6434, 4.0764]
  heading: [24.6, 167.2]
  forbidden_vehicles: []
- id: w20
  center: [74.25, 137.54]
  radius: 1.14
  window: [3.034, 3.0888]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w21
  center: [97.21, 126.25]
  radius: 2.23
  window: [2.5399, 3.1766]
  heading: [185.4, 346.3]
  forbidden_vehicles: []
- id: w22
  center: [116.24, 126.38]
  radius: 1.84
  window: [3.6157, 4.3474]
  heading: [293.5, 54.7]
  forbidden_vehicles: [uav1, uav3]
- id: w23
  center: [39.66, 167.9]
  radius: 2.92
  window: [4.792, 5.8604]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w24
  center: [37.48, 99.26]
  radius: 2.3
  window: [2.6793, 3.0544]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w25
  center: [115.85, 88.83]
  radius: 0.94
  window: [0.9795, 1.4688]
  heading: [302.1, 342.8]
  forbidden_vehicles: [uav1, uav2]
- id: w26
  center: [107.55, 95.21]
  radius: 2.59
  window: [1.5747, 2.2784]
  heading: [354.9, 90.1]
  forbidden_vehicles: []
- id: w27
  center: [57.73, 96.33]
  radius: 1.76
  window: [2.8702, 3.6799]
  heading: [175.3, 286.8]
  forbidden_vehicles: []
- id: w28
  center: [89.26, 118.63]
  radius: 2.79
  window: [3.9947, 5.0119]
  heading: [190.8, 8.9]
  forbidden_vehicles: []
- id: w29
  center: [30.83, 123.91]
  radius: 0.95
  window: [3.5694, 4.0585]
  heading: [82.6, 148.2]
  forbidden_vehicles: []
- id: w30
  center: [40.61, 161.92]
  radius: 2.88
  window: [2.257, 2.8204]
  heading: [172.7, 287.2]
  forbidden_vehicles: []
- id: w31
  center: [65.28, 158.3]
  radius: 2.8
  window: [1.7771, 2.0698]
  heading: [55.9, 214.4]
  forbidden_vehicles: [uav2, uav3]
- id: w32
  center: [74.95, 175.15]
  radius: 0.9
  window: [0.1698, 0.8808]
  heading: [221.1, 330.6]
  forbidden_vehicles: []
- id: w33
  center: [49.77, 170.2]
  radius: 2.54
  window: [2.449, 2.5316]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w34
  center: [50.02, 146.05]
  radius: 1.24
  window: [5.1149, 5.1984]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w35
  center: [83.76, 160.73]
  radius: 1.42
  window: [0.0, 0.6683]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w36
  center: [98.55, 110.7]
  radius: 1.0
  window: [0.5877, 1.2662]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w37
  center: [38.57, 137.56]
  radius: 1.24
  window: [1.7506, 2.3691]
  heading: [26.9, 110.7]
  forbidden_vehicles: []
- id: w38
  center: [128.09, 60.22]
  radius: 2.1
  window: [1.1023, 1.9613]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w39
  center: [83.6, 91.96]
  radius: 1.2
  window: [4.4502, 4.9135]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w40
  center: [25.74, 102.25]
  radius: 2.66
  window: [1.3013, 1.8117]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w41
  center: [75.61, 137.66]
  radius: 0.71
  window: [0.9601, 0.9868]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
relative:
- {from: w38, to: w9, min: null, max: 0.8832}
- {from: w28, to: w1, min: null, max: 0.1602}
- {from: w30, to: w37, min: -0.712, max: 0.0256}
- {from: w25, to: w20, min: 1.7022, max: 2.2417}
- {from: w10, to: w33, min: 1.0743062747540784, max: 1.0743062747540784}
- {from: w4, to: w27, min: 2.0853, max: 2.3873}
cost:
  base: 1.0
  gaussians:
  - center: [89.1, 21.95]
    height: 26.3
    sigma: [9.0, 8.66]
    correlation: -0.51
  - center: [124.33, 150.44]
    height: 14.26
    sigma: [8.76, 10.55]
    correlation: -0.37
  - center: [182.68, 194.38]
    height: 31.35
    sigma: [10.98, 6.17]
    correlation: 0.2
  - center: [185.23, 8.95]
    height: 34.62
    sigma: [5.9, 10.41]
    correlation: 0.17
  - center: [160.31, 80.2]
    height: 23.51
    sigma: [11.39, 4.57]
    correlation: -0.41
  - center: [194.57, 182.65]
    height: 14.41
    sigma: [11.79, 6.12]
    correlation: 0.47
  - center: [180.96, 4.75]
    height: 10.29
    sigma: [6.62, 11.45]
    correlation: 0.35
  - center: [77.37, 171.6]
    height: 19.23
    sigma: [6.78, 5.52]
    correlation: 0.55
  - center: [160.73, 92.48]
    height: 17.93
    sigma: [11.73, 7.17]
    correlation: -0.35
  - center: [84.93, 143.82]
    height: 33.12
    sigma: [4.87, 11.57]
    correlation: 0.21
keepouts:
- - [97.92, 51.68]
  - [82.38, 40.88]
  - [104.04, 36.16]
- - [137.65, 115.57]
  - [126.92, 109.85]
  - [142.18, 99.32]
- - [156.67, 33.33]
  - [173.05, 16.1]
  - [177.85, 33.91]
- - [71.9, 46.63]
  - [74.95, 65.77]
  - [52.38, 57.54]
objective: {makespan_weight: 0.0}
