# Reader check on the nine Radish logs (SLAM-corrected poses, see
# ../shared/data/README.md): each whole log replayed with laser_beam into an
# 80 m grid centred on its first pose, no indicators. The pictures show
# whether beam layouts (180, 181, 360, 361 beams) and poses are read right:
# walls must come out straight and single.
#   dsconflict run configs/real/radish_laser.yaml
version: 1
name: radish_laser
data_dir: ../../../shared/data

grid:
  size_m: 80.0
  resolution_m: 0.1016
  centre: start

sensors:
  - name: laser
    plugin: laser_beam
    params:
      max_range: 32.0        # every FLASER "no return" sentinel is >= 32 m
      max_used_range: 15.0
      no_echo: ignore

runs:
  - {name: acapulco, log: "${data_dir}/radish-corrected/acapulco-corrected.log.gz", format: carmen}
  - {name: belgioioso, log: "${data_dir}/radish-corrected/belgioioso-corrected.log.gz", format: carmen}
  - {name: edmonton, log: "${data_dir}/radish-corrected/edmonton-corrected.log.gz", format: carmen}
  - {name: fhw, log: "${data_dir}/radish-corrected/fhw-corrected.log.gz", format: carmen}
  - {name: freiburg-101, log: "${data_dir}/radish-corrected/freiburg-101-corrected.log.gz", format: carmen}
  - {name: freiburg-campus, log: "${data_dir}/radish-corrected/freiburg-campus-corrected.log.gz", format: carmen}
  - {name: infinite-corridor, log: "${data_dir}/radish-corrected/infinite-corridor-corrected.log.gz", format: carmen}
  - {name: orebro, log: "${data_dir}/radish-corrected/orebro-corrected.log.gz", format: carmen}
  - {name: seattle, log: "${data_dir}/radish-corrected/seattle-corrected.log.gz", format: carmen}

sampling:
  first_m: 1.0
  every_m: 10.0
  count: 1

output:
  dir: results/radish_laser
  images: true
  maps: true
