name: RC201 (Solomon VRPTW as m-VRPTW, 4 vehicles; file fleet 25; coordinates shifted by [4.75, 1.75])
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
waypoints:
- id: c1
  center: [29.75, 86.75]
  radius: 0.0
  window: [673.0, 793.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c2
  center: [26.75, 76.75]
  radius: 0.0
  window: [152.0, 272.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c3
  center: [26.75, 86.75]
  radius: 0.0
  window: [471.0, 591.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c4
  center: [24.75, 81.75]
  radius: 0.0
  window: [644.0, 764.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c5
  center: [24.75, 86.75]
  radius: 0.0
  window: [73.0, 193.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c6
  center: [22.75, 76.75]
  radius: 0.0
  window: [388.0, 508.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c7
  center: [19.75, 76.75]
  radius: 0.0
  window: [300.0, 420.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c8
  center: [19.75, 81.75]
  radius: 0.0
  window: [367.0, 487.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c9
  center: [14.75, 36.75]
  radius: 0.0
  window: [371.0, 491.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c10
  center: [14.75, 41.75]
  radius: 0.0
  window: [519.0, 639.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c11
  center: [12.75, 41.75]
  radius: 0.0
  window: [195.0, 315.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c12
  center: [12.75, 46.75]
  radius: 0.0
  window: [223.0, 343.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c13
  center: [9.75, 36.75]
  radius: 0.0
  window: [653.0, 773.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c14
  center: [9.75, 46.75]
  radius: 0.0
  window: [35.0, 155.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c15
  center: [6.75, 41.75]
  radius: 0.0
  window: [174.0, 294.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c16
  center: [4.75, 41.75]
  radius: 0.0
  window: [255.0, 375.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c17
  center: [4.75, 46.75]
  radius: 0.0
  window: [703.0, 823.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c18
  center: [48.75, 6.75]
  radius: 0.0
  window: [335.0, 455.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c19
  center: [46.75, 11.75]
  radius: 0.0
  window: [254.0, 374.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c20
  center: [46.75, 16.75]
  radius: 0.0
  window: [537.0, 657.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c21
  center: [44.75, 6.75]
  radius: 0.0
  window: [215.0, 335.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c22
  center: [44.75, 16.75]
  radius: 0.0
  window: [375.0, 495.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c23
  center: [42.75, 6.75]
  radius: 0.0
  window: [201.0, 321.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c24
  center: [42.75, 16.75]
  radius: 0.0
  window: [681.0, 801.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c25
  center: [39.75, 6.75]
  radius: 0.0
  window: [784.0, 904.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c26
  center: [99.75, 31.75]
  radius: 0.0
  window: [529.0, 649.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c27
  center: [99.75, 36.75]
  radius: 0.0
  window: [146.0, 266.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c28
  center: [96.75, 31.75]
  radius: 0.0
  window: [149.0, 269.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c29
  center: [94.75, 36.75]
  radius: 0.0
  window: [194.0, 314.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c30
  center: [92.75, 31.75]
  radius: 0.0
  window: [246.0, 366.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c31
  center: [92.75, 36.75]
  radius: 0.0
  window: [165.0, 285.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c32
  center: [91.75, 31.75]
  radius: 0.0
  window: [621.0, 741.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c33
  center: [89.75, 26.75]
  radius: 0.0
  window: [80.0, 200.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c34
  center: [89.75, 36.75]
  radius: 0.0
  window: [487.0, 607.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c35
  center: [71.75, 86.75]
  radius: 0.0
  window: [657.0, 777.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c36
  center: [69.75, 86.75]
  radius: 0.0
  window: [43.0, 163.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c37
  center: [69.75, 83.75]
  radius: 0.0
  window: [557.0, 677.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c38
  center: [66.75, 81.75]
  radius: 0.0
  window: [278.0, 398.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c39
  center: [64.75, 81.75]
  radius: 0.0
  window: [64.0, 184.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c40
  center: [64.75, 86.75]
  radius: 0.0
  window: [329.0, 449.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c41
  center: [62.75, 76.75]
  radius: 0.0
  window: [376.0, 496.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c42
  center: [59.75, 81.75]
  radius: 0.0
  window: [33.0, 153.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c43
  center: [59.75, 86.75]
  radius: 0.0
  window: [574.0, 694.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c44
  center: [59.75, 83.75]
  radius: 0.0
  window: [217.0, 337.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c45
  center: [24.75, 83.75]
  radius: 0.0
  window: [37.0, 157.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c46
  center: [22.75, 81.75]
  radius: 0.0
  window: [489.0, 609.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c47
  center: [6.75, 46.75]
  radius: 0.0
  window: [105.0, 225.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c48
  center: [46.75, 6.75]
  radius: 0.0
  window: [732.0, 852.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c49
  center: [46.75, 13.75]
  radius: 0.0
  window: [440.0, 560.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c50
  center: [76.75, 36.75]
  radius: 0.0
  window: [507.0, 627.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c51
  center: [59.75, 21.75]
  radius: 0.0
  window: [326.0, 446.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c52
  center: [29.75, 31.75]
  radius: 0.0
  window: [175.0, 295.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c53
  center: [24.75, 51.75]
  radius: 0.0
  window: [375.0, 495.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c54
  center: [59.75, 61.75]
  radius: 0.0
  window: [601.0, 721.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c55
  center: [34.75, 61.75]
  radius: 0.0
  window: [599.0, 719.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c56
  center: [54.75, 36.75]
  radius: 0.0
  window: [557.0, 677.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c57
  center: [34.75, 26.75]
  radius: 0.0
  window: [397.0, 517.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c58
  center: [19.75, 11.75]
  radius: 0.0
  window: [782.0, 902.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c59
  center: [14.75, 21.75]
  radius: 0.0
  window: [42.0, 162.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c60
  center: [19.75, 61.75]
  radius: 0.0
  window: [694.0, 814.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c61
  center: [49.75, 66.75]
  radius: 0.0
  window: [258.0, 378.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c62
  center: [69.75, 36.75]
  radius: 0.0
  window: [167.0, 287.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c63
  center: [69.75, 21.75]
  radius: 0.0
  window: [39.0, 159.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c64
  center: [49.75, 31.75]
  radius: 0.0
  window: [191.0, 311.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c65
  center: [39.75, 41.75]
  radius: 0.0
  window: [11.0, 131.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c66
  center: [45.75, 38.75]
  radius: 0.0
  window: [566.0, 686.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c67
  center: [68.75, 43.75]
  radius: 0.0
  window: [268.0, 388.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c68
  center: [44.75, 61.75]
  radius: 0.0
  window: [612.0, 732.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c69
  center: [35.75, 53.75]
  radius: 0.0
  window: [157.0, 277.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c70
  center: [39.75, 70.75]
  radius: 0.0
  window: [810.0, 930.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c71
  center: [69.75, 56.75]
  radius: 0.0
  window: [241.0, 361.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c72
  center: [67.75, 66.75]
  radius: 0.0
  window: [60.0, 180.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c73
  center: [6.75, 61.75]
  radius: 0.0
  window: [286.0, 406.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c74
  center: [24.75, 21.75]
  radius: 0.0
  window: [645.0, 765.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c75
  center: [9.75, 6.75]
  radius: 0.0
  window: [232.0, 352.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c76
  center: [64.75, 13.75]
  radius: 0.0
  window: [268.0, 388.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c77
  center: [27.75, 4.75]
  radius: 0.0
  window: [764.0, 884.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c78
  center: [12.75, 57.75]
  radius: 0.0
  window: [365.0, 485.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c79
  center: [10.75, 69.75]
  radius: 0.0
  window: [352.0, 472.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c80
  center: [51.75, 48.75]
  radius: 0.0
  window: [822.0, 942.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c81
  center: [53.75, 59.75]
  radius: 0.0
  window: [355.0, 475.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c82
  center: [31.75, 44.75]
  radius: 0.0
  window: [152.0, 272.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c83
  center: [41.75, 32.75]
  radius: 0.0
  window: [105.0, 225.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c84
  center: [61.75, 30.75]
  radius: 0.0
  window: [395.0, 515.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c85
  center: [67.75, 24.75]
  radius: 0.0
  window: [344.0, 464.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c86
  center: [25.75, 25.75]
  radius: 0.0
  window: [349.0, 469.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c87
  center: [16.75, 25.75]
  radius: 0.0
  window: [359.0, 479.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c88
  center: [28.75, 59.75]
  radius: 0.0
  window: [260.0, 380.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c89
  center: [71.75, 6.75]
  radius: 0.0
  window: [713.0, 833.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c90
  center: [41.75, 48.75]
  radius: 0.0
  window: [359.0, 479.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c91
  center: [53.75, 43.75]
  radius: 0.0
  window: [719.0, 839.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c92
  center: [57.75, 44.75]
  radius: 0.0
  window: [14.0, 134.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c93
  center: [65.75, 53.75]
  radius: 0.0
  window: [808.0, 928.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c94
  center: [61.75, 49.75]
  radius: 0.0
  window: [392.0, 512.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c95
  center: [60.75, 38.75]
  radius: 0.0
  window: [100.0, 220.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c96
  center: [59.75, 55.75]
  radius: 0.0
  window: [562.0, 682.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c97
  center: [8.75, 19.75]
  radius: 0.0
  window: [547.0, 667.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c98
  center: [30.75, 53.75]
  radius: 0.0
  window: [172.0, 292.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c99
  center: [30.75, 36.75]
  radius: 0.0
  window: [308.0, 428.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c100
  center: [35.75, 68.75]
  radius: 0.0
  window: [810.0, 930.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
relative: []
cost:
  base: 1.0
  gaussians: []
keepouts: []
objective: {makespan_weight: 0.0}
