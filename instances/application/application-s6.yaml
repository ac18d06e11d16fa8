name: application-s6
size: [200.0, 200.0]
units: {distance: mi, time: h}
vehicles:
- id: uav1
  start: [44.56, 24.46]
  heading: 161.6
  speed: 144.5
  turn_radius: 1.16
- id: uav2
  start: [66.84, 17.95]
  heading: 164.3
  speed: 108.3
  turn_radius: 1.5
- id: uav3
  start: [160.96, 15.35]
  heading: 13.8
  speed: 119.2
  turn_radius: 1.23
waypoints:
- id: w1
  center: [86.66, 30.22]
  radius: 2.97
  window: [0.0, 4.4587]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w2
  center: [127.84, 127.46]
  radius: 0.62
  window: [1.455, null]
  heading: [342.5, 118.1]
  forbidden_vehicles: []
- id: w3
  center: [84.72, 88.49]
  radius: 2.37
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w4
  center: [111.6, 115.86]
  radius: 0.84
  window: [0.0882, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w5
  center: [69.95, 42.12]
  radius: 1.43
  window: [0.0, null]
  heading: [130.1, 261.9]
  forbidden_vehicles: []
- id: w6
  center: [114.38, 126.58]
  radius: 1.3
  window: [0.3265, 5.2971]
  heading: [318.2, 167.0]
  forbidden_vehicles: []
- id: w7
  center: [154.64, 163.83]
  radius: 1.69
  window: [4.5721, 8.4567]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w8
  center: [102.76, 112.7]
  radius: 1.66
  window: [0.0, 7.4689]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w9
  center: [21.34, 73.04]
  radius: 2.67
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: [uav2]
- id: w10
  center: [34.79, 42.79]
  radius: 1.8
  window: [0.0, 5.502]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w11
  center: [76.91, 102.13]
  radius: 2.34
  window: [2.2628, 4.9635]
  heading: [162.2, 279.8]
  forbidden_vehicles: [uav2, uav3]
- id: w12
  center: [26.1, 81.33]
  radius: 0.85
  window: [0.0, 6.3304]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w13
  center: [90.13, 48.38]
  radius: 2.52
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w14
  center: [106.84, 122.05]
  radius: 1.15
  window: [0.3799, 7.1401]
  heading: [18.3, 151.2]
  forbidden_vehicles: []
- id: w15
  center: [54.76, 74.56]
  radius: 2.61
  window: [0.0655, 5.2647]
  heading: [86.1, 178.2]
  forbidden_vehicles: []
- id: w16
  center: [11.19, 62.68]
  radius: 1.32
  window: [0.2367, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w17
  center: [24.95, 28.96]
  radius: 2.68
  window: [0.0, 5.8306]
  heading: [310.5, 147.9]
  forbidden_vehicles: []
- id: w18
  center: [156.07, 158.9]
  radius: 2.13
  window: [0.7816, 7.7322]
  heading: [292.6, 107.3]
  forbidden_vehicles: []
- id: w19
  center: [43.25, 90.31]
  radius: 2.46
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w20
  center: [92.56, 88.13]
  radius: 1.84
  window: [1.2035, null]
  heading: [341.7, 216.7]
  forbidden_vehicles: []
- id: w21
  center: [86.48, 36.5]
  radius: 1.6
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w22
  center: [126.44, 28.07]
  radius: 0.94
  window: [0.0, 2.8959]
  heading: [33.2, 221.5]
  forbidden_vehicles: []
- id: w23
  center: [115.0, 136.41]
  radius: 0.66
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w24
  center: [30.95, 116.02]
  radius: 2.46
  window: [0.0, 5.7638]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w25
  center: [120.87, 120.64]
  radius: 1.21
  window: [3.6412, 10.4958]
  heading: [96.2, 295.3]
  forbidden_vehicles: []
- id: w26
  center: [74.75, 66.35]
  radius: 2.85
  window: [2.8937, null]
  heading: [256.4, 117.8]
  forbidden_vehicles: [uav1]
- id: w27
  center: [99.41, 36.5]
  radius: 1.37
  window: [0.0, 2.6191]
  heading: [191.0, 350.3]
  forbidden_vehicles: []
- id: w28
  center: [55.91, 85.71]
  radius: 2.27
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w29
  center: [109.29, 49.2]
  radius: 1.49
  window: [0.0, 5.2127]
  heading: [238.6, 78.2]
  forbidden_vehicles: []
- id: w30
  center: [87.23, 41.36]
  radius: 2.38
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w31
  center: [71.51, 69.56]
  radius: 2.31
  window: [2.2331, null]
  heading: [97.0, 260.7]
  forbidden_vehicles: []
- id: w32
  center: [126.43, 84.01]
  radius: 2.64
  window: [5.527, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w33
  center: [84.4, 98.29]
  radius: 2.97
  window: [0.0, null]
  heading: [33.0, 124.5]
  forbidden_vehicles: []
- id: w34
  center: [145.68, 58.11]
  radius: 1.74
  window: [4.5649, 8.8397]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w35
  center: [39.64, 26.42]
  radius: 1.5
  window: [1.3962, 5.9708]
  heading: [260.4, 92.2]
  forbidden_vehicles: []
- id: w36
  center: [123.02, 35.82]
  radius: 1.81
  window: [0.0, 2.7555]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w37
  center: [14.05, 114.68]
  radius: 0.81
  window: [1.2458, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w38
  center: [113.65, 44.36]
  radius: 2.12
  window: [0.0, 3.4099]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w39
  center: [91.32, 144.4]
  radius: 1.63
  window: [4.5155, 9.1988]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w40
  center: [117.66, 118.8]
  radius: 2.93
  window: [4.9555, 10.2086]
  heading: [51.1, 225.1]
  forbidden_vehicles: []
- id: w41
  center: [98.78, 125.24]
  radius: 2.95
  window: [0.0, 5.0623]
  heading: [253.9, 103.5]
  forbidden_vehicles: [uav2, uav3]
relative:
- {from: w36, to: w23, min: -1.8459, max: null}
- {from: w15, to: w8, min: -3.505, max: 3.0084}
- {from: w40, to: w5, min: -6.5697, max: null}
- {from: w30, to: w17, min: -1.5301, max: null}
- {from: w5, to: w31, min: null, max: 5.4467}
cost:
  base: 1.0
  gaussians:
  - center: [175.72, 147.99]
    height: 10.38
    sigma: [10.98, 29.26]
    correlation: 0.03
  - center: [151.11, 25.5]
    height: 13.28
    sigma: [18.75, 6.45]
    correlation: -0.31
  - center: [24.58, 185.6]
    height: 9.04
    sigma: [19.21, 10.13]
    correlation: -0.06
  - center: [128.27, 105.7]
    height: 4.18
    sigma: [28.83, 27.81]
    correlation: -0.56
  - center: [126.87, 41.41]
    height: 18.66
    sigma: [26.45, 28.46]
    correlation: -0.6
  - center: [57.34, 166.07]
    height: 17.86
    sigma: [21.94, 20.91]
    correlation: -0.23
  - center: [90.75, 143.71]
    height: 7.5
    sigma: [26.16, 14.48]
    correlation: -0.22
  - center: [146.35, 65.26]
    height: 12.51
    sigma: [14.65, 18.9]
    correlation: -0.14
  - center: [95.2, 195.28]
    height: 11.95
    sigma: [28.97, 28.44]
    correlation: 0.14
  - center: [10.11, 109.33]
    height: 15.5
    sigma: [20.36, 10.21]
    correlation: -0.48
  - center: [113.76, 130.36]
    height: 2.75
    sigma: [14.8, 6.42]
    correlation: 0.52
keepouts:
- - [58.54, 185.72]
  - [30.08, 179.97]
  - [44.51, 163.74]
- - [92.13, 187.51]
  - [71.76, 185.9]
  - [78.97, 166.85]
- - [173.74, 67.23]
  - [170.9, 90.85]
  - [154.15, 78.4]
objective: {makespan_weight: 0.0}
