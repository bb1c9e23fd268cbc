// The pieces and poses of a real log that the runs of a real-data study
// replay (docs/real-data.md): the corrected path of a log, its segments, and
// the source of one run (RunVariant: a segment with corrected, raw-odometry
// or noisy poses).
//
// A study entry's log is held in memory (its scans with Scan::robot, the
// log's own pose, and Scan::robot_true where the log has a corrected pose).
//
// Corrected path. A scan with a corrected pose keeps it. A scan k between
// two corrected scans i < k < j gets the odometry-interpolated pose
//   fwd = true_i ∘ (robot_i⁻¹ ∘ robot_k),   bwd = true_j ∘ (robot_j⁻¹ ∘ robot_k),
//   true_k = (1 − f)·fwd + f·bwd   (x, y linear; heading by the wrapped difference),
// f = the log's own travel from i to k over that from i to j (k − i over
// j − i when the log does not move): the log's odometry over the gap,
// anchored at both ends. Scans before the first and after the last corrected
// scan have no corrected pose and belong to no segment.
//
// Segments. Segment 0 starts at the first corrected scan; a segment ends with
// the first scan at which the corrected path has travelled more than length_m
// from its start (so a replay reaches every sample up to length_m); the next
// starts at the first corrected scan after it. A last piece shorter than
// length_m is dropped. With count > 0 and more segments than that, `count` of
// them are kept, spread evenly (indices round(i·(n − 1)/(count − 1))).
//
// A run's poses (scan k of the segment [s, e)):
//   kLog:       robot_k as read;
//   kCorrected: true_k;
//   kOdometry:  true_s ∘ (robot_s⁻¹ ∘ robot_k) — the corrected start, then
//               the log's own increments (raw odometry drifts from true_k);
// with a severity > 0, those poses are then the reference path of
// NoisyOdometry (odometry_noise.hpp, α = severity × alpha). Every output scan
// has robot_true = true_k where it has one.
#pragma once

#include <cstddef>
#include <memory>
#include <optional>
#include <vector>

#include "dsc/config.hpp"
#include "dsc/experiment.hpp"
#include "dsc/scan.hpp"

namespace dsc {

// A log held in memory, with its corrected path.
struct PosedLog {
  std::vector<Device> devices;
  std::vector<Scan> scans;                  // file order; robot_true where corrected
  std::vector<std::optional<Pose2>> truth;  // the corrected path (interpolated), per scan
  std::string description;
};

// Reads the whole source. Throws DataError if it has no scans.
[[nodiscard]] PosedLog load_posed_log(ScanSource& source);

// The corrected path of `scans` (above), one entry per scan.
[[nodiscard]] std::vector<std::optional<Pose2>> corrected_path(const std::vector<Scan>& scans);

struct LogSegment {
  std::size_t first = 0;  // scans [first, end)
  std::size_t end = 0;
  int index = -1;  // position among all the log's segments; -1 = not a segment
};

// The segments of a log (above). Empty if the corrected path is shorter than
// one segment.
[[nodiscard]] std::vector<LogSegment> cut_segments(const PosedLog& log, double length_m, int count);

// The scans with a corrected pose: [first, last + 1), or the whole log if it
// has none.
[[nodiscard]] LogSegment corrected_span(const PosedLog& log);

// The poses of one run (above) for the scans [variant.first_scan, end_scan).
[[nodiscard]] std::vector<Pose2> variant_poses(const PosedLog& log, const RunVariant& variant,
                                               const OdometryAlphas& alpha);

// The scan source of a run: `inner` as it is if the variant is not active,
// else the variant's scans and poses.
[[nodiscard]] std::unique_ptr<ScanSource> make_variant_source(std::unique_ptr<ScanSource> inner,
                                                              const RunConfig& entry,
                                                              const RunVariant& variant);

}  // namespace dsc
