name: R201 (Solomon VRPTW as m-VRPTW, 4 vehicles; file fleet 25)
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
waypoints:
- id: c1
  center: [41.0, 49.0]
  radius: 0.0
  window: [707.0, 848.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c2
  center: [35.0, 17.0]
  radius: 0.0
  window: [143.0, 282.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c3
  center: [55.0, 45.0]
  radius: 0.0
  window: [527.0, 584.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c4
  center: [55.0, 20.0]
  radius: 0.0
  window: [678.0, 801.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c5
  center: [15.0, 30.0]
  radius: 0.0
  window: [34.0, 209.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c6
  center: [25.0, 30.0]
  radius: 0.0
  window: [415.0, 514.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c7
  center: [20.0, 50.0]
  radius: 0.0
  window: [331.0, 410.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c8
  center: [10.0, 43.0]
  radius: 0.0
  window: [404.0, 481.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c9
  center: [55.0, 60.0]
  radius: 0.0
  window: [400.0, 497.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c10
  center: [30.0, 60.0]
  radius: 0.0
  window: [577.0, 632.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c11
  center: [20.0, 65.0]
  radius: 0.0
  window: [206.0, 325.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c12
  center: [50.0, 35.0]
  radius: 0.0
  window: [228.0, 345.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c13
  center: [30.0, 25.0]
  radius: 0.0
  window: [690.0, 827.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c14
  center: [15.0, 10.0]
  radius: 0.0
  window: [32.0, 243.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c15
  center: [30.0, 5.0]
  radius: 0.0
  window: [175.0, 300.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c16
  center: [10.0, 20.0]
  radius: 0.0
  window: [272.0, 373.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c17
  center: [5.0, 30.0]
  radius: 0.0
  window: [733.0, 870.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c18
  center: [20.0, 40.0]
  radius: 0.0
  window: [377.0, 434.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c19
  center: [15.0, 60.0]
  radius: 0.0
  window: [269.0, 378.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c20
  center: [45.0, 65.0]
  radius: 0.0
  window: [581.0, 666.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c21
  center: [45.0, 20.0]
  radius: 0.0
  window: [214.0, 331.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c22
  center: [45.0, 10.0]
  radius: 0.0
  window: [409.0, 494.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c23
  center: [55.0, 5.0]
  radius: 0.0
  window: [206.0, 325.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c24
  center: [65.0, 35.0]
  radius: 0.0
  window: [704.0, 847.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c25
  center: [65.0, 20.0]
  radius: 0.0
  window: [817.0, 956.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c26
  center: [45.0, 30.0]
  radius: 0.0
  window: [588.0, 667.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c27
  center: [35.0, 40.0]
  radius: 0.0
  window: [104.0, 255.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c28
  center: [41.0, 37.0]
  radius: 0.0
  window: [114.0, 255.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c29
  center: [64.0, 42.0]
  radius: 0.0
  window: [190.0, 313.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c30
  center: [40.0, 60.0]
  radius: 0.0
  window: [259.0, 354.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c31
  center: [31.0, 52.0]
  radius: 0.0
  window: [152.0, 275.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c32
  center: [35.0, 69.0]
  radius: 0.0
  window: [660.0, 777.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c33
  center: [53.0, 52.0]
  radius: 0.0
  window: [45.0, 200.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c34
  center: [65.0, 55.0]
  radius: 0.0
  window: [529.0, 614.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c35
  center: [63.0, 65.0]
  radius: 0.0
  window: [686.0, 813.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c36
  center: [2.0, 60.0]
  radius: 0.0
  window: [41.0, 208.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c37
  center: [20.0, 20.0]
  radius: 0.0
  window: [606.0, 693.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c38
  center: [5.0, 5.0]
  radius: 0.0
  window: [302.0, 405.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c39
  center: [60.0, 12.0]
  radius: 0.0
  window: [33.0, 224.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c40
  center: [40.0, 25.0]
  radius: 0.0
  window: [360.0, 437.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c41
  center: [42.0, 7.0]
  radius: 0.0
  window: [396.0, 511.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c42
  center: [24.0, 12.0]
  radius: 0.0
  window: [25.0, 172.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c43
  center: [23.0, 3.0]
  radius: 0.0
  window: [620.0, 705.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c44
  center: [11.0, 14.0]
  radius: 0.0
  window: [233.0, 340.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c45
  center: [6.0, 38.0]
  radius: 0.0
  window: [29.0, 189.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c46
  center: [2.0, 48.0]
  radius: 0.0
  window: [515.0, 628.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c47
  center: [8.0, 56.0]
  radius: 0.0
  window: [85.0, 250.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c48
  center: [13.0, 52.0]
  radius: 0.0
  window: [773.0, 906.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c49
  center: [6.0, 68.0]
  radius: 0.0
  window: [501.0, 540.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c50
  center: [47.0, 47.0]
  radius: 0.0
  window: [547.0, 642.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c51
  center: [49.0, 58.0]
  radius: 0.0
  window: [348.0, 453.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c52
  center: [27.0, 43.0]
  radius: 0.0
  window: [174.0, 299.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c53
  center: [37.0, 31.0]
  radius: 0.0
  window: [414.0, 489.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c54
  center: [57.0, 29.0]
  radius: 0.0
  window: [641.0, 734.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c55
  center: [63.0, 23.0]
  radius: 0.0
  window: [620.0, 739.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c56
  center: [53.0, 12.0]
  radius: 0.0
  window: [585.0, 692.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c57
  center: [32.0, 12.0]
  radius: 0.0
  window: [421.0, 530.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c58
  center: [36.0, 26.0]
  radius: 0.0
  window: [849.0, 980.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c59
  center: [21.0, 24.0]
  radius: 0.0
  window: [17.0, 229.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c60
  center: [17.0, 34.0]
  radius: 0.0
  window: [721.0, 862.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c61
  center: [12.0, 24.0]
  radius: 0.0
  window: [290.0, 377.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c62
  center: [24.0, 58.0]
  radius: 0.0
  window: [163.0, 302.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c63
  center: [27.0, 69.0]
  radius: 0.0
  window: [34.0, 191.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c64
  center: [15.0, 77.0]
  radius: 0.0
  window: [214.0, 333.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c65
  center: [62.0, 77.0]
  radius: 0.0
  window: [49.0, 188.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c66
  center: [49.0, 73.0]
  radius: 0.0
  window: [592.0, 693.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c67
  center: [67.0, 5.0]
  radius: 0.0
  window: [294.0, 401.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c68
  center: [56.0, 39.0]
  radius: 0.0
  window: [637.0, 752.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c69
  center: [37.0, 47.0]
  radius: 0.0
  window: [162.0, 293.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c70
  center: [37.0, 56.0]
  radius: 0.0
  window: [788.0, 968.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c71
  center: [57.0, 68.0]
  radius: 0.0
  window: [268.0, 367.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c72
  center: [47.0, 16.0]
  radius: 0.0
  window: [31.0, 208.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c73
  center: [44.0, 17.0]
  radius: 0.0
  window: [308.0, 399.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c74
  center: [46.0, 13.0]
  radius: 0.0
  window: [681.0, 802.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c75
  center: [49.0, 11.0]
  radius: 0.0
  window: [236.0, 345.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c76
  center: [49.0, 42.0]
  radius: 0.0
  window: [290.0, 373.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c77
  center: [53.0, 43.0]
  radius: 0.0
  window: [817.0, 952.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c78
  center: [61.0, 52.0]
  radius: 0.0
  window: [384.0, 499.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c79
  center: [57.0, 48.0]
  radius: 0.0
  window: [388.0, 465.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c80
  center: [56.0, 37.0]
  radius: 0.0
  window: [839.0, 968.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c81
  center: [55.0, 54.0]
  radius: 0.0
  window: [411.0, 456.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c82
  center: [15.0, 47.0]
  radius: 0.0
  window: [162.0, 289.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c83
  center: [14.0, 37.0]
  radius: 0.0
  window: [96.0, 249.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c84
  center: [11.0, 31.0]
  radius: 0.0
  window: [436.0, 511.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c85
  center: [16.0, 22.0]
  radius: 0.0
  window: [376.0, 461.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c86
  center: [4.0, 18.0]
  radius: 0.0
  window: [388.0, 465.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c87
  center: [28.0, 18.0]
  radius: 0.0
  window: [420.0, 447.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c88
  center: [26.0, 52.0]
  radius: 0.0
  window: [279.0, 388.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c89
  center: [26.0, 35.0]
  radius: 0.0
  window: [755.0, 920.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c90
  center: [31.0, 67.0]
  radius: 0.0
  window: [392.0, 487.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c91
  center: [15.0, 19.0]
  radius: 0.0
  window: [739.0, 866.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c92
  center: [22.0, 22.0]
  radius: 0.0
  window: [18.0, 181.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c93
  center: [18.0, 24.0]
  radius: 0.0
  window: [811.0, 969.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c94
  center: [26.0, 27.0]
  radius: 0.0
  window: [436.0, 503.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c95
  center: [25.0, 24.0]
  radius: 0.0
  window: [92.0, 231.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c96
  center: [22.0, 27.0]
  radius: 0.0
  window: [607.0, 690.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c97
  center: [25.0, 21.0]
  radius: 0.0
  window: [612.0, 673.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c98
  center: [19.0, 21.0]
  radius: 0.0
  window: [183.0, 306.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c99
  center: [20.0, 26.0]
  radius: 0.0
  window: [333.0, 432.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c100
  center: [18.0, 18.0]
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
