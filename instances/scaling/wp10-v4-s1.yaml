name: wp10-v4-s1
size: [200.0, 200.0]
units: {distance: mi, time: h}
vehicles:
- id: uav1
  start: [90.15, 33.93]
  heading: 159.8
  speed: 108.6
  turn_radius: 1.45
- id: uav2
  start: [163.89, 44.55]
  heading: 52.7
  speed: 128.8
  turn_radius: 1.43
- id: uav3
  start: [179.18, 110.11]
  heading: 277.7
  speed: 100.9
  turn_radius: 1.39
- id: uav4
  start: [117.73, 72.45]
  heading: 104.4
  speed: 101.2
  turn_radius: 1.05
waypoints:
- id: w1
  center: [74.18, 171.72]
  radius: 1.81
  window: [1.1613, 1.7542]
  heading: [343.2, 128.5]
  forbidden_vehicles: [uav2, uav3]
- id: w2
  center: [172.86, 66.04]
  radius: 2.6
  window: [0.129, null]
  heading: [328.2, 122.9]
  forbidden_vehicles: []
- id: w3
  center: [87.47, 54.92]
  radius: 2.07
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w4
  center: [117.74, 71.47]
  radius: 1.61
  window: [0.0, 0.6195]
  heading: [126.2, 306.3]
  forbidden_vehicles: [uav2, uav3]
- id: w5
  center: [91.27, 167.01]
  radius: 2.62
  window: [1.2895, 1.8165]
  heading: [276.5, 343.2]
  forbidden_vehicles: []
- id: w6
  center: [71.72, 89.45]
  radius: 1.97
  window: [0.1179, null]
  heading: [142.9, 231.4]
  forbidden_vehicles: []
- id: w7
  center: [137.43, 126.77]
  radius: 0.91
  window: [1.7401, 2.4806]
  heading: [290.1, 29.5]
  forbidden_vehicles: []
- id: w8
  center: [39.84, 99.75]
  radius: 1.08
  window: [0.0, null]
  heading: [135.7, 313.8]
  forbidden_vehicles: []
- id: w9
  center: [80.71, 125.9]
  radius: 1.9
  window: [0.5292, 1.126]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w10
  center: [159.35, 101.46]
  radius: 2.58
  window: [0.2734, null]
  heading: [43.8, 197.5]
  forbidden_vehicles: []
relative:
- {from: w4, to: w8, min: 0.8155541918348759, max: 0.8155541918348759}
- {from: w1, to: w2, min: -1.1701, max: -0.6399}
- {from: w6, to: w9, min: -0.0417, max: 0.3441}
- {from: w4, to: w7, min: 1.9947169206025994, max: 1.9947169206025994}
cost:
  base: 1.0
  gaussians:
  - center: [59.88, 41.14]
    height: 13.29
    sigma: [18.14, 12.63]
    correlation: 0.27
  - center: [171.21, 194.87]
    height: 6.75
    sigma: [27.01, 28.36]
    correlation: -0.04
  - center: [129.9, 87.16]
    height: 2.18
    sigma: [10.84, 7.38]
    correlation: -0.15
  - center: [117.21, 100.29]
    height: 12.87
    sigma: [12.29, 12.46]
    correlation: 0.41
  - center: [192.72, 2.71]
    height: 7.0
    sigma: [17.08, 19.91]
    correlation: -0.54
  - center: [132.58, 31.5]
    height: 14.41
    sigma: [17.19, 28.85]
    correlation: -0.25
keepouts:
- - [39.63, 122.41]
  - [40.04, 146.02]
  - [23.44, 139.49]
- - [141.58, 84.86]
  - [141.37, 95.89]
  - [127.3, 93.16]
objective: {makespan_weight: 0.0}
