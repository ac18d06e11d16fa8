name: maze-w4-s1 (gaps at y = 28.5, 71.1, 39.5, 71.6)
size: [100.0, 100.0]
units: null
vehicles:
- id: v1
  start: [8.0, 71.43]
  heading: 0.0
  speed: 1.0
  turn_radius: 1.0
waypoints:
- id: w1
  center: [92.0, 15.38]
  radius: 2.0
  window: [0.0, 1500.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
- id: w2
  center: [92.0, 81.84]
  radius: 2.0
  window: [0.0, 1500.0]
  heading: [0.0, 360.0]
  forbidden_vehicles: []
relative: []
cost:
  base: 1.0
  gaussians:
  - center: [20.0, 0.0]
    height: 50.0
    sigma: [1.5, 2.5]
    correlation: 0.0
  - center: [20.0, 3.75]
    height: 50.0
    sigma: [1.5, 2.5]
    correlation: 0.0
  - center: [20.0, 7.5]
    height: 50.0
    sigma: [1.5, 2.5]
    correlation: 0.0
  - center: [20.0, 11.25]
    height: 50.0
    sigma: [1.5, 2.5]
    correlation: 0.0
  - center: [20.0, 15.0]
    height: 50.0
    sigma: [1.5, 2.5]
    correlation: 0.0
  - center: [20.0, 18.75]
    height: 50.0
    sigma: [1.5, 2.5]
    correlation: 0.0
  - center: [20.0, 37.5]
    height: 50.0
    sigma: [1.5, 2.5]
    correlation: 0.0
  - center: [20.0, 41.25]
    height: 50.0
    sigma: [1.5, 2.5]
    correlation: 0.0
  - center: [20.0, 45.0]
    height: 50.0
    sigma: [1.5, 2.5]
    correlation: 0.0
  - center: [20.0, 48.75]
    height: 50.0
    sigma: [1.5, 2.5]
    correlation: 0.0
  - center: [20.0, 52.5]
    height: 50.0
    sigma: [1.5, 2.5]
    correlation: 0.0
  - center: [20.0, 56.25]
    height: 50.0
    sigma: [1.5, 2.5]
    correlation: 0.0
  - center: [20.0, 60.0]
    height: 50.0
    sigma: [1.5, 2.5]
    correlation: 0.0
  - center: [20.0, 63.75]
    height: 50.0
    sigma: [1.5, 2.5]
    correlation: 0.0
  - center: [20.0, 67.5]
    height: 50.0
    sigma: [1.5, 2.5]
    correlation: 0.0
  - center: [20.0, 71.25]
    height: 50.0
    sigma: [1.5, 2.5]
    correlation: 0.0
  - center: [20.0, 75.0]
    height: 50.0
    sigma: [1.5, 2.5]
    correlation: 0.0
  - center: [20.0, 78.75]
    height: 50.0
    sigma: [1.5, 2.5]
    correlation: 0.0
  - center: [20.0, 82.5]
    height: 50.0
    sigma: [1.5, 2.5]
    correlation: 0.0
  - center: [20.0, 86.25]
    height: 50.0
    sigma: [1.5, 2.5]
    correlation: 0.0
  - center: [20.0, 90.0]
    height: 50.0
    sigma: [1.5, 2.5]
    correlation: 0.0
  - center: [20.0, 93.75]
    height: 50.0
    sigma: [1.5, 2.5]
    correlation: 0.0
  - center: [20.0, 97.5]
    height: 50.0
    sigma: [1.5, 2.5]
    correlation: 0.0
  - center: [20.0, 101.25]
    height: 50.0
    sigma: [1.5, 2.5]
    correlation: 0.0
  - center: [40.0, 0.0]
    height: 50.0
    sigma: [1.5, 2.5]
    correlation: 0.0
  - center: [40.0, 3.75]
    height: 50.0
    sigma: [1.5, 2.5]
    correlation: 0.0
  - center: [40.0, 7.5]
    height: 50.0
    sigma: [1.5, 2.5]
    correlation: 0.0
  - center: [40.0, 11.25]
    height: 50.0
    sigma: [1.5, 2.5]
    correlation: 0.0
  - center: [40.0, 15.0]
    height: 50.0
    sigma: [1.5, 2.5]
    correlation: 0.0
  - center: [40.0, 18.75]
    height: 50.0
    sigma: [1.5, 2.5]
    correlation: 0.0
  - center: [40.0, 22.5]
    height: 50.0
    sigma: [1.5, 2.5]
    correlation: 0.0
  - center: [40.0, 26.25]
    height: 50.0
    sigma: [1.5, 2.5]
    correlation: 0.0
  - center: [40.0, 30.0]
    height: 50.0
    sigma: [1.5, 2.5]
    correlation: 0.0
  - center: [40.0, 33.75]
    height: 50.0
    sigma: [1.5, 2.5]
    correlation: 0.0
  - center: [40.0, 37.5]
    height: 50.0
    sigma: [1.5, 2.5]
    correlation: 0.0
  - center: [40.0, 41.25]
    height: 50.0
    sigma: [1.5, 2.5]
    correlation: 0.0
  - center: [40.0, 45.0]
    height: 50.0
    sigma: [1.5, 2.5]
    correlation: 0.0
  - center: [40.0, 48.75]
    height: 50.0
    sigma: [1.5, 2.5]
    correlation: 0.0
  - center: [40.0, 52.5]
    height: 50.0
    sigma: [1.5, 2.5]
    correlation: 0.0
  - center: [40.0, 56.25]
    height: 50.0
    sigma: [1.5, 2.5]
    correlation: 0.0
  - center: [40.0, 60.0]
    height: 50.0
    sigma: [1.5, 2.5]
    correlation: 0.0
  - center: [40.0, 82.5]
    height: 50.0
    sigma: [1.5, 2.5]
    correlation: 0.0
  - center: [40.0, 86.25]
    height: 50.0
    sigma: [1.5, 2.5]
    correlation: 0.0
  - center: [40.0, 90.0]
    height: 50.0
    sigma: [1.5, 2.5]
    correlation: 0.0
  - center: [40.0, 93.75]
    height: 50.0
    sigma: [1.5, 2.5]
    correlation: 0.0
  - center: [40.0, 97.5]
    height: 50.0
    sigma: [1.5, 2.5]
    correlation: 0.0
  - center: [40.0, 101.25]
    height: 50.0
    sigma: [1.5, 2.5]
    correlation: 0.0
  - center: [60.0, 0.0]
    height: 50.0
    sigma: [1.5, 2.5]
    correlation: 0.0
  - center: [60.0, 3.75]
    height: 50.0
    sigma: [1.5, 2.5]
    correlation: 0.0
  - center: [60.0, 7.5]
    height: 50.0
    sigma: [1.5, 2.5]
    correlation: 0.0
  - center: [60.0, 11.25]
    height: 50.0
    sigma: [1.5, 2.5]
    correlation: 0.0
  - center: [60.0, 15.0]
    height: 50.0
    sigma: [1.5, 2.5]
    correlation: 0.0
  - center: [60.0, 18.75]
    height: 50.0
    sigma: [1.5, 2.5]
    correlation: 0.0
  - center: [60.0, 22.5]
    height: 50.0
    sigma: [1.5, 2.5]
    correlation: 0.0
  - center: [60.0, 26.25]
    height: 50.0
    sigma: [1.5, 2.5]
    correlation: 0.0
  - center: [60.0, 30.0]
    height: 50.0
    sigma: [1.5, 2.5]
    correlation: 0.0
  - center: [60.0, 48.75]
    height: 50.0
    sigma: [1.5, 2.5]
    correlation: 0.0
  - center: [60.0, 52.5]
    height: 50.0
    sigma: [1.5, 2.5]
    correlation: 0.0
  - center: [60.0, 56.25]
    height: 50.0
    sigma: [1.5, 2.5]
    correlation: 0.0
  - center: [60.0, 60.0]
    height: 50.0
    sigma: [1.5, 2.5]
    correlation: 0.0
  - center: [60.0, 63.75]
    height: 50.0
    sigma: [1.5, 2.5]
    correlation: 0.0
  - center: [60.0, 67.5]
    height: 50.0
    sigma: [1.5, 2.5]
    correlation: 0.0
  - center: [60.0, 71.25]
    height: 50.0
    sigma: [1.5, 2.5]
    correlation: 0.0
  - center: [60.0, 75.0]
    height: 50.0
    sigma: [1.5, 2.5]
    correlation: 0.0
  - center: [60.0, 78.75]
    height: 50.0
    sigma: [1.5, 2.5]
    correlation: 0.0
  - center: [60.0, 82.5]
    height: 50.0
    sigma: [1.5, 2.5]
    correlation: 0.0
  - center: [60.0, 86.25]
    height: 50.0
    sigma: [1.5, 2.5]
    correlation: 0.0
  - center: [60.0, 90.0]
    height: 50.0
    sigma: [1.5, 2.5]
    correlation: 0.0
  - center: [60.0, 93.75]
    height: 50.0
    sigma: [1.5, 2.5]
    correlation: 0.0
  - center: [60.0, 97.5]
    height: 50.0
    sigma: [1.5, 2.5]
    correlation: 0.0
  - center: [60.0, 101.25]
    height: 50.0
    sigma: [1.5, 2.5]
    correlation: 0.0
  - center: [80.0, 0.0]
    height: 50.0
    sigma: [1.5, 2.5]
    correlation: 0.0
  - center: [80.0, 3.75]
    height: 50.0
    sigma: [1.5, 2.5]
    correlation: 0.0
  - center: [80.0, 7.5]
    height: 50.0
    sigma: [1.5, 2.5]
    correlation: 0.0
  - center: [80.0, 11.25]
    height: 50.0
    sigma: [1.5, 2.5]
    correlation: 0.0
  - center: [80.0, 15.0]
    height: 50.0
    sigma: [1.5, 2.5]
    correlation: 0.0
  - center: [80.0, 18.75]
    height: 50.0
    sigma: [1.5, 2.5]
    correlation: 0.0
  - center: [80.0, 22.5]
    height: 50.0
    sigma: [1.5, 2.5]
    correlation: 0.0
  - center: [80.0, 26.25]
    height: 50.0
    sigma: [1.5, 2.5]
    correlation: 0.0
  - center: [80.0, 30.0]
    height: 50.0
    sigma: [1.5, 2.5]
    correlation: 0.0
  - center: [80.0, 33.75]
    height: 50.0
    sigma: [1.5, 2.5]
    correlation: 0.0
  - center: [80.0, 37.5]
    height: 50.0
    sigma: [1.5, 2.5]
    correlation: 0.0
  - center: [80.0, 41.25]
    height: 50.0
    sigma: [1.5, 2.5]
    correlation: 0.0
  - center: [80.0, 45.0]
    height: 50.0
    sigma: [1.5, 2.5]
    correlation: 0.0
  - center: [80.0, 48.75]
    height: 50.0
    sigma: [1.5, 2.5]
    correlation: 0.0
  - center: [80.0, 52.5]
    height: 50.0
    sigma: [1.5, 2.5]
    correlation: 0.0
  - center: [80.0, 56.25]
    height: 50.0
    sigma: [1.5, 2.5]
    correlation: 0.0
  - center: [80.0, 60.0]
    height: 50.0
    sigma: [1.5, 2.5]
    correlation: 0.0
  - center: [80.0, 82.5]
    height: 50.0
    sigma: [1.5, 2.5]
    correlation: 0.0
  - center: [80.0, 86.25]
    height: 50.0
    sigma: [1.5, 2.5]
    correlation: 0.0
  - center: [80.0, 90.0]
    height: 50.0
    sigma: [1.5, 2.5]
    correlation: 0.0
  - center: [80.0, 93.75]
    height: 50.0
    sigma: [1.5, 2.5]
    correlation: 0.0
  - center: [80.0, 97.5]
    height: 50.0
    sigma: [1.5, 2.5]
    correlation: 0.0
  - center: [80.0, 101.25]
    height: 50.0
    sigma: [1.5, 2.5]
    correlation: 0.0
keepouts: []
objective: {makespan_weight: 0.0}
