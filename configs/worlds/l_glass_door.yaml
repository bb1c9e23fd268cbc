# Held-out world (issue 17, item 5): an L-shaped hall of painted sheetrock
# (2 m wide; leg 1 along x, leg 2 turning left at its end) with a 1 m glass
# door in the outer wall at the corner, on leg 1's centre line. The robot
# drives up leg 1 towards the door, turns the corner on a 0.6 m arc and
# drives up leg 2. The door faces the sonar's forward transducer at normal
# incidence for the whole approach (an echo every ring cycle); the laser
# returns from it only within 10 deg of its normal and otherwise passes
# through (close in and while turning) to the brick wall of the room behind
# (outside the truth map's labelled area). Not one of the paper's hallways:
# the attribution rule's defaults were not chosen on it.
world: 1
name: l_glass_door
description: "Held-out: L-shaped 2 m sheetrock hall, a 1 m glass door in the outer corner wall facing leg 1; the run turns the corner."
materials:
  sheetrock:
    sonar: {surface: smooth, critical_angle_deg: 3}
    laser: {type: opaque}
  glass:
    sonar: {surface: smooth, critical_angle_deg: 3}
    laser: {type: glass, return_cone_deg: 10, pass_probability: 0.9}
  brick:
    sonar: {surface: rough, critical_angle_deg: 80}
    laser: {type: opaque}
walls:
  - {from: [0, -1], to: [10, -1], material: sheetrock}        # leg 1, outer (right) wall
  - {from: [10, -1], to: [10, -0.5], material: sheetrock}     # corner, outer wall
  - {from: [10, -0.5], to: [10, 0.5], material: glass}        # the glass door
  - {from: [10, 0.5], to: [10, 10], material: sheetrock}      # leg 2, outer (right) wall
  - {from: [0, 1], to: [8, 1], material: sheetrock}           # leg 1, inner (left) wall
  - {from: [8, 1], to: [8, 10], material: sheetrock}          # leg 2, inner (left) wall
  - {from: [0, -1], to: [0, 1], material: sheetrock}          # leg 1, end
  - {from: [8, 10], to: [10, 10], material: sheetrock}        # leg 2, end
  # the room behind the door (outside the labelled area)
  - {polyline: [[10, -3], [13, -3], [13, 3], [10, 3]], material: brick}
free:
  - [[0, -1], [10, -1], [10, 10], [8, 10], [8, 1], [0, 1]]
trajectory:
  start: [4.0, 0.0]
  waypoints: [[9.0, 0.0], [9.0, 4.0]]
  turn_radius_m: 0.6
  speed_mps: 0.3
  speed_variation: 0.1
  lateral_wobble_m: 0.05
  heading_wobble_deg: 2.0
