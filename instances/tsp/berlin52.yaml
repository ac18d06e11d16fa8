name: berlin52 (TSPLIB EUC_2D, start c1; coordinates shifted by [10, 30])
size: [1785.0, 1240.0]
units: null
vehicles:
- id: v1
  start: [575.0, 605.0]
  heading: 167.47119229084848
  speed: 1.0
  turn_radius: 1.785
waypoints:
- id: c2
  center: [35.0, 215.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c3
  center: [355.0, 780.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c4
  center: [955.0, 715.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c5
  center: [855.0, 685.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c6
  center: [890.0, 690.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c7
  center: [35.0, 260.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c8
  center: [535.0, 1030.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c9
  center: [590.0, 1205.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c10
  center: [660.0, 1160.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c11
  center: [1615.0, 650.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c12
  center: [1230.0, 610.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c13
  center: [1475.0, 230.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c14
  center: [1540.0, 35.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c15
  center: [855.0, 710.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c16
  center: [735.0, 400.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c17
  center: [155.0, 695.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c18
  center: [425.0, 665.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c19
  center: [520.0, 905.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c20
  center: [570.0, 395.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c21
  center: [310.0, 495.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c22
  center: [530.0, 615.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c23
  center: [490.0, 445.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c24
  center: [845.0, 655.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c25
  center: [985.0, 610.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c26
  center: [1225.0, 275.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c27
  center: [1330.0, 345.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c28
  center: [1260.0, 430.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c29
  center: [670.0, 210.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c30
  center: [420.0, 280.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c31
  center: [430.0, 585.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c32
  center: [585.0, 695.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c33
  center: [1160.0, 1190.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c34
  center: [710.0, 610.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c35
  center: [695.0, 625.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c36
  center: [695.0, 640.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c37
  center: [780.0, 640.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c38
  center: [805.0, 675.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c39
  center: [730.0, 665.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c40
  center: [770.0, 680.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c41
  center: [485.0, 990.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c42
  center: [105.0, 290.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c43
  center: [885.0, 950.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c44
  center: [710.0, 530.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c45
  center: [565.0, 845.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c46
  center: [840.0, 515.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c47
  center: [1180.0, 95.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c48
  center: [840.0, 640.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c49
  center: [615.0, 655.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c50
  center: [605.0, 390.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c51
  center: [1350.0, 755.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: c52
  center: [1750.0, 275.0]
  radius: 0.0
  window: [0.0, null]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: return
  center: [575.0, 605.0]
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
cost:
  base: 1.0
  gaussians: []
keepouts: []
objective: {makespan_weight: 0.0}
