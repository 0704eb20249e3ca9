// The monitor's command body: any JSON (or not) a browser may POST, checked
// against the spindle's variables and sensor registers. Every body is either
// a command with its text or refused with 400 or 422 and a reason.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <string_view>
#include <vector>

#include "fuzz_support.hpp"
#include "monitor/command_json.hpp"

namespace mon = cadmus::monitor;
namespace plant = cadmus::plant;
using cadmus::fuzz::require;

namespace {

const std::vector<plant::VariableInfo>& variables() {
  constexpr double inf = std::numeric_limits<double>::infinity();
  static const std::vector<plant::VariableInfo> v{
      {"omega", "rad/s", plant::Kind::state, plant::Type::f64, 1, -inf, inf},
      {"torque_command", "N*m", plant::Kind::input, plant::Type::f64, 1, -30, 30},
      {"load_torque", "N*m", plant::Kind::disturbance, plant::Type::f64, 1, -inf, inf},
      {"b", "N*m*s/rad", plant::Kind::parameter, plant::Type::f64, 1, 0, 1},
      {"J", "kg*m^2", plant::Kind::constant, plant::Type::f64, 1, -inf, inf},
      {"gains", "", plant::Kind::parameter, plant::Type::f32, 3, -inf, inf},
      {"mode", "", plant::Kind::input, plant::Type::i16, 1, 0, 3},
      {"speed_out", "rad/s", plant::Kind::output, plant::Type::f64, 1, -inf, inf}};
  return v;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::vector<mon::SensorRegister> sensors{{1, "speed", "omega"}, {2, "counts", "theta"}};
  const std::string_view body(reinterpret_cast<const char*>(data), size);
  const auto parsed = mon::parse_command(body, variables(), sensors);
  if (parsed.command) {
    require(parsed.status == 202, "a command not answered 202");
    require(!parsed.text.empty(), "a command without its text");
  } else {
    require(parsed.status == 400 || parsed.status == 422, "a refusal with another status");
    require(!parsed.reason.empty(), "a refusal without a reason");
  }
  return 0;
}
