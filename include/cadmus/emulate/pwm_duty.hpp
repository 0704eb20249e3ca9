// The 10-bit PWM value the spindle scenario exchanges with the controller:
// 0..1023 for duty 0..100 % (thesis section 5.2.2).
#pragma once

#include <cmath>
#include <cstdint>

namespace cadmus::emulate {

inline constexpr std::int64_t kPwm10BitMax = 1023;

// Duty (0..1) to the nearest 10-bit value: round(duty x 1023). Values outside
// 0..1 clamp to the ends and NaN gives 0, because this runs inside the step.
[[nodiscard]] inline std::uint16_t duty_to_10bit(double duty) noexcept {
  if (!(duty > 0.0)) return 0;  // also NaN
  if (duty >= 1.0) return static_cast<std::uint16_t>(kPwm10BitMax);
  return static_cast<std::uint16_t>(std::lround(duty * static_cast<double>(kPwm10BitMax)));
}

// A 10-bit value back to duty: value / 1023 (values above 1023 read as 1023).
[[nodiscard]] constexpr double duty_from_10bit(std::uint16_t value) noexcept {
  const std::int64_t v = value > kPwm10BitMax ? kPwm10BitMax : value;
  return static_cast<double>(v) / static_cast<double>(kPwm10BitMax);
}

// The same in integers, as a receiver core would do it: the 10-bit value
// nearest to high / period, rounding halves up. high is clamped into
// 0..period; a period of 0 or less gives 0. Exact for periods up to 2^52 ticks.
[[nodiscard]] constexpr std::uint16_t high_ticks_to_10bit(std::int64_t high_ticks,
                                                          std::int64_t period_ticks) noexcept {
  if (period_ticks <= 0 || high_ticks <= 0) return 0;
  if (high_ticks >= period_ticks) return static_cast<std::uint16_t>(kPwm10BitMax);
  return static_cast<std::uint16_t>((2 * high_ticks * kPwm10BitMax + period_ticks) /
                                    (2 * period_ticks));
}

// High ticks for a 10-bit value in a period: round(value x period / 1023).
// For period >= 1023 ticks, high_ticks_to_10bit() of the result gives the
// value back exactly: each tick is finer than one step of the value.
[[nodiscard]] constexpr std::int64_t high_ticks_for_10bit(std::uint16_t value,
                                                          std::int64_t period_ticks) noexcept {
  if (period_ticks <= 0) return 0;
  const std::int64_t v = value > kPwm10BitMax ? kPwm10BitMax : value;
  return (2 * v * period_ticks + kPwm10BitMax) / (2 * kPwm10BitMax);
}

}  // namespace cadmus::emulate
