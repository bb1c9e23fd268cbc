# Held-out world (issue 17, item 5): a 2.2 m x 14 m hallway whose right wall
# is painted sheetrock (a specular acoustic mirror: the sonar misses it at
# glancing angles) and whose left wall is rough brick (the sonar sees it at
# wide angles). The laser sees both. Not one of the paper's hallways: the
# attribution rule's defaults were not chosen on it.
world: 1
name: mixed
description: "Held-out: 2.2 m x 14 m, right wall smooth sheetrock, left wall rough brick. Sonar poor on one side only."
materials:
  sheetrock:
    sonar: {surface: smooth, critical_angle_deg: 3}
    laser: {type: opaque}
  brick:
    sonar: {surface: rough, critical_angle_deg: 80}
    laser: {type: opaque}
walls:
  - {from: [0, -1.1], to: [14.0, -1.1], material: sheetrock}   # right wall
  - {from: [0, 1.1], to: [14.0, 1.1], material: brick}         # left wall
  - {from: [0, -1.1], to: [0, 1.1], material: sheetrock}
  - {from: [14.0, -1.1], to: [14.0, 1.1], material: sheetrock}
free:
  - [[0, -1.1], [14.0, -1.1], [14.0, 1.1], [0, 1.1]]
trajectory:
  start: [4.0, 0.0]
  heading_deg: 0
  distance_m: 6.0
  speed_mps: 0.3
  speed_variation: 0.1
  lateral_wobble_m: 0.05
  heading_wobble_deg: 2.0
