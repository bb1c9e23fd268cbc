# Held-out world (issue 17, item 5): a 3 m x 20 m hallway of painted
# sheetrock with two doorways (1 m, no door): one in the left wall at
# x = 7.5..8.5, one in the right wall at x = 1..2. Two people (0.2 m-radius
# discs: a torso at sensor height) are the moving obstacles, the paper's
# fourth cause of conflict. Clothing is acoustically rough (the sonar hears
# a person from any side) and opaque to the laser, which sees a person
# crisply as a moving wall. The truth map is the empty hallway.
#
# * "waiting": comes in through the left doorway, stands 7 s in front of
#   it, 0.8 m left of the centre line (as one waits for a lift), while the
#   robot approaches and passes, and leaves through the doorway again once
#   the robot is past (t = 9 s, robot at x ~ 8.7): the laser, looking
#   forward, never sees the spot empty again; the ring's rear transducers
#   do, for the 11 s that remain.
# * "walker": walks down the hallway towards the robot at 1.0 m/s, 0.8 m
#   right of the centre line, passes it and leaves through the right doorway.
#
# Not one of the paper's hallways: the attribution rule's defaults were not
# chosen on it.
world: 1
name: walker
description: "Held-out: 3 m x 20 m sheetrock hallway; one person stands by the robot's path and leaves once it has passed, one walks past it."
materials:
  sheetrock:
    sonar: {surface: smooth, critical_angle_deg: 3}
    laser: {type: opaque}
  clothing:
    sonar: {surface: rough, critical_angle_deg: 80}
    laser: {type: opaque}
walls:
  - {from: [0, -1.5], to: [1.0, -1.5], material: sheetrock}   # right wall, doorway at 1..2
  - {from: [2.0, -1.5], to: [20, -1.5], material: sheetrock}
  - {from: [0, 1.5], to: [7.5, 1.5], material: sheetrock}     # left wall, doorway at 7.5..8.5
  - {from: [8.5, 1.5], to: [20, 1.5], material: sheetrock}
  - {from: [0, -1.5], to: [0, 1.5], material: sheetrock}
  - {from: [20, -1.5], to: [20, 1.5], material: sheetrock}
free:
  - [[0, -1.5], [20, -1.5], [20, 1.5], [0, 1.5]]
trajectory:
  start: [6.0, 0.0]
  heading_deg: 0
  distance_m: 6.0
  speed_mps: 0.3
  speed_variation: 0.1
  lateral_wobble_m: 0.05
  heading_wobble_deg: 2.0
obstacles:
  # At (8, 0.8) from t = 2 s until 9 s; the robot (x ~ 6 + 0.3 t) passes
  # it at t ~ 6.7 s with 0.8 - 0.2 - 0.24 - 0.05 = 0.31 m to spare.
  - name: waiting
    material: clothing
    radius_m: 0.2
    path: [[8.0, 2.8], [8.0, 0.8, 7.0], [8.0, 2.8]]
    speed_mps: 1.0
  # Meets the robot at t ~ 9.2 s near x = 8.8 (person at 19 - (t - 1)).
  - name: walker
    material: clothing
    radius_m: 0.2
    path: [[19.0, -0.8], [1.5, -0.8], [1.5, -2.8]]
    speed_mps: 1.0
    start_time_s: 1.0
