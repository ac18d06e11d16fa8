name: v8-wp20-s1
size: [200.0, 200.0]
units: {distance: mi, time: h}
vehicles:
- id: uav1
  start: [77.06, 104.14]
  heading: 124.1
  speed: 137.5
  turn_radius: 1.31
- id: uav2
  start: [20.16, 58.05]
  heading: 107.2
  speed: 100.3
  turn_radius: 1.12
- id: uav3
  start: [172.75, 134.32]
  heading: 108.0
  speed: 115.2
  turn_radius: 1.11
- id: uav4
  start: [44.38, 128.74]
  heading: 319.2
  speed: 103.7
  turn_radius: 1.13
- id: uav5
  start: [45.51, 140.6]
  heading: 165.8
  speed: 123.6
  turn_radius: 1.15
- id: uav6
  start: [131.16, 64.57]
  heading: 143.9
  speed: 102.7
  turn_radius: 1.04
- id: uav7
  start: [54.83, 68.73]
  heading: 197.2
  speed: 107.9
  turn_radius: 1.11
- id: uav8
  start: [148.52, 99.24]
  heading: 334.7
  speed: 127.0
  turn_radius: 1.23
waypoints:
- id: w1
  center: [168.88, 100.58]
  radius: 0.73
  window: [1.3558, 1.9541]
  heading: [40.9, 73.3]
  forbidden_vehicles: []
- id: w2
  center: [69.91, 105.21]
  radius: 1.54
  window: [0.7578, 1.2783]
  heading: [182.6, 246.2]
  forbidden_vehicles: []
- id: w3
  center: [71.51, 86.2]
  radius: 2.0
  window: [0.3676, 0.929]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w4
  center: [156.45, 127.82]
  radius: 2.03
  window: [0.211, 0.2701]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w5
  center: [49.47, 123.26]
  radius: 2.75
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w6
  center: [103.31, 113.28]
  radius: 0.63
  window: [0.6685, 0.717]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w7
  center: [154.59, 104.87]
  radius: 1.24
  window: [0.5826, 0.6273]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w8
  center: [95.3, 78.42]
  radius: 2.47
  window: [0.604, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w9
  center: [112.61, 93.41]
  radius: 2.58
  window: [0.3019, 0.7536]
  heading: [300.0, 84.3]
  forbidden_vehicles: []
- id: w10
  center: [134.86, 92.67]
  radius: 2.42
  window: [0.5777, 1.2557]
  heading: [227.5, 311.5]
  forbidden_vehicles: []
- id: w11
  center: [93.6, 109.29]
  radius: 2.9
  window: [0.0, 0.5897]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w12
  center: [99.3, 92.16]
  radius: 0.58
  window: [0.2321, null]
  heading: [116.8, 247.1]
  forbidden_vehicles: [uav8]
- id: w13
  center: [109.91, 65.62]
  radius: 0.79
  window: [0.7127, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w14
  center: [61.82, 123.58]
  radius: 1.87
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w15
  center: [111.15, 30.71]
  radius: 2.84
  window: [1.3715, 1.9547]
  heading: [145.5, 317.2]
  forbidden_vehicles: []
- id: w16
  center: [43.0, 96.42]
  radius: 2.33
  window: [0.9941, 1.346]
  heading: [150.1, 203.8]
  forbidden_vehicles: []
- id: w17
  center: [71.08, 100.72]
  radius: 1.41
  window: [0.28, 0.6062]
  heading: [237.4, 337.1]
  forbidden_vehicles: [uav3]
- id: w18
  center: [145.92, 68.11]
  radius: 1.58
  window: [0.0, null]
  heading: [329.3, 104.7]
  forbidden_vehicles: []
- id: w19
  center: [18.94, 86.25]
  radius: 2.22
  window: [0.2481, 0.2955]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w20
  center: [74.41, 78.46]
  radius: 0.83
  window: [0.1508, 0.5581]
  heading: [351.9, 81.6]
  forbidden_vehicles: []
relative:
- {from: w18, to: w5, min: -1.1683836077101233, max: -1.1683836077101233}
- {from: w18, to: w2, min: null, max: -0.1765}
- {from: w16, to: w15, min: 0.3231046697257811, max: 0.3231046697257811}
- {from: w2, to: w4, min: -1.0187, max: null}
cost:
  base: 1.0
  gaussians:
  - center: [113.91, 143.84]
    height: 4.33
    sigma: [6.3, 7.68]
    correlation: 0.36
  - center: [113.64, 25.97]
    height: 8.96
    sigma: [25.16, 11.36]
    correlation: -0.38
  - center: [166.81, 180.55]
    height: 19.26
    sigma: [28.33, 13.76]
    correlation: -0.46
  - center: [110.93, 174.63]
    height: 4.37
    sigma: [13.4, 27.41]
    correlation: -0.58
  - center: [83.83, 166.36]
    height: 16.05
    sigma: [12.95, 29.75]
    correlation: 0.55
  - center: [165.94, 24.28]
    height: 16.12
    sigma: [7.59, 19.9]
    correlation: -0.47
keepouts:
- - [118.27, 134.48]
  - [107.45, 145.29]
  - [103.43, 137.59]
- - [72.2, 180.36]
  - [61.74, 188.37]
  - [53.96, 176.5]
objective: {makespan_weight: 0.0}
