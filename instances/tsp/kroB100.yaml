name: kroB100 (TSPLIB EUC_2D, start c1; coordinates shifted by [76, 59])
size: [4093.0, 2136.0]
units: null
vehicles:
- id: v1
  start: [3216.0, 1460.0]
  heading: 33.52447324857696
  speed: 1.0
  turn_radius: 4.093
waypoints:
- id: c2
  center: [632.0, 1115.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c3
  center: [3751.0, 1581.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c4
  center: [1258.0, 1912.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c5
  center: [3671.0, 170.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c6
  center: [1038.0, 1954.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c7
  center: [2106.0, 1245.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c8
  center: [3583.0, 1910.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c9
  center: [2718.0, 1328.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c10
  center: [3514.0, 960.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c11
  center: [3934.0, 1531.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c12
  center: [3013.0, 1627.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c13
  center: [452.0, 1077.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c14
  center: [915.0, 1414.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c15
  center: [782.0, 1984.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c16
  center: [825.0, 979.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c17
  center: [374.0, 674.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c18
  center: [770.0, 611.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c19
  center: [463.0, 249.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c20
  center: [2877.0, 754.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c21
  center: [3209.0, 1202.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c22
  center: [1593.0, 325.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c23
  center: [1614.0, 283.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c24
  center: [920.0, 579.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c25
  center: [2715.0, 1298.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c26
  center: [3199.0, 276.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c27
  center: [2565.0, 1579.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c28
  center: [3910.0, 1886.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c29
  center: [3493.0, 1867.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c30
  center: [3014.0, 602.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c31
  center: [147.0, 1382.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c32
  center: [3321.0, 1887.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c33
  center: [807.0, 1800.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c34
  center: [2388.0, 1329.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c35
  center: [2502.0, 1910.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c36
  center: [456.0, 537.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c37
  center: [2386.0, 694.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c38
  center: [2906.0, 834.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c39
  center: [3905.0, 572.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c40
  center: [3760.0, 504.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c41
  center: [247.0, 573.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c42
  center: [703.0, 1320.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c43
  center: [1566.0, 1182.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c44
  center: [137.0, 140.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c45
  center: [498.0, 601.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c46
  center: [2774.0, 1280.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c47
  center: [2448.0, 186.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c48
  center: [253.0, 1449.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c49
  center: [3160.0, 807.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c50
  center: [1289.0, 969.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c51
  center: [79.0, 1876.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c52
  center: [1858.0, 1054.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c53
  center: [3972.0, 801.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c54
  center: [1905.0, 871.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c55
  center: [1362.0, 609.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c56
  center: [3093.0, 167.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c57
  center: [2208.0, 1491.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c58
  center: [2076.0, 1169.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c59
  center: [3393.0, 2025.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c60
  center: [1805.0, 1557.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c61
  center: [2484.0, 1806.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c62
  center: [3368.0, 211.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c63
  center: [269.0, 1269.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c64
  center: [858.0, 1521.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c65
  center: [2579.0, 411.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c66
  center: [1773.0, 1983.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c67
  center: [3897.0, 206.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c68
  center: [3446.0, 850.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c69
  center: [3238.0, 426.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c70
  center: [4014.0, 575.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c71
  center: [2817.0, 1642.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c72
  center: [2406.0, 800.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c73
  center: [3994.0, 1147.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c74
  center: [1870.0, 1648.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c75
  center: [3005.0, 544.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c76
  center: [3529.0, 2057.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c77
  center: [972.0, 764.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c78
  center: [475.0, 909.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c79
  center: [2690.0, 254.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c80
  center: [2876.0, 712.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c81
  center: [2706.0, 79.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c82
  center: [639.0, 1572.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c83
  center: [1166.0, 1711.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c84
  center: [2085.0, 1222.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c85
  center: [3952.0, 1224.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c86
  center: [3160.0, 833.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c87
  center: [1602.0, 1671.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c88
  center: [1688.0, 387.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c89
  center: [1499.0, 1381.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c90
  center: [3134.0, 1335.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c91
  center: [3858.0, 1924.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c92
  center: [423.0, 311.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c93
  center: [3980.0, 1503.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c94
  center: [2267.0, 1638.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c95
  center: [3296.0, 1513.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c96
  center: [544.0, 378.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c97
  center: [3687.0, 2027.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c98
  center: [3190.0, 1688.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c99
  center: [3591.0, 1951.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c100
  center: [3136.0, 214.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: return
  center: [3216.0, 1460.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
relative:
- {from: c2, to: return, min: 0.0, max: null}
- {from: c3, to: return, min: 0.0, max: null}
- {from: c4, to: return, min: 0.0, max: null}
- {from: c5, to: return, min: 0.0, max: null}
- {from: c6, to: return, min: 0.0, max: null}
- {from: c7, to: return, min: 0.0, max: null}
- {from: c8, to: return, min: 0.0, max: null}
- {from: c9, to: return, min: 0.0, max: null}
- {from: c10, to: return, min: 0.0, max: null}
- {from: c11, to: return, min: 0.0, max: null}
- {from: c12, to: return, min: 0.0, max: null}
- {from: c13, to: return, min: 0.0, max: null}
- {from: c14, to: return, min: 0.0, max: null}
- {from: c15, to: return, min: 0.0, max: null}
- {from: c16, to: return, min: 0.0, max: null}
- {from: c17, to: return, min: 0.0, max: null}
- {from: c18, to: return, min: 0.0, max: null}
- {from: c19, to: return, min: 0.0, max: null}
- {from: c20, to: return, min: 0.0, max: null}
- {from: c21, to: return, min: 0.0, max: null}
- {from: c22, to: return, min: 0.0, max: null}
- {from: c23, to: return, min: 0.0, max: null}
- {from: c24, to: return, min: 0.0, max: null}
- {from: c25, to: return, min: 0.0, max: null}
- {from: c26, to: return, min: 0.0, max: null}
- {from: c27, to: return, min: 0.0, max: null}
- {from: c28, to: return, min: 0.0, max: null}
- {from: c29, to: return, min: 0.0, max: null}
- {from: c30, to: return, min: 0.0, max: null}
- {from: c31, to: return, min: 0.0, max: null}
- {from: c32, to: return, min: 0.0, max: null}
- {from: c33, to: return, min: 0.0, max: null}
- {from: c34, to: return, min: 0.0, max: null}
- {from: c35, to: return, min: 0.0, max: null}
- {from: c36, to: return, min: 0.0, max: null}
- {from: c37, to: return, min: 0.0, max: null}
- {from: c38, to: return, min: 0.0, max: null}
- {from: c39, to: return, min: 0.0, max: null}
- {from: c40, to: return, min: 0.0, max: null}
- {from: c41, to: return, min: 0.0, max: null}
- {from: c42, to: return, min: 0.0, max: null}
- {from: c43, to: return, min: 0.0, max: null}
- {from: c44, to: return, min: 0.0, max: null}
- {from: c45, to: return, min: 0.0, max: null}
- {from: c46, to: return, min: 0.0, max: null}
- {from: c47, to: return, min: 0.0, max: null}
- {from: c48, to: return, min: 0.0, max: null}
- {from: c49, to: return, min: 0.0, max: null}
- {from: c50, to: return, min: 0.0, max: null}
- {from: c51, to: return, min: 0.0, max: null}
- {from: c52, to: return, min: 0.0, max: null}
- {from: c53, to: return, min: 0.0, max: null}
- {from: c54, to: return, min: 0.0, max: null}
- {from: c55, to: return, min: 0.0, max: null}
- {from: c56, to: return, min: 0.0, max: null}
- {from: c57, to: return, min: 0.0, max: null}
- {from: c58, to: return, min: 0.0, max: null}
- {from: c59, to: return, min: 0.0, max: null}
- {from: c60, to: return, min: 0.0, max: null}
- {from: c61, to: return, min: 0.0, max: null}
- {from: c62, to: return, min: 0.0, max: null}
- {from: c63, to: return, min: 0.0, max: null}
- {from: c64, to: return, min: 0.0, max: null}
- {from: c65, to: return, min: 0.0, max: null}
- {from: c66, to: return, min: 0.0, max: null}
- {from: c67, to: return, min: 0.0, max: null}
- {from: c68, to: return, min: 0.0, max: null}
- {from: c69, to: return, min: 0.0, max: null}
- {from: c70, to: return, min: 0.0, max: null}
- {from: c71, to: return, min: 0.0, max: null}
- {from: c72, to: return, min: 0.0, max: null}
- {from: c73, to: return, min: 0.0, max: null}
- {from: c74, to: return, min: 0.0, max: null}
- {from: c75, to: return, min: 0.0, max: null}
- {from: c76, to: return, min: 0.0, max: null}
- {from: c77, to: return, min: 0.0, max: null}
- {from: c78, to: return, min: 0.0, max: null}
- {from: c79, to: return, min: 0.0, max: null}
- {from: c80, to: return, min: 0.0, max: null}
- {from: c81, to: return, min: 0.0, max: null}
- {from: c82, to: return, min: 0.0, max: null}
- {from: c83, to: return, min: 0.0, max: null}
- {from: c84, to: return, min: 0.0, max: null}
- {from: c85, to: return, min: 0.0, max: null}
- {from: c86, to: return, min: 0.0, max: null}
- {from: c87, to: return, min: 0.0, max: null}
- {from: c88, to: return, min: 0.0, max: null}
- {from: c89, to: return, min: 0.0, max: null}
- {from: c90, to: return, min: 0.0, max: null}
- {from: c91, to: return, min: 0.0, max: null}
- {from: c92, to: return, min: 0.0, max: null}
- {from: c93, to: return, min: 0.0, max: null}
- {from: c94, to: return, min: 0.0, max: null}
- {from: c95, to: return, min: 0.0, max: null}
- {from: c96, to: return, min: 0.0, max: null}
- {from: c97, to: return, min: 0.0, max: null}
- {from: c98, to: return, min: 0.0, max: null}
- {from: c99, to: return, min: 0.0, max: null}
- {from: c100, to: return, min: 0.0, max: null}
cost:
  base: 1.0
  gaussians: []
keepouts: []
objective: {makespan_weight: 0.0}
