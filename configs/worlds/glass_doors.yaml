# Held-out world (issue 17, item 5): a 2.2 m x 16 m hallway of rough brick
# (the sonar sees it at wide angles, the laser too) with three 2 m glass
# doors in the left wall and one in the right wall. At the doors both
# sensors fail in their own way: the sonar reflects specularly, the laser
# passes through except near normal incidence. Which sensor's own map is the
# worse one is not known beforehand. Behind each door, 3 m away, a brick
# wall (outside the truth map's labelled area).
world: 1
name: glass_doors
description: "Held-out: 2.2 m x 16 m brick hallway with four 2 m glass doors. Sonar and laser each fail at the glass."
materials:
  brick:
    sonar: {surface: rough, critical_angle_deg: 80}
    laser: {type: opaque}
  glass:
    sonar: {surface: smooth, critical_angle_deg: 3}
    laser: {type: glass, return_cone_deg: 10, pass_probability: 0.9}
walls:
  - {from: [0, 1.1], to: [3.0, 1.1], material: brick}
  - {from: [3.0, 1.1], to: [5.0, 1.1], material: glass}
  - {from: [5.0, 1.1], to: [7.0, 1.1], material: brick}
  - {from: [7.0, 1.1], to: [9.0, 1.1], material: glass}
  - {from: [9.0, 1.1], to: [11.0, 1.1], material: brick}
  - {from: [11.0, 1.1], to: [13.0, 1.1], material: glass}
  - {from: [13.0, 1.1], to: [16.0, 1.1], material: brick}
  - {from: [0, -1.1], to: [8.0, -1.1], material: brick}
  - {from: [8.0, -1.1], to: [10.0, -1.1], material: glass}
  - {from: [10.0, -1.1], to: [16.0, -1.1], material: brick}
  - {from: [0, -1.1], to: [0, 1.1], material: brick}
  - {from: [16.0, -1.1], to: [16.0, 1.1], material: brick}
  # rooms behind the doors: their far walls
  - {from: [0, 4.1], to: [16.0, 4.1], material: brick}
  - {from: [0, -4.1], to: [16.0, -4.1], material: brick}
free:
  - [[0, -1.1], [16.0, -1.1], [16.0, 1.1], [0, 1.1]]
trajectory:
  start: [5.0, 0.0]
  heading_deg: 0
  distance_m: 6.0
  speed_mps: 0.3
  speed_variation: 0.1
  lateral_wobble_m: 0.05
  heading_wobble_deg: 2.0
