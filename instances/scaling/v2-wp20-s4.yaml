name: v2-wp20-s4
size: [200.0, 200.0]
units: {distance: mi, time: h}
vehicles:
- id: uav1
  start: [52.19, 164.52]
  heading: 217.0
  speed: 108.5
  turn_radius: 1.03
- id: uav2
  start: [106.97, 137.91]
  heading: 220.1
  speed: 128.7
  turn_radius: 1.5
waypoints:
- id: w1
  center: [57.38, 64.0]
  radius: 0.78
  window: [3.3319, 3.4483]
  heading: [284.3, 66.4]
  forbidden_vehicles: []
- id: w2
  center: [134.85, 77.48]
  radius: 2.74
  window: [1.0726, null]
  heading: [110.4, 249.1]
  forbidden_vehicles: []
- id: w3
  center: [129.42, 118.28]
  radius: 2.29
  window: [0.1322, 1.3632]
  heading: [293.3, 342.0]
  forbidden_vehicles: []
- id: w4
  center: [107.04, 75.19]
  radius: 2.62
  window: [2.1756, 2.3603]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w5
  center: [101.84, 65.4]
  radius: 0.59
  window: [0.8636, 2.0997]
  heading: [309.1, 69.0]
  forbidden_vehicles: []
- id: w6
  center: [149.92, 76.06]
  radius: 1.86
  window: [2.1447, null]
  heading: [145.0, 320.4]
  forbidden_vehicles: []
- id: w7
  center: [32.2, 61.99]
  radius: 2.9
  window: [2.897, 3.0644]
  heading: [160.7, 306.2]
  forbidden_vehicles: []
- id: w8
  center: [121.76, 55.73]
  radius: 2.11
  window: [1.7531, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: [uav1]
- id: w9
  center: [130.4, 80.24]
  radius: 2.66
  window: [0.0, null]
  heading: [294.3, 23.2]
  forbidden_vehicles: []
- id: w10
  center: [154.99, 85.32]
  radius: 1.69
  window: [2.6965, null]
  heading: [168.0, 279.6]
  forbidden_vehicles: []
- id: w11
  center: [97.75, 72.34]
  radius: 0.78
  window: [3.0701, 4.6884]
  heading: [325.0, 19.2]
  forbidden_vehicles: []
- id: w12
  center: [118.25, 72.48]
  radius: 1.04
  window: [0.8329, null]
  heading: [344.6, 127.7]
  forbidden_vehicles: []
- id: w13
  center: [83.9, 144.32]
  radius: 0.87
  window: [0.0, null]
  heading: [260.7, 27.3]
  forbidden_vehicles: []
- id: w14
  center: [168.24, 90.99]
  radius: 0.51
  window: [2.0693, 2.2644]
  heading: [235.4, 266.7]
  forbidden_vehicles: [uav1]
- id: w15
  center: [159.83, 97.26]
  radius: 0.65
  window: [0.4288, 2.3995]
  heading: [271.6, 27.0]
  forbidden_vehicles: []
- id: w16
  center: [142.57, 140.3]
  radius: 2.23
  window: [0.0, 0.6024]
  heading: [298.9, 23.0]
  forbidden_vehicles: []
- id: w17
  center: [142.76, 106.63]
  radius: 1.96
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w18
  center: [124.9, 68.36]
  radius: 1.85
  window: [2.5136, 3.6679]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w19
  center: [142.17, 76.61]
  radius: 2.5
  window: [0.4152, 1.6709]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w20
  center: [88.44, 50.09]
  radius: 0.68
  window: [1.0485, null]
  heading: [121.6, 209.1]
  forbidden_vehicles: []
relative:
- {from: w4, to: w13, min: -2.7278, max: -1.3553}
- {from: w13, to: w12, min: null, max: 2.2155}
- {from: w6, to: w10, min: 0.3629, max: null}
- {from: w20, to: w12, min: 0.0271, max: 1.1795}
cost:
  base: 1.0
  gaussians:
  - center: [143.49, 132.35]
    height: 4.47
    sigma: [21.23, 9.3]
    correlation: -0.13
  - center: [54.25, 104.07]
    height: 5.19
    sigma: [13.86, 9.54]
    correlation: 0.28
  - center: [110.97, 161.8]
    height: 12.38
    sigma: [17.74, 18.58]
    correlation: 0.06
  - center: [103.91, 69.32]
    height: 5.96
    sigma: [13.66, 22.27]
    correlation: -0.32
  - center: [32.99, 103.36]
    height: 7.51
    sigma: [21.25, 25.11]
    correlation: 0.27
  - center: [185.92, 184.86]
    height: 16.51
    sigma: [13.57, 22.93]
    correlation: -0.12
keepouts:
- - [49.36, 43.21]
  - [51.63, 29.94]
  - [61.61, 34.95]
- - [65.74, 113.5]
  - [77.31, 87.21]
  - [91.71, 105.32]
objective: {makespan_weight: 0.0}
