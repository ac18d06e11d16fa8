name: planted-v4-wp20-s6
size: [200.0, 200.0]
units: {distance: mi, time: h}
vehicles:
- id: uav1
  start: [77.48, 78.41]
  heading: 355.5
  speed: 126.9
  turn_radius: 1.17
- id: uav2
  start: [70.75, 130.95]
  heading: 44.3
  speed: 131.6
  turn_radius: 1.34
- id: uav3
  start: [15.53, 182.35]
  heading: 297.7
  speed: 102.6
  turn_radius: 1.43
- id: uav4
  start: [49.68, 160.18]
  heading: 155.7
  speed: 139.3
  turn_radius: 1.02
waypoints:
- id: w1
  center: [104.06, 128.05]
  radius: 2.05
  window: [1.2293, 1.7781]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w2
  center: [66.04, 101.11]
  radius: 2.37
  window: [1.6094, 1.6516]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w3
  center: [106.28, 143.77]
  radius: 2.88
  window: [0.0, null]
  heading: [201.5, 244.7]
  forbidden_vehicles: [uav1]
- id: w4
  center: [44.26, 66.81]
  radius: 1.33
  window: [0.1904, null]
  heading: [217.1, 286.0]
  forbidden_vehicles: []
- id: w5
  center: [45.93, 116.74]
  radius: 0.74
  window: [1.7776, 2.3615]
  heading: [22.5, 63.6]
  forbidden_vehicles: []
- id: w6
  center: [60.15, 80.16]
  radius: 2.32
  window: [0.5811, 1.4419]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w7
  center: [101.29, 102.78]
  radius: 2.69
  window: [0.2383, 0.3097]
  heading: [16.2, 52.9]
  forbidden_vehicles: []
- id: w8
  center: [46.56, 115.98]
  radius: 0.64
  window: [0.3014, 0.3678]
  heading: [194.4, 289.3]
  forbidden_vehicles: [uav2]
- id: w9
  center: [142.62, 165.06]
  radius: 1.29
  window: [0.7719, null]
  heading: [197.3, 329.4]
  forbidden_vehicles: [uav1, uav3]
- id: w10
  center: [127.54, 151.72]
  radius: 1.88
  window: [1.3482, 2.1705]
  heading: [214.9, 258.2]
  forbidden_vehicles: []
- id: w11
  center: [117.89, 148.82]
  radius: 2.56
  window: [0.3617, 0.4302]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w12
  center: [165.36, 171.51]
  radius: 2.01
  window: [0.5127, 1.4236]
  heading: [22.0, 83.6]
  forbidden_vehicles: []
- id: w13
  center: [121.43, 122.54]
  radius: 1.23
  window: [0.287, 0.6967]
  heading: [350.4, 95.2]
  forbidden_vehicles: []
- id: w14
  center: [104.35, 148.44]
  radius: 1.74
  window: [0.0, null]
  heading: [294.9, 74.7]
  forbidden_vehicles: []
- id: w15
  center: [179.63, 175.77]
  radius: 1.9
  window: [0.9897, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w16
  center: [180.92, 125.06]
  radius: 2.07
  window: [1.4978, 2.1057]
  heading: [236.8, 278.4]
  forbidden_vehicles: []
- id: w17
  center: [40.18, 76.31]
  radius: 2.03
  window: [1.8292, 2.146]
  heading: [93.1, 253.5]
  forbidden_vehicles: []
- id: w18
  center: [108.29, 115.49]
  radius: 1.31
  window: [1.9601, 2.1994]
  heading: [200.1, 297.9]
  forbidden_vehicles: [uav3]
- id: w19
  center: [35.2, 173.84]
  radius: 1.45
  window: [0.0, null]
  heading: [290.2, 13.9]
  forbidden_vehicles: []
- id: w20
  center: [154.88, 160.73]
  radius: 2.7
  window: [0.3377, 0.8017]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
relative:
- {from: w5, to: w13, min: -1.9724, max: -1.3877}
- {from: w15, to: w17, min: 0.7439379433669462, max: 0.7439379433669462}
- {from: w10, to: w17, min: -0.1654, max: null}
- {from: w8, to: w5, min: null, max: 1.8219}
cost:
  base: 1.0
  gaussians:
  - center: [146.25, 134.0]
    height: 9.92
    sigma: [22.85, 9.97]
    correlation: -0.09
  - center: [156.31, 157.73]
    height: 15.55
    sigma: [29.96, 15.37]
    correlation: 0.5
  - center: [155.23, 152.31]
    height: 7.8
    sigma: [8.19, 24.46]
    correlation: -0.52
  - center: [131.89, 3.12]
    height: 5.34
    sigma: [16.65, 26.03]
    correlation: -0.24
  - center: [184.46, 188.34]
    height: 15.52
    sigma: [14.34, 16.89]
    correlation: 0.56
  - center: [113.47, 118.92]
    height: 12.17
    sigma: [9.78, 29.8]
    correlation: 0.11
  - center: [135.76, 162.46]
    height: 10.89
    sigma: [11.95, 28.48]
    correlation: -0.39
  - center: [73.76, 140.66]
    height: 9.97
    sigma: [20.27, 11.33]
    correlation: 0.42
  - center: [172.71, 87.9]
    height: 18.5
    sigma: [26.85, 21.55]
    correlation: -0.33
  - center: [6.24, 186.34]
    height: 18.69
    sigma: [20.73, 18.91]
    correlation: 0.28
keepouts:
- - [112.19, 37.98]
  - [122.24, 30.05]
  - [126.25, 44.93]
- - [121.69, 63.85]
  - [112.15, 80.14]
  - [106.2, 65.18]
- - [31.98, 125.51]
  - [14.24, 139.87]
  - [10.35, 121.96]
- - [131.77, 95.31]
  - [156.44, 98.52]
  - [140.28, 122.02]
objective: {makespan_weight: 0.0}
