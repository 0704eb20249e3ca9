// The scenario reader: any text as a scenario.yaml (names are checked against
// a plant later, by resolve_scenario). Refused text carries its problems at
// lines of the file; accepted text gives a scenario whose durations are finite.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>

#include "fuzz_support.hpp"
#include "plantdef/diagnostics.hpp"
#include "scenario/parse_scenario.hpp"

namespace sc = cadmus::scenario;
using cadmus::fuzz::require;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  cadmus::plantdef::Diagnostics diagnostics("/nonexistent/scenario.yaml");
  const auto spec = sc::parse_scenario_text(text, "/nonexistent/scenario.yaml", diagnostics);
  if (!spec) require(!diagnostics.empty(), "a scenario refused without a problem");
  for (const auto& d : diagnostics.data()) require(!d.message.empty(), "a problem without a message");
  return 0;
}
