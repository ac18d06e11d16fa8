name: v4-wp20-s3
size: [200.0, 200.0]
units: {distance: mi, time: h}
vehicles:
- id: uav1
  start: [62.15, 80.06]
  heading: 73.2
  speed: 142.7
  turn_radius: 1.37
- id: uav2
  start: [117.39, 179.42]
  heading: 108.5
  speed: 137.5
  turn_radius: 1.01
- id: uav3
  start: [54.36, 51.88]
  heading: 142.7
  speed: 120.7
  turn_radius: 1.11
- id: uav4
  start: [131.6, 134.61]
  heading: 115.7
  speed: 145.6
  turn_radius: 1.45
waypoints:
- id: w1
  center: [55.81, 59.73]
  radius: 2.47
  window: [1.7552, 1.8611]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w2
  center: [36.69, 130.98]
  radius: 1.49
  window: [1.1623, 1.8687]
  heading: [0.0, 360.0]
  forbidden_vehicles: [uav1, uav4]
- id: w3
  center: [160.94, 116.06]
  radius: 2.48
  window: [0.7702, 1.5538]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w4
  center: [154.94, 91.56]
  radius: 1.18
  window: [0.979, 1.0381]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w5
  center: [54.05, 104.36]
  radius: 1.92
  window: [0.0078, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w6
  center: [90.81, 56.22]
  radius: 2.8
  window: [2.083, 2.5525]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w7
  center: [34.49, 120.3]
  radius: 1.3
  window: [1.093, 1.8523]
  heading: [274.9, 322.2]
  forbidden_vehicles: [uav2]
- id: w8
  center: [149.28, 128.0]
  radius: 0.97
  window: [0.2301, 0.7321]
  heading: [267.9, 53.1]
  forbidden_vehicles: []
- id: w9
  center: [128.14, 141.79]
  radius: 2.07
  window: [0.7003, 1.3313]
  heading: [211.5, 267.5]
  forbidden_vehicles: []
- id: w10
  center: [60.79, 118.04]
  radius: 2.62
  window: [0.7857, 1.426]
  heading: [0.0, 360.0]
  forbidden_vehicles: [uav4]
- id: w11
  center: [77.95, 78.1]
  radius: 2.63
  window: [0.2801, 0.3119]
  heading: [0.0, 360.0]
  forbidden_vehicles: [uav2, uav4]
- id: w12
  center: [22.64, 26.65]
  radius: 0.98
  window: [0.0, null]
  heading: [333.4, 78.6]
  forbidden_vehicles: []
- id: w13
  center: [132.15, 106.92]
  radius: 2.67
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w14
  center: [100.0, 102.9]
  radius: 2.07
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w15
  center: [161.59, 108.64]
  radius: 1.25
  window: [0.2954, null]
  heading: [86.2, 141.6]
  forbidden_vehicles: [uav1]
- id: w16
  center: [129.96, 96.26]
  radius: 2.97
  window: [0.5362, 1.2633]
  heading: [315.3, 6.0]
  forbidden_vehicles: []
- id: w17
  center: [78.53, 105.95]
  radius: 1.41
  window: [0.2054, null]
  heading: [342.7, 22.9]
  forbidden_vehicles: []
- id: w18
  center: [120.25, 160.39]
  radius: 0.84
  window: [0.0, 0.3869]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w19
  center: [60.09, 87.35]
  radius: 2.79
  window: [0.0, null]
  heading: [283.8, 40.4]
  forbidden_vehicles: []
- id: w20
  center: [101.22, 112.79]
  radius: 1.52
  window: [1.292, 1.3567]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
relative:
- {from: w17, to: w18, min: -0.2814255572361787, max: -0.2814255572361787}
- {from: w6, to: w16, min: -1.4943944920013088, max: -1.4943944920013088}
- {from: w7, to: w6, min: 0.711342621649254, max: 0.711342621649254}
- {from: w10, to: w8, min: -0.5448088615904656, max: -0.5448088615904656}
cost:
  base: 1.0
  gaussians:
  - center: [180.29, 182.67]
    height: 19.88
    sigma: [29.46, 15.86]
    correlation: 0.5
  - center: [194.68, 130.57]
    height: 4.53
    sigma: [28.18, 9.61]
    correlation: 0.13
  - center: [66.48, 196.11]
    height: 4.76
    sigma: [19.62, 7.8]
    correlation: -0.04
  - center: [180.06, 140.83]
    height: 15.09
    sigma: [7.39, 14.76]
    correlation: -0.42
  - center: [35.59, 62.65]
    height: 19.06
    sigma: [20.42, 19.92]
    correlation: -0.29
  - center: [172.38, 1.93]
    height: 4.41
    sigma: [18.39, 19.96]
    correlation: -0.55
keepouts:
- - [85.19, 176.7]
  - [76.85, 158.32]
  - [100.49, 162.52]
- - [125.53, 64.79]
  - [117.48, 40.41]
  - [138.88, 38.91]
objective: {makespan_weight: 0.0}
