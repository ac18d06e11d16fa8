name: v1-wp20-s3
size: [200.0, 200.0]
units: {distance: mi, time: h}
vehicles:
- id: uav1
  start: [172.18, 183.11]
  heading: 114.1
  speed: 145.7
  turn_radius: 1.31
waypoints:
- id: w1
  center: [46.35, 103.42]
  radius: 2.78
  window: [1.9334, null]
  heading: [317.0, 25.3]
  forbidden_vehicles: []
- id: w2
  center: [83.67, 130.61]
  radius: 0.76
  window: [2.4461, 2.6271]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w3
  center: [90.23, 89.49]
  radius: 1.01
  window: [0.6744, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w4
  center: [106.48, 51.42]
  radius: 2.49
  window: [3.6675, null]
  heading: [239.2, 301.6]
  forbidden_vehicles: []
- id: w5
  center: [114.32, 105.93]
  radius: 2.09
  window: [0.0, null]
  heading: [198.5, 266.0]
  forbidden_vehicles: []
- id: w6
  center: [16.94, 103.88]
  radius: 0.76
  window: [0.864, 2.8547]
  heading: [306.2, 108.5]
  forbidden_vehicles: []
- id: w7
  center: [145.03, 49.02]
  radius: 1.69
  window: [4.6158, 6.3171]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w8
  center: [121.02, 54.96]
  radius: 2.24
  window: [4.5843, 6.6288]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w9
  center: [80.97, 172.63]
  radius: 1.53
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w10
  center: [118.96, 156.2]
  radius: 1.34
  window: [1.7244, 3.6025]
  heading: [23.0, 68.4]
  forbidden_vehicles: []
- id: w11
  center: [117.67, 26.22]
  radius: 1.64
  window: [3.8704, null]
  heading: [297.4, 58.1]
  forbidden_vehicles: []
- id: w12
  center: [21.81, 66.74]
  radius: 2.61
  window: [1.0943, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w13
  center: [100.22, 99.56]
  radius: 2.86
  window: [3.423, null]
  heading: [138.8, 315.8]
  forbidden_vehicles: []
- id: w14
  center: [83.14, 130.6]
  radius: 2.93
  window: [3.2817, 3.5444]
  heading: [85.6, 131.4]
  forbidden_vehicles: []
- id: w15
  center: [108.05, 134.15]
  radius: 1.26
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w16
  center: [46.46, 57.21]
  radius: 1.42
  window: [1.3365, 1.4687]
  heading: [205.9, 262.9]
  forbidden_vehicles: []
- id: w17
  center: [153.13, 135.6]
  radius: 1.91
  window: [0.0, 1.8334]
  heading: [200.3, 290.2]
  forbidden_vehicles: []
- id: w18
  center: [94.32, 142.12]
  radius: 0.6
  window: [3.124, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w19
  center: [83.28, 74.13]
  radius: 2.24
  window: [5.4658, 6.9601]
  heading: [347.9, 153.8]
  forbidden_vehicles: []
- id: w20
  center: [78.9, 46.16]
  radius: 2.07
  window: [4.901, null]
  heading: [142.5, 278.1]
  forbidden_vehicles: []
relative:
- {from: w8, to: w3, min: -4.459790984392386, max: -4.459790984392386}
- {from: w19, to: w5, min: -6.6019, max: -4.3359}
- {from: w16, to: w12, min: null, max: 1.8098}
- {from: w8, to: w13, min: -1.8177, max: null}
cost:
  base: 1.0
  gaussians:
  - center: [196.69, 187.91]
    height: 7.78
    sigma: [10.67, 10.97]
    correlation: 0.01
  - center: [35.55, 176.96]
    height: 16.36
    sigma: [11.8, 28.37]
    correlation: -0.56
  - center: [21.24, 88.49]
    height: 9.19
    sigma: [12.05, 16.31]
    correlation: -0.49
  - center: [100.86, 122.36]
    height: 14.01
    sigma: [16.75, 11.1]
    correlation: -0.54
  - center: [3.3, 86.45]
    height: 2.17
    sigma: [28.83, 7.67]
    correlation: 0.07
  - center: [119.04, 58.76]
    height: 2.04
    sigma: [17.39, 10.79]
    correlation: 0.34
keepouts:
- - [57.34, 145.38]
  - [58.17, 132.44]
  - [67.49, 137.43]
- - [28.93, 174.54]
  - [11.26, 167.32]
  - [30.36, 154.65]
objective: {makespan_weight: 0.0}
