// Torque modulator output (thesis eq. 3.23, departure D6): the command passes
// unless |T*| >= T_max, then sgn(T*) T_max. Shared by envelopes A and B.
#pragma once

#include <cmath>

namespace cadmus::model {

// Symmetric in sign: the thesis compared T* (not |T*|) with T_max, which let any
// negative command through unlimited.
[[nodiscard]] inline double saturate_torque_nm(double command_nm, double limit_nm) noexcept {
  return std::abs(command_nm) >= limit_nm ? std::copysign(limit_nm, command_nm) : command_nm;
}

}  // namespace cadmus::model
