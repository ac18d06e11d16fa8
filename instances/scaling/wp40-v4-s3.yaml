name: wp40-v4-s3
size: [200.0, 200.0]
units: {distance: mi, time: h}
vehicles:
- id: uav1
  start: [57.93, 131.36]
  heading: 227.7
  speed: 143.2
  turn_radius: 1.07
- id: uav2
  start: [173.62, 41.71]
  heading: 191.2
  speed: 133.4
  turn_radius: 1.42
- id: uav3
  start: [95.28, 77.86]
  heading: 268.8
  speed: 101.2
  turn_radius: 1.48
- id: uav4
  start: [47.74, 179.57]
  heading: 91.9
  speed: 143.1
  turn_radius: 1.28
waypoints:
- id: w1
  center: [103.1, 148.05]
  radius: 2.67
  window: [3.0031, null]
  heading: [196.5, 318.6]
  forbidden_vehicles: []
- id: w2
  center: [75.24, 84.31]
  radius: 1.84
  window: [0.3005, 1.3496]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w3
  center: [44.74, 113.28]
  radius: 1.59
  window: [1.3703, 1.5005]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w4
  center: [91.15, 104.28]
  radius: 2.17
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w5
  center: [143.69, 94.32]
  radius: 1.61
  window: [3.8568, 4.0349]
  heading: [344.1, 143.0]
  forbidden_vehicles: [uav3]
- id: w6
  center: [124.95, 124.46]
  radius: 2.45
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w7
  center: [149.92, 51.58]
  radius: 1.38
  window: [0.0, null]
  heading: [122.5, 212.6]
  forbidden_vehicles: []
- id: w8
  center: [148.57, 117.29]
  radius: 2.14
  window: [0.2413, 1.355]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w9
  center: [108.98, 79.84]
  radius: 2.84
  window: [2.9825, 3.1274]
  heading: [295.1, 14.9]
  forbidden_vehicles: [uav1]
- id: w10
  center: [72.78, 166.05]
  radius: 0.75
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w11
  center: [71.45, 72.69]
  radius: 2.94
  window: [0.0, null]
  heading: [306.5, 6.1]
  forbidden_vehicles: []
- id: w12
  center: [131.1, 146.22]
  radius: 2.68
  window: [0.5521, 2.1362]
  heading: [101.8, 281.3]
  forbidden_vehicles: []
- id: w13
  center: [81.7, 177.77]
  radius: 1.4
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w14
  center: [137.17, 84.79]
  radius: 1.98
  window: [3.5367, 3.7234]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w15
  center: [101.67, 73.2]
  radius: 1.85
  window: [0.3054, 1.2491]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w16
  center: [117.32, 137.9]
  radius: 1.52
  window: [0.5147, 2.161]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w17
  center: [60.19, 134.74]
  radius: 1.48
  window: [1.5586, 1.7443]
  heading: [353.2, 111.5]
  forbidden_vehicles: []
- id: w18
  center: [90.07, 67.63]
  radius: 1.59
  window: [2.0374, 2.8185]
  heading: [54.3, 195.5]
  forbidden_vehicles: [uav1]
- id: w19
  center: [98.74, 113.81]
  radius: 1.44
  window: [0.1268, 1.319]
  heading: [168.6, 209.4]
  forbidden_vehicles: []
- id: w20
  center: [27.7, 106.1]
  radius: 2.6
  window: [1.1086, 1.2796]
  heading: [58.0, 210.7]
  forbidden_vehicles: []
- id: w21
  center: [77.34, 149.54]
  radius: 2.23
  window: [0.7126, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w22
  center: [89.31, 104.13]
  radius: 2.8
  window: [1.1847, 2.1147]
  heading: [264.2, 295.7]
  forbidden_vehicles: []
- id: w23
  center: [99.52, 98.69]
  radius: 2.29
  window: [0.0, 1.0008]
  heading: [97.3, 201.3]
  forbidden_vehicles: []
- id: w24
  center: [113.38, 179.38]
  radius: 1.38
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w25
  center: [110.27, 95.11]
  radius: 0.86
  window: [0.0, null]
  heading: [238.9, 44.3]
  forbidden_vehicles: [uav2, uav3]
- id: w26
  center: [77.77, 105.47]
  radius: 2.72
  window: [1.8259, 1.9493]
  heading: [337.5, 9.6]
  forbidden_vehicles: []
- id: w27
  center: [107.32, 66.58]
  radius: 2.8
  window: [3.3736, null]
  heading: [282.2, 9.7]
  forbidden_vehicles: [uav2, uav3]
- id: w28
  center: [50.73, 87.27]
  radius: 1.77
  window: [3.6526, 3.7822]
  heading: [152.3, 287.1]
  forbidden_vehicles: []
- id: w29
  center: [104.17, 172.69]
  radius: 2.77
  window: [1.8636, 3.0772]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w30
  center: [103.1, 121.55]
  radius: 1.16
  window: [1.6618, 3.3108]
  heading: [266.6, 39.1]
  forbidden_vehicles: []
- id: w31
  center: [83.97, 153.31]
  radius: 1.21
  window: [1.5795, null]
  heading: [289.6, 84.4]
  forbidden_vehicles: []
- id: w32
  center: [39.09, 159.84]
  radius: 0.9
  window: [1.7929, 1.9]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w33
  center: [124.72, 123.38]
  radius: 0.96
  window: [0.3902, 0.5913]
  heading: [340.5, 23.1]
  forbidden_vehicles: [uav3, uav4]
- id: w34
  center: [76.04, 168.18]
  radius: 0.86
  window: [1.4997, 1.6237]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w35
  center: [109.26, 149.98]
  radius: 2.51
  window: [2.7304, 2.893]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w36
  center: [119.74, 100.89]
  radius: 0.95
  window: [2.3972, 3.4486]
  heading: [55.7, 120.0]
  forbidden_vehicles: []
- id: w37
  center: [126.58, 93.07]
  radius: 2.2
  window: [1.5032, 2.7079]
  heading: [315.7, 16.9]
  forbidden_vehicles: []
- id: w38
  center: [98.97, 112.36]
  radius: 2.58
  window: [3.1995, null]
  heading: [149.7, 244.7]
  forbidden_vehicles: []
- id: w39
  center: [62.12, 139.88]
  radius: 1.75
  window: [1.3814, 3.2314]
  heading: [304.1, 105.2]
  forbidden_vehicles: []
- id: w40
  center: [96.62, 59.25]
  radius: 0.97
  window: [2.168, 2.2532]
  heading: [236.8, 311.9]
  forbidden_vehicles: []
relative:
- {from: w23, to: w38, min: 2.7966, max: 3.1259}
- {from: w33, to: w37, min: 1.1982, max: null}
- {from: w32, to: w9, min: 0.0771, max: null}
- {from: w18, to: w23, min: -2.5259, max: -1.8027}
cost:
  base: 1.0
  gaussians:
  - center: [151.98, 46.23]
    height: 17.38
    sigma: [8.26, 25.22]
    correlation: 0.21
  - center: [108.19, 96.72]
    height: 5.03
    sigma: [27.22, 27.32]
    correlation: -0.18
  - center: [0.5, 104.17]
    height: 6.4
    sigma: [26.86, 22.01]
    correlation: 0.46
  - center: [24.31, 60.78]
    height: 9.48
    sigma: [15.04, 23.33]
    correlation: -0.39
  - center: [189.62, 135.93]
    height: 5.32
    sigma: [9.54, 19.49]
    correlation: -0.09
  - center: [128.45, 105.84]
    height: 11.39
    sigma: [6.2, 13.06]
    correlation: -0.0
keepouts:
- - [141.84, 27.94]
  - [124.38, 44.86]
  - [114.82, 30.56]
- - [53.59, 49.36]
  - [57.4, 38.85]
  - [63.57, 46.28]
objective: {makespan_weight: 0.0}
