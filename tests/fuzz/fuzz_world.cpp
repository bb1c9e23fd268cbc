// Fuzz target: the simulator's world reader (dsc::sim::parse_world, the text
// part of load_world), then what a run does with an accepted world: its truth
// map on the default grid and the first kScans simulated scans (default
// simulator options, seed 1). Bad input must be a dsc::ConfigError.
#include <cstddef>
#include <cstdint>

#include "dsc/error.hpp"
#include "dsc/sim/simulator.hpp"
#include "dsc/sim/world.hpp"
#include "fuzz_support.hpp"

namespace {
constexpr int kScans = 4;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    const dsc::sim::World world =
        dsc::sim::parse_world(dsc::fuzz::as_text(data, size), "fuzz_world.yaml");
    const dsc::LabelMap truth = dsc::sim::truth_map(world, dsc::sim::default_geometry(world));
    (void)truth;
    auto source = dsc::sim::make_source(world, dsc::sim::SimOptions{}, 1);
    dsc::Scan scan;
    for (int i = 0; i < kScans && source->next(scan); ++i) {
    }
  } catch (const dsc::Error&) {
    // The documented answer to bad input.
  }
  return 0;
}
