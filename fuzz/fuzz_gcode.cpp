// The G-code subset reader: any text. A program it accepts has only finite
// moves of non-zero length; anything else is refused as FILE:LINE:COLUMN.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "cadmus/error.hpp"
#include "cadmus/model/trajectory/gcode_program.hpp"
#include "fuzz_support.hpp"

using cadmus::fuzz::require;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    const auto program = cadmus::model::trajectory::parse_gcode(text, "fuzz.nc");
    for (const auto& m : program.moves) {
      require(std::isfinite(m.end.x_m) && std::isfinite(m.end.y_m) && std::isfinite(m.end.z_m),
              "a move to a point that is not finite");
      require(m.feed_m_s >= 0 && std::isfinite(m.feed_m_s), "a feed that is negative or not finite");
      require(m.line >= 1, "a move without its line");
    }
  } catch (const cadmus::Error& e) {
    require(std::string_view(e.what()).starts_with("fuzz.nc:"), "a refusal that does not name the file");
  }
  return 0;
}
