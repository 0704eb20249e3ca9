// An FMU's modelDescription.xml (FMI 2.0 and 3.0): any text. A description
// the reader takes must be consistent (a version of 2 or 3, states and their
// derivatives pointing at declared variables, every start inside its range);
// anything else is refused as a cadmus::Error naming the FMU.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "cadmus/error.hpp"
#include "fmi/model_description.hpp"
#include "fuzz_support.hpp"
#include "scratch_file.hpp"

using cadmus::fuzz::require;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto file = cadmus::fuzz::scratch_file("modelDescription.xml", data, size);
  try {
    const auto md = cadmus::fmi::read_model_description(file, "fuzz.fmu");
    require(md.fmi_version == 2 || md.fmi_version == 3, "an FMI version other than 2 or 3");
    for (const std::size_t s : md.states) require(s < md.variables.size(), "a state that is not a variable");
    for (const auto& v : md.variables) {
      require(!(v.min > v.max), "a variable whose min is above its max");
      if (v.start) require(!(*v.start < v.min) && !(*v.start > v.max), "a start outside its range");
    }
  } catch (const cadmus::Error& e) {
    require(std::string_view(e.what()).find("fuzz.fmu") != std::string_view::npos,
            "a refusal that does not name the FMU");
  }
  return 0;
}
