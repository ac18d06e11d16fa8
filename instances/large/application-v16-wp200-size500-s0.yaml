name: application-s0
size: [500.0, 500.0]
units: {distance: mi, time: h}
vehicles:
- id: uav1
  start: [307.12, 392.11]
  heading: 266.0
  speed: 107.3
  turn_radius: 1.35
- id: uav2
  start: [173.43, 28.47]
  heading: 326.1
  speed: 130.8
  turn_radius: 1.06
- id: uav3
  start: [20.9, 338.62]
  heading: 69.5
  speed: 101.6
  turn_radius: 1.44
- id: uav4
  start: [445.28, 249.42]
  heading: 251.5
  speed: 106.0
  turn_radius: 1.35
- id: uav5
  start: [90.44, 134.26]
  heading: 92.6
  speed: 133.8
  turn_radius: 1.43
- id: uav6
  start: [400.81, 20.15]
  heading: 164.0
  speed: 143.7
  turn_radius: 1.49
- id: uav7
  start: [150.6, 458.0]
  heading: 250.2
  speed: 120.4
  turn_radius: 1.43
- id: uav8
  start: [185.53, 299.16]
  heading: 169.2
  speed: 127.3
  turn_radius: 1.4
- id: uav9
  start: [468.88, 191.47]
  heading: 164.6
  speed: 105.7
  turn_radius: 1.39
- id: uav10
  start: [419.64, 314.43]
  heading: 274.9
  speed: 136.1
  turn_radius: 1.28
- id: uav11
  start: [228.48, 103.47]
  heading: 309.7
  speed: 108.2
  turn_radius: 1.32
- id: uav12
  start: [27.14, 329.83]
  heading: 332.2
  speed: 105.0
  turn_radius: 1.31
- id: uav13
  start: [302.55, 275.09]
  heading: 209.1
  speed: 119.9
  turn_radius: 1.22
- id: uav14
  start: [264.58, 214.32]
  heading: 241.9
  speed: 103.6
  turn_radius: 1.45
- id: uav15
  start: [265.46, 414.19]
  heading: 101.5
  speed: 139.4
  turn_radius: 1.12
- id: uav16
  start: [129.86, 382.36]
  heading: 290.4
  speed: 143.1
  turn_radius: 1.1
waypoints:
- id: w1
  center: [351.6, 346.18]
  radius: 1.38
  window: [0.0, null]
  heading: [240.3, 117.7]
  forbidden_vehicles: []
- id: w2
  center: [129.86, 360.54]
  radius: 1.48
  window: [1.505, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w3
  center: [431.66, 104.45]
  radius: 1.66
  window: [4.162, 15.888]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w4
  center: [173.76, 371.37]
  radius: 2.98
  window: [6.032, 20.579]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w5
  center: [271.05, 387.27]
  radius: 2.47
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: [uav2]
- id: w6
  center: [387.09, 151.55]
  radius: 1.04
  window: [0.0, 7.258]
  heading: [312.5, 185.5]
  forbidden_vehicles: []
- id: w7
  center: [441.56, 191.56]
  radius: 0.77
  window: [0.16, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w8
  center: [455.02, 126.8]
  radius: 2.45
  window: [2.723, 18.061]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w9
  center: [118.63, 352.99]
  radius: 1.89
  window: [3.842, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w10
  center: [351.65, 239.82]
  radius: 1.68
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w11
  center: [17.61, 450.37]
  radius: 0.94
  window: [0.0, 3.968]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w12
  center: [351.73, 258.39]
  radius: 2.0
  window: [0.0, 14.81]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w13
  center: [159.78, 355.29]
  radius: 2.97
  window: [4.513, 21.102]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w14
  center: [384.28, 188.33]
  radius: 2.75
  window: [3.366, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w15
  center: [376.94, 381.82]
  radius: 2.17
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w16
  center: [370.44, 233.15]
  radius: 2.99
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: [uav5, uav14]
- id: w17
  center: [160.13, 120.22]
  radius: 1.49
  window: [3.63, 14.724]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w18
  center: [97.7, 461.7]
  radius: 2.11
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w19
  center: [276.13, 327.32]
  radius: 1.89
  window: [0.0, 10.275]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w20
  center: [155.26, 58.77]
  radius: 2.87
  window: [2.412, 16.228]
  heading: [163.5, 311.9]
  forbidden_vehicles: []
- id: w21
  center: [286.16, 385.57]
  radius: 1.19
  window: [2.805, 20.786]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w22
  center: [224.21, 130.99]
  radius: 1.4
  window: [0.0, 10.958]
  heading: [196.5, 66.7]
  forbidden_vehicles: []
- id: w23
  center: [354.7, 390.08]
  radius: 2.8
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: [uav2, uav13]
- id: w24
  center: [104.84, 270.36]
  radius: 2.54
  window: [14.05, 22.035]
  heading: [244.5, 58.0]
  forbidden_vehicles: [uav8, uav12]
- id: w25
  center: [344.53, 173.73]
  radius: 2.33
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w26
  center: [343.7, 373.05]
  radius: 1.72
  window: [6.772, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w27
  center: [218.37, 423.27]
  radius: 0.78
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: [uav2, uav9]
- id: w28
  center: [466.09, 171.73]
  radius: 1.67
  window: [5.003, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w29
  center: [284.48, 349.34]
  radius: 2.23
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: [uav13, uav16]
- id: w30
  center: [378.19, 182.16]
  radius: 2.29
  window: [6.474, 20.147]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w31
  center: [47.73, 307.13]
  radius: 0.79
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w32
  center: [138.71, 419.6]
  radius: 1.72
  window: [0.0, 6.305]
  heading: [0.0, 360.0]
  forbidden_vehicles: [uav2, uav16]
- id: w33
  center: [274.23, 418.98]
  radius: 2.16
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w34
  center: [92.62, 331.24]
  radius: 2.41
  window: [6.937, 18.652]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w35
  center: [187.61, 145.73]
  radius: 2.0
  window: [11.558, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w36
  center: [307.33, 144.52]
  radius: 2.48
  window: [0.0, null]
  heading: [146.9, 345.5]
  forbidden_vehicles: []
- id: w37
  center: [55.89, 111.88]
  radius: 0.63
  window: [0.0, 8.376]
  heading: [193.1, 1.7]
  forbidden_vehicles: []
- id: w38
  center: [264.46, 325.86]
  radius: 2.16
  window: [0.0, null]
  heading: [279.2, 14.5]
  forbidden_vehicles: []
- id: w39
  center: [70.67, 458.19]
  radius: 2.86
  window: [2.071, 8.336]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w40
  center: [285.82, 411.17]
  radius: 1.03
  window: [3.981, 12.887]
  heading: [255.7, 100.5]
  forbidden_vehicles: []
- id: w41
  center: [342.06, 257.25]
  radius: 1.96
  window: [1.031, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: [uav14, uav15]
- id: w42
  center: [242.12, 447.18]
  radius: 1.03
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w43
  center: [441.42, 389.01]
  radius: 2.53
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w44
  center: [167.28, 267.78]
  radius: 2.39
  window: [0.0, 5.845]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w45
  center: [342.56, 120.47]
  radius: 0.58
  window: [0.0, 13.327]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w46
  center: [245.17, 436.41]
  radius: 2.0
  window: [7.635, 16.683]
  heading: [233.2, 341.3]
  forbidden_vehicles: []
- id: w47
  center: [145.34, 143.02]
  radius: 1.25
  window: [0.0, 10.544]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w48
  center: [371.96, 164.25]
  radius: 2.26
  window: [0.0, 6.624]
  heading: [0.0, 360.0]
  forbidden_vehicles: [uav1]
- id: w49
  center: [220.18, 383.37]
  radius: 0.52
  window: [0.0, null]
  heading: [158.2, 287.2]
  forbidden_vehicles: []
- id: w50
  center: [365.03, 342.58]
  radius: 0.85
  window: [0.0, null]
  heading: [339.4, 95.4]
  forbidden_vehicles: []
- id: w51
  center: [376.23, 159.7]
  radius: 2.13
  window: [3.786, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w52
  center: [380.73, 124.85]
  radius: 1.14
  window: [1.724, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w53
  center: [205.81, 364.49]
  radius: 1.74
  window: [0.0, null]
  heading: [258.8, 117.9]
  forbidden_vehicles: []
- id: w54
  center: [346.14, 238.99]
  radius: 2.63
  window: [0.0, null]
  heading: [30.4, 177.5]
  forbidden_vehicles: [uav2, uav11]
- id: w55
  center: [93.74, 415.75]
  radius: 0.5
  window: [0.0, 5.237]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w56
  center: [340.33, 259.26]
  radius: 2.26
  window: [0.0, null]
  heading: [303.2, 173.0]
  forbidden_vehicles: []
- id: w57
  center: [471.93, 268.36]
  radius: 1.26
  window: [0.149, null]
  heading: [117.9, 262.5]
  forbidden_vehicles: []
- id: w58
  center: [212.76, 390.12]
  radius: 0.72
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w59
  center: [169.96, 369.03]
  radius: 2.26
  window: [3.426, 18.344]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w60
  center: [238.33, 351.91]
  radius: 0.56
  window: [1.878, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w61
  center: [194.91, 402.98]
  radius: 0.9
  window: [0.0, 8.786]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w62
  center: [217.63, 102.26]
  radius: 2.53
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w63
  center: [416.25, 402.38]
  radius: 1.95
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w64
  center: [94.41, 349.22]
  radius: 1.46
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w65
  center: [134.48, 367.22]
  radius: 1.91
  window: [0.87, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w66
  center: [377.73, 269.37]
  radius: 0.67
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w67
  center: [154.35, 81.49]
  radius: 2.15
  window: [0.0, 7.905]
  heading: [298.6, 29.3]
  forbidden_vehicles: []
- id: w68
  center: [75.72, 299.88]
  radius: 1.57
  window: [6.506, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w69
  center: [439.09, 311.24]
  radius: 2.02
  window: [2.737, 9.43]
  heading: [146.0, 238.9]
  forbidden_vehicles: []
- id: w70
  center: [294.18, 250.57]
  radius: 1.06
  window: [3.716, 17.33]
  heading: [353.7, 225.0]
  forbidden_vehicles: [uav4, uav7]
- id: w71
  center: [436.05, 216.49]
  radius: 2.42
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: [uav6, uav16]
- id: w72
  center: [311.16, 134.72]
  radius: 1.33
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w73
  center: [365.72, 140.58]
  radius: 2.47
  window: [6.413, 19.829]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w74
  center: [360.69, 278.72]
  radius: 2.9
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w75
  center: [197.59, 392.62]
  radius: 1.9
  window: [3.614, 17.974]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w76
  center: [376.76, 156.1]
  radius: 2.4
  window: [1.543, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w77
  center: [162.83, 243.89]
  radius: 2.38
  window: [2.002, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w78
  center: [394.87, 386.88]
  radius: 1.95
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w79
  center: [155.19, 383.7]
  radius: 1.58
  window: [0.0, 8.352]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w80
  center: [402.25, 326.26]
  radius: 1.71
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w81
  center: [439.0, 180.58]
  radius: 2.68
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w82
  center: [340.45, 98.12]
  radius: 2.67
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w83
  center: [139.04, 361.01]
  radius: 0.81
  window: [0.0, 7.598]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w84
  center: [146.38, 269.73]
  radius: 2.41
  window: [7.845, 18.01]
  heading: [162.1, 258.8]
  forbidden_vehicles: []
- id: w85
  center: [84.36, 300.03]
  radius: 1.25
  window: [7.946, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w86
  center: [156.11, 293.14]
  radius: 2.6
  window: [1.45, 16.974]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w87
  center: [170.39, 266.78]
  radius: 2.35
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w88
  center: [109.36, 299.49]
  radius: 1.46
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w89
  center: [58.92, 94.25]
  radius: 0.93
  window: [0.0, 11.494]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w90
  center: [214.86, 95.75]
  radius: 0.63
  window: [0.0, null]
  heading: [110.8, 335.4]
  forbidden_vehicles: []
- id: w91
  center: [458.21, 143.85]
  radius: 0.87
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w92
  center: [50.81, 368.86]
  radius: 2.44
  window: [12.326, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w93
  center: [293.42, 457.02]
  radius: 2.11
  window: [3.225, 15.345]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w94
  center: [132.08, 250.03]
  radius: 2.14
  window: [8.51, 20.023]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w95
  center: [271.19, 46.05]
  radius: 1.23
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w96
  center: [38.05, 377.84]
  radius: 2.62
  window: [0.0, null]
  heading: [57.9, 170.2]
  forbidden_vehicles: [uav15]
- id: w97
  center: [303.3, 267.0]
  radius: 1.85
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w98
  center: [292.24, 65.62]
  radius: 0.86
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w99
  center: [359.44, 144.28]
  radius: 1.58
  window: [0.59, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w100
  center: [420.61, 330.82]
  radius: 0.85
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w101
  center: [413.91, 245.29]
  radius: 2.1
  window: [0.0, null]
  heading: [352.4, 149.2]
  forbidden_vehicles: []
- id: w102
  center: [362.1, 376.83]
  radius: 2.27
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w103
  center: [175.61, 333.77]
  radius: 0.62
  window: [0.0, 17.283]
  heading: [322.2, 74.8]
  forbidden_vehicles: []
- id: w104
  center: [363.74, 161.39]
  radius: 1.17
  window: [0.0, 8.373]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w105
  center: [34.63, 400.53]
  radius: 1.85
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w106
  center: [224.99, 123.09]
  radius: 1.36
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w107
  center: [325.09, 370.39]
  radius: 2.69
  window: [4.437, 18.271]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w108
  center: [148.35, 313.08]
  radius: 1.63
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w109
  center: [86.4, 432.65]
  radius: 1.61
  window: [6.324, 21.494]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w110
  center: [396.17, 247.56]
  radius: 2.22
  window: [6.527, 20.794]
  heading: [0.0, 360.0]
  forbidden_vehicles: [uav4]
- id: w111
  center: [245.44, 345.85]
  radius: 2.3
  window: [0.367, null]
  heading: [60.1, 282.0]
  forbidden_vehicles: []
- id: w112
  center: [226.27, 412.54]
  radius: 0.57
  window: [6.805, 19.799]
  heading: [0.0, 360.0]
  forbidden_vehicles: [uav11]
- id: w113
  center: [53.89, 409.79]
  radius: 0.84
  window: [0.0, 6.004]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w114
  center: [167.6, 304.67]
  radius: 2.15
  window: [0.0, 11.115]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w115
  center: [108.89, 215.64]
  radius: 2.14
  window: [0.0, 10.058]
  heading: [328.4, 151.0]
  forbidden_vehicles: []
- id: w116
  center: [176.4, 306.57]
  radius: 2.99
  window: [0.0, null]
  heading: [155.5, 252.9]
  forbidden_vehicles: [uav6, uav11]
- id: w117
  center: [327.25, 138.95]
  radius: 0.71
  window: [8.796, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w118
  center: [464.22, 98.59]
  radius: 1.37
  window: [0.585, 15.832]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w119
  center: [359.13, 66.68]
  radius: 0.65
  window: [1.439, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w120
  center: [393.66, 318.16]
  radius: 0.65
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w121
  center: [138.0, 42.36]
  radius: 2.79
  window: [0.398, 16.291]
  heading: [175.8, 48.6]
  forbidden_vehicles: []
- id: w122
  center: [72.39, 280.82]
  radius: 2.92
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w123
  center: [290.02, 417.68]
  radius: 1.86
  window: [3.746, null]
  heading: [26.5, 220.6]
  forbidden_vehicles: []
- id: w124
  center: [365.95, 36.25]
  radius: 2.92
  window: [2.046, 13.776]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w125
  center: [394.57, 64.06]
  radius: 1.41
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w126
  center: [120.5, 422.08]
  radius: 1.72
  window: [1.425, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w127
  center: [354.72, 430.02]
  radius: 1.88
  window: [3.838, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w128
  center: [149.6, 75.42]
  radius: 0.96
  window: [1.946, 12.504]
  heading: [0.0, 360.0]
  forbidden_vehicles: [uav6, uav12]
- id: w129
  center: [227.53, 357.87]
  radius: 2.48
  window: [9.717, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w130
  center: [386.98, 51.47]
  radius: 0.54
  window: [3.816, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w131
  center: [87.64, 361.94]
  radius: 1.1
  window: [4.117, 14.848]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w132
  center: [305.74, 396.99]
  radius: 2.34
  window: [1.691, 9.558]
  heading: [234.4, 90.3]
  forbidden_vehicles: []
- id: w133
  center: [287.0, 395.51]
  radius: 1.97
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w134
  center: [277.16, 100.2]
  radius: 2.25
  window: [0.0, 13.465]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w135
  center: [289.71, 50.82]
  radius: 1.1
  window: [0.0, null]
  heading: [246.5, 65.2]
  forbidden_vehicles: []
- id: w136
  center: [243.12, 437.1]
  radius: 1.2
  window: [0.0, 12.108]
  heading: [272.0, 114.9]
  forbidden_vehicles: []
- id: w137
  center: [45.11, 437.84]
  radius: 1.58
  window: [12.414, null]
  heading: [58.3, 211.3]
  forbidden_vehicles: []
- id: w138
  center: [363.89, 320.91]
  radius: 2.9
  window: [8.992, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w139
  center: [184.61, 173.39]
  radius: 2.95
  window: [0.0, 11.729]
  heading: [109.4, 204.8]
  forbidden_vehicles: []
- id: w140
  center: [311.6, 334.09]
  radius: 2.45
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w141
  center: [99.36, 279.38]
  radius: 2.43
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: [uav9]
- id: w142
  center: [436.83, 354.6]
  radius: 2.42
  window: [6.311, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w143
  center: [193.4, 314.94]
  radius: 0.8
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w144
  center: [200.13, 287.03]
  radius: 0.77
  window: [8.363, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w145
  center: [473.46, 133.99]
  radius: 2.7
  window: [7.039, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w146
  center: [362.6, 114.88]
  radius: 2.39
  window: [0.172, 10.441]
  heading: [116.7, 289.2]
  forbidden_vehicles: []
- id: w147
  center: [219.45, 122.38]
  radius: 2.02
  window: [0.291, 18.278]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w148
  center: [391.06, 299.41]
  radius: 2.36
  window: [0.0, 15.09]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w149
  center: [108.41, 376.41]
  radius: 1.3
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: [uav3, uav6]
- id: w150
  center: [293.24, 330.19]
  radius: 0.68
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w151
  center: [328.93, 326.78]
  radius: 1.46
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w152
  center: [131.2, 231.6]
  radius: 2.28
  window: [1.802, 16.219]
  heading: [47.6, 238.0]
  forbidden_vehicles: []
- id: w153
  center: [296.28, 114.34]
  radius: 1.69
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w154
  center: [145.77, 23.46]
  radius: 2.03
  window: [0.74, 9.481]
  heading: [35.9, 192.5]
  forbidden_vehicles: []
- id: w155
  center: [428.9, 217.02]
  radius: 0.83
  window: [0.465, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w156
  center: [318.66, 397.01]
  radius: 1.74
  window: [0.0, 11.939]
  heading: [0.0, 360.0]
  forbidden_vehicles: [uav9, uav13]
- id: w157
  center: [209.01, 343.16]
  radius: 2.98
  window: [2.719, 18.365]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w158
  center: [158.88, 109.78]
  radius: 2.37
  window: [0.0, 6.399]
  heading: [63.1, 211.0]
  forbidden_vehicles: []
- id: w159
  center: [361.29, 396.34]
  radius: 1.25
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w160
  center: [132.28, 415.66]
  radius: 2.29
  window: [3.892, null]
  heading: [164.9, 339.0]
  forbidden_vehicles: []
- id: w161
  center: [430.17, 70.45]
  radius: 2.77
  window: [8.043, null]
  heading: [294.1, 116.7]
  forbidden_vehicles: []
- id: w162
  center: [131.67, 417.59]
  radius: 0.77
  window: [0.109, 12.53]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w163
  center: [215.2, 141.31]
  radius: 1.04
  window: [0.611, 7.777]
  heading: [248.1, 62.0]
  forbidden_vehicles: []
- id: w164
  center: [222.85, 338.96]
  radius: 1.6
  window: [2.906, null]
  heading: [129.4, 299.9]
  forbidden_vehicles: []
- id: w165
  center: [383.68, 313.82]
  radius: 1.02
  window: [0.0, null]
  heading: [176.1, 352.5]
  forbidden_vehicles: []
- id: w166
  center: [236.3, 385.91]
  radius: 2.32
  window: [11.424, 18.685]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w167
  center: [188.74, 206.8]
  radius: 0.63
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w168
  center: [267.89, 369.98]
  radius: 0.6
  window: [1.389, 17.157]
  heading: [109.7, 222.2]
  forbidden_vehicles: []
- id: w169
  center: [164.06, 276.22]
  radius: 1.74
  window: [1.215, 11.166]
  heading: [304.3, 109.8]
  forbidden_vehicles: []
- id: w170
  center: [398.21, 214.77]
  radius: 0.55
  window: [3.398, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w171
  center: [170.88, 392.72]
  radius: 1.19
  window: [0.0, 9.231]
  heading: [96.8, 263.0]
  forbidden_vehicles: []
- id: w172
  center: [107.47, 157.88]
  radius: 1.52
  window: [0.0, 9.317]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w173
  center: [282.7, 94.39]
  radius: 2.2
  window: [0.0, null]
  heading: [113.9, 297.1]
  forbidden_vehicles: []
- id: w174
  center: [436.36, 269.85]
  radius: 2.87
  window: [0.0, 12.94]
  heading: [15.7, 225.4]
  forbidden_vehicles: []
- id: w175
  center: [112.1, 79.22]
  radius: 2.58
  window: [5.338, 18.283]
  heading: [141.1, 335.4]
  forbidden_vehicles: []
- id: w176
  center: [331.78, 355.39]
  radius: 1.41
  window: [3.172, null]
  heading: [139.0, 305.8]
  forbidden_vehicles: []
- id: w177
  center: [408.2, 466.48]
  radius: 0.64
  window: [0.0, 9.649]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w178
  center: [164.12, 257.86]
  radius: 0.51
  window: [5.399, 17.817]
  heading: [21.3, 141.5]
  forbidden_vehicles: []
- id: w179
  center: [332.58, 441.37]
  radius: 2.36
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: [uav14, uav16]
- id: w180
  center: [474.08, 375.33]
  radius: 2.67
  window: [5.313, 14.248]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w181
  center: [53.15, 426.21]
  radius: 1.69
  window: [10.996, 17.245]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w182
  center: [257.03, 99.85]
  radius: 2.99
  window: [3.84, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w183
  center: [360.84, 459.31]
  radius: 2.73
  window: [0.0, 8.213]
  heading: [271.3, 98.9]
  forbidden_vehicles: []
- id: w184
  center: [331.82, 365.56]
  radius: 0.81
  window: [5.32, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w185
  center: [208.21, 401.77]
  radius: 1.09
  window: [7.47, null]
  heading: [132.4, 329.8]
  forbidden_vehicles: []
- id: w186
  center: [455.23, 211.96]
  radius: 1.48
  window: [0.92, 8.866]
  heading: [0.0, 360.0]
  forbidden_vehicles: [uav16]
- id: w187
  center: [208.69, 120.6]
  radius: 1.66
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: [uav15]
- id: w188
  center: [164.89, 210.97]
  radius: 1.83
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w189
  center: [369.27, 59.51]
  radius: 2.16
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w190
  center: [96.83, 255.01]
  radius: 0.63
  window: [0.0, 6.474]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w191
  center: [417.88, 338.13]
  radius: 2.43
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w192
  center: [81.08, 412.06]
  radius: 1.21
  window: [1.74, 12.101]
  heading: [25.7, 210.7]
  forbidden_vehicles: []
- id: w193
  center: [387.58, 342.52]
  radius: 2.46
  window: [0.0, null]
  heading: [89.5, 277.1]
  forbidden_vehicles: []
- id: w194
  center: [358.62, 186.24]
  radius: 0.81
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w195
  center: [400.86, 426.12]
  radius: 2.49
  window: [0.0, 6.852]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w196
  center: [48.51, 403.38]
  radius: 0.66
  window: [0.0, 16.391]
  heading: [254.9, 41.4]
  forbidden_vehicles: []
- id: w197
  center: [304.8, 393.81]
  radius: 1.9
  window: [9.955, 17.442]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w198
  center: [300.09, 32.48]
  radius: 1.01
  window: [5.769, 15.043]
  heading: [12.1, 123.1]
  forbidden_vehicles: []
- id: w199
  center: [367.0, 390.42]
  radius: 1.83
  window: [8.468, 21.023]
  heading: [283.4, 94.2]
  forbidden_vehicles: []
- id: w200
  center: [120.12, 290.48]
  radius: 1.95
  window: [0.0, 9.67]
  heading: [353.1, 124.0]
  forbidden_vehicles: []
relative:
- {from: w141, to: w61, min: -8.95, max: null}
- {from: w164, to: w113, min: -5.73, max: -2.2}
- {from: w6, to: w157, min: 5.503, max: null}
cost:
  base: 1.0
  gaussians:
  - center: [238.3, 37.03]
    height: 13.11
    sigma: [69.56, 71.47]
    correlation: 0.38
  - center: [386.49, 27.05]
    height: 2.05
    sigma: [38.83, 46.85]
    correlation: 0.43
  - center: [404.19, 254.06]
    height: 10.08
    sigma: [35.18, 59.43]
    correlation: 0.0
  - center: [11.8, 237.55]
    height: 11.43
    sigma: [34.16, 54.6]
    correlation: -0.39
  - center: [258.34, 101.25]
    height: 9.83
    sigma: [52.0, 58.59]
    correlation: -0.34
  - center: [91.83, 358.61]
    height: 11.34
    sigma: [31.37, 70.96]
    correlation: 0.37
  - center: [456.03, 349.79]
    height: 14.75
    sigma: [16.73, 28.73]
    correlation: -0.29
  - center: [478.42, 461.07]
    height: 6.27
    sigma: [33.03, 22.4]
    correlation: -0.5
  - center: [437.7, 434.8]
    height: 7.88
    sigma: [47.92, 60.86]
    correlation: 0.4
  - center: [438.46, 333.84]
    height: 2.65
    sigma: [74.72, 31.92]
    correlation: -0.07
  - center: [32.58, 469.69]
    height: 4.01
    sigma: [40.44, 53.17]
    correlation: 0.38
  - center: [54.77, 330.76]
    height: 6.99
    sigma: [48.9, 21.4]
    correlation: 0.59
keepouts:
- - [72.25, 192.65]
  - [80.16, 242.44]
  - [22.29, 216.83]
- - [233.47, 196.1]
  - [192.46, 191.09]
  - [219.64, 169.46]
- - [260.67, 311.22]
  - [210.64, 309.22]
  - [245.01, 257.62]
- - [273.3, 179.39]
  - [332.75, 182.7]
  - [310.64, 237.28]
objective: {makespan_weight: 0.0}
