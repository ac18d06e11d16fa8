name: C201 (Solomon VRPTW as m-VRPTW, 3 vehicles; file fleet 25; coordinates shifted by [4.75, 0])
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
waypoints:
- id: c1
  center: [56.75, 75.0]
  radius: 0.0
  window: [311.0, 471.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c2
  center: [49.75, 70.0]
  radius: 0.0
  window: [213.0, 373.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c3
  center: [66.75, 69.0]
  radius: 0.0
  window: [1167.0, 1327.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c4
  center: [64.75, 66.0]
  radius: 0.0
  window: [1261.0, 1421.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c5
  center: [46.75, 65.0]
  radius: 0.0
  window: [25.0, 185.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c6
  center: [20.75, 42.0]
  radius: 0.0
  window: [497.0, 657.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c7
  center: [62.75, 70.0]
  radius: 0.0
  window: [1073.0, 1233.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c8
  center: [38.75, 60.0]
  radius: 0.0
  window: [2887.0, 3047.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c9
  center: [32.75, 70.0]
  radius: 0.0
  window: [2601.0, 2761.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c10
  center: [39.75, 66.0]
  radius: 0.0
  window: [2791.0, 2951.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c11
  center: [39.75, 69.0]
  radius: 0.0
  window: [2698.0, 2858.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c12
  center: [29.75, 85.0]
  radius: 0.0
  window: [2119.0, 2279.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c13
  center: [26.75, 75.0]
  radius: 0.0
  window: [2405.0, 2565.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c14
  center: [26.75, 85.0]
  radius: 0.0
  window: [2026.0, 2186.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c15
  center: [24.75, 80.0]
  radius: 0.0
  window: [2216.0, 2376.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c16
  center: [24.75, 85.0]
  radius: 0.0
  window: [1934.0, 2094.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c17
  center: [22.75, 75.0]
  radius: 0.0
  window: [2311.0, 2471.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c18
  center: [19.75, 75.0]
  radius: 0.0
  window: [1742.0, 1902.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c19
  center: [19.75, 80.0]
  radius: 0.0
  window: [1837.0, 1997.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c20
  center: [34.75, 50.0]
  radius: 0.0
  window: [10.0, 170.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c21
  center: [34.75, 56.0]
  radius: 0.0
  window: [2983.0, 3143.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c22
  center: [32.75, 52.0]
  radius: 0.0
  window: [22.0, 182.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c23
  center: [18.75, 66.0]
  radius: 0.0
  window: [1643.0, 1803.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c24
  center: [29.75, 50.0]
  radius: 0.0
  window: [116.0, 276.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c25
  center: [26.75, 66.0]
  radius: 0.0
  window: [2504.0, 2664.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c26
  center: [12.75, 62.0]
  radius: 0.0
  window: [1545.0, 1705.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c27
  center: [27.75, 52.0]
  radius: 0.0
  window: [209.0, 369.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c28
  center: [8.75, 55.0]
  radius: 0.0
  window: [1447.0, 1607.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c29
  center: [24.75, 50.0]
  radius: 0.0
  window: [398.0, 558.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c30
  center: [24.75, 55.0]
  radius: 0.0
  window: [303.0, 463.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c31
  center: [14.75, 35.0]
  radius: 0.0
  window: [781.0, 941.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c32
  center: [14.75, 40.0]
  radius: 0.0
  window: [593.0, 753.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c33
  center: [12.75, 40.0]
  radius: 0.0
  window: [685.0, 845.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c34
  center: [12.75, 45.0]
  radius: 0.0
  window: [1346.0, 1506.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c35
  center: [9.75, 35.0]
  radius: 0.0
  window: [876.0, 1036.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c36
  center: [9.75, 45.0]
  radius: 0.0
  window: [1253.0, 1413.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c37
  center: [6.75, 40.0]
  radius: 0.0
  window: [971.0, 1131.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c38
  center: [4.75, 40.0]
  radius: 0.0
  window: [1063.0, 1223.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c39
  center: [4.75, 45.0]
  radius: 0.0
  window: [1158.0, 1318.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c40
  center: [40.75, 18.0]
  radius: 0.0
  window: [1819.0, 1979.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c41
  center: [39.75, 32.0]
  radius: 0.0
  window: [2758.0, 2918.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c42
  center: [37.75, 32.0]
  radius: 0.0
  window: [2666.0, 2826.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c43
  center: [37.75, 35.0]
  radius: 0.0
  window: [2573.0, 2733.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c44
  center: [36.75, 20.0]
  radius: 0.0
  window: [1913.0, 2073.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c45
  center: [34.75, 30.0]
  radius: 0.0
  window: [2105.0, 2265.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c46
  center: [38.75, 25.0]
  radius: 0.0
  window: [2009.0, 2169.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c47
  center: [34.75, 35.0]
  radius: 0.0
  window: [2480.0, 2640.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c48
  center: [40.75, 40.0]
  radius: 0.0
  window: [2856.0, 3016.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c49
  center: [52.75, 20.0]
  radius: 0.0
  window: [967.0, 1127.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c50
  center: [30.75, 32.0]
  radius: 0.0
  window: [2292.0, 2452.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c51
  center: [29.75, 30.0]
  radius: 0.0
  window: [2200.0, 2360.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c52
  center: [29.75, 35.0]
  radius: 0.0
  window: [2385.0, 2545.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c53
  center: [48.75, 5.0]
  radius: 0.0
  window: [1256.0, 1416.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c54
  center: [46.75, 10.0]
  radius: 0.0
  window: [1160.0, 1320.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c55
  center: [46.75, 15.0]
  radius: 0.0
  window: [1065.0, 1225.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c56
  center: [44.75, 5.0]
  radius: 0.0
  window: [1350.0, 1510.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c57
  center: [42.75, 15.0]
  radius: 0.0
  window: [1725.0, 1885.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c58
  center: [42.75, 5.0]
  radius: 0.0
  window: [1442.0, 1602.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c59
  center: [42.75, 10.0]
  radius: 0.0
  window: [1630.0, 1790.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c60
  center: [39.75, 5.0]
  radius: 0.0
  window: [1535.0, 1695.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c61
  center: [54.75, 30.0]
  radius: 0.0
  window: [401.0, 561.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c62
  center: [54.75, 35.0]
  radius: 0.0
  window: [120.0, 280.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c63
  center: [54.75, 40.0]
  radius: 0.0
  window: [25.0, 185.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c64
  center: [52.75, 30.0]
  radius: 0.0
  window: [493.0, 653.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c65
  center: [48.75, 25.0]
  radius: 0.0
  window: [871.0, 1031.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c66
  center: [51.75, 35.0]
  radius: 0.0
  window: [588.0, 748.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c67
  center: [51.75, 40.0]
  radius: 0.0
  window: [12.0, 172.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c68
  center: [46.75, 30.0]
  radius: 0.0
  window: [776.0, 936.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c69
  center: [49.75, 35.0]
  radius: 0.0
  window: [680.0, 840.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c70
  center: [99.75, 30.0]
  radius: 0.0
  window: [2321.0, 2481.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c71
  center: [99.75, 35.0]
  radius: 0.0
  window: [2226.0, 2386.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c72
  center: [57.75, 30.0]
  radius: 0.0
  window: [308.0, 468.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c73
  center: [96.75, 30.0]
  radius: 0.0
  window: [2414.0, 2574.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c74
  center: [57.75, 35.0]
  radius: 0.0
  window: [213.0, 373.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c75
  center: [49.75, 65.0]
  radius: 0.0
  window: [118.0, 278.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c76
  center: [94.75, 35.0]
  radius: 0.0
  window: [2131.0, 2291.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c77
  center: [76.75, 45.0]
  radius: 0.0
  window: [2900.0, 3060.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c78
  center: [82.75, 40.0]
  radius: 0.0
  window: [2802.0, 2962.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c79
  center: [91.75, 30.0]
  radius: 0.0
  window: [2608.0, 2768.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c80
  center: [89.75, 25.0]
  radius: 0.0
  window: [2513.0, 2673.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c81
  center: [89.75, 35.0]
  radius: 0.0
  window: [2703.0, 2863.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c82
  center: [79.75, 55.0]
  radius: 0.0
  window: [1925.0, 2085.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c83
  center: [76.75, 55.0]
  radius: 0.0
  window: [1832.0, 1992.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c84
  center: [74.75, 58.0]
  radius: 0.0
  window: [1641.0, 1801.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c85
  center: [90.75, 46.0]
  radius: 0.0
  window: [2029.0, 2189.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c86
  center: [70.75, 55.0]
  radius: 0.0
  window: [1736.0, 1896.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c87
  center: [68.75, 46.0]
  radius: 0.0
  window: [3097.0, 3257.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c88
  center: [69.75, 60.0]
  radius: 0.0
  window: [1546.0, 1706.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c89
  center: [60.75, 64.0]
  radius: 0.0
  window: [1355.0, 1515.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c90
  center: [64.75, 55.0]
  radius: 0.0
  window: [3119.0, 3279.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c91
  center: [64.75, 60.0]
  radius: 0.0
  window: [1451.0, 1611.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c92
  center: [71.75, 85.0]
  radius: 0.0
  window: [694.0, 854.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c93
  center: [46.75, 58.0]
  radius: 0.0
  window: [8.0, 168.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c94
  center: [69.75, 82.0]
  radius: 0.0
  window: [788.0, 948.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c95
  center: [66.75, 80.0]
  radius: 0.0
  window: [881.0, 1041.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c96
  center: [66.75, 40.0]
  radius: 0.0
  window: [3001.0, 3161.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c97
  center: [64.75, 85.0]
  radius: 0.0
  window: [597.0, 757.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c98
  center: [62.75, 75.0]
  radius: 0.0
  window: [978.0, 1138.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c99
  center: [59.75, 80.0]
  radius: 0.0
  window: [407.0, 567.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c100
  center: [59.75, 85.0]
  radius: 0.0
  window: [502.0, 662.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
relative: []
cost:
  base: 1.0
  gaussians: []
keepouts: []
objective: {makespan_weight: 0.0}
