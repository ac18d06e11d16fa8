name: wp20-v4-s0
size: [200.0, 200.0]
units: {distance: mi, time: h}
vehicles:
- id: uav1
  start: [42.54, 56.15]
  heading: 30.1
  speed: 122.4
  turn_radius: 1.49
- id: uav2
  start: [152.69, 176.67]
  heading: 282.3
  speed: 129.2
  turn_radius: 1.5
- id: uav3
  start: [104.77, 181.82]
  heading: 314.2
  speed: 129.4
  turn_radius: 1.34
- id: uav4
  start: [87.56, 159.63]
  heading: 322.0
  speed: 147.0
  turn_radius: 1.41
waypoints:
- id: w1
  center: [176.33, 165.63]
  radius: 0.91
  window: [1.4112, 1.726]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w2
  center: [81.53, 146.06]
  radius: 2.92
  window: [1.105, 1.1661]
  heading: [0.0, 360.0]
  forbidden_vehicles: [uav2]
- id: w3
  center: [68.68, 154.25]
  radius: 2.46
  window: [0.0, null]
  heading: [309.2, 56.1]
  forbidden_vehicles: []
- id: w4
  center: [63.9, 151.91]
  radius: 0.76
  window: [0.5803, 1.0112]
  heading: [40.5, 104.7]
  forbidden_vehicles: []
- id: w5
  center: [149.75, 142.71]
  radius: 2.19
  window: [1.7633, 2.6069]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w6
  center: [132.65, 135.88]
  radius: 0.68
  window: [0.2963, 0.3876]
  heading: [238.1, 5.4]
  forbidden_vehicles: []
- id: w7
  center: [90.37, 176.94]
  radius: 0.55
  window: [0.0, null]
  heading: [197.6, 271.5]
  forbidden_vehicles: []
- id: w8
  center: [96.09, 61.07]
  radius: 1.45
  window: [1.1022, 1.8584]
  heading: [245.2, 62.7]
  forbidden_vehicles: []
- id: w9
  center: [108.83, 114.3]
  radius: 1.49
  window: [1.4689, 1.5167]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w10
  center: [55.5, 119.68]
  radius: 2.95
  window: [0.3261, null]
  heading: [59.0, 97.0]
  forbidden_vehicles: []
- id: w11
  center: [156.97, 94.0]
  radius: 1.54
  window: [0.4374, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w12
  center: [148.6, 127.81]
  radius: 2.62
  window: [0.1682, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w13
  center: [157.63, 61.02]
  radius: 1.65
  window: [0.0, null]
  heading: [227.3, 24.8]
  forbidden_vehicles: []
- id: w14
  center: [141.0, 133.39]
  radius: 1.93
  window: [0.058, null]
  heading: [162.4, 271.1]
  forbidden_vehicles: []
- id: w15
  center: [140.71, 162.51]
  radius: 1.5
  window: [1.147, 1.597]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w16
  center: [127.33, 88.96]
  radius: 2.3
  window: [0.5764, 0.9654]
  heading: [160.4, 298.5]
  forbidden_vehicles: []
- id: w17
  center: [118.7, 76.08]
  radius: 0.8
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w18
  center: [128.66, 92.51]
  radius: 0.62
  window: [1.4547, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w19
  center: [165.85, 63.48]
  radius: 2.76
  window: [1.2404, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: [uav1, uav4]
- id: w20
  center: [48.87, 79.71]
  radius: 2.58
  window: [0.0994, null]
  heading: [67.3, 112.5]
  forbidden_vehicles: [uav2]
relative:
- {from: w19, to: w12, min: -1.32, max: null}
- {from: w7, to: w13, min: 0.9287587045148243, max: 0.9287587045148243}
- {from: w9, to: w11, min: -0.5332890965759819, max: -0.5332890965759819}
- {from: w13, to: w15, min: null, max: 0.4507}
cost:
  base: 1.0
  gaussians:
  - center: [26.01, 55.47]
    height: 9.99
    sigma: [28.01, 17.41]
    correlation: -0.57
  - center: [155.04, 114.58]
    height: 6.88
    sigma: [8.28, 28.77]
    correlation: 0.33
  - center: [12.85, 71.87]
    height: 13.0
    sigma: [20.39, 20.87]
    correlation: 0.13
  - center: [199.27, 14.53]
    height: 17.39
    sigma: [12.7, 23.2]
    correlation: 0.51
  - center: [4.47, 169.01]
    height: 13.21
    sigma: [18.18, 12.95]
    correlation: -0.53
  - center: [115.99, 132.67]
    height: 15.0
    sigma: [16.9, 20.79]
    correlation: -0.34
keepouts:
- - [91.33, 121.77]
  - [82.39, 132.54]
  - [74.77, 109.81]
- - [36.3, 30.69]
  - [37.28, 19.44]
  - [49.33, 27.07]
objective: {makespan_weight: 0.0}
