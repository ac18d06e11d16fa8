name: v2-wp20-s0
size: [200.0, 200.0]
units: {distance: mi, time: h}
vehicles:
- id: uav1
  start: [43.93, 126.17]
  heading: 322.5
  speed: 111.5
  turn_radius: 1.3
- id: uav2
  start: [151.68, 136.39]
  heading: 303.9
  speed: 126.8
  turn_radius: 1.39
waypoints:
- id: w1
  center: [129.93, 33.07]
  radius: 0.75
  window: [2.3665, null]
  heading: [82.7, 226.7]
  forbidden_vehicles: [uav2]
- id: w2
  center: [111.19, 131.65]
  radius: 1.97
  window: [2.0432, 2.1951]
  heading: [139.8, 247.0]
  forbidden_vehicles: []
- id: w3
  center: [138.55, 143.16]
  radius: 0.74
  window: [1.3015, 3.0514]
  heading: [55.7, 234.6]
  forbidden_vehicles: []
- id: w4
  center: [99.22, 100.12]
  radius: 1.02
  window: [4.0748, 4.274]
  heading: [70.4, 137.5]
  forbidden_vehicles: []
- id: w5
  center: [58.26, 115.44]
  radius: 2.92
  window: [1.7239, 2.9042]
  heading: [4.1, 43.2]
  forbidden_vehicles: []
- id: w6
  center: [96.02, 162.89]
  radius: 1.45
  window: [4.5635, null]
  heading: [156.0, 335.5]
  forbidden_vehicles: []
- id: w7
  center: [76.6, 125.12]
  radius: 2.58
  window: [3.0985, 3.2601]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w8
  center: [110.06, 136.67]
  radius: 0.84
  window: [1.7542, 3.9112]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w9
  center: [171.31, 166.62]
  radius: 0.9
  window: [0.9594, 1.8713]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w10
  center: [121.34, 54.53]
  radius: 1.57
  window: [3.3856, 4.3985]
  heading: [74.5, 132.1]
  forbidden_vehicles: []
- id: w11
  center: [119.81, 115.12]
  radius: 0.97
  window: [0.0, null]
  heading: [210.8, 303.8]
  forbidden_vehicles: [uav2]
- id: w12
  center: [135.86, 151.93]
  radius: 2.16
  window: [0.4067, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: [uav1]
- id: w13
  center: [94.55, 149.5]
  radius: 1.4
  window: [4.6114, 4.7057]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w14
  center: [104.04, 155.09]
  radius: 1.55
  window: [0.0, null]
  heading: [21.0, 81.1]
  forbidden_vehicles: []
- id: w15
  center: [127.43, 47.19]
  radius: 2.6
  window: [2.7427, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w16
  center: [88.52, 119.29]
  radius: 1.5
  window: [1.7124, 2.9742]
  heading: [252.6, 51.4]
  forbidden_vehicles: []
- id: w17
  center: [89.34, 130.75]
  radius: 1.57
  window: [0.4431, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: [uav1]
- id: w18
  center: [135.34, 165.19]
  radius: 1.62
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: [uav2]
- id: w19
  center: [118.68, 160.06]
  radius: 1.39
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w20
  center: [53.01, 117.09]
  radius: 2.87
  window: [0.4149, 2.1066]
  heading: [185.8, 224.9]
  forbidden_vehicles: []
relative:
- {from: w9, to: w7, min: 0.9858, max: 2.212}
- {from: w3, to: w4, min: 2.355058561896794, max: 2.355058561896794}
- {from: w4, to: w14, min: -3.9318, max: -3.0485}
- {from: w7, to: w17, min: -2.437, max: null}
cost:
  base: 1.0
  gaussians:
  - center: [173.22, 29.04]
    height: 15.66
    sigma: [7.95, 17.6]
    correlation: 0.38
  - center: [33.43, 148.92]
    height: 19.87
    sigma: [24.03, 27.21]
    correlation: -0.46
  - center: [33.3, 154.5]
    height: 4.14
    sigma: [15.48, 21.82]
    correlation: -0.11
  - center: [34.86, 67.63]
    height: 11.06
    sigma: [24.43, 6.12]
    correlation: 0.26
  - center: [72.47, 76.15]
    height: 17.87
    sigma: [10.02, 16.74]
    correlation: -0.35
  - center: [19.71, 120.36]
    height: 19.87
    sigma: [19.89, 28.26]
    correlation: -0.41
keepouts:
- - [62.28, 59.95]
  - [86.29, 63.57]
  - [71.45, 81.77]
- - [41.17, 166.15]
  - [52.78, 149.77]
  - [59.71, 169.22]
objective: {makespan_weight: 0.0}
