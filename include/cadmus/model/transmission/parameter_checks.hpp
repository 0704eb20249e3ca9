// Construction-time checks shared by the drive-train models (transmissions and
// motor envelopes): each throws cadmus::Error naming the part, the parameter and the value.
#pragma once

#include <charconv>
#include <cmath>
#include <string>
#include <string_view>

#include "cadmus/error.hpp"

namespace cadmus::model::drive_checks {

// Shortest text that reads back as the same double ("1.2", not "1.200000"),
// so a message shows the value the caller actually passed.
inline std::string format_value(double value) {
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  return std::string(buffer, result.ptr);
}

[[noreturn]] inline void reject(std::string_view part, std::string_view parameter,
                                std::string_view rule, double value, std::string_view unit) {
  std::string message;
  message.append(part).append(": ").append(parameter).append(" must be ").append(rule);
  message.append(", got ").append(format_value(value));
  if (!unit.empty()) message.append(" ").append(unit);
  throw Error(ErrorCode::invalid_argument, message);
}

// Each check returns the value it passed, so a constructor can check in its
// member initialisers before anything is built from the value.

// Radii, leads, inertias of a real body: strictly positive and finite.
inline double require_positive(std::string_view part, std::string_view parameter, double value,
                               std::string_view unit) {
  if (!(value > 0.0) || !std::isfinite(value)) reject(part, parameter, "positive", value, unit);
  return value;
}

// Backlash, stiffness, damping, masses that may be absent: zero allowed, NaN not.
inline double require_non_negative(std::string_view part, std::string_view parameter, double value,
                                   std::string_view unit) {
  if (!(value >= 0.0) || !std::isfinite(value)) {
    reject(part, parameter, "non-negative", value, unit);
  }
  return value;
}

// A slope that may only fall (a torque that drops with speed): zero allowed.
inline double require_non_positive(std::string_view part, std::string_view parameter, double value,
                                   std::string_view unit) {
  if (!(value <= 0.0) || !std::isfinite(value)) {
    reject(part, parameter, "zero or negative", value, unit);
  }
  return value;
}

// An efficiency is a fraction of the input power that arrives: (0, 1].
inline double require_efficiency(std::string_view part, double value) {
  if (!(value > 0.0 && value <= 1.0)) reject(part, "efficiency", "in (0, 1]", value, "");
  return value;
}

}  // namespace cadmus::model::drive_checks
