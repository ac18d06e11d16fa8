name: v2-wp20-s1
size: [200.0, 200.0]
units: {distance: mi, time: h}
vehicles:
- id: uav1
  start: [24.79, 82.76]
  heading: 134.1
  speed: 137.2
  turn_radius: 1.38
- id: uav2
  start: [23.3, 23.98]
  heading: 305.8
  speed: 133.3
  turn_radius: 1.26
waypoints:
- id: w1
  center: [86.54, 115.58]
  radius: 2.06
  window: [1.8212, null]
  heading: [197.9, 312.8]
  forbidden_vehicles: [uav2]
- id: w2
  center: [87.88, 131.71]
  radius: 1.63
  window: [0.0, null]
  heading: [246.0, 26.5]
  forbidden_vehicles: []
- id: w3
  center: [128.24, 100.1]
  radius: 1.02
  window: [0.4949, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w4
  center: [79.09, 32.07]
  radius: 2.09
  window: [2.2847, 3.0808]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w5
  center: [166.0, 33.38]
  radius: 2.03
  window: [1.4752, 2.3066]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w6
  center: [111.36, 42.91]
  radius: 0.99
  window: [2.3995, 2.4818]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w7
  center: [155.97, 82.75]
  radius: 1.07
  window: [1.0725, 1.1595]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w8
  center: [89.91, 84.18]
  radius: 0.75
  window: [0.5071, 0.6234]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w9
  center: [27.69, 69.59]
  radius: 2.82
  window: [0.0, null]
  heading: [164.7, 314.8]
  forbidden_vehicles: []
- id: w10
  center: [26.15, 69.37]
  radius: 2.9
  window: [0.0, 0.6611]
  heading: [0.0, 360.0]
  forbidden_vehicles: [uav1]
- id: w11
  center: [73.63, 48.06]
  radius: 1.49
  window: [0.0, null]
  heading: [49.3, 123.7]
  forbidden_vehicles: []
- id: w12
  center: [65.88, 86.34]
  radius: 2.05
  window: [0.3047, 0.4481]
  heading: [344.7, 45.8]
  forbidden_vehicles: []
- id: w13
  center: [81.65, 73.66]
  radius: 1.36
  window: [2.1462, 2.273]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w14
  center: [72.18, 80.21]
  radius: 0.68
  window: [2.7619, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w15
  center: [45.14, 37.2]
  radius: 1.26
  window: [0.9912, 1.1166]
  heading: [334.3, 93.5]
  forbidden_vehicles: []
- id: w16
  center: [101.87, 34.45]
  radius: 2.0
  window: [0.6503, 1.7869]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w17
  center: [123.78, 79.22]
  radius: 2.0
  window: [0.7009, 0.8529]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w18
  center: [78.31, 48.92]
  radius: 2.7
  window: [2.3585, 3.0173]
  heading: [0.0, 360.0]
  forbidden_vehicles: [uav1]
- id: w19
  center: [36.26, 60.25]
  radius: 1.41
  window: [2.664, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w20
  center: [60.91, 73.94]
  radius: 0.59
  window: [3.1854, 4.0487]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
relative:
- {from: w5, to: w16, min: -0.9433, max: null}
- {from: w4, to: w8, min: -2.726, max: -1.2052}
- {from: w20, to: w16, min: -2.3893, max: null}
- {from: w8, to: w1, min: 0.5738, max: null}
cost:
  base: 1.0
  gaussians:
  - center: [45.56, 6.2]
    height: 17.38
    sigma: [10.36, 20.08]
    correlation: -0.06
  - center: [105.26, 136.29]
    height: 10.11
    sigma: [28.98, 10.68]
    correlation: -0.21
  - center: [189.51, 37.45]
    height: 10.26
    sigma: [20.56, 17.62]
    correlation: 0.11
  - center: [86.27, 195.38]
    height: 14.31
    sigma: [25.91, 7.71]
    correlation: 0.36
  - center: [101.01, 24.25]
    height: 6.51
    sigma: [22.0, 17.28]
    correlation: 0.46
  - center: [43.03, 83.2]
    height: 4.07
    sigma: [18.48, 18.31]
    correlation: -0.1
keepouts:
- - [125.3, 144.66]
  - [137.89, 165.51]
  - [117.07, 165.1]
- - [62.84, 157.71]
  - [41.23, 151.09]
  - [61.74, 132.63]
objective: {makespan_weight: 0.0}
