name: v16-wp20-s0
size: [200.0, 200.0]
units: {distance: mi, time: h}
vehicles:
- id: uav1
  start: [158.37, 148.71]
  heading: 228.9
  speed: 126.0
  turn_radius: 1.49
- id: uav2
  start: [173.63, 135.35]
  heading: 201.0
  speed: 145.9
  turn_radius: 1.48
- id: uav3
  start: [51.02, 83.7]
  heading: 272.9
  speed: 104.1
  turn_radius: 1.14
- id: uav4
  start: [40.65, 103.44]
  heading: 349.6
  speed: 119.5
  turn_radius: 1.4
- id: uav5
  start: [146.13, 33.12]
  heading: 125.0
  speed: 111.7
  turn_radius: 1.08
- id: uav6
  start: [159.93, 64.24]
  heading: 312.5
  speed: 119.3
  turn_radius: 1.32
- id: uav7
  start: [166.98, 24.23]
  heading: 187.7
  speed: 116.5
  turn_radius: 1.21
- id: uav8
  start: [175.79, 39.29]
  heading: 20.2
  speed: 144.5
  turn_radius: 1.2
- id: uav9
  start: [113.78, 88.12]
  heading: 153.0
  speed: 130.3
  turn_radius: 1.46
- id: uav10
  start: [125.06, 183.66]
  heading: 197.8
  speed: 116.2
  turn_radius: 1.29
- id: uav11
  start: [79.13, 36.05]
  heading: 259.1
  speed: 130.4
  turn_radius: 1.09
- id: uav12
  start: [86.5, 90.9]
  heading: 195.7
  speed: 134.9
  turn_radius: 1.3
- id: uav13
  start: [100.06, 152.87]
  heading: 167.4
  speed: 106.1
  turn_radius: 1.05
- id: uav14
  start: [176.62, 40.4]
  heading: 180.7
  speed: 127.3
  turn_radius: 1.1
- id: uav15
  start: [92.81, 169.74]
  heading: 342.3
  speed: 105.0
  turn_radius: 1.24
- id: uav16
  start: [158.33, 128.93]
  heading: 16.8
  speed: 104.8
  turn_radius: 1.24
waypoints:
- id: w1
  center: [67.3, 87.27]
  radius: 2.42
  window: [0.0616, 0.4767]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w2
  center: [122.11, 152.82]
  radius: 2.28
  window: [1.0575, null]
  heading: [185.9, 323.8]
  forbidden_vehicles: []
- id: w3
  center: [167.57, 58.17]
  radius: 1.53
  window: [0.0, null]
  heading: [47.9, 158.9]
  forbidden_vehicles: []
- id: w4
  center: [140.09, 137.64]
  radius: 1.45
  window: [0.0101, 0.4762]
  heading: [151.0, 246.6]
  forbidden_vehicles: []
- id: w5
  center: [106.9, 36.36]
  radius: 2.69
  window: [0.2233, 0.2513]
  heading: [291.4, 26.0]
  forbidden_vehicles: []
- id: w6
  center: [97.87, 140.95]
  radius: 1.95
  window: [0.509, 0.5378]
  heading: [135.7, 200.9]
  forbidden_vehicles: []
- id: w7
  center: [107.17, 66.01]
  radius: 0.87
  window: [0.5547, 1.0374]
  heading: [210.7, 30.1]
  forbidden_vehicles: [uav4, uav5]
- id: w8
  center: [99.24, 128.44]
  radius: 1.27
  window: [0.5195, 0.5472]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w9
  center: [123.96, 48.4]
  radius: 1.79
  window: [0.0, null]
  heading: [144.7, 207.2]
  forbidden_vehicles: [uav14]
- id: w10
  center: [93.0, 76.54]
  radius: 1.27
  window: [0.9686, 1.0056]
  heading: [169.4, 293.8]
  forbidden_vehicles: []
- id: w11
  center: [137.72, 124.57]
  radius: 2.42
  window: [0.7248, 0.7733]
  heading: [13.2, 134.2]
  forbidden_vehicles: [uav4, uav5]
- id: w12
  center: [28.3, 77.25]
  radius: 1.52
  window: [0.4915, 0.8323]
  heading: [119.0, 205.0]
  forbidden_vehicles: []
- id: w13
  center: [69.87, 99.86]
  radius: 2.97
  window: [1.1522, 1.1799]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w14
  center: [145.22, 127.39]
  radius: 1.95
  window: [0.1836, 0.2062]
  heading: [117.6, 258.5]
  forbidden_vehicles: []
- id: w15
  center: [39.98, 96.7]
  radius: 0.84
  window: [0.1528, 0.1949]
  heading: [93.5, 221.9]
  forbidden_vehicles: []
- id: w16
  center: [117.72, 170.39]
  radius: 1.78
  window: [0.0135, 0.2393]
  heading: [181.6, 267.0]
  forbidden_vehicles: []
- id: w17
  center: [111.92, 108.94]
  radius: 2.19
  window: [0.0, 0.3046]
  heading: [59.9, 104.2]
  forbidden_vehicles: []
- id: w18
  center: [160.37, 54.96]
  radius: 2.45
  window: [0.0, null]
  heading: [82.7, 136.8]
  forbidden_vehicles: []
- id: w19
  center: [82.45, 142.45]
  radius: 1.52
  window: [0.0096, 0.4184]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w20
  center: [157.15, 50.69]
  radius: 2.54
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
relative:
- {from: w17, to: w12, min: 0.1719, max: null}
- {from: w15, to: w9, min: -0.105, max: 0.3186}
- {from: w18, to: w12, min: 0.0863, max: null}
- {from: w1, to: w6, min: 0.18353891476348028, max: 0.18353891476348028}
cost:
  base: 1.0
  gaussians:
  - center: [194.73, 174.16]
    height: 4.25
    sigma: [8.18, 24.72]
    correlation: -0.48
  - center: [10.17, 178.2]
    height: 15.08
    sigma: [29.44, 13.1]
    correlation: 0.49
  - center: [95.14, 20.73]
    height: 9.12
    sigma: [14.36, 23.57]
    correlation: -0.35
  - center: [71.03, 196.05]
    height: 13.74
    sigma: [19.19, 27.04]
    correlation: 0.13
  - center: [180.13, 129.8]
    height: 17.21
    sigma: [27.39, 20.92]
    correlation: 0.06
  - center: [47.45, 31.59]
    height: 12.29
    sigma: [13.42, 21.49]
    correlation: -0.45
keepouts:
- - [76.1, 60.32]
  - [72.57, 71.64]
  - [65.5, 59.0]
- - [36.33, 148.82]
  - [52.54, 152.02]
  - [33.21, 161.17]
objective: {makespan_weight: 0.0}
