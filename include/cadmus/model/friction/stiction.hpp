// Stiction of a body at rest, thesis eq. 3.27: F = F_tot while |F_tot| < F_s,
// else F_s sgn(F_tot) (the thesis omits the sign). Valid only at rest.
#pragma once

#include <cmath>

#include "cadmus/model/friction/common.hpp"

namespace cadmus::model {

class Stiction {
 public:
  // Throws cadmus::Error unless the stiction (break-away) force is non-negative and finite.
  explicit Stiction(double stiction_force_n) : stiction_force_n_(stiction_force_n) {
    friction_detail::require_nonnegative("stiction", "stiction force", stiction_force_n, "N");
  }

  // True while the applied force cannot break the body loose.
  [[nodiscard]] bool holds(double applied_force_n) const noexcept {
    return std::abs(applied_force_n) < stiction_force_n_;
  }

  // The force opposing the applied force F_tot on a body at rest: all of it while it
  // holds (net force exactly zero), the break-away level beyond.
  [[nodiscard]] double force_n(double applied_force_n) const noexcept {
    return holds(applied_force_n) ? applied_force_n
                                  : std::copysign(stiction_force_n_, applied_force_n);
  }

  [[nodiscard]] double stiction_force_n() const noexcept { return stiction_force_n_; }

 private:
  double stiction_force_n_;
};

}  // namespace cadmus::model
