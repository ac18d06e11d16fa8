name: R101 (Solomon VRPTW as m-VRPTW, 19 vehicles; file fleet 25; coordinates shifted by [1.85, 0.85])
size: [73.0, 82.0]
units: null
vehicles:
- id: v1
  start: [36.85, 35.85]
  heading: 0.0
  speed: 1.0
  turn_radius: 0.082
- id: v2
  start: [36.85, 35.85]
  heading: 0.0
  speed: 1.0
  turn_radius: 0.082
- id: v3
  start: [36.85, 35.85]
  heading: 0.0
  speed: 1.0
  turn_radius: 0.082
- id: v4
  start: [36.85, 35.85]
  heading: 0.0
  speed: 1.0
  turn_radius: 0.082
- id: v5
  start: [36.85, 35.85]
  heading: 0.0
  speed: 1.0
  turn_radius: 0.082
- id: v6
  start: [36.85, 35.85]
  heading: 0.0
  speed: 1.0
  turn_radius: 0.082
- id: v7
  start: [36.85, 35.85]
  heading: 0.0
  speed: 1.0
  turn_radius: 0.082
- id: v8
  start: [36.85, 35.85]
  heading: 0.0
  speed: 1.0
  turn_radius: 0.082
- id: v9
  start: [36.85, 35.85]
  heading: 0.0
  speed: 1.0
  turn_radius: 0.082
- id: v10
  start: [36.85, 35.85]
  heading: 0.0
  speed: 1.0
  turn_radius: 0.082
- id: v11
  start: [36.85, 35.85]
  heading: 0.0
  speed: 1.0
  turn_radius: 0.082
- id: v12
  start: [36.85, 35.85]
  heading: 0.0
  speed: 1.0
  turn_radius: 0.082
- id: v13
  start: [36.85, 35.85]
  heading: 0.0
  speed: 1.0
  turn_radius: 0.082
- id: v14
  start: [36.85, 35.85]
  heading: 0.0
  speed: 1.0
  turn_radius: 0.082
- id: v15
  start: [36.85, 35.85]
  heading: 0.0
  speed: 1.0
  turn_radius: 0.082
- id: v16
  start: [36.85, 35.85]
  heading: 0.0
  speed: 1.0
  turn_radius: 0.082
- id: v17
  start: [36.85, 35.85]
  heading: 0.0
  speed: 1.0
  turn_radius: 0.082
- id: v18
  start: [36.85, 35.85]
  heading: 0.0
  speed: 1.0
  turn_radius: 0.082
- id: v19
  start: [36.85, 35.85]
  heading: 0.0
  speed: 1.0
  turn_radius: 0.082
waypoints:
- id: c1
  center: [42.85, 49.85]
  radius: 0.0
  window: [161.0, 171.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c2
  center: [36.85, 17.85]
  radius: 0.0
  window: [50.0, 60.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c3
  center: [56.85, 45.85]
  radius: 0.0
  window: [116.0, 126.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c4
  center: [56.85, 20.85]
  radius: 0.0
  window: [149.0, 159.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c5
  center: [16.85, 30.85]
  radius: 0.0
  window: [34.0, 44.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c6
  center: [26.85, 30.85]
  radius: 0.0
  window: [99.0, 109.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c7
  center: [21.85, 50.85]
  radius: 0.0
  window: [81.0, 91.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c8
  center: [11.85, 43.85]
  radius: 0.0
  window: [95.0, 105.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c9
  center: [56.85, 60.85]
  radius: 0.0
  window: [97.0, 107.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c10
  center: [31.85, 60.85]
  radius: 0.0
  window: [124.0, 134.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c11
  center: [21.85, 65.85]
  radius: 0.0
  window: [67.0, 77.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c12
  center: [51.85, 35.85]
  radius: 0.0
  window: [63.0, 73.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c13
  center: [31.85, 25.85]
  radius: 0.0
  window: [159.0, 169.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c14
  center: [16.85, 10.85]
  radius: 0.0
  window: [32.0, 42.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c15
  center: [31.85, 5.85]
  radius: 0.0
  window: [61.0, 71.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c16
  center: [11.85, 20.85]
  radius: 0.0
  window: [75.0, 85.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c17
  center: [6.85, 30.85]
  radius: 0.0
  window: [157.0, 167.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c18
  center: [21.85, 40.85]
  radius: 0.0
  window: [87.0, 97.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c19
  center: [16.85, 60.85]
  radius: 0.0
  window: [76.0, 86.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c20
  center: [46.85, 65.85]
  radius: 0.0
  window: [126.0, 136.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c21
  center: [46.85, 20.85]
  radius: 0.0
  window: [62.0, 72.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c22
  center: [46.85, 10.85]
  radius: 0.0
  window: [97.0, 107.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c23
  center: [56.85, 5.85]
  radius: 0.0
  window: [68.0, 78.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c24
  center: [66.85, 35.85]
  radius: 0.0
  window: [153.0, 163.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c25
  center: [66.85, 20.85]
  radius: 0.0
  window: [172.0, 182.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c26
  center: [46.85, 30.85]
  radius: 0.0
  window: [132.0, 142.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c27
  center: [36.85, 40.85]
  radius: 0.0
  window: [37.0, 47.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c28
  center: [42.85, 37.85]
  radius: 0.0
  window: [39.0, 49.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c29
  center: [65.85, 42.85]
  radius: 0.0
  window: [63.0, 73.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c30
  center: [41.85, 60.85]
  radius: 0.0
  window: [71.0, 81.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c31
  center: [32.85, 52.85]
  radius: 0.0
  window: [50.0, 60.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c32
  center: [36.85, 69.85]
  radius: 0.0
  window: [141.0, 151.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c33
  center: [54.85, 52.85]
  radius: 0.0
  window: [37.0, 47.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c34
  center: [66.85, 55.85]
  radius: 0.0
  window: [117.0, 127.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c35
  center: [64.85, 65.85]
  radius: 0.0
  window: [143.0, 153.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c36
  center: [3.85, 60.85]
  radius: 0.0
  window: [41.0, 51.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c37
  center: [21.85, 20.85]
  radius: 0.0
  window: [134.0, 144.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c38
  center: [6.85, 5.85]
  radius: 0.0
  window: [83.0, 93.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c39
  center: [61.85, 12.85]
  radius: 0.0
  window: [44.0, 54.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c40
  center: [41.85, 25.85]
  radius: 0.0
  window: [85.0, 95.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c41
  center: [43.85, 7.85]
  radius: 0.0
  window: [97.0, 107.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c42
  center: [25.85, 12.85]
  radius: 0.0
  window: [31.0, 41.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c43
  center: [24.85, 3.85]
  radius: 0.0
  window: [132.0, 142.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c44
  center: [12.85, 14.85]
  radius: 0.0
  window: [69.0, 79.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c45
  center: [7.85, 38.85]
  radius: 0.0
  window: [32.0, 42.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c46
  center: [3.85, 48.85]
  radius: 0.0
  window: [117.0, 127.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c47
  center: [9.85, 56.85]
  radius: 0.0
  window: [51.0, 61.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c48
  center: [14.85, 52.85]
  radius: 0.0
  window: [165.0, 175.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c49
  center: [7.85, 68.85]
  radius: 0.0
  window: [108.0, 118.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c50
  center: [48.85, 47.85]
  radius: 0.0
  window: [124.0, 134.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c51
  center: [50.85, 58.85]
  radius: 0.0
  window: [88.0, 98.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c52
  center: [28.85, 43.85]
  radius: 0.0
  window: [52.0, 62.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c53
  center: [38.85, 31.85]
  radius: 0.0
  window: [95.0, 105.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c54
  center: [58.85, 29.85]
  radius: 0.0
  window: [140.0, 150.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c55
  center: [64.85, 23.85]
  radius: 0.0
  window: [136.0, 146.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c56
  center: [54.85, 12.85]
  radius: 0.0
  window: [130.0, 140.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c57
  center: [33.85, 12.85]
  radius: 0.0
  window: [101.0, 111.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c58
  center: [37.85, 26.85]
  radius: 0.0
  window: [200.0, 210.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c59
  center: [22.85, 24.85]
  radius: 0.0
  window: [18.0, 28.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c60
  center: [18.85, 34.85]
  radius: 0.0
  window: [162.0, 172.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c61
  center: [13.85, 24.85]
  radius: 0.0
  window: [76.0, 86.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c62
  center: [25.85, 58.85]
  radius: 0.0
  window: [58.0, 68.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c63
  center: [28.85, 69.85]
  radius: 0.0
  window: [34.0, 44.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c64
  center: [16.85, 77.85]
  radius: 0.0
  window: [73.0, 83.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c65
  center: [63.85, 77.85]
  radius: 0.0
  window: [51.0, 61.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c66
  center: [50.85, 73.85]
  radius: 0.0
  window: [127.0, 137.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c67
  center: [68.85, 5.85]
  radius: 0.0
  window: [83.0, 93.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c68
  center: [57.85, 39.85]
  radius: 0.0
  window: [142.0, 152.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c69
  center: [38.85, 47.85]
  radius: 0.0
  window: [50.0, 60.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c70
  center: [38.85, 56.85]
  radius: 0.0
  window: [182.0, 192.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c71
  center: [58.85, 68.85]
  radius: 0.0
  window: [77.0, 87.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c72
  center: [48.85, 16.85]
  radius: 0.0
  window: [35.0, 45.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c73
  center: [45.85, 17.85]
  radius: 0.0
  window: [78.0, 88.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c74
  center: [47.85, 13.85]
  radius: 0.0
  window: [149.0, 159.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c75
  center: [50.85, 11.85]
  radius: 0.0
  window: [69.0, 79.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c76
  center: [50.85, 42.85]
  radius: 0.0
  window: [73.0, 83.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c77
  center: [54.85, 43.85]
  radius: 0.0
  window: [179.0, 189.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c78
  center: [62.85, 52.85]
  radius: 0.0
  window: [96.0, 106.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c79
  center: [58.85, 48.85]
  radius: 0.0
  window: [92.0, 102.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c80
  center: [57.85, 37.85]
  radius: 0.0
  window: [182.0, 192.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c81
  center: [56.85, 54.85]
  radius: 0.0
  window: [94.0, 104.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c82
  center: [16.85, 47.85]
  radius: 0.0
  window: [55.0, 65.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c83
  center: [15.85, 37.85]
  radius: 0.0
  window: [44.0, 54.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c84
  center: [12.85, 31.85]
  radius: 0.0
  window: [101.0, 111.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c85
  center: [17.85, 22.85]
  radius: 0.0
  window: [91.0, 101.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c86
  center: [5.85, 18.85]
  radius: 0.0
  window: [94.0, 104.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c87
  center: [29.85, 18.85]
  radius: 0.0
  window: [93.0, 103.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c88
  center: [27.85, 52.85]
  radius: 0.0
  window: [74.0, 84.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c89
  center: [27.85, 35.85]
  radius: 0.0
  window: [176.0, 186.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c90
  center: [32.85, 67.85]
  radius: 0.0
  window: [95.0, 105.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c91
  center: [16.85, 19.85]
  radius: 0.0
  window: [160.0, 170.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c92
  center: [23.85, 22.85]
  radius: 0.0
  window: [18.0, 28.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c93
  center: [19.85, 24.85]
  radius: 0.0
  window: [188.0, 198.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c94
  center: [27.85, 27.85]
  radius: 0.0
  window: [100.0, 110.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c95
  center: [26.85, 24.85]
  radius: 0.0
  window: [39.0, 49.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c96
  center: [23.85, 27.85]
  radius: 0.0
  window: [135.0, 145.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c97
  center: [26.85, 21.85]
  radius: 0.0
  window: [133.0, 143.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c98
  center: [20.85, 21.85]
  radius: 0.0
  window: [58.0, 68.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c99
  center: [21.85, 26.85]
  radius: 0.0
  window: [83.0, 93.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c100
  center: [19.85, 18.85]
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
