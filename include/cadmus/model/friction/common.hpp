// Shared pieces of the friction models (thesis section 3.3):
// sgn with sgn(0) = 0, and parameter checks whose message names the bad value.
#pragma once

#include <cmath>
#include <cstdio>
#include <string>

#include "cadmus/error.hpp"

namespace cadmus::model::friction_detail {

// sgn(v) of eqs. 3.24-3.42: zero at exactly zero, so a body at rest feels no
// sliding friction (what holds it is stiction, decided separately).
[[nodiscard]] constexpr double sgn(double x) noexcept {
  return x > 0.0 ? 1.0 : (x < 0.0 ? -1.0 : 0.0);
}

// "%g" rather than std::to_string, which prints 1e-7 as "0.000000".
[[nodiscard]] inline std::string format_value(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", value);
  return text;
}

[[noreturn]] inline void refuse(const char* part, const char* parameter, const char* rule,
                                double value, const char* unit) {
  std::string message =
      std::string(part) + ": " + parameter + " must be " + rule + ", got " + format_value(value);
  if (unit[0] != '\0') message += std::string(" ") + unit;
  throw Error(ErrorCode::invalid_argument, message);
}

// The checks below also refuse NaN (every comparison with NaN is false) and
// infinity, which would turn the first step's force into NaN.
inline void require_positive(const char* part, const char* parameter, double value,
                             const char* unit = "") {
  if (!(value > 0.0) || !std::isfinite(value)) refuse(part, parameter, "positive", value, unit);
}

inline void require_nonnegative(const char* part, const char* parameter, double value,
                                const char* unit = "") {
  if (!(value >= 0.0) || !std::isfinite(value)) {
    refuse(part, parameter, "non-negative", value, unit);
  }
}

// Stiction below the Coulomb level would let a body break away and then be
// braked harder than the force that held it, chattering at zero speed.
inline void require_stiction_at_least_coulomb(const char* part, double stiction_force_n,
                                              double coulomb_force_n) {
  if (!(stiction_force_n >= coulomb_force_n)) {
    throw Error(ErrorCode::invalid_argument,
                std::string(part) + ": stiction force must be at least the Coulomb force " +
                    format_value(coulomb_force_n) + " N, got " + format_value(stiction_force_n) +
                    " N");
  }
}

}  // namespace cadmus::model::friction_detail
