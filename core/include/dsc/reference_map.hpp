// Reference maps of real logs (docs/real-data.md): a truth map built from a
// log's own corrected (SLAM) poses. It is NOT independent ground truth: it
// comes from the same scans, the same sensor model and the SLAM system's
// poses, so a run with corrected poses agrees with it by construction and
// Error measures how far a run's map departs from the corrected map.
//
// Rule. Every scan that has a corrected pose (Scan::robot_true as the source
// gives it: the 406 matched scans of a paired log, every scan of a
// `log_poses: corrected` log; interpolated poses are not used) is replayed,
// posed by that pose, with the entry's first sensor (the first configured
// sensor whose device the log has) into one DS grid. A cell is then
//   occupied    if BetP(O) = mO + mΘ/2 > 0.65 (kReferenceOccupied),
//   free        if BetP(O) < 0.196 (kReferenceFree),
//   unlabelled  otherwise, and if no reading updated it,
// the thresholds of ROS map_server's trinary maps, so the map written with
// write_map_server() reads back with the same labels. With laser_beam's
// defaults (mO 0.8 per hit, mE 0.6 per pass) one hit makes a cell occupied,
// one pass leaves it unlabelled (BetP 0.2), two passes make it free, and a
// cell both hit and passed is unlabelled unless one side dominates.
//
// Geometry. The grid's resolution; the box of the corrected positions grown
// by half the grid size plus one cell on every side (so that a grid centred
// on any corrected pose lies inside), origin on a multiple of the resolution
// (run_geometry() puts study runs on the same lattice). With a fixed
// grid.centre, the config's grid itself.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "dsc/config.hpp"
#include "dsc/experiment.hpp"
#include "dsc/map_io.hpp"
#include "dsc/mass.hpp"

namespace dsc {

struct ResolvedPlugins;  // dsc/resolved_plugins.hpp

inline constexpr double kReferenceOccupied = 0.65;
inline constexpr double kReferenceFree = 0.196;

// The label of a cell with Shafer state `m` updated `updates` times (rule above).
[[nodiscard]] CellLabel reference_label(const Mass& m, std::uint32_t updates) noexcept;

struct ReferenceMap {
  std::string entry;   // the run entry's name
  std::string sensor;  // the sensor it was built with
  LabelMap map;
  std::size_t scans = 0;  // corrected scans replayed
};

// The reference map of entry `e` (which has truth: reference).
[[nodiscard]] ReferenceMap build_reference_map(const Config& config, const ResolvedPlugins& plugins,
                                               const RunInputs& inputs, std::size_t e);

// The reference maps of every entry with truth: reference, and `inputs` made
// to use them: truth() resamples the entry's map onto the run's grid,
// truth_geometry() gives its geometry (for plan_runs' coverage check).
// Entries are told apart by name (names are unique).
[[nodiscard]] std::shared_ptr<const std::vector<ReferenceMap>> use_reference_maps(
    const Config& config, const ResolvedPlugins& plugins, RunInputs& inputs);

// Writes `dir`/<entry>.yaml + .pgm (map_server, trinary) and <entry>.png
// (render_truth: occupied black, free white, unlabelled gray).
void write_reference_maps(const std::filesystem::path& dir, const std::vector<ReferenceMap>& maps);

}  // namespace dsc
