# Three aircraft, nine waypoints: seven lie in a row ahead of uav1, one beside uav2, none near
# uav3; w9's window closes before anyone can reach it. With the default cost-only objective
# uav1 flies the row alone (issue 17), and w9 stays unassigned.
name: unbalanced
size: [200, 100]
units: {distance: mi, time: h}
vehicles:
  - {id: uav1, start: [10, 50], heading: 0, speed: 100, turn_radius: 1.5}
  - {id: uav2, start: [100, 90], heading: 0, speed: 100, turn_radius: 1.5}
  - {id: uav3, start: [190, 10], heading: 180, speed: 100, turn_radius: 1.5}
waypoints:
  - {id: w1, center: [30, 50], radius: 2}
  - {id: w2, center: [50, 50], radius: 2}
  - {id: w3, center: [70, 50], radius: 2}
  - {id: w4, center: [90, 50], radius: 2}
  - {id: w5, center: [110, 50], radius: 2, window: [0, 2]}
  - {id: w6, center: [130, 50], radius: 2}
  - {id: w7, center: [150, 50], radius: 2}
  - {id: w8, center: [125, 90], radius: 2}
  - {id: w9, center: [190, 90], radius: 1, window: [0, 0.01]}
cost: {base: 1}
