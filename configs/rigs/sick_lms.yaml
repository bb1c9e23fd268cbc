# A SICK LMS 200 at the robot origin: 180° field of view, 0.5° steps (361
# beams, from -90° to +90°). For 1° steps (181 beams) set resolution: 1.
# 8 m is the mm-mode range; in cm mode the LMS reports up to 81.91 m.
version: 1
name: sick_lms
devices:
  - name: laser
    kind: laser
    max_range: 8.0
    fan:
      fov: 180
      resolution: 0.5
      start: -90
