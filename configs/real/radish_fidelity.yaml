# The laser-model fidelity study on the nine Radish logs (SLAM-corrected
# poses, docs/data.md): each whole log replayed twice, with the incidence-aware
# laser model (empty_until: surface, the default) and with the rule before
# (empty_until: tolerance), into an 80 m grid centred on its first pose,
# every indicator observing. A corrected log's map is good, so its conflict
# map should be (nearly) empty; docs/sensors.md has the table.
#   dsconflict run configs/real/radish_fidelity.yaml --data-dir DIR
# summary.csv / summary.md: per run, the suspect cells of each indicator at
# its point below on the final grid; runs/<log>-laser_*/conflict_*.png.
# Points: Gambino at 2.0, the one the paper names (§5); the others at their
# default point (the first value of Table 1's sweep: the paper gives no best
# threshold for them).
version: 1
name: radish_fidelity

grid:
  size_m: 80.0
  resolution_m: 0.1016
  centre: start

sensors:
  - name: laser_surface      # the default model
    device: laser
    plugin: laser_beam
    params:
      max_range: 32.0        # every FLASER "no return" sentinel is >= 32 m
      max_used_range: 15.0
      no_echo: ignore
      empty_until: surface
  - name: laser_tolerance    # the model before (laser_beam 1.0)
    device: laser
    plugin: laser_beam
    params:
      max_range: 32.0
      max_used_range: 15.0
      no_echo: ignore
      empty_until: tolerance

indicators:
  - {plugin: gambino, params: {threshold: 2.0}}
  - {plugin: total}
  - {plugin: angular_resolution}
  - {plugin: range_resolution}
  - {plugin: update_rate}
  - {plugin: maximum_increase}
  - {plugin: average}
  - {plugin: average_sequence}
  - {plugin: frequency}
  - {plugin: increase_frequency}
  - {plugin: area}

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
  dir: results/radish_fidelity
  images: true
  maps: true
