// Fuzz target: the experiment config loader (dsc::parse_config, the text part
// of load_config). The input is the config's YAML; relative paths resolve in
// the scratch folder. Bad input must be a dsc::ConfigError.
#include <cstddef>
#include <cstdint>

#include "dsc/config.hpp"
#include "dsc/error.hpp"
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    const dsc::Config c = dsc::parse_config(dsc::fuzz::as_text(data, size),
                                            dsc::fuzz::scratch().path() / "fuzz.yaml");
    (void)c;
  } catch (const dsc::Error&) {
    // The documented answer to bad input.
  }
  return 0;
}
