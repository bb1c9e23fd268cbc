// Fuzz target: the map_server reader (dsc::read_map_server) with a PNG image
// (input layout: fuzz_readers.hpp, fuzz_map). Bad input must be a dsc::DataError
// or, for the YAML, a dsc::ConfigError.
#include "fuzz_readers.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  dsc::fuzz::fuzz_map(data, size, "map.png");
  return 0;
}
