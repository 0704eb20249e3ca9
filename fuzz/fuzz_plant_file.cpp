// The plant file reader: any text as a plant.yaml, read, checked and, when
// it passes, generated into C++ (not compiled: a fuzzer cannot wait for a
// compiler). Every problem is reported at a line of the file, never thrown.
#include <cstddef>
#include <cstdint>

#include "fuzz_support.hpp"
#include "plantdef/diagnostics.hpp"
#include "plantdef/generate_plant.hpp"
#include "plantdef/parse_plant.hpp"
#include "scratch_file.hpp"

namespace pd = cadmus::plantdef;
using cadmus::fuzz::require;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto file = cadmus::fuzz::scratch_file("plant.yaml", data, size);
  pd::Diagnostics diagnostics(file.string());
  pd::PlantSpec spec;
  if (pd::check_plant(file, diagnostics, spec)) {
    require(diagnostics.empty(), "a plant that passed with problems");
    require(!pd::generate_plant(spec, "fuzz_plant").empty(), "a plant that generates nothing");
  } else {
    require(!diagnostics.empty(), "a plant refused without a problem");
    for (const auto& d : diagnostics.data()) require(!d.message.empty(), "a problem without a message");
  }
  return 0;
}
