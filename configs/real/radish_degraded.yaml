# Controlled degradation of real scans (issue 12, docs/real-data.md): the
# nine SLAM-corrected Radish logs. For each building the reference map is
# built from its corrected poses (it is not independent ground truth) and is
# the truth map of its runs. Each log is cut into 6 m segments of corrected
# travel; two of them, spread over the log, are replayed with the same real
# scans and poses perturbed by Thrun et al.'s odometry motion model, starting
# at the segment's corrected pose, at three severities: 0 (the corrected
# poses: normal), 1 and 4 (α = severity × alpha). The noise is fixed by the
# config's seed and the run's name. The paper's sampling inside each segment.
#   dsconflict run configs/real/radish_degraded.yaml --data-dir ../shared/data
# Which logs: the runs list; which severities: odometry_noise.severities.
version: 1
name: radish_degraded
data_dir: ../../../shared/data   # relative to this file; --data-dir overrides
seed: 12

grid:
  size_m: 20.0           # 60 s budget: a 20 m grid around each 6 m segment
  resolution_m: 0.1016
  centre: start

sensors:
  - name: laser
    plugin: laser_beam
    params:
      max_range: 32.0        # every FLASER "no return" sentinel is >= 32 m
      max_used_range: 15.0
      no_echo: ignore

indicators: all

# odometry_noise (given once, on acapulco, and reused with the YAML alias
# *noise): alpha = α1 [rad²/rad²], α2 [rad²/m²], α3 [m²/m²], α4 [m²/rad²]
# (docs/real-data.md). Severity 1 gives about 6° of heading error after 6 m
# at 0.5 m per scan; MIT CSAIL's raw odometry drifts by 8° (median) over 6 m.
runs:
  - {name: acapulco, log: "${data_dir}/radish-corrected/acapulco-corrected.log.gz", log_poses: corrected,
     truth: reference, poses: corrected, segments: {length_m: 6.0, count: 2},
     odometry_noise: &noise {alpha: [0.05, 0.002, 0.01, 0.001], severities: [0, 1, 4]}}
  - {name: belgioioso, log: "${data_dir}/radish-corrected/belgioioso-corrected.log.gz", log_poses: corrected,
     truth: reference, poses: corrected, segments: {length_m: 6.0, count: 2}, odometry_noise: *noise}
  - {name: edmonton, log: "${data_dir}/radish-corrected/edmonton-corrected.log.gz", log_poses: corrected,
     truth: reference, poses: corrected, segments: {length_m: 6.0, count: 2}, odometry_noise: *noise}
  - {name: fhw, log: "${data_dir}/radish-corrected/fhw-corrected.log.gz", log_poses: corrected,
     truth: reference, poses: corrected, segments: {length_m: 6.0, count: 2}, odometry_noise: *noise}
  - {name: freiburg-101, log: "${data_dir}/radish-corrected/freiburg-101-corrected.log.gz", log_poses: corrected,
     truth: reference, poses: corrected, segments: {length_m: 6.0, count: 2}, odometry_noise: *noise}
  - {name: freiburg-campus, log: "${data_dir}/radish-corrected/freiburg-campus-corrected.log.gz", log_poses: corrected,
     truth: reference, poses: corrected, segments: {length_m: 6.0, count: 2}, odometry_noise: *noise}
  - {name: infinite-corridor, log: "${data_dir}/radish-corrected/infinite-corridor-corrected.log.gz", log_poses: corrected,
     truth: reference, poses: corrected, segments: {length_m: 6.0, count: 2}, odometry_noise: *noise}
  - {name: orebro, log: "${data_dir}/radish-corrected/orebro-corrected.log.gz", log_poses: corrected,
     truth: reference, poses: corrected, segments: {length_m: 6.0, count: 2}, odometry_noise: *noise}
  - {name: seattle, log: "${data_dir}/radish-corrected/seattle-corrected.log.gz", log_poses: corrected,
     truth: reference, poses: corrected, segments: {length_m: 6.0, count: 2}, odometry_noise: *noise}

sampling:
  first_m: 1.0
  every_m: 0.5
  count: 10

# Error is a sum over the counted cells (Eq. 2), and a real laser grid counts
# thousands: the paper's fixed 300 (chosen by eye on its 28 m hallways) marks
# most normal samples degraded here, so the study uses the k-means rule — the
# paper's "between the groups" made automatic (docs/evaluation.md). The
# paper's rule: dsconflict analyze DIR --error-threshold 300.
# fraction_suspect beside the paper's mean_suspect: mean_suspect averages Con
# over the suspect cells and so hides how many there are (docs/real-data.md).
evaluation:
  error_threshold: kmeans
  score: [mean_suspect, fraction_suspect]

output:
  dir: results/radish_degraded
  images: true
  maps: true
