// Fuzz target: the CARMEN reader (dsc::CarmenReader) on a gzip-compressed CARMEN log (the bytes as
// the file holds them: corrupt streams included). Bad input must be a dsc::DataError.
#include "fuzz_readers.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  dsc::fuzz::fuzz_carmen(data, size, "log.clf.gz");
  return 0;
}
