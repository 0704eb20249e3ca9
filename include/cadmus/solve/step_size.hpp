// Checks a step or sampling time before it is used, so that a zero, negative
// or non-finite h is named at once instead of turning the state into NaN.
#pragma once

#include <cmath>
#include <string>

#include "cadmus/error.hpp"

namespace cadmus::solve {

// Throws cadmus::Error naming `what` unless h is positive and finite.
inline void require_valid_step(double h, const char* what = "step size") {
  if (!(h > 0.0) || !std::isfinite(h)) {
    throw Error(ErrorCode::invalid_argument,
                std::string(what) + " must be positive and finite, got " + std::to_string(h));
  }
}

}  // namespace cadmus::solve
