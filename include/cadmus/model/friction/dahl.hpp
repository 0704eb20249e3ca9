// Dahl's friction model, thesis eqs. 3.29-3.31: dF/dt = sigma (1 - F/F_c sgn v)^alpha v,
// the friction force F itself being the state. Power taken with its sign (see below).
#pragma once

#include <cmath>

#include "cadmus/model/friction/common.hpp"

namespace cadmus::model {

class DahlFriction {
 public:
  // stiffness sigma in N/m (rest slope of force against displacement), Coulomb level
  // F_c in N, sharpness alpha (usually 1). All must be positive and finite.
  DahlFriction(double stiffness_n_per_m, double coulomb_force_n, double exponent = 1.0)
      : stiffness_n_per_m_(stiffness_n_per_m),
        coulomb_force_n_(coulomb_force_n),
        exponent_(exponent) {
    constexpr const char* part = "Dahl friction";
    friction_detail::require_positive(part, "stiffness sigma", stiffness_n_per_m, "N/m");
    friction_detail::require_positive(part, "Coulomb force F_c", coulomb_force_n, "N");
    friction_detail::require_positive(part, "exponent alpha", exponent);
  }

  // dF/dx of eq. 3.29 while moving in the direction of velocity_m_s. The base
  // 1 - F/F_c sgn(v) is negative when |F| exceeds F_c (a start above the Coulomb level,
  // or a step that overshoots it), where a non-integer power is undefined; the usual
  // sgn(base) |base|^alpha keeps the slope defined and still drives F back to F_c.
  [[nodiscard]] double slope_n_per_m(double force_n, double velocity_m_s) const noexcept {
    const double base = 1.0 - force_n / coulomb_force_n_ * friction_detail::sgn(velocity_m_s);
    const double shaped =
        exponent_ == 1.0 ? base : std::copysign(std::pow(std::abs(base), exponent_), base);
    return stiffness_n_per_m_ * shaped;
  }

  // Eq. 3.31: the state derivative dF/dt = (dF/dx) v. The friction force the plant
  // subtracts (m a = F_applied - F) is the state itself.
  [[nodiscard]] double force_rate_n_per_s(double force_n, double velocity_m_s) const noexcept {
    return slope_n_per_m(force_n, velocity_m_s) * velocity_m_s;
  }

  [[nodiscard]] double stiffness_n_per_m() const noexcept { return stiffness_n_per_m_; }
  [[nodiscard]] double coulomb_force_n() const noexcept { return coulomb_force_n_; }
  [[nodiscard]] double exponent() const noexcept { return exponent_; }

 private:
  double stiffness_n_per_m_;
  double coulomb_force_n_;
  double exponent_;
};

}  // namespace cadmus::model
