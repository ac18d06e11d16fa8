name: v2-wp20-s3
size: [200.0, 200.0]
units: {distance: mi, time: h}
vehicles:
- id: uav1
  start: [33.35, 104.71]
  heading: 257.6
  speed: 118.4
  turn_radius: 1.01
- id: uav2
  start: [130.77, 44.75]
  heading: 76.1
  speed: 148.0
  turn_radius: 1.09
waypoints:
- id: w1
  center: [94.18, 136.19]
  radius: 1.57
  window: [3.4303, 4.6329]
  heading: [108.0, 140.1]
  forbidden_vehicles: []
- id: w2
  center: [138.59, 95.54]
  radius: 0.82
  window: [2.6015, 3.497]
  heading: [229.0, 3.6]
  forbidden_vehicles: []
- id: w3
  center: [85.68, 152.58]
  radius: 2.5
  window: [2.7068, null]
  heading: [84.9, 137.9]
  forbidden_vehicles: [uav1]
- id: w4
  center: [103.24, 25.61]
  radius: 1.64
  window: [0.8665, 0.985]
  heading: [256.2, 26.8]
  forbidden_vehicles: []
- id: w5
  center: [120.26, 94.42]
  radius: 1.89
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: [uav1]
- id: w6
  center: [108.04, 38.16]
  radius: 0.99
  window: [0.0, null]
  heading: [73.5, 121.0]
  forbidden_vehicles: [uav2]
- id: w7
  center: [115.0, 16.68]
  radius: 1.52
  window: [0.0, 1.025]
  heading: [126.2, 179.4]
  forbidden_vehicles: [uav1]
- id: w8
  center: [114.34, 170.71]
  radius: 2.63
  window: [1.2802, 2.5573]
  heading: [90.4, 247.2]
  forbidden_vehicles: []
- id: w9
  center: [136.87, 32.64]
  radius: 1.38
  window: [1.313, 2.2592]
  heading: [295.2, 114.3]
  forbidden_vehicles: []
- id: w10
  center: [63.64, 78.45]
  radius: 2.75
  window: [0.9531, 1.0688]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w11
  center: [144.88, 51.41]
  radius: 0.74
  window: [1.495, 3.4581]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w12
  center: [114.3, 125.57]
  radius: 0.96
  window: [0.0, null]
  heading: [52.8, 150.5]
  forbidden_vehicles: []
- id: w13
  center: [71.67, 77.33]
  radius: 2.73
  window: [1.3308, 1.4791]
  heading: [282.2, 87.2]
  forbidden_vehicles: []
- id: w14
  center: [122.48, 126.64]
  radius: 1.44
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w15
  center: [84.86, 64.79]
  radius: 1.44
  window: [0.2717, null]
  heading: [50.5, 130.4]
  forbidden_vehicles: []
- id: w16
  center: [73.4, 170.93]
  radius: 0.91
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w17
  center: [110.89, 75.14]
  radius: 2.45
  window: [0.7633, 1.6891]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w18
  center: [117.43, 46.16]
  radius: 1.95
  window: [1.0899, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w19
  center: [63.26, 69.51]
  radius: 1.23
  window: [0.3219, 0.4248]
  heading: [175.1, 353.8]
  forbidden_vehicles: [uav2]
- id: w20
  center: [116.98, 92.71]
  radius: 0.88
  window: [2.8526, 3.9859]
  heading: [70.4, 165.4]
  forbidden_vehicles: []
relative:
- {from: w20, to: w12, min: -2.6529, max: null}
- {from: w5, to: w16, min: 0.5648, max: 2.3513}
- {from: w6, to: w18, min: null, max: 1.7278}
- {from: w2, to: w7, min: -2.7198676078026094, max: -2.7198676078026094}
cost:
  base: 1.0
  gaussians:
  - center: [135.95, 150.34]
    height: 15.18
    sigma: [19.05, 21.37]
    correlation: 0.24
  - center: [41.8, 63.54]
    height: 3.84
    sigma: [10.88, 17.53]
    correlation: -0.35
  - center: [186.23, 3.5]
    height: 12.17
    sigma: [14.73, 20.96]
    correlation: -0.26
  - center: [185.17, 20.8]
    height: 2.87
    sigma: [12.1, 6.54]
    correlation: 0.48
  - center: [168.63, 6.08]
    height: 4.85
    sigma: [22.4, 28.36]
    correlation: -0.56
  - center: [120.69, 160.02]
    height: 2.75
    sigma: [13.41, 29.49]
    correlation: -0.4
keepouts:
- - [147.0, 122.01]
  - [164.49, 135.92]
  - [147.03, 144.22]
- - [58.76, 142.33]
  - [48.93, 129.57]
  - [67.01, 123.37]
objective: {makespan_weight: 0.0}
