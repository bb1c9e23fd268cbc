# Paper Table 2 'wide' hallway: 2.5 m x 14.2 m, smooth (painted sheetrock) walls. Sonar poor, laser good.
# Hallway along +x from x = 0 to x = 14.2, walls at y = ±1.25; the robot drives
# 6 m down the centre line (schema: docs/simulator.md).
world: 1
name: wide
description: "Paper Table 2 'wide' hallway: 2.5 m x 14.2 m, smooth (painted sheetrock) walls. Sonar poor, laser good."
materials:
  # Painted sheetrock (paper Table 2 "smooth"): a specular acoustic mirror
  # (small critical angle, docs/simulator.md), opaque to the laser.
  sheetrock:
    sonar: {surface: smooth, critical_angle_deg: 3}
    laser: {type: opaque}
walls:
  - {from: [0, -1.25], to: [14.2, -1.25], material: sheetrock}   # right wall
  - {from: [0, 1.25], to: [14.2, 1.25], material: sheetrock}     # left wall
  - {from: [0, -1.25], to: [0, 1.25], material: sheetrock}     # end wall behind the start
  - {from: [14.2, -1.25], to: [14.2, 1.25], material: sheetrock}  # end wall ahead
free:
  - [[0, -1.25], [14.2, -1.25], [14.2, 1.25], [0, 1.25]]
trajectory:
  start: [4.1, 0.0]
  heading_deg: 0
  distance_m: 6.0
  speed_mps: 0.3
  speed_variation: 0.1
  lateral_wobble_m: 0.05
  heading_wobble_deg: 2.0
