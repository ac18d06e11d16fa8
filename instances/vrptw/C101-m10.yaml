name: C101 (Solomon VRPTW as m-VRPTW, 10 vehicles; file fleet 25; coordinates shifted by [4.75, 0])
size: [105.0, 90.0]
units: null
vehicles:
- id: v1
  start: [44.75, 50.0]
  heading: 0.0
  speed: 1.0
  turn_radius: 0.105
- id: v2
  start: [44.75, 50.0]
  heading: 0.0
  speed: 1.0
  turn_radius: 0.105
- id: v3
  start: [44.75, 50.0]
  heading: 0.0
  speed: 1.0
  turn_radius: 0.105
- id: v4
  start: [44.75, 50.0]
  heading: 0.0
  speed: 1.0
  turn_radius: 0.105
- id: v5
  start: [44.75, 50.0]
  heading: 0.0
  speed: 1.0
  turn_radius: 0.105
- id: v6
  start: [44.75, 50.0]
  heading: 0.0
  speed: 1.0
  turn_radius: 0.105
- id: v7
  start: [44.75, 50.0]
  heading: 0.0
  speed: 1.0
  turn_radius: 0.105
- id: v8
  start: [44.75, 50.0]
  heading: 0.0
  speed: 1.0
  turn_radius: 0.105
- id: v9
  start: [44.75, 50.0]
  heading: 0.0
  speed: 1.0
  turn_radius: 0.105
- id: v10
  start: [44.75, 50.0]
  heading: 0.0
  speed: 1.0
  turn_radius: 0.105
waypoints:
- id: c1
  center: [49.75, 68.0]
  radius: 0.0
  window: [912.0, 967.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c2
  center: [49.75, 70.0]
  radius: 0.0
  window: [825.0, 870.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c3
  center: [46.75, 66.0]
  radius: 0.0
  window: [65.0, 146.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c4
  center: [46.75, 68.0]
  radius: 0.0
  window: [727.0, 782.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c5
  center: [46.75, 65.0]
  radius: 0.0
  window: [15.0, 67.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c6
  center: [44.75, 69.0]
  radius: 0.0
  window: [621.0, 702.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c7
  center: [44.75, 66.0]
  radius: 0.0
  window: [170.0, 225.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c8
  center: [42.75, 68.0]
  radius: 0.0
  window: [255.0, 324.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c9
  center: [42.75, 70.0]
  radius: 0.0
  window: [534.0, 605.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c10
  center: [39.75, 66.0]
  radius: 0.0
  window: [357.0, 410.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c11
  center: [39.75, 69.0]
  radius: 0.0
  window: [448.0, 505.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c12
  center: [29.75, 85.0]
  radius: 0.0
  window: [652.0, 721.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c13
  center: [26.75, 75.0]
  radius: 0.0
  window: [30.0, 92.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c14
  center: [26.75, 85.0]
  radius: 0.0
  window: [567.0, 620.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c15
  center: [24.75, 80.0]
  radius: 0.0
  window: [384.0, 429.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c16
  center: [24.75, 85.0]
  radius: 0.0
  window: [475.0, 528.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c17
  center: [22.75, 75.0]
  radius: 0.0
  window: [99.0, 148.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c18
  center: [19.75, 75.0]
  radius: 0.0
  window: [179.0, 254.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c19
  center: [19.75, 80.0]
  radius: 0.0
  window: [278.0, 345.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c20
  center: [34.75, 50.0]
  radius: 0.0
  window: [10.0, 73.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c21
  center: [34.75, 52.0]
  radius: 0.0
  window: [914.0, 965.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c22
  center: [32.75, 52.0]
  radius: 0.0
  window: [812.0, 883.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c23
  center: [32.75, 55.0]
  radius: 0.0
  window: [732.0, 777.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c24
  center: [29.75, 50.0]
  radius: 0.0
  window: [65.0, 144.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c25
  center: [29.75, 52.0]
  radius: 0.0
  window: [169.0, 224.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c26
  center: [29.75, 55.0]
  radius: 0.0
  window: [622.0, 701.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c27
  center: [27.75, 52.0]
  radius: 0.0
  window: [261.0, 316.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c28
  center: [27.75, 55.0]
  radius: 0.0
  window: [546.0, 593.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c29
  center: [24.75, 50.0]
  radius: 0.0
  window: [358.0, 405.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c30
  center: [24.75, 55.0]
  radius: 0.0
  window: [449.0, 504.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c31
  center: [14.75, 35.0]
  radius: 0.0
  window: [200.0, 237.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c32
  center: [14.75, 40.0]
  radius: 0.0
  window: [31.0, 100.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c33
  center: [12.75, 40.0]
  radius: 0.0
  window: [87.0, 158.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c34
  center: [12.75, 45.0]
  radius: 0.0
  window: [751.0, 816.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c35
  center: [9.75, 35.0]
  radius: 0.0
  window: [283.0, 344.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c36
  center: [9.75, 45.0]
  radius: 0.0
  window: [665.0, 716.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c37
  center: [6.75, 40.0]
  radius: 0.0
  window: [383.0, 434.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c38
  center: [4.75, 40.0]
  radius: 0.0
  window: [479.0, 522.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c39
  center: [4.75, 45.0]
  radius: 0.0
  window: [567.0, 624.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c40
  center: [39.75, 30.0]
  radius: 0.0
  window: [264.0, 321.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c41
  center: [39.75, 32.0]
  radius: 0.0
  window: [166.0, 235.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c42
  center: [37.75, 32.0]
  radius: 0.0
  window: [68.0, 149.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c43
  center: [37.75, 35.0]
  radius: 0.0
  window: [16.0, 80.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c44
  center: [36.75, 30.0]
  radius: 0.0
  window: [359.0, 412.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c45
  center: [34.75, 30.0]
  radius: 0.0
  window: [541.0, 600.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c46
  center: [34.75, 32.0]
  radius: 0.0
  window: [448.0, 509.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c47
  center: [34.75, 35.0]
  radius: 0.0
  window: [1054.0, 1127.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c48
  center: [32.75, 30.0]
  radius: 0.0
  window: [632.0, 693.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c49
  center: [32.75, 35.0]
  radius: 0.0
  window: [1001.0, 1066.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c50
  center: [30.75, 32.0]
  radius: 0.0
  window: [815.0, 880.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c51
  center: [29.75, 30.0]
  radius: 0.0
  window: [725.0, 786.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c52
  center: [29.75, 35.0]
  radius: 0.0
  window: [912.0, 969.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c53
  center: [48.75, 5.0]
  radius: 0.0
  window: [286.0, 347.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c54
  center: [46.75, 10.0]
  radius: 0.0
  window: [186.0, 257.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c55
  center: [46.75, 15.0]
  radius: 0.0
  window: [95.0, 158.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c56
  center: [44.75, 5.0]
  radius: 0.0
  window: [385.0, 436.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c57
  center: [44.75, 15.0]
  radius: 0.0
  window: [35.0, 87.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c58
  center: [42.75, 5.0]
  radius: 0.0
  window: [471.0, 534.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c59
  center: [42.75, 15.0]
  radius: 0.0
  window: [651.0, 740.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c60
  center: [39.75, 5.0]
  radius: 0.0
  window: [562.0, 629.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c61
  center: [54.75, 30.0]
  radius: 0.0
  window: [531.0, 610.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c62
  center: [54.75, 35.0]
  radius: 0.0
  window: [262.0, 317.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c63
  center: [54.75, 40.0]
  radius: 0.0
  window: [171.0, 218.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c64
  center: [52.75, 30.0]
  radius: 0.0
  window: [632.0, 693.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c65
  center: [52.75, 40.0]
  radius: 0.0
  window: [76.0, 129.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c66
  center: [51.75, 35.0]
  radius: 0.0
  window: [826.0, 875.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c67
  center: [51.75, 40.0]
  radius: 0.0
  window: [12.0, 77.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c68
  center: [49.75, 30.0]
  radius: 0.0
  window: [734.0, 777.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c69
  center: [49.75, 35.0]
  radius: 0.0
  window: [916.0, 969.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c70
  center: [99.75, 30.0]
  radius: 0.0
  window: [387.0, 456.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c71
  center: [99.75, 35.0]
  radius: 0.0
  window: [293.0, 360.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c72
  center: [57.75, 30.0]
  radius: 0.0
  window: [450.0, 505.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c73
  center: [96.75, 30.0]
  radius: 0.0
  window: [478.0, 551.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c74
  center: [57.75, 35.0]
  radius: 0.0
  window: [353.0, 412.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c75
  center: [49.75, 65.0]
  radius: 0.0
  window: [997.0, 1068.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c76
  center: [94.75, 35.0]
  radius: 0.0
  window: [203.0, 260.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c77
  center: [92.75, 30.0]
  radius: 0.0
  window: [574.0, 643.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c78
  center: [92.75, 35.0]
  radius: 0.0
  window: [109.0, 170.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c79
  center: [91.75, 30.0]
  radius: 0.0
  window: [668.0, 731.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c80
  center: [89.75, 25.0]
  radius: 0.0
  window: [769.0, 820.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c81
  center: [89.75, 35.0]
  radius: 0.0
  window: [47.0, 124.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c82
  center: [79.75, 55.0]
  radius: 0.0
  window: [369.0, 420.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c83
  center: [76.75, 55.0]
  radius: 0.0
  window: [265.0, 338.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c84
  center: [74.75, 58.0]
  radius: 0.0
  window: [458.0, 523.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c85
  center: [72.75, 60.0]
  radius: 0.0
  window: [555.0, 612.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c86
  center: [70.75, 55.0]
  radius: 0.0
  window: [173.0, 238.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c87
  center: [69.75, 55.0]
  radius: 0.0
  window: [85.0, 144.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c88
  center: [69.75, 60.0]
  radius: 0.0
  window: [645.0, 708.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c89
  center: [67.75, 58.0]
  radius: 0.0
  window: [737.0, 802.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c90
  center: [64.75, 55.0]
  radius: 0.0
  window: [20.0, 84.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c91
  center: [64.75, 60.0]
  radius: 0.0
  window: [836.0, 889.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c92
  center: [71.75, 85.0]
  radius: 0.0
  window: [368.0, 441.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c93
  center: [69.75, 85.0]
  radius: 0.0
  window: [475.0, 518.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c94
  center: [69.75, 82.0]
  radius: 0.0
  window: [285.0, 336.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c95
  center: [66.75, 80.0]
  radius: 0.0
  window: [196.0, 239.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c96
  center: [64.75, 80.0]
  radius: 0.0
  window: [95.0, 156.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c97
  center: [64.75, 85.0]
  radius: 0.0
  window: [561.0, 622.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c98
  center: [62.75, 75.0]
  radius: 0.0
  window: [30.0, 84.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c99
  center: [59.75, 80.0]
  radius: 0.0
  window: [743.0, 820.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c100
  center: [59.75, 85.0]
  radius: 0.0
  window: [647.0, 726.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
relative: []
cost:
  base: 1.0
  gaussians: []
keepouts: []
objective: {makespan_weight: 0.0}
