# Smoke path on a real log: the first 30 m of the MIT CSAIL run with the
# poses corrected by SLAM (Radish/Freiburg, see ../shared/data/README.md),
# replayed with laser_beam into a DS grid; every indicator observes.
#   dsconflict run configs/real/csail_laser.yaml
# The corrected log keeps 406 of the 1,988 scans (about one per metre), so
# the first 30 m are 46 scans × 361 beams. There is no truth map, so no Error.
version: 1
name: csail_laser
data_dir: ../../../shared/data   # relative to this file; --data-dir overrides

grid:
  size_m: 40.0
  resolution_m: 0.1016
  centre: [-3.0, -3.5]   # middle of the first 30 m of path (x -6.4..0.3, y -7.8..0.8)

sensors:
  - name: laser          # the CARMEN reader's device for FLASER lines
    plugin: laser_beam
    params:
      max_range: 32.0        # FLASER sentinels (81.91 m) are no-echo readings
      no_echo: ignore        # a SICK "no return" here is often glass or a dark surface
      max_used_range: 15.0   # longer returns: empty evidence up to 15 m only
      occupied_mass: 0.8
      empty_mass: 0.6
      angular_resolution: 0.5   # 361 beams over 180°
      update_rate: 0.96         # 406 scans in 424 s in the corrected log

indicators: all

runs:
  - name: csail
    log: ${data_dir}/mit-csail/csail-corrected.log.gz
    format: carmen
    max_distance_m: 30.0

sampling:
  first_m: 1.0
  every_m: 1.0
  count: 29

output:
  dir: results/csail_laser
  images: true
  maps: true
