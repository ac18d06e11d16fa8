name: planted-v6-wp12-s8
size: [200.0, 200.0]
units: {distance: mi, time: h}
vehicles:
- id: uav1
  start: [68.82, 149.63]
  heading: 313.2
  speed: 116.3
  turn_radius: 1.49
- id: uav2
  start: [78.11, 32.4]
  heading: 172.4
  speed: 119.6
  turn_radius: 1.22
- id: uav3
  start: [45.77, 47.34]
  heading: 293.0
  speed: 112.1
  turn_radius: 1.13
- id: uav4
  start: [115.64, 117.93]
  heading: 232.9
  speed: 121.1
  turn_radius: 1.13
- id: uav5
  start: [77.88, 62.95]
  heading: 6.0
  speed: 145.6
  turn_radius: 1.08
- id: uav6
  start: [81.65, 120.08]
  heading: 162.8
  speed: 109.1
  turn_radius: 1.2
waypoints:
- id: w1
  center: [88.9, 52.82]
  radius: 0.55
  window: [0.2637, 0.3322]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w2
  center: [90.7, 155.46]
  radius: 2.36
  window: [0.3335, null]
  heading: [8.1, 180.5]
  forbidden_vehicles: []
- id: w3
  center: [59.14, 65.03]
  radius: 2.54
  window: [0.2022, 0.8632]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w4
  center: [76.31, 154.87]
  radius: 2.53
  window: [0.0022, 0.6686]
  heading: [353.6, 46.4]
  forbidden_vehicles: []
- id: w5
  center: [174.82, 62.25]
  radius: 3.0
  window: [1.6672, 1.9433]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w6
  center: [166.4, 89.06]
  radius: 1.73
  window: [1.2124, 1.8895]
  heading: [258.2, 299.9]
  forbidden_vehicles: []
- id: w7
  center: [61.64, 44.03]
  radius: 0.84
  window: [0.0, 0.5583]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w8
  center: [127.88, 161.81]
  radius: 0.72
  window: [0.7415, 0.8041]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w9
  center: [148.19, 145.25]
  radius: 1.78
  window: [0.6562, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w10
  center: [101.21, 149.72]
  radius: 2.27
  window: [0.0, null]
  heading: [172.9, 328.8]
  forbidden_vehicles: []
- id: w11
  center: [126.16, 115.67]
  radius: 0.65
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w12
  center: [87.65, 85.61]
  radius: 2.13
  window: [0.3258, 0.7789]
  heading: [252.4, 19.1]
  forbidden_vehicles: []
relative:
- {from: w1, to: w8, min: 0.1321, max: 0.8062}
- {from: w3, to: w7, min: -0.43848260421662205, max: -0.43848260421662205}
- {from: w11, to: w6, min: 1.0524, max: 1.6512}
- {from: w11, to: w10, min: 0.7175614470117612, max: 0.7175614470117612}
cost:
  base: 1.0
  gaussians:
  - center: [168.83, 82.18]
    height: 2.25
    sigma: [10.96, 11.38]
    correlation: -0.53
  - center: [192.23, 85.67]
    height: 12.05
    sigma: [20.3, 28.65]
    correlation: 0.05
  - center: [68.4, 87.37]
    height: 7.56
    sigma: [24.14, 26.9]
    correlation: -0.39
  - center: [5.95, 173.39]
    height: 13.66
    sigma: [28.4, 14.05]
    correlation: -0.36
  - center: [179.85, 12.5]
    height: 16.1
    sigma: [25.1, 26.19]
    correlation: -0.05
  - center: [45.04, 6.0]
    height: 10.46
    sigma: [29.94, 14.26]
    correlation: 0.04
keepouts: []
objective: {makespan_weight: 0.0}
