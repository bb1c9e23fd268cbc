// The simulator's random numbers are core's (dsc/rng.hpp): one generator and
// one seeding convention for every random draw of an experiment.
#pragma once

#include "dsc/rng.hpp"

namespace dsc::sim {

using dsc::Rng;
using dsc::splitmix64;

}  // namespace dsc::sim
