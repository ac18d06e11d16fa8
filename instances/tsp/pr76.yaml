name: pr76 (TSPLIB EUC_2D, start c1; coordinates shifted by [192, -408])
size: [20384.0, 12184.0]
units: null
vehicles:
- id: v1
  start: [3792.0, 1892.0]
  heading: 116.56505117707799
  speed: 1.0
  turn_radius: 20.384
waypoints:
- id: c2
  center: [3292.0, 2892.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c3
  center: [4892.0, 5342.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c4
  center: [5592.0, 5342.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c5
  center: [5800.0, 6695.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c6
  center: [4685.0, 6694.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c7
  center: [3792.0, 6542.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c8
  center: [3292.0, 6842.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c9
  center: [4892.0, 8042.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c10
  center: [5592.0, 8042.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c11
  center: [5802.0, 9645.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c12
  center: [4684.0, 9644.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c13
  center: [3792.0, 10392.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c14
  center: [3292.0, 10542.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c15
  center: [4892.0, 11242.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c16
  center: [5592.0, 11242.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c17
  center: [6842.0, 10392.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c18
  center: [7492.0, 10542.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c19
  center: [7492.0, 6842.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c20
  center: [6842.0, 6542.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c21
  center: [7492.0, 2892.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c22
  center: [6842.0, 1892.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c23
  center: [5592.0, 1192.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c24
  center: [8542.0, 1892.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c25
  center: [8042.0, 2892.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c26
  center: [9642.0, 5342.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c27
  center: [10342.0, 5342.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c28
  center: [10550.0, 6695.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c29
  center: [9435.0, 6694.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c30
  center: [8542.0, 6542.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c31
  center: [8042.0, 6842.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c32
  center: [9642.0, 8042.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c33
  center: [10342.0, 8042.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c34
  center: [10552.0, 9645.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c35
  center: [9434.0, 9644.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c36
  center: [8542.0, 10392.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c37
  center: [8042.0, 10542.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c38
  center: [9642.0, 11242.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c39
  center: [10342.0, 11242.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c40
  center: [11592.0, 10392.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c41
  center: [12242.0, 10542.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c42
  center: [12242.0, 6842.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c43
  center: [11592.0, 6542.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c44
  center: [12242.0, 2892.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c45
  center: [11592.0, 1892.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c46
  center: [10342.0, 1192.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c47
  center: [13292.0, 1892.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c48
  center: [12792.0, 2892.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c49
  center: [14392.0, 5342.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c50
  center: [15092.0, 5342.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c51
  center: [15300.0, 6695.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c52
  center: [14185.0, 6694.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c53
  center: [13292.0, 6542.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c54
  center: [12792.0, 6842.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c55
  center: [14392.0, 8042.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c56
  center: [15092.0, 8042.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c57
  center: [15302.0, 9645.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c58
  center: [14184.0, 9644.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c59
  center: [13292.0, 10392.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c60
  center: [12792.0, 10542.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c61
  center: [14392.0, 11242.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c62
  center: [15092.0, 11242.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c63
  center: [16342.0, 10392.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c64
  center: [16992.0, 10542.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c65
  center: [16992.0, 6842.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c66
  center: [16342.0, 6542.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c67
  center: [16992.0, 2892.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c68
  center: [16342.0, 1892.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c69
  center: [15092.0, 1192.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c70
  center: [19992.0, 392.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c71
  center: [19992.0, 9592.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c72
  center: [19992.0, 11492.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c73
  center: [19992.0, 11792.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c74
  center: [392.0, 11792.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c75
  center: [392.0, 692.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c76
  center: [392.0, 392.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: return
  center: [3792.0, 1892.0]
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
cost:
  base: 1.0
  gaussians: []
keepouts: []
objective: {makespan_weight: 0.0}
