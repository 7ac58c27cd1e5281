// libFuzzer target: the plant-parameter config loader (ehsa::sim::load_params_text) on
// arbitrary text. Contract (include/ehsa/sim/params_config.hpp): any failure is a
// sim::ConfigError; no other exception type, no crash, no UB (ASan + UBSan). An accepted text
// must round-trip: params_to_yaml(p) loads back to the same parameters
// (load_params_text(params_to_yaml(p)) == p exactly, compared through param_values' shortest
// round-trip texts).
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "fuzz_check.hpp"
#include "ehsa/sim/config_error.hpp"
#include "ehsa/sim/params_config.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  ehsa::plant::EhsaParams p;
  try {
    p = ehsa::sim::load_params_text(text, "fuzz.yaml");
  } catch (const ehsa::sim::ConfigError&) {
    return 0;  // the documented way to reject a file
  }
  // Accepted: the writer's output must read back to exactly the same parameter set. A
  // ConfigError here is a bug too (the writer produced a file the reader refuses), so it is
  // not caught: libFuzzer reports the uncaught exception as a crash with this input.
  const std::string yaml = ehsa::sim::params_to_yaml(p, text);
  const ehsa::plant::EhsaParams q = ehsa::sim::load_params_text(yaml, "roundtrip.yaml");
  EHSA_FUZZ_CHECK(ehsa::sim::param_values(p) == ehsa::sim::param_values(q));
  return 0;
}
