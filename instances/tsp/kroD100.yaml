name: kroD100 (TSPLIB EUC_2D, start c1; coordinates shifted by [31, 53])
size: [4055.0, 2113.0]
units: null
vehicles:
- id: v1
  start: [3026.0, 317.0]
  heading: 44.13194855025446
  speed: 1.0
  turn_radius: 4.055
waypoints:
- id: c2
  center: [233.0, 286.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c3
  center: [1012.0, 901.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c4
  center: [1377.0, 461.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c5
  center: [812.0, 723.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c6
  center: [1040.0, 1054.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c7
  center: [2958.0, 1830.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c8
  center: [3013.0, 1002.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c9
  center: [586.0, 1174.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c10
  center: [495.0, 1355.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c11
  center: [3483.0, 690.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c12
  center: [602.0, 2035.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c13
  center: [2687.0, 181.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c14
  center: [1654.0, 1776.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c15
  center: [2098.0, 747.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c16
  center: [1756.0, 980.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c17
  center: [3631.0, 512.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c18
  center: [1140.0, 1249.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c19
  center: [397.0, 392.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c20
  center: [809.0, 1335.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c21
  center: [417.0, 1669.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c22
  center: [3949.0, 1270.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c23
  center: [3363.0, 1102.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c24
  center: [2628.0, 402.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c25
  center: [842.0, 1348.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c26
  center: [272.0, 1122.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c27
  center: [2689.0, 413.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c28
  center: [425.0, 1997.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c29
  center: [3817.0, 1915.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c30
  center: [295.0, 89.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c31
  center: [2081.0, 1886.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c32
  center: [3569.0, 178.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c33
  center: [1677.0, 1870.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c34
  center: [3024.0, 677.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c35
  center: [578.0, 78.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c36
  center: [3404.0, 1955.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c37
  center: [491.0, 320.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c38
  center: [3091.0, 834.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c39
  center: [1859.0, 509.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c40
  center: [1052.0, 1015.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c41
  center: [2378.0, 441.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c42
  center: [3566.0, 1165.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c43
  center: [1560.0, 634.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c44
  center: [1234.0, 438.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c45
  center: [1818.0, 1955.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c46
  center: [2771.0, 1154.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c47
  center: [586.0, 1806.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c48
  center: [78.0, 416.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c49
  center: [3966.0, 593.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c50
  center: [3093.0, 382.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c51
  center: [418.0, 252.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c52
  center: [2932.0, 973.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c53
  center: [962.0, 565.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c54
  center: [1797.0, 745.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c55
  center: [432.0, 1033.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c56
  center: [180.0, 1682.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c57
  center: [2245.0, 2030.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c58
  center: [3836.0, 1672.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c59
  center: [1210.0, 1022.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c60
  center: [1048.0, 386.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c61
  center: [2865.0, 1565.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c62
  center: [665.0, 347.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c63
  center: [1850.0, 867.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c64
  center: [1424.0, 912.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c65
  center: [1799.0, 1631.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c66
  center: [3054.0, 924.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c67
  center: [3279.0, 1959.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c68
  center: [1663.0, 1795.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c69
  center: [2254.0, 1043.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c70
  center: [3899.0, 750.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c71
  center: [1572.0, 407.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c72
  center: [2405.0, 1997.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c73
  center: [1993.0, 442.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c74
  center: [3038.0, 1577.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c75
  center: [3251.0, 1998.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c76
  center: [2387.0, 1621.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c77
  center: [1635.0, 759.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c78
  center: [2059.0, 1789.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c79
  center: [2612.0, 174.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c80
  center: [2252.0, 1631.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c81
  center: [2975.0, 685.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c82
  center: [1113.0, 1614.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c83
  center: [1028.0, 995.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c84
  center: [2365.0, 576.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c85
  center: [1295.0, 1143.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c86
  center: [1730.0, 1347.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c87
  center: [266.0, 1112.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c88
  center: [2623.0, 301.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c89
  center: [3673.0, 752.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c90
  center: [3630.0, 567.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c91
  center: [1797.0, 731.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c92
  center: [271.0, 672.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c93
  center: [1303.0, 299.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c94
  center: [3534.0, 354.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c95
  center: [111.0, 1586.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c96
  center: [1708.0, 1291.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c97
  center: [3797.0, 207.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c98
  center: [3977.0, 512.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c99
  center: [2025.0, 1905.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c100
  center: [309.0, 218.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: return
  center: [3026.0, 317.0]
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
