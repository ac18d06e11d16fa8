name: mission-slack25-loose-s13
size: [200.0, 200.0]
units: {distance: mi, time: h}
vehicles:
- id: uav1
  start: [153.5, 58.97]
  heading: 27.8
  speed: 143.2
  turn_radius: 1.43
- id: uav2
  start: [14.45, 170.59]
  heading: 354.5
  speed: 147.3
  turn_radius: 1.31
- id: uav3
  start: [28.17, 89.38]
  heading: 294.4
  speed: 114.3
  turn_radius: 1.41
waypoints:
- id: w1
  center: [128.39, 92.84]
  radius: 0.96
  window: [1.9125, 3.2331]
  heading: [22.5, 116.9]
  forbidden_vehicles: []
- id: w2
  center: [103.33, 47.56]
  radius: 2.44
  window: [1.1524, 2.3665]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w3
  center: [136.68, 64.39]
  radius: 1.92
  window: [0.5308, 2.138]
  heading: [245.2, 42.4]
  forbidden_vehicles: [uav2]
- id: w4
  center: [75.27, 166.43]
  radius: 2.64
  window: [4.2757, 5.2109]
  heading: [335.1, 68.8]
  forbidden_vehicles: []
- id: w5
  center: [153.91, 94.87]
  radius: 1.52
  window: [0.0, 1.1871]
  heading: [324.3, 144.0]
  forbidden_vehicles: []
- id: w6
  center: [133.63, 44.72]
  radius: 1.9
  window: [1.1537, 2.6896]
  heading: [160.1, 194.4]
  forbidden_vehicles: []
- id: w7
  center: [147.16, 63.12]
  radius: 1.56
  window: [2.7829, 2.8538]
  heading: [193.3, 242.8]
  forbidden_vehicles: []
- id: w8
  center: [109.65, 166.65]
  radius: 0.72
  window: [4.4335, 5.8448]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w9
  center: [144.16, 121.08]
  radius: 2.86
  window: [2.6189, 4.1692]
  heading: [0.0, 360.0]
  forbidden_vehicles: [uav1, uav3]
- id: w10
  center: [82.93, 188.2]
  radius: 2.15
  window: [1.3186, 1.4445]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w11
  center: [154.85, 170.51]
  radius: 2.61
  window: [0.72, 1.6389]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w12
  center: [141.29, 114.5]
  radius: 0.85
  window: [2.7199, 3.5762]
  heading: [2.8, 154.9]
  forbidden_vehicles: [uav2, uav3]
- id: w13
  center: [153.94, 162.64]
  radius: 2.08
  window: [2.9607, 4.9512]
  heading: [97.4, 254.9]
  forbidden_vehicles: []
- id: w14
  center: [77.11, 173.6]
  radius: 1.69
  window: [0.0723, 1.358]
  heading: [340.7, 62.5]
  forbidden_vehicles: []
- id: w15
  center: [159.42, 131.63]
  radius: 1.38
  window: [1.2326, 1.425]
  heading: [251.9, 287.3]
  forbidden_vehicles: []
- id: w16
  center: [57.31, 48.24]
  radius: 0.66
  window: [2.1233, 3.1174]
  heading: [280.3, 84.3]
  forbidden_vehicles: []
- id: w17
  center: [161.02, 124.26]
  radius: 1.55
  window: [2.1121, 2.3136]
  heading: [217.6, 16.4]
  forbidden_vehicles: []
- id: w18
  center: [120.81, 181.5]
  radius: 2.2
  window: [1.0328, 2.8267]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w19
  center: [85.55, 70.76]
  radius: 1.87
  window: [2.2367, 3.09]
  heading: [10.2, 78.2]
  forbidden_vehicles: []
- id: w20
  center: [131.78, 76.55]
  radius: 2.17
  window: [4.7184, 4.8922]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w21
  center: [131.27, 167.79]
  radius: 2.23
  window: [0.0, 1.4368]
  heading: [99.9, 275.9]
  forbidden_vehicles: []
- id: w22
  center: [153.63, 140.24]
  radius: 2.8
  window: [1.5874, 2.8648]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w23
  center: [143.04, 156.4]
  radius: 1.31
  window: [3.4419, 3.6244]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w24
  center: [50.01, 60.86]
  radius: 1.18
  window: [0.0, 1.2392]
  heading: [319.0, 83.9]
  forbidden_vehicles: [uav1, uav2]
- id: w25
  center: [136.57, 91.97]
  radius: 2.87
  window: [1.5809, 2.8697]
  heading: [132.0, 250.1]
  forbidden_vehicles: []
- id: w26
  center: [35.58, 168.44]
  radius: 2.5
  window: [4.0248, 5.2722]
  heading: [163.3, 263.7]
  forbidden_vehicles: []
- id: w27
  center: [107.06, 176.96]
  radius: 1.14
  window: [0.2846, 1.9372]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w28
  center: [179.61, 170.89]
  radius: 0.71
  window: [3.4339, 4.7154]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w29
  center: [176.31, 132.51]
  radius: 1.33
  window: [3.1764, 4.432]
  heading: [198.3, 0.8]
  forbidden_vehicles: [uav1, uav2]
- id: w30
  center: [115.62, 96.34]
  radius: 1.91
  window: [2.9115, 3.7288]
  heading: [1.2, 108.7]
  forbidden_vehicles: []
- id: w31
  center: [148.85, 98.55]
  radius: 2.37
  window: [3.6784, 5.7196]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w32
  center: [113.22, 79.8]
  radius: 2.39
  window: [0.3299, 2.085]
  heading: [313.3, 91.1]
  forbidden_vehicles: [uav2]
- id: w33
  center: [128.58, 167.42]
  radius: 2.52
  window: [2.6651, 5.0081]
  heading: [158.3, 193.4]
  forbidden_vehicles: [uav2]
- id: w34
  center: [171.91, 168.68]
  radius: 1.76
  window: [2.6132, 4.7961]
  heading: [14.1, 189.1]
  forbidden_vehicles: []
- id: w35
  center: [100.09, 43.4]
  radius: 1.09
  window: [1.3225, 3.3621]
  heading: [45.7, 108.3]
  forbidden_vehicles: []
- id: w36
  center: [169.05, 113.26]
  radius: 1.61
  window: [0.8669, 2.3256]
  heading: [74.7, 143.1]
  forbidden_vehicles: [uav3]
- id: w37
  center: [162.77, 77.5]
  radius: 1.94
  window: [2.3136, 3.2804]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w38
  center: [119.35, 63.08]
  radius: 1.55
  window: [0.9542, 2.65]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w39
  center: [156.53, 154.81]
  radius: 2.86
  window: [0.0, 1.8025]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w40
  center: [84.34, 168.6]
  radius: 1.59
  window: [3.7633, 5.0812]
  heading: [120.8, 249.5]
  forbidden_vehicles: []
- id: w41
  center: [160.61, 131.23]
  radius: 2.32
  window: [3.5901, 3.8015]
  heading: [353.2, 137.3]
  forbidden_vehicles: []
relative:
- {from: w40, to: w18, min: null, max: -1.5211}
- {from: w16, to: w31, min: 1.3244, max: null}
- {from: w18, to: w7, min: 1.002, max: 1.2588}
- {from: w21, to: w6, min: null, max: 1.5266}
- {from: w29, to: w18, min: -2.5566, max: -1.8407}
- {from: w26, to: w3, min: -3.5784, max: null}
cost:
  base: 1.0
  gaussians:
  - center: [102.53, 14.28]
    height: 4.21
    sigma: [39.77, 30.07]
    correlation: -0.24
  - center: [106.91, 41.37]
    height: 1.55
    sigma: [53.22, 47.05]
    correlation: -0.56
  - center: [137.92, 16.3]
    height: 4.17
    sigma: [54.79, 38.3]
    correlation: -0.59
  - center: [107.73, 111.91]
    height: 2.3
    sigma: [41.74, 30.78]
    correlation: 0.54
  - center: [19.25, 90.21]
    height: 2.01
    sigma: [48.47, 36.73]
    correlation: -0.53
  - center: [101.31, 49.88]
    height: 3.62
    sigma: [38.72, 56.88]
    correlation: 0.09
  - center: [99.57, 95.23]
    height: 3.28
    sigma: [46.33, 45.74]
    correlation: -0.37
  - center: [154.43, 76.34]
    height: 1.95
    sigma: [48.27, 49.08]
    correlation: -0.16
  - center: [141.11, 39.78]
    height: 1.16
    sigma: [36.41, 52.65]
    correlation: -0.46
  - center: [129.62, 113.06]
    height: 3.32
    sigma: [39.83, 42.29]
    correlation: 0.39
keepouts:
- - [87.96, 96.78]
  - [89.23, 111.34]
  - [77.02, 103.6]
- - [187.97, 19.7]
  - [174.11, 37.46]
  - [170.95, 15.2]
- - [35.14, 145.84]
  - [19.62, 144.41]
  - [27.66, 130.6]
- - [103.72, 129.27]
  - [128.29, 134.3]
  - [121.9, 152.25]
objective: {makespan_weight: 0.0}
