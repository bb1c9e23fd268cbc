# Localization error on MIT CSAIL (issue 12, docs/real-data.md): the raw
# odometry log mit-csail.clf paired, by ranges, with the SLAM-corrected log of
# the same run. The reference map is built from the 406 corrected scans and is
# the truth map of every run (it is not independent ground truth). The log is
# cut into segments of 6 m of corrected travel; each is replayed twice with
# all 1,988 raw scans: with corrected poses throughout (normal) and from its
# corrected start pose on raw odometry (drift grows within the segment). The
# paper's sampling inside each: 1.0 m, then every 0.5 m, 10 samples.
#   dsconflict run configs/real/csail_odometry.yaml --data-dir ../shared/data
version: 1
name: csail_odometry
data_dir: ../../../shared/data   # relative to this file; --data-dir overrides

grid:
  size_m: 20.0
  resolution_m: 0.1016
  centre: start           # each segment's first corrected pose

sensors:
  - name: laser
    plugin: laser_beam
    params:
      max_range: 32.0        # FLASER sentinels (81.91 m) are no-echo readings
      no_echo: ignore
      max_used_range: 15.0
      angular_resolution: 0.5   # 361 beams over 180°
      update_rate: 4.7          # 1,988 scans in 424 s

indicators: all

runs:
  - name: csail
    log: ${data_dir}/mit-csail/mit-csail.clf
    corrected: ${data_dir}/mit-csail/csail-corrected.log.gz
    truth: reference
    segments: {length_m: 6.0, count: 24}
    poses: [corrected, odometry]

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
  dir: results/csail_odometry
  images: true
  maps: true
