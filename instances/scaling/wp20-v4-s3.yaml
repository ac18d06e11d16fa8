name: wp20-v4-s3
size: [200.0, 200.0]
units: {distance: mi, time: h}
vehicles:
- id: uav1
  start: [21.2, 34.34]
  heading: 211.0
  speed: 135.1
  turn_radius: 1.47
- id: uav2
  start: [177.8, 164.98]
  heading: 26.2
  speed: 132.9
  turn_radius: 1.07
- id: uav3
  start: [51.94, 132.61]
  heading: 104.4
  speed: 130.1
  turn_radius: 1.42
- id: uav4
  start: [149.05, 177.38]
  heading: 96.0
  speed: 125.7
  turn_radius: 1.35
waypoints:
- id: w1
  center: [161.7, 93.12]
  radius: 0.86
  window: [1.344, 2.533]
  heading: [282.4, 86.4]
  forbidden_vehicles: []
- id: w2
  center: [110.19, 51.91]
  radius: 0.65
  window: [1.3473, null]
  heading: [22.3, 53.1]
  forbidden_vehicles: []
- id: w3
  center: [74.66, 57.51]
  radius: 0.57
  window: [0.6645, 1.3903]
  heading: [277.5, 4.2]
  forbidden_vehicles: []
- id: w4
  center: [98.3, 73.14]
  radius: 1.41
  window: [0.9165, 0.9804]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w5
  center: [153.23, 181.69]
  radius: 1.89
  window: [0.0, 0.7016]
  heading: [43.3, 143.0]
  forbidden_vehicles: []
- id: w6
  center: [134.28, 112.44]
  radius: 2.23
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w7
  center: [19.09, 57.78]
  radius: 0.99
  window: [0.1151, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w8
  center: [35.33, 103.89]
  radius: 2.83
  window: [0.3083, 1.0318]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w9
  center: [122.68, 76.01]
  radius: 1.75
  window: [2.0122, 2.9197]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w10
  center: [114.37, 70.19]
  radius: 1.09
  window: [0.5092, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w11
  center: [148.69, 131.15]
  radius: 1.51
  window: [0.0, null]
  heading: [211.5, 260.3]
  forbidden_vehicles: [uav1]
- id: w12
  center: [122.64, 62.42]
  radius: 2.82
  window: [1.1673, null]
  heading: [27.8, 132.2]
  forbidden_vehicles: []
- id: w13
  center: [136.77, 45.33]
  radius: 1.68
  window: [0.9158, 0.9735]
  heading: [240.9, 338.3]
  forbidden_vehicles: []
- id: w14
  center: [54.86, 86.04]
  radius: 1.86
  window: [0.4188, 1.1073]
  heading: [282.2, 24.4]
  forbidden_vehicles: []
- id: w15
  center: [107.69, 131.88]
  radius: 0.58
  window: [0.4864, 1.2771]
  heading: [193.9, 269.9]
  forbidden_vehicles: []
- id: w16
  center: [156.25, 98.66]
  radius: 1.12
  window: [2.2704, 2.3699]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w17
  center: [134.08, 167.53]
  radius: 1.96
  window: [0.3389, 0.9438]
  heading: [142.8, 267.6]
  forbidden_vehicles: []
- id: w18
  center: [161.67, 27.0]
  radius: 2.1
  window: [0.7832, null]
  heading: [348.0, 86.7]
  forbidden_vehicles: []
- id: w19
  center: [73.25, 114.23]
  radius: 2.18
  window: [0.0, 0.5555]
  heading: [302.3, 18.6]
  forbidden_vehicles: [uav1]
- id: w20
  center: [95.91, 115.25]
  radius: 0.91
  window: [0.0, null]
  heading: [178.0, 357.8]
  forbidden_vehicles: []
relative:
- {from: w1, to: w7, min: -2.3987, max: null}
- {from: w12, to: w19, min: -1.3825571297308425, max: -1.3825571297308425}
- {from: w9, to: w5, min: -2.783, max: -2.2793}
- {from: w20, to: w3, min: -0.4245, max: null}
cost:
  base: 1.0
  gaussians:
  - center: [13.06, 155.66]
    height: 3.99
    sigma: [8.67, 24.28]
    correlation: 0.21
  - center: [25.02, 53.07]
    height: 4.22
    sigma: [9.41, 28.05]
    correlation: 0.31
  - center: [156.92, 146.21]
    height: 9.31
    sigma: [9.45, 18.62]
    correlation: -0.0
  - center: [24.88, 21.31]
    height: 19.75
    sigma: [13.49, 22.14]
    correlation: -0.35
  - center: [34.87, 55.0]
    height: 14.02
    sigma: [21.31, 10.02]
    correlation: 0.44
  - center: [116.6, 113.55]
    height: 3.25
    sigma: [13.46, 26.79]
    correlation: 0.04
keepouts:
- - [118.9, 17.43]
  - [137.82, 11.6]
  - [136.15, 27.09]
- - [80.78, 177.77]
  - [92.45, 163.27]
  - [102.9, 179.35]
objective: {makespan_weight: 0.0}
