name: wp10-v4-s2
size: [200.0, 200.0]
units: {distance: mi, time: h}
vehicles:
- id: uav1
  start: [26.65, 104.8]
  heading: 113.4
  speed: 138.3
  turn_radius: 1.41
- id: uav2
  start: [75.67, 16.02]
  heading: 182.2
  speed: 138.1
  turn_radius: 1.09
- id: uav3
  start: [60.18, 133.65]
  heading: 335.3
  speed: 126.2
  turn_radius: 1.43
- id: uav4
  start: [134.39, 58.67]
  heading: 227.3
  speed: 135.5
  turn_radius: 1.17
waypoints:
- id: w1
  center: [81.3, 167.36]
  radius: 1.1
  window: [0.3086, 0.3521]
  heading: [291.5, 104.5]
  forbidden_vehicles: []
- id: w2
  center: [137.98, 63.03]
  radius: 1.18
  window: [0.0885, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w3
  center: [102.81, 120.64]
  radius: 2.44
  window: [0.9478, 1.011]
  heading: [174.8, 300.7]
  forbidden_vehicles: []
- id: w4
  center: [57.77, 126.29]
  radius: 1.88
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w5
  center: [76.65, 137.03]
  radius: 1.88
  window: [0.4123, 0.4581]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w6
  center: [109.56, 156.58]
  radius: 0.86
  window: [0.4402, null]
  heading: [240.8, 348.6]
  forbidden_vehicles: []
- id: w7
  center: [106.37, 15.4]
  radius: 2.09
  window: [0.0, null]
  heading: [338.1, 143.7]
  forbidden_vehicles: []
- id: w8
  center: [92.86, 136.62]
  radius: 2.87
  window: [0.6166, null]
  heading: [150.8, 280.3]
  forbidden_vehicles: [uav1, uav4]
- id: w9
  center: [102.69, 89.79]
  radius: 1.05
  window: [1.5302, 2.0293]
  heading: [6.9, 151.9]
  forbidden_vehicles: []
- id: w10
  center: [91.37, 71.57]
  radius: 1.03
  window: [0.0, null]
  heading: [247.6, 301.9]
  forbidden_vehicles: [uav2, uav3]
relative:
- {from: w9, to: w5, min: -1.2845344945360297, max: -1.2845344945360297}
- {from: w7, to: w9, min: 1.3932, max: null}
- {from: w8, to: w9, min: 0.5637, max: 1.2721}
- {from: w4, to: w6, min: 0.4423761511917333, max: 0.4423761511917333}
cost:
  base: 1.0
  gaussians:
  - center: [15.6, 72.31]
    height: 7.59
    sigma: [16.14, 12.71]
    correlation: -0.39
  - center: [198.93, 131.83]
    height: 2.93
    sigma: [7.54, 7.12]
    correlation: -0.35
  - center: [26.29, 22.72]
    height: 6.48
    sigma: [11.11, 21.81]
    correlation: -0.19
  - center: [31.98, 94.57]
    height: 15.67
    sigma: [9.27, 19.96]
    correlation: -0.05
  - center: [172.09, 127.8]
    height: 14.76
    sigma: [17.21, 20.89]
    correlation: 0.04
  - center: [84.87, 18.57]
    height: 13.37
    sigma: [12.09, 11.96]
    correlation: 0.01
keepouts:
- - [178.16, 170.65]
  - [165.0, 180.31]
  - [161.18, 167.5]
- - [157.38, 133.31]
  - [145.34, 144.81]
  - [140.3, 133.38]
objective: {makespan_weight: 0.0}
