name: mission-slack50-tight-s17
size: [200.0, 200.0]
units: {distance: mi, time: h}
vehicles:
- id: uav1
  start: [109.93, 77.31]
  heading: 77.4
  speed: 142.3
  turn_radius: 1.08
- id: uav2
  start: [119.15, 140.66]
  heading: 5.5
  speed: 119.3
  turn_radius: 1.21
- id: uav3
  start: [28.4, 185.62]
  heading: 299.6
  speed: 112.7
  turn_radius: 1.3
waypoints:
- id: w1
  center: [129.11, 168.87]
  radius: 1.22
  window: [5.4126, 5.8862]
  heading: [296.0, 21.0]
  forbidden_vehicles: []
- id: w2
  center: [50.85, 125.54]
  radius: 2.67
  window: [4.0536, 4.4025]
  heading: [26.6, 204.7]
  forbidden_vehicles: []
- id: w3
  center: [137.0, 49.26]
  radius: 1.05
  window: [0.7129, 5.9865]
  heading: [73.2, 234.8]
  forbidden_vehicles: []
- id: w4
  center: [87.43, 118.41]
  radius: 2.86
  window: [0.0, 2.3242]
  heading: [234.6, 327.9]
  forbidden_vehicles: []
- id: w5
  center: [113.94, 84.59]
  radius: 1.31
  window: [1.0726, 1.4909]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w6
  center: [98.05, 88.17]
  radius: 1.92
  window: [0.9221, 4.5283]
  heading: [0.0, 360.0]
  forbidden_vehicles: [uav2, uav3]
- id: w7
  center: [85.48, 121.72]
  radius: 2.32
  window: [0.2581, 0.5226]
  heading: [97.1, 173.8]
  forbidden_vehicles: []
- id: w8
  center: [31.95, 40.36]
  radius: 1.96
  window: [0.0, 4.5137]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w9
  center: [58.37, 151.34]
  radius: 1.16
  window: [0.3602, 3.8174]
  heading: [97.1, 241.3]
  forbidden_vehicles: []
- id: w10
  center: [55.2, 65.9]
  radius: 1.21
  window: [2.6415, 2.9862]
  heading: [349.7, 115.4]
  forbidden_vehicles: []
- id: w11
  center: [109.07, 168.21]
  radius: 0.8
  window: [5.2412, 5.6707]
  heading: [0.0, 360.0]
  forbidden_vehicles: [uav1, uav3]
- id: w12
  center: [88.39, 172.09]
  radius: 2.74
  window: [0.7084, 1.265]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w13
  center: [25.49, 170.37]
  radius: 0.56
  window: [2.7331, 8.1195]
  heading: [161.5, 208.0]
  forbidden_vehicles: []
- id: w14
  center: [66.66, 106.64]
  radius: 1.11
  window: [1.3716, 1.7967]
  heading: [180.2, 266.8]
  forbidden_vehicles: []
- id: w15
  center: [43.94, 138.08]
  radius: 0.59
  window: [1.8885, 2.3936]
  heading: [0.0, 360.0]
  forbidden_vehicles: [uav2, uav3]
- id: w16
  center: [127.97, 65.61]
  radius: 2.97
  window: [0.0, 4.5605]
  heading: [247.2, 11.0]
  forbidden_vehicles: [uav2]
- id: w17
  center: [70.77, 140.69]
  radius: 1.76
  window: [0.0, 3.1291]
  heading: [311.2, 78.6]
  forbidden_vehicles: []
- id: w18
  center: [96.47, 181.11]
  radius: 1.48
  window: [4.7355, 8.8404]
  heading: [41.7, 200.6]
  forbidden_vehicles: []
- id: w19
  center: [44.79, 60.35]
  radius: 0.89
  window: [0.7394, 3.0559]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w20
  center: [123.44, 160.06]
  radius: 2.29
  window: [2.8806, 6.2729]
  heading: [0.0, 360.0]
  forbidden_vehicles: [uav1, uav3]
- id: w21
  center: [81.07, 83.04]
  radius: 1.62
  window: [0.1736, 5.9676]
  heading: [159.5, 292.9]
  forbidden_vehicles: [uav2]
- id: w22
  center: [140.41, 155.4]
  radius: 2.97
  window: [0.0, 3.8421]
  heading: [129.2, 208.5]
  forbidden_vehicles: []
- id: w23
  center: [98.88, 96.34]
  radius: 2.91
  window: [0.3378, 4.5912]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w24
  center: [111.75, 95.6]
  radius: 1.7
  window: [1.2008, 4.6176]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w25
  center: [94.75, 119.14]
  radius: 2.53
  window: [0.4205, 6.572]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w26
  center: [40.77, 52.0]
  radius: 2.5
  window: [0.9965, 4.7957]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w27
  center: [130.06, 183.2]
  radius: 2.66
  window: [3.9535, 8.3225]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w28
  center: [107.74, 75.66]
  radius: 0.76
  window: [2.6951, 4.5223]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w29
  center: [144.09, 56.23]
  radius: 0.79
  window: [0.0, 4.3158]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w30
  center: [76.89, 174.06]
  radius: 1.5
  window: [2.2418, 5.6061]
  heading: [0.0, 360.0]
  forbidden_vehicles: [uav1, uav3]
- id: w31
  center: [81.76, 98.69]
  radius: 0.96
  window: [0.9728, 5.0449]
  heading: [88.1, 211.7]
  forbidden_vehicles: []
- id: w32
  center: [84.19, 105.48]
  radius: 0.74
  window: [2.8788, 6.3592]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w33
  center: [101.64, 160.53]
  radius: 2.99
  window: [0.5195, 2.4535]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w34
  center: [138.96, 167.12]
  radius: 0.58
  window: [0.5567, 3.5663]
  heading: [0.0, 360.0]
  forbidden_vehicles: [uav3]
- id: w35
  center: [45.02, 169.01]
  radius: 2.08
  window: [3.8085, 7.3421]
  heading: [303.8, 14.1]
  forbidden_vehicles: []
- id: w36
  center: [138.08, 50.91]
  radius: 0.97
  window: [0.8323, 6.2089]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w37
  center: [52.95, 156.44]
  radius: 1.12
  window: [0.0, 1.9951]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w38
  center: [125.32, 149.86]
  radius: 1.28
  window: [0.4984, 0.9752]
  heading: [138.4, 300.7]
  forbidden_vehicles: []
- id: w39
  center: [59.77, 167.04]
  radius: 2.09
  window: [0.0, 3.2017]
  heading: [17.3, 100.5]
  forbidden_vehicles: []
- id: w40
  center: [121.52, 176.55]
  radius: 2.12
  window: [3.8055, 4.0835]
  heading: [84.5, 202.4]
  forbidden_vehicles: []
- id: w41
  center: [70.49, 113.41]
  radius: 1.36
  window: [0.0, 3.5354]
  heading: [293.7, 346.3]
  forbidden_vehicles: []
relative:
- {from: w10, to: w36, min: 0.3457515852945332, max: 0.3457515852945332}
- {from: w27, to: w1, min: null, max: 1.2419}
- {from: w37, to: w7, min: 0.026844036676329397, max: 0.026844036676329397}
- {from: w11, to: w19, min: null, max: -0.619}
- {from: w40, to: w29, min: -3.4106, max: null}
- {from: w9, to: w17, min: -0.6207989348969678, max: -0.6207989348969678}
cost:
  base: 1.0
  gaussians:
  - center: [20.49, 141.75]
    height: 23.15
    sigma: [9.53, 6.19]
    correlation: -0.51
  - center: [175.58, 60.49]
    height: 34.77
    sigma: [9.68, 6.12]
    correlation: 0.37
  - center: [162.93, 104.8]
    height: 35.36
    sigma: [4.64, 10.11]
    correlation: -0.02
  - center: [126.8, 163.63]
    height: 19.91
    sigma: [11.37, 11.32]
    correlation: 0.02
  - center: [142.23, 72.21]
    height: 11.77
    sigma: [10.5, 5.86]
    correlation: 0.31
  - center: [70.96, 28.02]
    height: 35.34
    sigma: [5.64, 10.73]
    correlation: -0.45
  - center: [114.43, 183.92]
    height: 16.6
    sigma: [4.3, 6.68]
    correlation: 0.14
  - center: [31.9, 78.27]
    height: 30.6
    sigma: [4.9, 10.35]
    correlation: 0.11
  - center: [163.76, 167.13]
    height: 11.9
    sigma: [10.31, 7.13]
    correlation: 0.0
  - center: [116.81, 149.21]
    height: 27.19
    sigma: [7.19, 6.63]
    correlation: 0.42
keepouts:
- - [35.85, 108.65]
  - [19.41, 121.69]
  - [18.54, 97.93]
- - [144.02, 88.55]
  - [150.61, 75.56]
  - [159.39, 83.7]
- - [62.08, 39.87]
  - [80.5, 43.88]
  - [68.8, 57.3]
- - [106.84, 25.59]
  - [94.49, 28.63]
  - [101.91, 13.54]
objective: {makespan_weight: 0.0}
