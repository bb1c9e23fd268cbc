// Where the CLI's runs get their scans and truth maps: the log readers of
// core (CARMEN, dsclog, udacity) and the hallway simulator of tools/sim.
#pragma once

#include "dsc/config.hpp"
#include "dsc/experiment.hpp"

namespace dsc::cli {

[[nodiscard]] RunInputs make_run_inputs(const Config& config);

}  // namespace dsc::cli
