// Fuzz target: the sensor-rig reader (dsc::parse_rig, the text part of
// load_rig). Bad input must be a dsc::ConfigError.
#include <cstddef>
#include <cstdint>

#include "dsc/error.hpp"
#include "dsc/rig.hpp"
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    (void)dsc::parse_rig(dsc::fuzz::as_text(data, size), "fuzz_rig.yaml");
  } catch (const dsc::Error&) {
    // The documented answer to bad input.
  }
  return 0;
}
