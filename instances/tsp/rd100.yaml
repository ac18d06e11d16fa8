name: rd100 (TSPLIB EUC_2D, start c1; coordinates shifted by [16.7546, 18.8357])
size: [1014.35558, 1020.80567]
units: null
vehicles:
- id: v1
  start: [160.52958, 881.46567]
  heading: 267.93891905048804
  speed: 1.0
  turn_radius: 1.02080567
waypoints:
- id: c2
  center: [898.53458, 20.01886]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c3
  center: [561.99858, 753.84067]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c4
  center: [519.56758, 894.83667]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c5
  center: [221.63058, 364.06067]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c6
  center: [718.39158, 595.82267]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c7
  center: [163.92158, 183.12167]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c8
  center: [152.13658, 826.74567]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c9
  center: [645.75358, 995.80667]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c10
  center: [691.75358, 750.28267]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c11
  center: [330.45058, 317.96167]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c12
  center: [462.44358, 1000.80567]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c13
  center: [371.54758, 784.05067]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c14
  center: [414.88358, 994.86967]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c15
  center: [289.79558, 872.77967]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c16
  center: [683.04958, 331.10567]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c17
  center: [893.69658, 944.22567]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c18
  center: [150.78058, 968.65167]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c19
  center: [983.57958, 745.63467]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c20
  center: [676.10058, 907.91567]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c21
  center: [417.09458, 893.32467]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c22
  center: [134.79558, 330.87567]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c23
  center: [826.62458, 69.69117]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c24
  center: [33.03668, 132.99667]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c25
  center: [29.37378, 67.07637]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c26
  center: [666.79358, 959.09667]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c27
  center: [807.94358, 777.78667]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c28
  center: [923.94858, 631.44067]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c29
  center: [527.61158, 44.69857]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c30
  center: [48.39118, 450.05667]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c31
  center: [793.51758, 272.61667]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c32
  center: [548.57358, 925.72567]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c33
  center: [671.71958, 786.59467]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c34
  center: [202.81458, 225.36267]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c35
  center: [581.34958, 21.83252]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c36
  center: [427.57058, 456.75667]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c37
  center: [946.94358, 658.65267]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c38
  center: [958.14658, 908.81467]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c39
  center: [358.29258, 58.24977]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c40
  center: [179.37658, 114.03257]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c41
  center: [124.31258, 281.58167]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c42
  center: [99.39438, 149.96467]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c43
  center: [59.76828, 96.73667]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c44
  center: [571.20458, 118.61757]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c45
  center: [625.37258, 246.69867]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c46
  center: [906.34358, 779.79567]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c47
  center: [576.21558, 526.96067]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c48
  center: [30.35728, 527.30267]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c49
  center: [419.32158, 858.01367]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c50
  center: [902.91058, 783.14567]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c51
  center: [101.40078, 647.90367]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c52
  center: [503.53758, 277.89767]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c53
  center: [664.27058, 572.35267]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c54
  center: [984.40458, 843.08167]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c55
  center: [253.37758, 20.35964]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c56
  center: [896.27258, 756.41967]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c57
  center: [526.59458, 439.62267]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c58
  center: [952.88858, 322.72867]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c59
  center: [889.09758, 517.85367]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c60
  center: [159.75058, 859.81967]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c61
  center: [249.85658, 322.76467]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c62
  center: [216.57358, 956.55667]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c63
  center: [318.87758, 866.27567]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c64
  center: [382.28558, 585.06467]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c65
  center: [124.34758, 568.30667]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c66
  center: [819.41158, 363.70367]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c67
  center: [336.24058, 831.93967]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c68
  center: [20.0, 720.37467]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c69
  center: [196.78158, 785.14267]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c70
  center: [994.35558, 987.67867]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c71
  center: [31.38468, 861.21867]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c72
  center: [939.38058, 973.12067]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c73
  center: [913.02658, 807.90267]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c74
  center: [684.70658, 924.94367]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c75
  center: [441.81258, 888.37667]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c76
  center: [882.67258, 388.44567]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c77
  center: [915.32658, 557.94367]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c78
  center: [638.44358, 896.99467]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c79
  center: [690.48458, 631.95267]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c80
  center: [106.05248, 510.75867]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c81
  center: [164.61258, 478.67567]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c82
  center: [445.04758, 924.20567]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c83
  center: [68.50448, 655.17167]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c84
  center: [843.21258, 250.53667]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c85
  center: [443.00358, 965.19267]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c86
  center: [332.82358, 872.22467]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c87
  center: [292.46758, 992.58967]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c88
  center: [852.04758, 266.80967]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c89
  center: [986.94158, 82.35697]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c90
  center: [140.37058, 663.00567]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c91
  center: [243.42258, 581.29167]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c92
  center: [825.67458, 810.22567]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c93
  center: [959.01058, 549.85867]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c94
  center: [722.58558, 474.59267]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c95
  center: [872.98558, 528.59867]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c96
  center: [369.23158, 20.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c97
  center: [325.63658, 861.62767]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c98
  center: [767.73358, 413.76967]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c99
  center: [627.52958, 603.24367]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c100
  center: [500.39158, 135.16067]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: return
  center: [160.52958, 881.46567]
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
