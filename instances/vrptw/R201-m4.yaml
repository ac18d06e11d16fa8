name: R201 (Solomon VRPTW as m-VRPTW, 4 vehicles; file fleet 25; coordinates shifted by [1.85, 0.85])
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
waypoints:
- id: c1
  center: [42.85, 49.85]
  radius: 0.0
  window: [707.0, 848.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c2
  center: [36.85, 17.85]
  radius: 0.0
  window: [143.0, 282.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c3
  center: [56.85, 45.85]
  radius: 0.0
  window: [527.0, 584.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c4
  center: [56.85, 20.85]
  radius: 0.0
  window: [678.0, 801.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c5
  center: [16.85, 30.85]
  radius: 0.0
  window: [34.0, 209.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c6
  center: [26.85, 30.85]
  radius: 0.0
  window: [415.0, 514.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c7
  center: [21.85, 50.85]
  radius: 0.0
  window: [331.0, 410.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c8
  center: [11.85, 43.85]
  radius: 0.0
  window: [404.0, 481.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c9
  center: [56.85, 60.85]
  radius: 0.0
  window: [400.0, 497.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c10
  center: [31.85, 60.85]
  radius: 0.0
  window: [577.0, 632.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c11
  center: [21.85, 65.85]
  radius: 0.0
  window: [206.0, 325.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c12
  center: [51.85, 35.85]
  radius: 0.0
  window: [228.0, 345.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c13
  center: [31.85, 25.85]
  radius: 0.0
  window: [690.0, 827.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c14
  center: [16.85, 10.85]
  radius: 0.0
  window: [32.0, 243.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c15
  center: [31.85, 5.85]
  radius: 0.0
  window: [175.0, 300.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c16
  center: [11.85, 20.85]
  radius: 0.0
  window: [272.0, 373.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c17
  center: [6.85, 30.85]
  radius: 0.0
  window: [733.0, 870.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c18
  center: [21.85, 40.85]
  radius: 0.0
  window: [377.0, 434.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c19
  center: [16.85, 60.85]
  radius: 0.0
  window: [269.0, 378.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c20
  center: [46.85, 65.85]
  radius: 0.0
  window: [581.0, 666.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c21
  center: [46.85, 20.85]
  radius: 0.0
  window: [214.0, 331.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c22
  center: [46.85, 10.85]
  radius: 0.0
  window: [409.0, 494.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c23
  center: [56.85, 5.85]
  radius: 0.0
  window: [206.0, 325.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c24
  center: [66.85, 35.85]
  radius: 0.0
  window: [704.0, 847.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c25
  center: [66.85, 20.85]
  radius: 0.0
  window: [817.0, 956.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c26
  center: [46.85, 30.85]
  radius: 0.0
  window: [588.0, 667.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c27
  center: [36.85, 40.85]
  radius: 0.0
  window: [104.0, 255.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c28
  center: [42.85, 37.85]
  radius: 0.0
  window: [114.0, 255.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c29
  center: [65.85, 42.85]
  radius: 0.0
  window: [190.0, 313.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c30
  center: [41.85, 60.85]
  radius: 0.0
  window: [259.0, 354.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c31
  center: [32.85, 52.85]
  radius: 0.0
  window: [152.0, 275.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c32
  center: [36.85, 69.85]
  radius: 0.0
  window: [660.0, 777.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c33
  center: [54.85, 52.85]
  radius: 0.0
  window: [45.0, 200.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c34
  center: [66.85, 55.85]
  radius: 0.0
  window: [529.0, 614.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c35
  center: [64.85, 65.85]
  radius: 0.0
  window: [686.0, 813.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c36
  center: [3.85, 60.85]
  radius: 0.0
  window: [41.0, 208.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c37
  center: [21.85, 20.85]
  radius: 0.0
  window: [606.0, 693.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c38
  center: [6.85, 5.85]
  radius: 0.0
  window: [302.0, 405.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c39
  center: [61.85, 12.85]
  radius: 0.0
  window: [33.0, 224.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c40
  center: [41.85, 25.85]
  radius: 0.0
  window: [360.0, 437.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c41
  center: [43.85, 7.85]
  radius: 0.0
  window: [396.0, 511.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c42
  center: [25.85, 12.85]
  radius: 0.0
  window: [25.0, 172.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c43
  center: [24.85, 3.85]
  radius: 0.0
  window: [620.0, 705.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c44
  center: [12.85, 14.85]
  radius: 0.0
  window: [233.0, 340.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c45
  center: [7.85, 38.85]
  radius: 0.0
  window: [29.0, 189.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c46
  center: [3.85, 48.85]
  radius: 0.0
  window: [515.0, 628.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c47
  center: [9.85, 56.85]
  radius: 0.0
  window: [85.0, 250.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c48
  center: [14.85, 52.85]
  radius: 0.0
  window: [773.0, 906.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c49
  center: [7.85, 68.85]
  radius: 0.0
  window: [501.0, 540.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c50
  center: [48.85, 47.85]
  radius: 0.0
  window: [547.0, 642.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c51
  center: [50.85, 58.85]
  radius: 0.0
  window: [348.0, 453.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c52
  center: [28.85, 43.85]
  radius: 0.0
  window: [174.0, 299.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c53
  center: [38.85, 31.85]
  radius: 0.0
  window: [414.0, 489.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c54
  center: [58.85, 29.85]
  radius: 0.0
  window: [641.0, 734.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c55
  center: [64.85, 23.85]
  radius: 0.0
  window: [620.0, 739.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c56
  center: [54.85, 12.85]
  radius: 0.0
  window: [585.0, 692.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c57
  center: [33.85, 12.85]
  radius: 0.0
  window: [421.0, 530.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c58
  center: [37.85, 26.85]
  radius: 0.0
  window: [849.0, 980.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c59
  center: [22.85, 24.85]
  radius: 0.0
  window: [17.0, 229.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c60
  center: [18.85, 34.85]
  radius: 0.0
  window: [721.0, 862.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c61
  center: [13.85, 24.85]
  radius: 0.0
  window: [290.0, 377.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c62
  center: [25.85, 58.85]
  radius: 0.0
  window: [163.0, 302.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c63
  center: [28.85, 69.85]
  radius: 0.0
  window: [34.0, 191.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c64
  center: [16.85, 77.85]
  radius: 0.0
  window: [214.0, 333.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c65
  center: [63.85, 77.85]
  radius: 0.0
  window: [49.0, 188.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c66
  center: [50.85, 73.85]
  radius: 0.0
  window: [592.0, 693.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c67
  center: [68.85, 5.85]
  radius: 0.0
  window: [294.0, 401.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c68
  center: [57.85, 39.85]
  radius: 0.0
  window: [637.0, 752.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c69
  center: [38.85, 47.85]
  radius: 0.0
  window: [162.0, 293.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c70
  center: [38.85, 56.85]
  radius: 0.0
  window: [788.0, 968.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c71
  center: [58.85, 68.85]
  radius: 0.0
  window: [268.0, 367.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c72
  center: [48.85, 16.85]
  radius: 0.0
  window: [31.0, 208.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c73
  center: [45.85, 17.85]
  radius: 0.0
  window: [308.0, 399.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c74
  center: [47.85, 13.85]
  radius: 0.0
  window: [681.0, 802.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c75
  center: [50.85, 11.85]
  radius: 0.0
  window: [236.0, 345.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c76
  center: [50.85, 42.85]
  radius: 0.0
  window: [290.0, 373.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c77
  center: [54.85, 43.85]
  radius: 0.0
  window: [817.0, 952.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c78
  center: [62.85, 52.85]
  radius: 0.0
  window: [384.0, 499.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c79
  center: [58.85, 48.85]
  radius: 0.0
  window: [388.0, 465.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c80
  center: [57.85, 37.85]
  radius: 0.0
  window: [839.0, 968.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c81
  center: [56.85, 54.85]
  radius: 0.0
  window: [411.0, 456.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c82
  center: [16.85, 47.85]
  radius: 0.0
  window: [162.0, 289.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c83
  center: [15.85, 37.85]
  radius: 0.0
  window: [96.0, 249.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c84
  center: [12.85, 31.85]
  radius: 0.0
  window: [436.0, 511.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c85
  center: [17.85, 22.85]
  radius: 0.0
  window: [376.0, 461.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c86
  center: [5.85, 18.85]
  radius: 0.0
  window: [388.0, 465.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c87
  center: [29.85, 18.85]
  radius: 0.0
  window: [420.0, 447.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c88
  center: [27.85, 52.85]
  radius: 0.0
  window: [279.0, 388.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c89
  center: [27.85, 35.85]
  radius: 0.0
  window: [755.0, 920.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c90
  center: [32.85, 67.85]
  radius: 0.0
  window: [392.0, 487.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c91
  center: [16.85, 19.85]
  radius: 0.0
  window: [739.0, 866.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c92
  center: [23.85, 22.85]
  radius: 0.0
  window: [18.0, 181.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c93
  center: [19.85, 24.85]
  radius: 0.0
  window: [811.0, 969.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c94
  center: [27.85, 27.85]
  radius: 0.0
  window: [436.0, 503.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c95
  center: [26.85, 24.85]
  radius: 0.0
  window: [92.0, 231.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c96
  center: [23.85, 27.85]
  radius: 0.0
  window: [607.0, 690.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c97
  center: [26.85, 21.85]
  radius: 0.0
  window: [612.0, 673.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c98
  center: [20.85, 21.85]
  radius: 0.0
  window: [183.0, 306.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c99
  center: [21.85, 26.85]
  radius: 0.0
  window: [333.0, 432.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c100
  center: [19.85, 18.85]
  radius: 0.0
  window: [798.0, 965.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
relative: []
cost:
  base: 1.0
  gaussians: []
keepouts: []
objective: {makespan_weight: 0.0}
