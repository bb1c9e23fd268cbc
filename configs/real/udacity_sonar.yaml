# Smoke path on the udacity sonar set (8 sonars, about 25 m of path, see
# ../shared/data/README.md and docs/data.md for the mapping), replayed with
# Murphy's sonar_cone into a DS grid; every indicator observes.
#   dsconflict run configs/real/udacity_sonar.yaml
# Robot, environment and sonar geometry are undocumented: a real-format smoke
# test, not a benchmark. No truth map.
version: 1
name: udacity_sonar
data_dir: ../../../shared/data   # relative to this file; --data-dir overrides

grid:
  size_m: 28.0
  resolution_m: 0.1016
  centre: [8.5, -4.6]    # middle of the path (x 0..16.9 m, y -9.4..0.2 m)

sensors:
  - name: sonar
    plugin: sonar_cone
    params:
      beta: 10               # the course code's 20° beam
      tolerance: 0.1         # the course code's 200 mm obstacle band
      max_occupied: 0.98
      max_range: 5.11        # 5110 mm = no echo
      no_echo: free
      update_rate: 4.45      # 413 pings of the ring in 92.8 s

indicators: all

runs:
  - name: udacity
    log: ${data_dir}/udacity-sonar
    format: udacity
    rig: ../rigs/udacity_sonar.yaml

sampling:
  first_m: 1.0
  every_m: 1.0
  count: 24

output:
  dir: results/udacity_sonar
  images: true
  maps: true
