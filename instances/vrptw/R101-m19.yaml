name: R101 (Solomon VRPTW as m-VRPTW, 19 vehicles; file fleet 25)
size: [71.0, 81.0]
units: null
vehicles:
- id: v1
  start: [35.0, 35.0]
  heading: 0.0
  speed: 1.0
  turn_radius: 0.081
- id: v2
  start: [35.0, 35.0]
  heading: 0.0
  speed: 1.0
  turn_radius: 0.081
- id: v3
  start: [35.0, 35.0]
  heading: 0.0
  speed: 1.0
  turn_radius: 0.081
- id: v4
  start: [35.0, 35.0]
  heading: 0.0
  speed: 1.0
  turn_radius: 0.081
- id: v5
  start: [35.0, 35.0]
  heading: 0.0
  speed: 1.0
  turn_radius: 0.081
- id: v6
  start: [35.0, 35.0]
  heading: 0.0
  speed: 1.0
  turn_radius: 0.081
- id: v7
  start: [35.0, 35.0]
  heading: 0.0
  speed: 1.0
  turn_radius: 0.081
- id: v8
  start: [35.0, 35.0]
  heading: 0.0
  speed: 1.0
  turn_radius: 0.081
- id: v9
  start: [35.0, 35.0]
  heading: 0.0
  speed: 1.0
  turn_radius: 0.081
- id: v10
  start: [35.0, 35.0]
  heading: 0.0
  speed: 1.0
  turn_radius: 0.081
- id: v11
  start: [35.0, 35.0]
  heading: 0.0
  speed: 1.0
  turn_radius: 0.081
- id: v12
  start: [35.0, 35.0]
  heading: 0.0
  speed: 1.0
  turn_radius: 0.081
- id: v13
  start: [35.0, 35.0]
  heading: 0.0
  speed: 1.0
  turn_radius: 0.081
- id: v14
  start: [35.0, 35.0]
  heading: 0.0
  speed: 1.0
  turn_radius: 0.081
- id: v15
  start: [35.0, 35.0]
  heading: 0.0
  speed: 1.0
  turn_radius: 0.081
- id: v16
  start: [35.0, 35.0]
  heading: 0.0
  speed: 1.0
  turn_radius: 0.081
- id: v17
  start: [35.0, 35.0]
  heading: 0.0
  speed: 1.0
  turn_radius: 0.081
- id: v18
  start: [35.0, 35.0]
  heading: 0.0
  speed: 1.0
  turn_radius: 0.081
- id: v19
  start: [35.0, 35.0]
  heading: 0.0
  speed: 1.0
  turn_radius: 0.081
waypoints:
- id: c1
  center: [41.0, 49.0]
  radius: 0.0
  window: [161.0, 171.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c2
  center: [35.0, 17.0]
  radius: 0.0
  window: [50.0, 60.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c3
  center: [55.0, 45.0]
  radius: 0.0
  window: [116.0, 126.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c4
  center: [55.0, 20.0]
  radius: 0.0
  window: [149.0, 159.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c5
  center: [15.0, 30.0]
  radius: 0.0
  window: [34.0, 44.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c6
  center: [25.0, 30.0]
  radius: 0.0
  window: [99.0, 109.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c7
  center: [20.0, 50.0]
  radius: 0.0
  window: [81.0, 91.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c8
  center: [10.0, 43.0]
  radius: 0.0
  window: [95.0, 105.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c9
  center: [55.0, 60.0]
  radius: 0.0
  window: [97.0, 107.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c10
  center: [30.0, 60.0]
  radius: 0.0
  window: [124.0, 134.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c11
  center: [20.0, 65.0]
  radius: 0.0
  window: [67.0, 77.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c12
  center: [50.0, 35.0]
  radius: 0.0
  window: [63.0, 73.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c13
  center: [30.0, 25.0]
  radius: 0.0
  window: [159.0, 169.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c14
  center: [15.0, 10.0]
  radius: 0.0
  window: [32.0, 42.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c15
  center: [30.0, 5.0]
  radius: 0.0
  window: [61.0, 71.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c16
  center: [10.0, 20.0]
  radius: 0.0
  window: [75.0, 85.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c17
  center: [5.0, 30.0]
  radius: 0.0
  window: [157.0, 167.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c18
  center: [20.0, 40.0]
  radius: 0.0
  window: [87.0, 97.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c19
  center: [15.0, 60.0]
  radius: 0.0
  window: [76.0, 86.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c20
  center: [45.0, 65.0]
  radius: 0.0
  window: [126.0, 136.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c21
  center: [45.0, 20.0]
  radius: 0.0
  window: [62.0, 72.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c22
  center: [45.0, 10.0]
  radius: 0.0
  window: [97.0, 107.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c23
  center: [55.0, 5.0]
  radius: 0.0
  window: [68.0, 78.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c24
  center: [65.0, 35.0]
  radius: 0.0
  window: [153.0, 163.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c25
  center: [65.0, 20.0]
  radius: 0.0
  window: [172.0, 182.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c26
  center: [45.0, 30.0]
  radius: 0.0
  window: [132.0, 142.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c27
  center: [35.0, 40.0]
  radius: 0.0
  window: [37.0, 47.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c28
  center: [41.0, 37.0]
  radius: 0.0
  window: [39.0, 49.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c29
  center: [64.0, 42.0]
  radius: 0.0
  window: [63.0, 73.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c30
  center: [40.0, 60.0]
  radius: 0.0
  window: [71.0, 81.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c31
  center: [31.0, 52.0]
  radius: 0.0
  window: [50.0, 60.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c32
  center: [35.0, 69.0]
  radius: 0.0
  window: [141.0, 151.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c33
  center: [53.0, 52.0]
  radius: 0.0
  window: [37.0, 47.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c34
  center: [65.0, 55.0]
  radius: 0.0
  window: [117.0, 127.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c35
  center: [63.0, 65.0]
  radius: 0.0
  window: [143.0, 153.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c36
  center: [2.0, 60.0]
  radius: 0.0
  window: [41.0, 51.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c37
  center: [20.0, 20.0]
  radius: 0.0
  window: [134.0, 144.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c38
  center: [5.0, 5.0]
  radius: 0.0
  window: [83.0, 93.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c39
  center: [60.0, 12.0]
  radius: 0.0
  window: [44.0, 54.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c40
  center: [40.0, 25.0]
  radius: 0.0
  window: [85.0, 95.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c41
  center: [42.0, 7.0]
  radius: 0.0
  window: [97.0, 107.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c42
  center: [24.0, 12.0]
  radius: 0.0
  window: [31.0, 41.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c43
  center: [23.0, 3.0]
  radius: 0.0
  window: [132.0, 142.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c44
  center: [11.0, 14.0]
  radius: 0.0
  window: [69.0, 79.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c45
  center: [6.0, 38.0]
  radius: 0.0
  window: [32.0, 42.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c46
  center: [2.0, 48.0]
  radius: 0.0
  window: [117.0, 127.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c47
  center: [8.0, 56.0]
  radius: 0.0
  window: [51.0, 61.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c48
  center: [13.0, 52.0]
  radius: 0.0
  window: [165.0, 175.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c49
  center: [6.0, 68.0]
  radius: 0.0
  window: [108.0, 118.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c50
  center: [47.0, 47.0]
  radius: 0.0
  window: [124.0, 134.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c51
  center: [49.0, 58.0]
  radius: 0.0
  window: [88.0, 98.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c52
  center: [27.0, 43.0]
  radius: 0.0
  window: [52.0, 62.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c53
  center: [37.0, 31.0]
  radius: 0.0
  window: [95.0, 105.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c54
  center: [57.0, 29.0]
  radius: 0.0
  window: [140.0, 150.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c55
  center: [63.0, 23.0]
  radius: 0.0
  window: [136.0, 146.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c56
  center: [53.0, 12.0]
  radius: 0.0
  window: [130.0, 140.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c57
  center: [32.0, 12.0]
  radius: 0.0
  window: [101.0, 111.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c58
  center: [36.0, 26.0]
  radius: 0.0
  window: [200.0, 210.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c59
  center: [21.0, 24.0]
  radius: 0.0
  window: [18.0, 28.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c60
  center: [17.0, 34.0]
  radius: 0.0
  window: [162.0, 172.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c61
  center: [12.0, 24.0]
  radius: 0.0
  window: [76.0, 86.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c62
  center: [24.0, 58.0]
  radius: 0.0
  window: [58.0, 68.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c63
  center: [27.0, 69.0]
  radius: 0.0
  window: [34.0, 44.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c64
  center: [15.0, 77.0]
  radius: 0.0
  window: [73.0, 83.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c65
  center: [62.0, 77.0]
  radius: 0.0
  window: [51.0, 61.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c66
  center: [49.0, 73.0]
  radius: 0.0
  window: [127.0, 137.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c67
  center: [67.0, 5.0]
  radius: 0.0
  window: [83.0, 93.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c68
  center: [56.0, 39.0]
  radius: 0.0
  window: [142.0, 152.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c69
  center: [37.0, 47.0]
  radius: 0.0
  window: [50.0, 60.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c70
  center: [37.0, 56.0]
  radius: 0.0
  window: [182.0, 192.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c71
  center: [57.0, 68.0]
  radius: 0.0
  window: [77.0, 87.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c72
  center: [47.0, 16.0]
  radius: 0.0
  window: [35.0, 45.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c73
  center: [44.0, 17.0]
  radius: 0.0
  window: [78.0, 88.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c74
  center: [46.0, 13.0]
  radius: 0.0
  window: [149.0, 159.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c75
  center: [49.0, 11.0]
  radius: 0.0
  window: [69.0, 79.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c76
  center: [49.0, 42.0]
  radius: 0.0
  window: [73.0, 83.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c77
  center: [53.0, 43.0]
  radius: 0.0
  window: [179.0, 189.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c78
  center: [61.0, 52.0]
  radius: 0.0
  window: [96.0, 106.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c79
  center: [57.0, 48.0]
  radius: 0.0
  window: [92.0, 102.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c80
  center: [56.0, 37.0]
  radius: 0.0
  window: [182.0, 192.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c81
  center: [55.0, 54.0]
  radius: 0.0
  window: [94.0, 104.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c82
  center: [15.0, 47.0]
  radius: 0.0
  window: [55.0, 65.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c83
  center: [14.0, 37.0]
  radius: 0.0
  window: [44.0, 54.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c84
  center: [11.0, 31.0]
  radius: 0.0
  window: [101.0, 111.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c85
  center: [16.0, 22.0]
  radius: 0.0
  window: [91.0, 101.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c86
  center: [4.0, 18.0]
  radius: 0.0
  window: [94.0, 104.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c87
  center: [28.0, 18.0]
  radius: 0.0
  window: [93.0, 103.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c88
  center: [26.0, 52.0]
  radius: 0.0
  window: [74.0, 84.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c89
  center: [26.0, 35.0]
  radius: 0.0
  window: [176.0, 186.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c90
  center: [31.0, 67.0]
  radius: 0.0
  window: [95.0, 105.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c91
  center: [15.0, 19.0]
  radius: 0.0
  window: [160.0, 170.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c92
  center: [22.0, 22.0]
  radius: 0.0
  window: [18.0, 28.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c93
  center: [18.0, 24.0]
  radius: 0.0
  window: [188.0, 198.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c94
  center: [26.0, 27.0]
  radius: 0.0
  window: [100.0, 110.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c95
  center: [25.0, 24.0]
  radius: 0.0
  window: [39.0, 49.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c96
  center: [22.0, 27.0]
  radius: 0.0
  window: [135.0, 145.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c97
  center: [25.0, 21.0]
  radius: 0.0
  window: [133.0, 143.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c98
  center: [19.0, 21.0]
  radius: 0.0
  window: [58.0, 68.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c99
  center: [20.0, 26.0]
  radius: 0.0
  window: [83.0, 93.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c100
  center: [18.0, 18.0]
  radius: 0.0
  window: [185.0, 195.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
relative: []
cost:
  base: 1.0
  gaussians: []
keepouts: []
objective: {makespan_weight: 0.0}
