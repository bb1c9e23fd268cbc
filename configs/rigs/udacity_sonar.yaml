# The udacity sonar set (../shared/data/udacity-sonar): its geometry is not
# documented; the course code assumes these 8 bearings (r1..r8) at the robot
# origin and a 20° beam (sonar_cone beta: 10). 5110 mm is "no echo", so
# max_range 5.11 m; the course ignores readings below 170 mm.
version: 1
name: udacity_sonar
devices:
  - name: sonar
    kind: sonar
    max_range: 5.11
    min_range: 0.17
    beams:
      - [0, 0, -90]
      - [0, 0, -37.5]
      - [0, 0, -22.5]
      - [0, 0, -7.5]
      - [0, 0, 7.5]
      - [0, 0, 22.5]
      - [0, 0, 37.5]
      - [0, 0, 90]
