# Conflict attribution (docs/attribution.md, issue 17): the paper's three
# hallways and four held-out worlds (mixed, glass_doors, l_glass_door,
# walker), sonar ring and
# laser fused into one grid per run, five seeds each. Beside the fused grid every run keeps one shadow state per sensor;
# each sample records self- and cross-conflict, the attribution score per
# sensor and the source-switch advice (samples.csv); every run draws
# runs/<run>/blame_<sensor>.png and cross_conflict.png; attribution.md scores
# the blame rule against the truth (the sensor whose own map has the larger
# Error) beside the baselines "always blame one sensor" and "blame the sensor
# with the larger total Con".
version: 1
name: attribution
seed: 0

grid:
  size_m: 28.0
  resolution_m: 0.1016
  centre: start

sensors:                # as in hallways.yaml
  - name: sonar
    plugin: sonar_cone
    params: {beta: 15, tolerance: 0.5, max_occupied: 0.98, max_range: 6.5, no_echo: free,
             update_rate: 3.125}
  - name: laser
    plugin: laser_beam
    params: {max_range: 8.0, max_used_range: 8.0, angular_resolution: 0.5, update_rate: 5.0}

indicators:             # samples.csv has one row per point: one point keeps it small
  - {plugin: total, params: {threshold: 1.0}}

runs:
  - name: narrow
    world: ../worlds/narrow.yaml
    seeds: [1, 2, 3, 4, 5]
    fuse: true
    sim: &sick_8m_mode {laser: {max_range_m: 8.0, quantum_m: 0.001}}
  - {name: wide, world: ../worlds/wide.yaml, seeds: [1, 2, 3, 4, 5], fuse: true, sim: *sick_8m_mode}
  - {name: window, world: ../worlds/window.yaml, seeds: [1, 2, 3, 4, 5], fuse: true,
     sim: *sick_8m_mode}
  # Held-out worlds (issue 17, item 5; docs/simulator.md): the rule's
  # defaults were not chosen on them.
  - {name: mixed, world: ../worlds/mixed.yaml, seeds: [1, 2, 3, 4, 5], fuse: true, sim: *sick_8m_mode}
  - {name: glass_doors, world: ../worlds/glass_doors.yaml, seeds: [1, 2, 3, 4, 5], fuse: true,
     sim: *sick_8m_mode}
  # An L-shaped hall whose run turns the corner, and a hallway with people
  # walking (moving obstacles); the truth maps are the static halls.
  - {name: l_glass_door, world: ../worlds/l_glass_door.yaml, seeds: [1, 2, 3, 4, 5], fuse: true,
     sim: *sick_8m_mode}
  - {name: walker, world: ../worlds/walker.yaml, seeds: [1, 2, 3, 4, 5], fuse: true,
     sim: *sick_8m_mode}

sampling: {first_m: 1.0, every_m: 0.5, count: 10}

attribution:
  threshold: 1.0         # a cell is conflicted when its fused Σ Con ≥ 1
  ratio: 2.0             # blame a sensor whose share is ≥ 2 × the other's
  min_region_cells: 5    # smaller connected regions are not judged
  connectivity: 8

output:
  dir: results/attribution
  images: true
  maps: false
