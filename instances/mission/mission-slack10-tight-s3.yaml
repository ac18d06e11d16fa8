name: mission-slack10-tight-s3
size: [200.0, 200.0]
units: {distance: mi, time: h}
vehicles:
- id: uav1
  start: [151.82, 114.13]
  heading: 33.9
  speed: 104.3
  turn_radius: 1.12
- id: uav2
  start: [41.48, 140.35]
  heading: 40.9
  speed: 121.7
  turn_radius: 1.24
- id: uav3
  start: [88.07, 114.93]
  heading: 265.6
  speed: 119.6
  turn_radius: 1.26
waypoints:
- id: w1
  center: [60.75, 102.23]
  radius: 1.03
  window: [2.0679, 2.1431]
  heading: [202.4, 240.9]
  forbidden_vehicles: []
- id: w2
  center: [57.15, 166.88]
  radius: 1.43
  window: [3.179, 4.104]
  heading: [49.9, 226.7]
  forbidden_vehicles: [uav2]
- id: w3
  center: [116.47, 118.18]
  radius: 1.99
  window: [2.6439, 3.2784]
  heading: [114.5, 200.5]
  forbidden_vehicles: []
- id: w4
  center: [69.28, 103.45]
  radius: 0.87
  window: [2.0495, 3.0382]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w5
  center: [30.08, 177.26]
  radius: 0.89
  window: [6.3471, 7.3107]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w6
  center: [73.22, 100.74]
  radius: 2.11
  window: [4.0514, 4.1276]
  heading: [164.0, 268.0]
  forbidden_vehicles: []
- id: w7
  center: [69.44, 168.09]
  radius: 0.61
  window: [4.0396, 4.6849]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w8
  center: [60.07, 125.65]
  radius: 1.46
  window: [5.8263, 6.7362]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w9
  center: [93.89, 149.09]
  radius: 0.63
  window: [0.9607, 2.0401]
  heading: [203.1, 246.2]
  forbidden_vehicles: []
- id: w10
  center: [76.65, 89.01]
  radius: 1.26
  window: [1.8345, 1.9073]
  heading: [308.8, 54.1]
  forbidden_vehicles: []
- id: w11
  center: [82.23, 168.25]
  radius: 0.59
  window: [0.6249, 1.0042]
  heading: [120.3, 290.0]
  forbidden_vehicles: []
- id: w12
  center: [55.6, 63.99]
  radius: 2.77
  window: [1.9394, 2.5483]
  heading: [290.5, 92.0]
  forbidden_vehicles: []
- id: w13
  center: [97.65, 90.41]
  radius: 1.44
  window: [2.4267, 3.0734]
  heading: [203.9, 342.0]
  forbidden_vehicles: []
- id: w14
  center: [81.23, 143.57]
  radius: 0.78
  window: [0.542, 1.2386]
  heading: [148.3, 284.2]
  forbidden_vehicles: [uav1]
- id: w15
  center: [84.91, 77.3]
  radius: 0.64
  window: [5.1666, 6.0097]
  heading: [35.9, 196.9]
  forbidden_vehicles: []
- id: w16
  center: [98.18, 150.72]
  radius: 2.46
  window: [3.309, 3.7596]
  heading: [290.3, 358.3]
  forbidden_vehicles: []
- id: w17
  center: [122.84, 105.59]
  radius: 0.95
  window: [2.2318, 2.3236]
  heading: [8.5, 110.7]
  forbidden_vehicles: []
- id: w18
  center: [80.64, 148.23]
  radius: 0.69
  window: [2.7479, 4.0142]
  heading: [0.0, 360.0]
  forbidden_vehicles: [uav3]
- id: w19
  center: [79.52, 106.98]
  radius: 0.66
  window: [2.0294, 2.9969]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w20
  center: [84.4, 145.2]
  radius: 2.93
  window: [0.0, 0.8562]
  heading: [295.1, 62.1]
  forbidden_vehicles: []
- id: w21
  center: [119.08, 126.21]
  radius: 2.12
  window: [5.0082, 5.127]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w22
  center: [52.8, 144.83]
  radius: 2.01
  window: [4.5471, 5.2591]
  heading: [0.0, 360.0]
  forbidden_vehicles: [uav1, uav2]
- id: w23
  center: [50.62, 122.52]
  radius: 2.28
  window: [3.9414, 4.5323]
  heading: [265.2, 338.1]
  forbidden_vehicles: []
- id: w24
  center: [142.28, 106.1]
  radius: 0.66
  window: [5.012, 5.913]
  heading: [114.5, 162.8]
  forbidden_vehicles: []
- id: w25
  center: [101.93, 125.17]
  radius: 2.57
  window: [3.157, 4.0726]
  heading: [230.6, 284.7]
  forbidden_vehicles: [uav1]
- id: w26
  center: [62.32, 72.6]
  radius: 0.91
  window: [4.8132, 4.8868]
  heading: [255.8, 304.6]
  forbidden_vehicles: []
- id: w27
  center: [71.57, 97.76]
  radius: 0.7
  window: [4.9557, 6.0458]
  heading: [271.6, 334.0]
  forbidden_vehicles: []
- id: w28
  center: [104.42, 163.88]
  radius: 1.72
  window: [1.1415, 1.9075]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w29
  center: [13.89, 72.03]
  radius: 2.69
  window: [0.8215, 1.9729]
  heading: [202.6, 253.2]
  forbidden_vehicles: [uav3]
- id: w30
  center: [56.65, 84.52]
  radius: 1.31
  window: [0.7997, 1.666]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w31
  center: [99.37, 167.84]
  radius: 1.32
  window: [0.2347, 0.7179]
  heading: [59.7, 221.4]
  forbidden_vehicles: []
- id: w32
  center: [71.35, 76.82]
  radius: 1.62
  window: [2.8684, 3.3784]
  heading: [127.6, 233.9]
  forbidden_vehicles: []
- id: w33
  center: [53.72, 103.59]
  radius: 0.72
  window: [0.5362, 1.5676]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w34
  center: [42.48, 165.66]
  radius: 0.79
  window: [3.2708, 4.3281]
  heading: [265.8, 307.1]
  forbidden_vehicles: []
- id: w35
  center: [110.73, 87.67]
  radius: 0.76
  window: [5.3957, 6.2864]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w36
  center: [38.45, 177.74]
  radius: 2.09
  window: [4.7415, 4.8091]
  heading: [234.9, 327.3]
  forbidden_vehicles: []
- id: w37
  center: [118.53, 133.03]
  radius: 1.11
  window: [3.3718, 4.1078]
  heading: [113.3, 165.7]
  forbidden_vehicles: []
- id: w38
  center: [125.18, 136.55]
  radius: 2.67
  window: [0.0, 0.8841]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w39
  center: [45.63, 57.82]
  radius: 0.51
  window: [1.1745, 1.869]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w40
  center: [74.49, 95.25]
  radius: 2.87
  window: [4.2732, 5.0109]
  heading: [18.6, 63.4]
  forbidden_vehicles: []
- id: w41
  center: [57.25, 149.14]
  radius: 2.42
  window: [2.4037, 3.14]
  heading: [61.0, 234.5]
  forbidden_vehicles: []
relative:
- {from: w31, to: w22, min: 4.574300225319313, max: 4.574300225319313}
- {from: w7, to: w15, min: null, max: 1.4697}
- {from: w34, to: w16, min: null, max: -0.3554}
- {from: w12, to: w36, min: 2.6198975611146578, max: 2.6198975611146578}
- {from: w19, to: w3, min: 0.3678756859648664, max: 0.3678756859648664}
- {from: w32, to: w5, min: 3.702058841947023, max: 3.702058841947023}
cost:
  base: 1.0
  gaussians:
  - center: [124.6, 152.33]
    height: 38.91
    sigma: [7.19, 6.29]
    correlation: 0.09
  - center: [130.27, 184.61]
    height: 27.57
    sigma: [7.51, 6.38]
    correlation: 0.27
  - center: [127.52, 14.33]
    height: 18.98
    sigma: [5.34, 7.96]
    correlation: -0.14
  - center: [31.76, 105.98]
    height: 29.78
    sigma: [6.73, 10.68]
    correlation: -0.48
  - center: [11.49, 141.47]
    height: 26.9
    sigma: [10.01, 11.48]
    correlation: 0.01
  - center: [163.41, 129.58]
    height: 25.43
    sigma: [8.03, 11.94]
    correlation: -0.19
  - center: [84.93, 94.9]
    height: 29.19
    sigma: [4.49, 9.21]
    correlation: -0.55
  - center: [75.9, 88.47]
    height: 26.98
    sigma: [8.57, 8.83]
    correlation: -0.57
  - center: [65.71, 147.62]
    height: 22.52
    sigma: [10.61, 8.35]
    correlation: 0.08
  - center: [135.31, 196.58]
    height: 10.12
    sigma: [4.95, 4.71]
    correlation: -0.35
keepouts:
- - [168.43, 57.17]
  - [182.6, 71.55]
  - [164.98, 78.26]
- - [114.68, 53.2]
  - [133.94, 74.45]
  - [109.03, 73.29]
- - [145.16, 154.3]
  - [146.64, 166.75]
  - [132.66, 161.11]
- - [78.68, 40.29]
  - [70.93, 32.48]
  - [88.16, 28.96]
objective: {makespan_weight: 0.0}
