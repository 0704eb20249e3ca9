// The cores of a build with Verilator: which exist, and making them.
#include "cadmus/verilated/cores.hpp"

#include <fmt/format.h>

#include "cadmus/error.hpp"
#include "pwm_models.hpp"
#include "verilated_encoder.hpp"

namespace cadmus::verilated {
namespace {

const PwmModel* pwm_model(std::int64_t period_ticks) noexcept {
  for (const PwmModel& m : pwm_models())
    if (m.period_ticks == period_ticks) return &m;
  return nullptr;
}

}  // namespace

bool built() noexcept { return true; }

std::vector<std::int64_t> pwm_periods() {
  std::vector<std::int64_t> out;
  for (const PwmModel& m : pwm_models()) out.push_back(m.period_ticks);
  return out;
}

std::string unavailable(Core core, std::int64_t pwm_period_ticks) {
  if (core == Core::encoder || pwm_model(pwm_period_ticks) != nullptr) return {};
  // The receiver's PERIOD_TICKS is a parameter of the logic, fixed when it is Verilated.
  return fmt::format(
      "this build's Verilated pwm_receiver has PWM periods of {} clock ticks, not {}: "
      "reconfigure with {} added to -DCADMUS_HW_PWM_PERIODS (a list) and rebuild",
      fmt::join(pwm_periods(), ", "), pwm_period_ticks, pwm_period_ticks);
}

std::unique_ptr<emulate::EncoderChannel> encoder(std::int64_t pulses_per_revolution) {
  return std::make_unique<VerilatedEncoder>(pulses_per_revolution);
}

std::unique_ptr<emulate::PwmChannel> pwm_line(std::int64_t period_ticks, std::int64_t receiver_phase_ticks) {
  const PwmModel* m = pwm_model(period_ticks);
  if (m == nullptr) throw Error(ErrorCode::invalid_argument, unavailable(Core::pwm_receiver, period_ticks));
  return m->make(period_ticks, receiver_phase_ticks);
}

}  // namespace cadmus::verilated
