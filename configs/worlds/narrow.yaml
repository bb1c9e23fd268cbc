# Paper Table 2 'narrow' hallway: 1.8 m x 11.2 m, smooth (painted sheetrock) walls. Sonar poor, laser good.
# Hallway along +x from x = 0 to x = 11.2, walls at y = ±0.9; the robot drives
# 6 m down the centre line (schema: docs/simulator.md).
world: 1
name: narrow
description: "Paper Table 2 'narrow' hallway: 1.8 m x 11.2 m, smooth (painted sheetrock) walls. Sonar poor, laser good."
materials:
  # Painted sheetrock (paper Table 2 "smooth"): a specular acoustic mirror
  # (small critical angle, docs/simulator.md), opaque to the laser.
  sheetrock:
    sonar: {surface: smooth, critical_angle_deg: 3}
    laser: {type: opaque}
walls:
  - {from: [0, -0.9], to: [11.2, -0.9], material: sheetrock}   # right wall
  - {from: [0, 0.9], to: [11.2, 0.9], material: sheetrock}     # left wall
  - {from: [0, -0.9], to: [0, 0.9], material: sheetrock}     # end wall behind the start
  - {from: [11.2, -0.9], to: [11.2, 0.9], material: sheetrock}  # end wall ahead
free:
  - [[0, -0.9], [11.2, -0.9], [11.2, 0.9], [0, 0.9]]
trajectory:
  start: [2.6, 0.0]
  heading_deg: 0
  distance_m: 6.0
  speed_mps: 0.3
  speed_variation: 0.1
  lateral_wobble_m: 0.05
  heading_wobble_deg: 2.0
