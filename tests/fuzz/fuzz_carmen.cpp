// Fuzz target: the CARMEN reader (dsc::CarmenReader) on a plain-text CARMEN log.
// Bad input must be a dsc::DataError.
#include "fuzz_readers.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  dsc::fuzz::fuzz_carmen(data, size, "log.clf");
  return 0;
}
