# Nomad 200 (Nomadic Technologies), the robot of the paper (§4.1): one ring of
# 16 Polaroid transducers (Sensus 200) at 22.5° steps and a SICK laser mounted
# just above them. The ring radius is approximate (a ~0.5 m diameter body);
# the Sensus 200 ranges 0.15–6.5 m (255 in). Angles in degrees.
version: 1
name: nomad200
devices:
  - name: sonar
    kind: sonar
    max_range: 6.5
    min_range: 0.15
    ring:
      count: 16
      radius: 0.25
      first: 0
      step: 22.5
  - name: laser
    kind: laser
    max_range: 8.0        # SICK LMS 200, 8 m (mm) mode
    fan:
      fov: 180
      resolution: 0.5     # 361 beams
