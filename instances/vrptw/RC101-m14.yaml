name: RC101 (Solomon VRPTW as m-VRPTW, 14 vehicles; file fleet 25; coordinates shifted by [4.75, 1.75])
size: [105.0, 92.0]
units: null
vehicles:
- id: v1
  start: [44.75, 51.75]
  heading: 0.0
  speed: 1.0
  turn_radius: 0.105
- id: v2
  start: [44.75, 51.75]
  heading: 0.0
  speed: 1.0
  turn_radius: 0.105
- id: v3
  start: [44.75, 51.75]
  heading: 0.0
  speed: 1.0
  turn_radius: 0.105
- id: v4
  start: [44.75, 51.75]
  heading: 0.0
  speed: 1.0
  turn_radius: 0.105
- id: v5
  start: [44.75, 51.75]
  heading: 0.0
  speed: 1.0
  turn_radius: 0.105
- id: v6
  start: [44.75, 51.75]
  heading: 0.0
  speed: 1.0
  turn_radius: 0.105
- id: v7
  start: [44.75, 51.75]
  heading: 0.0
  speed: 1.0
  turn_radius: 0.105
- id: v8
  start: [44.75, 51.75]
  heading: 0.0
  speed: 1.0
  turn_radius: 0.105
- id: v9
  start: [44.75, 51.75]
  heading: 0.0
  speed: 1.0
  turn_radius: 0.105
- id: v10
  start: [44.75, 51.75]
  heading: 0.0
  speed: 1.0
  turn_radius: 0.105
- id: v11
  start: [44.75, 51.75]
  heading: 0.0
  speed: 1.0
  turn_radius: 0.105
- id: v12
  start: [44.75, 51.75]
  heading: 0.0
  speed: 1.0
  turn_radius: 0.105
- id: v13
  start: [44.75, 51.75]
  heading: 0.0
  speed: 1.0
  turn_radius: 0.105
- id: v14
  start: [44.75, 51.75]
  heading: 0.0
  speed: 1.0
  turn_radius: 0.105
waypoints:
- id: c1
  center: [29.75, 86.75]
  radius: 0.0
  window: [145.0, 175.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c2
  center: [26.75, 76.75]
  radius: 0.0
  window: [50.0, 80.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c3
  center: [26.75, 86.75]
  radius: 0.0
  window: [109.0, 139.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c4
  center: [24.75, 81.75]
  radius: 0.0
  window: [141.0, 171.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c5
  center: [24.75, 86.75]
  radius: 0.0
  window: [41.0, 71.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c6
  center: [22.75, 76.75]
  radius: 0.0
  window: [95.0, 125.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c7
  center: [19.75, 76.75]
  radius: 0.0
  window: [79.0, 109.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c8
  center: [19.75, 81.75]
  radius: 0.0
  window: [91.0, 121.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c9
  center: [14.75, 36.75]
  radius: 0.0
  window: [91.0, 121.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c10
  center: [14.75, 41.75]
  radius: 0.0
  window: [119.0, 149.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c11
  center: [12.75, 41.75]
  radius: 0.0
  window: [59.0, 89.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c12
  center: [12.75, 46.75]
  radius: 0.0
  window: [64.0, 94.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c13
  center: [9.75, 36.75]
  radius: 0.0
  window: [142.0, 172.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c14
  center: [9.75, 46.75]
  radius: 0.0
  window: [35.0, 65.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c15
  center: [6.75, 41.75]
  radius: 0.0
  window: [58.0, 88.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c16
  center: [4.75, 41.75]
  radius: 0.0
  window: [72.0, 102.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c17
  center: [4.75, 46.75]
  radius: 0.0
  window: [149.0, 179.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c18
  center: [48.75, 6.75]
  radius: 0.0
  window: [87.0, 117.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c19
  center: [46.75, 11.75]
  radius: 0.0
  window: [72.0, 102.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c20
  center: [46.75, 16.75]
  radius: 0.0
  window: [122.0, 152.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c21
  center: [44.75, 6.75]
  radius: 0.0
  window: [67.0, 97.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c22
  center: [44.75, 16.75]
  radius: 0.0
  window: [92.0, 122.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c23
  center: [42.75, 6.75]
  radius: 0.0
  window: [65.0, 95.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c24
  center: [42.75, 16.75]
  radius: 0.0
  window: [148.0, 178.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c25
  center: [39.75, 6.75]
  radius: 0.0
  window: [154.0, 184.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c26
  center: [99.75, 31.75]
  radius: 0.0
  window: [115.0, 145.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c27
  center: [99.75, 36.75]
  radius: 0.0
  window: [62.0, 92.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c28
  center: [96.75, 31.75]
  radius: 0.0
  window: [62.0, 92.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c29
  center: [94.75, 36.75]
  radius: 0.0
  window: [67.0, 97.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c30
  center: [92.75, 31.75]
  radius: 0.0
  window: [74.0, 104.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c31
  center: [92.75, 36.75]
  radius: 0.0
  window: [61.0, 91.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c32
  center: [91.75, 31.75]
  radius: 0.0
  window: [131.0, 161.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c33
  center: [89.75, 26.75]
  radius: 0.0
  window: [51.0, 81.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c34
  center: [89.75, 36.75]
  radius: 0.0
  window: [111.0, 141.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c35
  center: [71.75, 86.75]
  radius: 0.0
  window: [139.0, 169.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c36
  center: [69.75, 86.75]
  radius: 0.0
  window: [43.0, 73.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c37
  center: [69.75, 83.75]
  radius: 0.0
  window: [124.0, 154.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c38
  center: [66.75, 81.75]
  radius: 0.0
  window: [75.0, 105.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c39
  center: [64.75, 81.75]
  radius: 0.0
  window: [37.0, 67.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c40
  center: [64.75, 86.75]
  radius: 0.0
  window: [85.0, 115.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c41
  center: [62.75, 76.75]
  radius: 0.0
  window: [92.0, 122.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c42
  center: [59.75, 81.75]
  radius: 0.0
  window: [33.0, 63.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c43
  center: [59.75, 86.75]
  radius: 0.0
  window: [128.0, 158.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c44
  center: [59.75, 83.75]
  radius: 0.0
  window: [64.0, 94.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c45
  center: [24.75, 83.75]
  radius: 0.0
  window: [37.0, 67.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c46
  center: [22.75, 81.75]
  radius: 0.0
  window: [113.0, 143.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c47
  center: [6.75, 46.75]
  radius: 0.0
  window: [45.0, 75.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c48
  center: [46.75, 6.75]
  radius: 0.0
  window: [151.0, 181.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c49
  center: [46.75, 13.75]
  radius: 0.0
  window: [104.0, 134.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c50
  center: [76.75, 36.75]
  radius: 0.0
  window: [116.0, 146.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c51
  center: [59.75, 21.75]
  radius: 0.0
  window: [83.0, 113.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c52
  center: [29.75, 31.75]
  radius: 0.0
  window: [52.0, 82.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c53
  center: [24.75, 51.75]
  radius: 0.0
  window: [91.0, 121.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c54
  center: [59.75, 61.75]
  radius: 0.0
  window: [139.0, 169.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c55
  center: [34.75, 61.75]
  radius: 0.0
  window: [140.0, 170.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c56
  center: [54.75, 36.75]
  radius: 0.0
  window: [130.0, 160.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c57
  center: [34.75, 26.75]
  radius: 0.0
  window: [96.0, 126.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c58
  center: [19.75, 11.75]
  radius: 0.0
  window: [152.0, 182.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c59
  center: [14.75, 21.75]
  radius: 0.0
  window: [42.0, 72.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c60
  center: [19.75, 61.75]
  radius: 0.0
  window: [155.0, 185.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c61
  center: [49.75, 66.75]
  radius: 0.0
  window: [66.0, 96.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c62
  center: [69.75, 36.75]
  radius: 0.0
  window: [52.0, 82.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c63
  center: [69.75, 21.75]
  radius: 0.0
  window: [39.0, 69.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c64
  center: [49.75, 31.75]
  radius: 0.0
  window: [53.0, 83.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c65
  center: [39.75, 41.75]
  radius: 0.0
  window: [11.0, 41.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c66
  center: [45.75, 38.75]
  radius: 0.0
  window: [133.0, 163.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c67
  center: [68.75, 43.75]
  radius: 0.0
  window: [70.0, 100.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c68
  center: [44.75, 61.75]
  radius: 0.0
  window: [144.0, 174.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c69
  center: [35.75, 53.75]
  radius: 0.0
  window: [41.0, 71.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c70
  center: [39.75, 70.75]
  radius: 0.0
  window: [180.0, 210.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c71
  center: [69.75, 56.75]
  radius: 0.0
  window: [65.0, 95.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c72
  center: [67.75, 66.75]
  radius: 0.0
  window: [30.0, 60.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c73
  center: [6.75, 61.75]
  radius: 0.0
  window: [77.0, 107.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c74
  center: [24.75, 21.75]
  radius: 0.0
  window: [141.0, 171.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c75
  center: [9.75, 6.75]
  radius: 0.0
  window: [74.0, 104.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c76
  center: [64.75, 13.75]
  radius: 0.0
  window: [75.0, 105.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c77
  center: [27.75, 4.75]
  radius: 0.0
  window: [150.0, 180.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c78
  center: [12.75, 57.75]
  radius: 0.0
  window: [90.0, 120.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c79
  center: [10.75, 69.75]
  radius: 0.0
  window: [89.0, 119.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c80
  center: [51.75, 48.75]
  radius: 0.0
  window: [192.0, 222.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c81
  center: [53.75, 59.75]
  radius: 0.0
  window: [86.0, 116.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c82
  center: [31.75, 44.75]
  radius: 0.0
  window: [42.0, 72.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c83
  center: [41.75, 32.75]
  radius: 0.0
  window: [35.0, 65.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c84
  center: [61.75, 30.75]
  radius: 0.0
  window: [96.0, 126.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c85
  center: [67.75, 24.75]
  radius: 0.0
  window: [87.0, 117.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c86
  center: [25.75, 25.75]
  radius: 0.0
  window: [87.0, 117.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c87
  center: [16.75, 25.75]
  radius: 0.0
  window: [90.0, 120.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c88
  center: [28.75, 59.75]
  radius: 0.0
  window: [67.0, 97.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c89
  center: [71.75, 6.75]
  radius: 0.0
  window: [144.0, 174.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c90
  center: [41.75, 48.75]
  radius: 0.0
  window: [86.0, 116.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c91
  center: [53.75, 43.75]
  radius: 0.0
  window: [167.0, 197.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c92
  center: [57.75, 44.75]
  radius: 0.0
  window: [14.0, 44.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c93
  center: [65.75, 53.75]
  radius: 0.0
  window: [178.0, 208.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c94
  center: [61.75, 49.75]
  radius: 0.0
  window: [95.0, 125.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c95
  center: [60.75, 38.75]
  radius: 0.0
  window: [34.0, 64.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c96
  center: [59.75, 55.75]
  radius: 0.0
  window: [132.0, 162.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c97
  center: [8.75, 19.75]
  radius: 0.0
  window: [120.0, 150.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c98
  center: [30.75, 53.75]
  radius: 0.0
  window: [46.0, 76.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c99
  center: [30.75, 36.75]
  radius: 0.0
  window: [77.0, 107.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c100
  center: [35.75, 68.75]
  radius: 0.0
  window: [180.0, 210.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
relative: []
cost:
  base: 1.0
  gaussians: []
keepouts: []
objective: {makespan_weight: 0.0}
