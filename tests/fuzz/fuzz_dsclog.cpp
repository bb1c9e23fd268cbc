// Fuzz target: the dsclog reader (dsc::OwnLogReader, docs/log-format.md) on
// the input in memory; all scans are read. Bad input must be a dsc::DataError.
#include <cstddef>
#include <cstdint>
#include <memory>
#include <sstream>

#include "dsc/error.hpp"
#include "dsc/own_log.hpp"
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    dsc::OwnLogReader reader(std::make_unique<std::istringstream>(dsc::fuzz::as_text(data, size)),
                             "fuzz.dsclog");
    dsc::Scan scan;
    while (reader.next(scan)) {
    }
  } catch (const dsc::Error&) {
    // The documented answer to bad input.
  }
  return 0;
}
