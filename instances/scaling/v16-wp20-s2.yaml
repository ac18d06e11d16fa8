name: v16-wp20-s2
size: [200.0, 200.0]
units: {distance: mi, time: h}
vehicles:
- id: uav1
  start: [40.31, 55.83]
  heading: 185.0
  speed: 102.1
  turn_radius: 1.1
- id: uav2
  start: [185.66, 69.78]
  heading: 27.3
  speed: 136.5
  turn_radius: 1.27
- id: uav3
  start: [42.91, 134.53]
  heading: 227.5
  speed: 104.6
  turn_radius: 1.24
- id: uav4
  start: [59.57, 105.81]
  heading: 170.0
  speed: 103.7
  turn_radius: 1.26
- id: uav5
  start: [130.99, 177.99]
  heading: 30.8
  speed: 146.9
  turn_radius: 1.33
- id: uav6
  start: [47.59, 124.99]
  heading: 349.8
  speed: 145.9
  turn_radius: 1.49
- id: uav7
  start: [76.71, 48.48]
  heading: 263.3
  speed: 101.5
  turn_radius: 1.04
- id: uav8
  start: [84.67, 172.5]
  heading: 130.6
  speed: 149.1
  turn_radius: 1.38
- id: uav9
  start: [89.63, 48.47]
  heading: 235.0
  speed: 114.6
  turn_radius: 1.11
- id: uav10
  start: [178.48, 97.38]
  heading: 178.8
  speed: 128.6
  turn_radius: 1.49
- id: uav11
  start: [76.88, 153.77]
  heading: 55.4
  speed: 120.1
  turn_radius: 1.38
- id: uav12
  start: [80.94, 93.14]
  heading: 286.1
  speed: 131.4
  turn_radius: 1.1
- id: uav13
  start: [41.03, 90.71]
  heading: 221.0
  speed: 103.7
  turn_radius: 1.01
- id: uav14
  start: [171.35, 80.88]
  heading: 298.8
  speed: 139.4
  turn_radius: 1.23
- id: uav15
  start: [23.39, 109.4]
  heading: 216.5
  speed: 135.2
  turn_radius: 1.11
- id: uav16
  start: [140.56, 88.96]
  heading: 302.1
  speed: 130.0
  turn_radius: 1.03
waypoints:
- id: w1
  center: [46.31, 97.82]
  radius: 2.89
  window: [0.2076, 0.5425]
  heading: [133.4, 311.0]
  forbidden_vehicles: [uav2, uav15]
- id: w2
  center: [158.11, 154.08]
  radius: 1.47
  window: [0.6744, 0.9922]
  heading: [64.3, 196.9]
  forbidden_vehicles: []
- id: w3
  center: [156.82, 45.96]
  radius: 1.67
  window: [0.5026, 0.5461]
  heading: [51.4, 218.6]
  forbidden_vehicles: []
- id: w4
  center: [47.1, 117.91]
  radius: 0.85
  window: [0.647, null]
  heading: [10.9, 185.9]
  forbidden_vehicles: []
- id: w5
  center: [153.52, 47.81]
  radius: 2.85
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: [uav7, uav12]
- id: w6
  center: [62.36, 77.24]
  radius: 2.38
  window: [0.2946, null]
  heading: [121.6, 151.8]
  forbidden_vehicles: []
- id: w7
  center: [43.36, 91.11]
  radius: 2.54
  window: [0.0256, 0.4082]
  heading: [87.0, 255.9]
  forbidden_vehicles: []
- id: w8
  center: [123.64, 171.13]
  radius: 1.34
  window: [0.0, null]
  heading: [136.9, 206.7]
  forbidden_vehicles: []
- id: w9
  center: [84.61, 114.93]
  radius: 2.1
  window: [0.3808, 0.4209]
  heading: [350.3, 104.9]
  forbidden_vehicles: [uav6, uav8]
- id: w10
  center: [47.4, 162.65]
  radius: 1.82
  window: [0.4139, null]
  heading: [3.5, 143.2]
  forbidden_vehicles: []
- id: w11
  center: [191.39, 78.13]
  radius: 1.24
  window: [0.0, 0.344]
  heading: [6.8, 181.5]
  forbidden_vehicles: [uav12]
- id: w12
  center: [143.61, 125.8]
  radius: 1.38
  window: [0.5994, 0.6485]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w13
  center: [169.34, 128.38]
  radius: 1.75
  window: [0.5552, 0.5757]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w14
  center: [97.39, 72.95]
  radius: 2.65
  window: [0.2308, 0.529]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w15
  center: [27.08, 117.98]
  radius: 0.78
  window: [0.0, null]
  heading: [6.4, 147.2]
  forbidden_vehicles: []
- id: w16
  center: [177.85, 99.86]
  radius: 1.56
  window: [0.1933, null]
  heading: [80.3, 239.0]
  forbidden_vehicles: []
- id: w17
  center: [46.41, 163.56]
  radius: 1.04
  window: [0.2473, 0.2852]
  heading: [180.0, 283.5]
  forbidden_vehicles: [uav15]
- id: w18
  center: [43.95, 115.61]
  radius: 2.81
  window: [0.0665, 0.3138]
  heading: [224.1, 266.9]
  forbidden_vehicles: []
- id: w19
  center: [101.48, 105.78]
  radius: 0.99
  window: [0.2479, 0.2798]
  heading: [349.9, 110.9]
  forbidden_vehicles: []
- id: w20
  center: [36.07, 147.77]
  radius: 1.26
  window: [1.0593, 1.2459]
  heading: [97.7, 131.8]
  forbidden_vehicles: []
relative:
- {from: w6, to: w17, min: null, max: 0.0779}
- {from: w11, to: w8, min: 0.9412, max: 1.128}
- {from: w4, to: w11, min: -0.7089390460159661, max: -0.7089390460159661}
- {from: w9, to: w1, min: -0.0989, max: 0.0594}
cost:
  base: 1.0
  gaussians:
  - center: [37.04, 36.18]
    height: 8.04
    sigma: [20.43, 10.01]
    correlation: 0.38
  - center: [48.9, 141.15]
    height: 16.64
    sigma: [27.57, 27.13]
    correlation: 0.42
  - center: [93.28, 173.36]
    height: 16.94
    sigma: [7.24, 28.17]
    correlation: 0.27
  - center: [53.29, 76.18]
    height: 3.52
    sigma: [16.24, 9.18]
    correlation: 0.14
  - center: [167.97, 195.84]
    height: 16.61
    sigma: [23.12, 27.07]
    correlation: -0.37
  - center: [59.48, 21.75]
    height: 15.43
    sigma: [23.14, 19.71]
    correlation: 0.18
keepouts:
- - [135.44, 21.54]
  - [126.8, 54.79]
  - [107.38, 35.26]
- - [134.22, 40.63]
  - [107.55, 32.83]
  - [128.46, 22.44]
objective: {makespan_weight: 0.0}
