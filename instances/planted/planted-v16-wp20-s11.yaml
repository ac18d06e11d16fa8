name: planted-v16-wp20-s11
size: [300.0, 300.0]
units: {distance: mi, time: h}
vehicles:
- id: uav1
  start: [177.4, 22.75]
  heading: 53.3
  speed: 106.4
  turn_radius: 1.25
- id: uav2
  start: [50.04, 271.05]
  heading: 223.9
  speed: 146.4
  turn_radius: 1.04
- id: uav3
  start: [193.97, 89.33]
  heading: 49.7
  speed: 118.4
  turn_radius: 1.26
- id: uav4
  start: [153.34, 235.52]
  heading: 197.7
  speed: 139.4
  turn_radius: 1.34
- id: uav5
  start: [164.51, 145.58]
  heading: 127.2
  speed: 149.0
  turn_radius: 1.1
- id: uav6
  start: [231.59, 249.18]
  heading: 46.4
  speed: 129.6
  turn_radius: 1.12
- id: uav7
  start: [37.44, 256.9]
  heading: 154.8
  speed: 123.4
  turn_radius: 1.14
- id: uav8
  start: [69.6, 258.39]
  heading: 78.2
  speed: 107.4
  turn_radius: 1.34
- id: uav9
  start: [108.35, 141.61]
  heading: 326.2
  speed: 101.7
  turn_radius: 1.1
- id: uav10
  start: [19.56, 58.15]
  heading: 358.7
  speed: 134.9
  turn_radius: 1.17
- id: uav11
  start: [29.76, 24.19]
  heading: 304.5
  speed: 123.0
  turn_radius: 1.35
- id: uav12
  start: [100.69, 39.09]
  heading: 62.2
  speed: 129.4
  turn_radius: 1.15
- id: uav13
  start: [140.9, 49.34]
  heading: 266.1
  speed: 101.2
  turn_radius: 1.42
- id: uav14
  start: [176.57, 256.85]
  heading: 9.7
  speed: 109.8
  turn_radius: 1.03
- id: uav15
  start: [40.08, 19.85]
  heading: 105.5
  speed: 140.3
  turn_radius: 1.1
- id: uav16
  start: [245.29, 73.65]
  heading: 113.5
  speed: 136.4
  turn_radius: 1.25
waypoints:
- id: w1
  center: [115.12, 138.9]
  radius: 2.21
  window: [0.0, null]
  heading: [308.9, 342.2]
  forbidden_vehicles: [uav11, uav15]
- id: w2
  center: [142.0, 40.8]
  radius: 1.27
  window: [0.2874, 0.623]
  heading: [110.0, 173.7]
  forbidden_vehicles: []
- id: w3
  center: [217.79, 243.46]
  radius: 1.18
  window: [0.0017, 0.5391]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w4
  center: [225.79, 134.92]
  radius: 0.95
  window: [0.0876, null]
  heading: [14.5, 64.6]
  forbidden_vehicles: []
- id: w5
  center: [172.44, 217.37]
  radius: 1.94
  window: [0.0359, 0.5623]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w6
  center: [94.25, 276.65]
  radius: 2.62
  window: [0.0, null]
  heading: [290.6, 28.4]
  forbidden_vehicles: []
- id: w7
  center: [108.16, 22.8]
  radius: 2.69
  window: [0.6529, null]
  heading: [315.0, 129.4]
  forbidden_vehicles: []
- id: w8
  center: [108.06, 86.17]
  radius: 1.31
  window: [1.4945, 1.9435]
  heading: [158.5, 322.2]
  forbidden_vehicles: []
- id: w9
  center: [111.57, 49.81]
  radius: 1.15
  window: [0.3332, 0.9963]
  heading: [0.0, 360.0]
  forbidden_vehicles: [uav10, uav15]
- id: w10
  center: [236.3, 133.56]
  radius: 1.92
  window: [0.7592, 1.2196]
  heading: [244.5, 16.1]
  forbidden_vehicles: []
- id: w11
  center: [37.42, 24.87]
  radius: 1.16
  window: [0.0, null]
  heading: [333.4, 37.8]
  forbidden_vehicles: [uav3]
- id: w12
  center: [65.72, 272.55]
  radius: 0.55
  window: [0.0564, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w13
  center: [54.97, 58.46]
  radius: 1.84
  window: [0.2152, 0.598]
  heading: [331.3, 51.3]
  forbidden_vehicles: []
- id: w14
  center: [226.54, 148.74]
  radius: 0.53
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w15
  center: [257.92, 91.85]
  radius: 2.8
  window: [0.0, null]
  heading: [39.2, 76.1]
  forbidden_vehicles: []
- id: w16
  center: [144.48, 165.98]
  radius: 2.76
  window: [0.0, null]
  heading: [220.9, 274.9]
  forbidden_vehicles: []
- id: w17
  center: [210.34, 170.36]
  radius: 2.23
  window: [0.3447, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w18
  center: [165.67, 223.01]
  radius: 2.53
  window: [0.0, 0.5271]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w19
  center: [141.31, 132.12]
  radius: 2.28
  window: [1.2478, 1.2869]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w20
  center: [127.74, 82.75]
  radius: 1.27
  window: [0.1635, 0.6998]
  heading: [50.8, 213.0]
  forbidden_vehicles: [uav3, uav5]
relative:
- {from: w19, to: w4, min: -0.9501, max: null}
- {from: w2, to: w10, min: 0.6508907626687388, max: 0.6508907626687388}
- {from: w16, to: w20, min: -0.8792, max: null}
- {from: w16, to: w6, min: null, max: -0.1201}
cost:
  base: 1.0
  gaussians:
  - center: [118.76, 93.8]
    height: 11.02
    sigma: [10.26, 9.67]
    correlation: -0.28
  - center: [178.76, 224.82]
    height: 19.23
    sigma: [38.45, 42.88]
    correlation: 0.16
  - center: [220.17, 176.21]
    height: 3.47
    sigma: [11.23, 36.37]
    correlation: -0.36
  - center: [236.95, 139.22]
    height: 2.13
    sigma: [29.22, 24.95]
    correlation: -0.51
  - center: [78.32, 91.99]
    height: 8.22
    sigma: [34.45, 15.02]
    correlation: -0.07
  - center: [182.05, 283.9]
    height: 4.07
    sigma: [11.86, 15.9]
    correlation: -0.34
keepouts:
- - [68.49, 223.85]
  - [110.0, 220.31]
  - [99.46, 251.61]
- - [78.9, 129.3]
  - [68.78, 153.21]
  - [52.3, 124.2]
objective: {makespan_weight: 0.0}
