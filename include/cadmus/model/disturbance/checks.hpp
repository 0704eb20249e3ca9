// Shared parameter checks of the disturbance sources (thesis sections 6.2.2 and 6.3.1):
// each refusal names the source, the parameter and the bad value.
#pragma once

#include <cmath>
#include <cstdio>
#include <string>

#include "cadmus/error.hpp"

namespace cadmus::model::disturbance_detail {

// %.17g would print 0.1 as 0.10000000000000001; %g is what a user typed in.
[[nodiscard]] inline std::string format_value(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", value);
  return text;
}

[[noreturn]] inline void refuse(const std::string& part, const char* parameter, const char* rule,
                                double value, const char* unit = "") {
  std::string message =
      part + ": " + parameter + " must be " + rule + ", got " + format_value(value);
  if (unit[0] != '\0') message += std::string(" ") + unit;
  throw Error(ErrorCode::invalid_argument, message);
}

// Every comparison with NaN is false, so these also refuse NaN.
inline void require_finite(const std::string& part, const char* parameter, double value,
                           const char* unit = "") {
  if (!std::isfinite(value)) refuse(part, parameter, "finite", value, unit);
}

inline void require_positive(const std::string& part, const char* parameter, double value,
                             const char* unit = "") {
  if (!(value > 0.0) || !std::isfinite(value)) refuse(part, parameter, "positive", value, unit);
}

inline void require_nonnegative(const std::string& part, const char* parameter, double value,
                                const char* unit = "") {
  if (!(value >= 0.0) || !std::isfinite(value)) {
    refuse(part, parameter, "non-negative", value, unit);
  }
}

inline void require_unit_interval(const std::string& part, const char* parameter, double value) {
  if (!(value >= 0.0 && value <= 1.0)) refuse(part, parameter, "in [0, 1]", value);
}

}  // namespace cadmus::model::disturbance_detail
