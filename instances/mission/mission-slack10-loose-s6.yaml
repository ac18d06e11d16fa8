name: mission-slack10-loose-s6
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
waypoints:
- id: w1
  center: [28.71, 109.94]
  radius: 2.41
  window: [3.9977, 4.6727]
  heading: [325.2, 11.5]
  forbidden_vehicles: [uav1]
- id: w2
  center: [104.15, 149.54]
  radius: 1.54
  window: [0.3577, 0.8904]
  heading: [225.1, 354.9]
  forbidden_vehicles: []
- id: w3
  center: [36.8, 83.72]
  radius: 0.73
  window: [3.427, 4.2759]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w4
  center: [164.0, 73.83]
  radius: 2.76
  window: [1.9766, 2.5424]
  heading: [158.5, 244.3]
  forbidden_vehicles: []
- id: w5
  center: [67.54, 85.49]
  radius: 2.6
  window: [3.0325, 3.447]
  heading: [159.8, 271.4]
  forbidden_vehicles: []
- id: w6
  center: [104.06, 155.27]
  radius: 1.91
  window: [0.728, 1.1333]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w7
  center: [55.17, 148.5]
  radius: 2.98
  window: [3.8593, 4.5397]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w8
  center: [150.82, 127.22]
  radius: 2.51
  window: [1.278, 1.6136]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w9
  center: [23.66, 86.4]
  radius: 0.69
  window: [2.1663, 2.8002]
  heading: [314.6, 358.0]
  forbidden_vehicles: [uav1, uav2]
- id: w10
  center: [133.61, 166.1]
  radius: 2.72
  window: [1.7899, 2.4254]
  heading: [197.5, 236.7]
  forbidden_vehicles: []
- id: w11
  center: [61.67, 34.49]
  radius: 1.53
  window: [3.1591, 3.8689]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w12
  center: [69.72, 71.56]
  radius: 0.72
  window: [2.5065, 3.4723]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w13
  center: [178.29, 98.22]
  radius: 1.51
  window: [1.8027, 2.2898]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w14
  center: [85.8, 123.49]
  radius: 2.96
  window: [1.5188, 1.5874]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w15
  center: [134.64, 81.46]
  radius: 2.01
  window: [0.1299, 0.7508]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w16
  center: [64.35, 159.85]
  radius: 1.6
  window: [3.2147, 4.1056]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w17
  center: [53.62, 96.58]
  radius: 1.48
  window: [4.2265, 4.6196]
  heading: [0.0, 360.0]
  forbidden_vehicles: [uav3]
- id: w18
  center: [161.6, 97.17]
  radius: 0.54
  window: [0.5033, 1.2445]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w19
  center: [170.98, 134.01]
  radius: 1.37
  window: [0.6844, 1.3987]
  heading: [338.1, 157.0]
  forbidden_vehicles: []
- id: w20
  center: [175.99, 168.7]
  radius: 2.53
  window: [1.1322, 1.5824]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w21
  center: [92.15, 145.06]
  radius: 1.99
  window: [2.2197, 3.0185]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w22
  center: [76.8, 106.8]
  radius: 1.07
  window: [2.6918, 3.4027]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w23
  center: [132.23, 131.86]
  radius: 1.3
  window: [0.9043, 1.2221]
  heading: [242.0, 44.9]
  forbidden_vehicles: []
- id: w24
  center: [48.73, 107.32]
  radius: 2.86
  window: [1.5647, 2.1907]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w25
  center: [138.21, 76.86]
  radius: 2.81
  window: [2.4472, 3.2499]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w26
  center: [38.13, 100.7]
  radius: 1.95
  window: [4.3541, 4.9558]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w27
  center: [127.83, 172.36]
  radius: 2.26
  window: [4.8771, 5.5681]
  heading: [266.7, 344.6]
  forbidden_vehicles: []
- id: w28
  center: [167.1, 178.39]
  radius: 1.44
  window: [1.6074, 2.062]
  heading: [0.0, 360.0]
  forbidden_vehicles: [uav3]
- id: w29
  center: [25.58, 64.52]
  radius: 1.71
  window: [4.5045, 5.4514]
  heading: [197.0, 339.0]
  forbidden_vehicles: []
- id: w30
  center: [117.5, 142.53]
  radius: 0.98
  window: [4.2198, 4.8996]
  heading: [345.9, 85.4]
  forbidden_vehicles: []
- id: w31
  center: [45.73, 49.46]
  radius: 1.15
  window: [3.2241, 3.9682]
  heading: [134.2, 246.8]
  forbidden_vehicles: [uav1, uav3]
- id: w32
  center: [81.73, 138.85]
  radius: 1.05
  window: [3.292, 3.9305]
  heading: [118.3, 148.5]
  forbidden_vehicles: []
- id: w33
  center: [119.7, 95.63]
  radius: 1.39
  window: [2.5266, 3.3935]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w34
  center: [86.92, 152.21]
  radius: 0.93
  window: [2.6669, 2.7362]
  heading: [0.0, 360.0]
  forbidden_vehicles: [uav3]
- id: w35
  center: [96.87, 97.3]
  radius: 2.9
  window: [4.1384, 4.5395]
  heading: [49.1, 85.0]
  forbidden_vehicles: []
- id: w36
  center: [53.35, 166.75]
  radius: 2.14
  window: [4.0701, 4.1241]
  heading: [297.6, 76.5]
  forbidden_vehicles: []
- id: w37
  center: [175.38, 142.77]
  radius: 2.42
  window: [1.426, 2.3434]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w38
  center: [57.14, 169.07]
  radius: 0.88
  window: [0.0861, 0.5365]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w39
  center: [70.61, 171.3]
  radius: 2.08
  window: [0.1992, 0.6309]
  heading: [303.5, 352.9]
  forbidden_vehicles: []
- id: w40
  center: [87.29, 73.6]
  radius: 1.45
  window: [3.8065, 4.4907]
  heading: [29.9, 194.2]
  forbidden_vehicles: []
- id: w41
  center: [155.25, 113.5]
  radius: 1.96
  window: [0.755, 1.3911]
  heading: [244.0, 277.7]
  forbidden_vehicles: [uav1]
relative:
- {from: w9, to: w12, min: null, max: 1.0682}
- {from: w30, to: w10, min: -2.570350339775437, max: -2.570350339775437}
- {from: w29, to: w7, min: -0.7104892219417751, max: -0.7104892219417751}
- {from: w10, to: w39, min: -1.7052214765583473, max: -1.7052214765583473}
- {from: w36, to: w33, min: -1.6386, max: -0.7128}
- {from: w2, to: w8, min: 0.556, max: 0.8975}
cost:
  base: 1.0
  gaussians:
  - center: [69.01, 77.93]
    height: 4.69
    sigma: [57.28, 31.75]
    correlation: -0.08
  - center: [32.69, 162.82]
    height: 3.04
    sigma: [43.22, 52.59]
    correlation: 0.42
  - center: [1.43, 31.97]
    height: 1.32
    sigma: [58.3, 40.59]
    correlation: -0.21
  - center: [62.04, 33.5]
    height: 1.77
    sigma: [40.98, 57.07]
    correlation: -0.12
  - center: [14.03, 71.02]
    height: 2.67
    sigma: [53.83, 51.06]
    correlation: 0.05
  - center: [62.06, 22.36]
    height: 1.76
    sigma: [40.65, 56.1]
    correlation: -0.58
  - center: [81.27, 131.62]
    height: 1.39
    sigma: [44.71, 53.92]
    correlation: 0.07
  - center: [69.17, 181.79]
    height: 3.05
    sigma: [47.2, 40.13]
    correlation: 0.33
  - center: [68.95, 114.15]
    height: 2.7
    sigma: [42.47, 36.59]
    correlation: -0.26
  - center: [104.26, 109.95]
    height: 1.88
    sigma: [49.63, 56.99]
    correlation: 0.16
keepouts:
- - [150.48, 20.2]
  - [150.31, 33.0]
  - [136.2, 26.73]
- - [116.75, 48.42]
  - [92.96, 41.46]
  - [115.23, 25.77]
- - [112.16, 169.56]
  - [105.1, 182.26]
  - [98.09, 168.66]
- - [163.86, 23.06]
  - [169.86, 36.98]
  - [155.98, 29.47]
objective: {makespan_weight: 0.0}
