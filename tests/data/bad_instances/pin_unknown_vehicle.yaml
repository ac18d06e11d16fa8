name: bad-case
size: [100, 100]
vehicles:
- id: uav1
  start: [10, 10]
  heading: 45
  speed: 10
  turn_radius: 1.5
- id: uav2
  start: [90, 10]
  heading: 90
  speed: 12
  turn_radius: 2
waypoints:
- id: w1
  center: [50, 60]
  radius: 2
  window: [0, 40]
  heading: [0, 90]
- id: w2
  center: [20, 80]
  radius: 1
  vehicle: uav3
relative:
- {from: w1, to: w2, min: 0.5, max: 10}
cost:
  base: 1
  gaussians:
  - center: [50, 50]
    height: 5
    sigma: [10, 5]
    correlation: 0.3
keepouts:
- - [70, 70]
  - [90, 70]
  - [80, 90]
objective: {makespan_weight: 0.5}
