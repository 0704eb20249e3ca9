// Viscous friction with an exponent, thesis eq. 3.26: F = b |v|^delta sgn(v),
// delta > 0 (1 is linear; the CNC axes of thesis chapter 6 use 2/3).
#pragma once

#include <cmath>

#include "cadmus/model/friction/common.hpp"

namespace cadmus::model {

class ViscousFriction {
 public:
  // coefficient b in N (s/m)^delta (N m (s/rad)^delta for a shaft), exponent delta > 0.
  explicit ViscousFriction(double coefficient, double exponent = 1.0)
      : coefficient_(coefficient), exponent_(exponent) {
    friction_detail::require_nonnegative("viscous friction", "coefficient b", coefficient);
    friction_detail::require_positive("viscous friction", "exponent delta", exponent);
  }

  // The force opposing the motion (m a = F_applied - force_n(v)); odd in v.
  [[nodiscard]] double force_n(double velocity_m_s) const noexcept {
    const double speed = std::abs(velocity_m_s);
    // delta = 1 is by far the common case; skip pow there, it is also exact.
    const double magnitude = exponent_ == 1.0 ? speed : std::pow(speed, exponent_);
    return std::copysign(coefficient_ * magnitude, velocity_m_s);
  }

  [[nodiscard]] double coefficient() const noexcept { return coefficient_; }
  [[nodiscard]] double exponent() const noexcept { return exponent_; }

 private:
  double coefficient_;
  double exponent_;
};

}  // namespace cadmus::model
