// The cores of a build without Verilator: none, and every request refused with how
// to build them, never answered by the C++ emulators instead.
#include <string>

#include "build_hint.hpp"
#include "cadmus/error.hpp"
#include "cadmus/verilated/cores.hpp"

namespace cadmus::verilated {

bool built() noexcept { return false; }

std::vector<std::int64_t> pwm_periods() { return {}; }

std::string unavailable(Core, std::int64_t) {
  return "this build has no Verilated cores: " + std::string(build_hint);
}

std::unique_ptr<emulate::EncoderChannel> encoder(std::int64_t) {
  throw Error(ErrorCode::invalid_argument, unavailable(Core::encoder, 0));
}

std::unique_ptr<emulate::PwmChannel> pwm_line(std::int64_t period_ticks, std::int64_t) {
  throw Error(ErrorCode::invalid_argument, unavailable(Core::pwm_receiver, period_ticks));
}

}  // namespace cadmus::verilated
