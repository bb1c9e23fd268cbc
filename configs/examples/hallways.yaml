# The embedded default main job: the paper's three hallways (Table 2),
# simulated with sonar and laser physics (tools/sim, docs/simulator.md), five
# seeds each, each run replayed once with the sonar ring and once with the
# laser into its own DS grid, every indicator plugin observing.
# Needs nothing outside the repository.
version: 1
name: hallways
seed: 0

grid:
  size_m: 28.0          # paper §4.2: 28 m square
  resolution_m: 0.1016  # 4 inches
  centre: start         # centred on the run's first pose

sensors:
  - name: sonar         # reads the simulator's device "sonar" (16-transducer ring)
    plugin: sonar_cone
    params:
      beta: 15            # Murphy (2000) defaults
      tolerance: 0.5
      max_occupied: 0.98
      max_range: 6.5      # the simulated ring's maximum range
      no_echo: free
      update_rate: 3.125  # ring cycles per second (0.32 s per cycle)
  - name: laser         # reads the simulator's device "laser" (SICK, 361 beams)
    plugin: laser_beam
    params:
      max_range: 8.0      # SICK 8 m mode (the simulator is set to it in runs below)
      max_used_range: 8.0
      angular_resolution: 0.5
      update_rate: 5.0

indicators: all         # every indicator plugin found, default sweeps (Table 1)

runs:
  # The simulated SICK runs in its 8 m mode (mm range resolution), as the
  # laser_beam model above assumes; everything else at the simulator's
  # defaults (docs/simulator.md).
  - name: narrow
    world: ../worlds/narrow.yaml
    seeds: [1, 2, 3, 4, 5]
    sim: &sick_8m_mode {laser: {max_range_m: 8.0, quantum_m: 0.001}}
  - {name: wide, world: ../worlds/wide.yaml, seeds: [1, 2, 3, 4, 5], sim: *sick_8m_mode}
  - {name: window, world: ../worlds/window.yaml, seeds: [1, 2, 3, 4, 5], sim: *sick_8m_mode}

sampling:
  first_m: 1.0          # first sample after 1 m of travel
  every_m: 0.5          # then every 0.5 m
  count: 10

evaluation:
  # Both readings of "conflict score": the mean over suspect cells (our
  # default, fits the paper's reported Gambino scores) and the mean over the
  # whole grid (the paper's literal wording, §4.1).
  score: [mean_suspect, mean_grid]

output:
  dir: results/hallways
  images: true
  maps: true
