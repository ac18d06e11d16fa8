name: planted-v3-wp15-s4
size: [200.0, 200.0]
units: {distance: mi, time: h}
vehicles:
- id: uav1
  start: [181.91, 27.9]
  heading: 218.6
  speed: 147.2
  turn_radius: 1.26
- id: uav2
  start: [44.02, 163.92]
  heading: 195.8
  speed: 118.8
  turn_radius: 1.4
- id: uav3
  start: [88.05, 149.7]
  heading: 354.3
  speed: 145.1
  turn_radius: 1.24
waypoints:
- id: w1
  center: [107.74, 149.73]
  radius: 2.83
  window: [0.9584, 1.0329]
  heading: [341.8, 31.8]
  forbidden_vehicles: []
- id: w2
  center: [40.4, 173.37]
  radius: 2.37
  window: [1.3062, 2.0019]
  heading: [94.8, 258.3]
  forbidden_vehicles: []
- id: w3
  center: [50.15, 160.49]
  radius: 2.53
  window: [0.0712, 0.9409]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w4
  center: [45.81, 83.54]
  radius: 2.34
  window: [0.0, null]
  heading: [251.9, 352.3]
  forbidden_vehicles: []
- id: w5
  center: [44.97, 160.43]
  radius: 1.23
  window: [1.6103, 2.4718]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w6
  center: [58.47, 96.1]
  radius: 2.98
  window: [1.381, 2.4556]
  heading: [290.5, 359.0]
  forbidden_vehicles: []
- id: w7
  center: [92.6, 33.95]
  radius: 0.99
  window: [0.0, null]
  heading: [116.7, 152.0]
  forbidden_vehicles: []
- id: w8
  center: [93.24, 55.81]
  radius: 0.93
  window: [1.866, 2.6328]
  heading: [289.9, 94.6]
  forbidden_vehicles: []
- id: w9
  center: [54.47, 87.5]
  radius: 1.63
  window: [1.2894, 1.3275]
  heading: [24.1, 169.3]
  forbidden_vehicles: []
- id: w10
  center: [30.84, 123.35]
  radius: 1.5
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w11
  center: [41.85, 119.5]
  radius: 1.92
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w12
  center: [94.03, 164.59]
  radius: 1.12
  window: [1.3854, 1.4736]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w13
  center: [157.72, 53.83]
  radius: 2.48
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w14
  center: [59.5, 161.9]
  radius: 1.1
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w15
  center: [119.87, 40.54]
  radius: 1.59
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: [uav2]
relative:
- {from: w9, to: w14, min: -1.0442285380280594, max: -1.0442285380280594}
- {from: w3, to: w12, min: 0.8395042916897357, max: 0.8395042916897357}
- {from: w12, to: w6, min: 0.48398611337727426, max: 0.48398611337727426}
- {from: w14, to: w3, min: 0.33737148754822904, max: 0.33737148754822904}
- {from: w11, to: w5, min: 1.7275972244172608, max: 1.7275972244172608}
- {from: w6, to: w10, min: -0.33046202732838403, max: -0.33046202732838403}
cost:
  base: 1.0
  gaussians:
  - center: [18.8, 135.62]
    height: 18.48
    sigma: [10.12, 28.05]
    correlation: -0.59
  - center: [190.88, 121.84]
    height: 6.65
    sigma: [9.95, 16.49]
    correlation: -0.08
  - center: [101.25, 103.44]
    height: 3.56
    sigma: [11.96, 9.48]
    correlation: 0.38
  - center: [30.18, 133.33]
    height: 3.59
    sigma: [21.67, 16.43]
    correlation: 0.0
  - center: [149.64, 62.01]
    height: 14.52
    sigma: [27.93, 23.68]
    correlation: 0.12
  - center: [138.05, 178.5]
    height: 2.45
    sigma: [29.87, 17.22]
    correlation: 0.47
keepouts:
- - [92.74, 114.52]
  - [93.24, 81.89]
  - [112.57, 102.37]
- - [155.63, 103.88]
  - [174.82, 89.62]
  - [176.55, 107.8]
objective: {makespan_weight: 0.0}
