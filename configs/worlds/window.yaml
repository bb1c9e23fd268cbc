# Paper Table 2 'window' hallway: 2.0 m x 27 m, smooth sheetrock walls with
# large windows. The left wall (y = +1) is a row of 3 m glass panes between
# 1 m sheetrock piers (1.5 m at the ends); the right wall is solid. Outside the
# windows, 10 m away, is a brick facade (outside the truth map's labelled area).
world: 1
name: window
description: "Paper Table 2 'window' hallway: 2.0 m x 27 m, smooth walls with large windows. Sonar poor, laser poor."
materials:
  # Painted sheetrock (paper Table 2 "smooth"): a specular acoustic mirror
  # (small critical angle, docs/simulator.md), opaque to the laser.
  sheetrock:
    sonar: {surface: smooth, critical_angle_deg: 3}
    laser: {type: opaque}
  # Float glass: acoustically a smooth hard mirror like sheetrock; the laser
  # passes through it except near normal incidence (docs/simulator.md).
  glass:
    sonar: {surface: smooth, critical_angle_deg: 3}
    laser: {type: glass, return_cone_deg: 10, pass_probability: 0.9}
  # Brick: rough, returns sonar at wide angles; opaque to the laser.
  brick:
    sonar: {surface: rough, critical_angle_deg: 80}
    laser: {type: opaque}
walls:
  - {from: [0, -1.0], to: [27.0, -1.0], material: sheetrock}   # right wall, solid
  - {from: [0, 1.0], to: [1.5, 1.0], material: sheetrock}
  - {from: [1.5, 1.0], to: [4.5, 1.0], material: glass}
  - {from: [4.5, 1.0], to: [5.5, 1.0], material: sheetrock}
  - {from: [5.5, 1.0], to: [8.5, 1.0], material: glass}
  - {from: [8.5, 1.0], to: [9.5, 1.0], material: sheetrock}
  - {from: [9.5, 1.0], to: [12.5, 1.0], material: glass}
  - {from: [12.5, 1.0], to: [13.5, 1.0], material: sheetrock}
  - {from: [13.5, 1.0], to: [16.5, 1.0], material: glass}
  - {from: [16.5, 1.0], to: [17.5, 1.0], material: sheetrock}
  - {from: [17.5, 1.0], to: [20.5, 1.0], material: glass}
  - {from: [20.5, 1.0], to: [21.5, 1.0], material: sheetrock}
  - {from: [21.5, 1.0], to: [24.5, 1.0], material: glass}
  - {from: [24.5, 1.0], to: [27, 1.0], material: sheetrock}
  - {from: [0, -1.0], to: [0, 1.0], material: sheetrock}
  - {from: [27, -1.0], to: [27, 1.0], material: sheetrock}
  # outside: the facade of the building across the courtyard, 10 m beyond the windows
  - {from: [-40, 11], to: [70, 11], material: brick}
free:
  - [[0, -1.0], [27, -1.0], [27, 1.0], [0, 1.0]]
trajectory:
  start: [10.5, 0.0]
  heading_deg: 0
  distance_m: 6.0
  speed_mps: 0.3
  speed_variation: 0.1
  lateral_wobble_m: 0.05
  heading_wobble_deg: 2.0
