// Edges of fixed-period PWM (thesis section 5.2.3).
#include "cadmus/emulate/pwm_generator.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "cadmus/error.hpp"

namespace cadmus::emulate {

PwmGenerator::PwmGenerator(std::int64_t period_ticks, std::int64_t start_tick, bool initial_level)
    : period_(period_ticks), start_(start_tick), level_(initial_level) {
  if (period_ticks <= 0) {
    throw Error(ErrorCode::invalid_argument,
                "PWM generator: period must be a positive number of ticks, got " +
                    std::to_string(period_ticks));
  }
}

PwmPeriodEdges PwmGenerator::next_period(std::int64_t high_ticks) noexcept {
  const std::int64_t high = std::clamp<std::int64_t>(high_ticks, 0, period_);
  PwmPeriodEdges out;
  auto add = [&out, this](std::int64_t tick, bool level) {
    if (level == level_) return;  // no change, no edge
    out.edges[static_cast<std::size_t>(out.count++)] = {tick, level};
    level_ = level;
  };
  if (high > 0) add(start_, true);
  if (high < period_) add(start_ + high, false);
  start_ += period_;
  return out;
}

PwmPeriodEdges PwmGenerator::next_period_duty(double duty) noexcept {
  const double d = duty > 0.0 ? std::min(duty, 1.0) : 0.0;  // NaN fails duty > 0
  return next_period(std::llround(d * static_cast<double>(period_)));
}

}  // namespace cadmus::emulate
