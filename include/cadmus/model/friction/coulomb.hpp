// Coulomb (dry) friction, thesis eqs. 3.24-3.25: F = F_f sgn(v), F_f = mu N.
// Linear or rotary: read N and m/s, or N m and rad/s, throughout.
#pragma once

#include "cadmus/model/friction/common.hpp"

namespace cadmus::model {

class CoulombFriction {
 public:
  // Throws cadmus::Error unless the friction force is non-negative and finite.
  explicit CoulombFriction(double friction_force_n) : friction_force_n_(friction_force_n) {
    friction_detail::require_nonnegative("Coulomb friction", "friction force", friction_force_n,
                                         "N");
  }

  // Eq. 3.25: the dry friction level from the friction coefficient and the normal load.
  [[nodiscard]] static CoulombFriction from_coefficient(double coefficient, double normal_force_n) {
    friction_detail::require_nonnegative("Coulomb friction", "friction coefficient mu",
                                         coefficient);
    friction_detail::require_nonnegative("Coulomb friction", "normal force", normal_force_n, "N");
    return CoulombFriction(coefficient * normal_force_n);
  }

  // The force opposing the motion: the equation of motion reads m a = F_applied - force_n(v).
  // Zero at exactly zero speed; what holds a body at rest is stiction (stiction.hpp).
  [[nodiscard]] double force_n(double velocity_m_s) const noexcept {
    return friction_force_n_ * friction_detail::sgn(velocity_m_s);
  }

  [[nodiscard]] double friction_force_n() const noexcept { return friction_force_n_; }

 private:
  double friction_force_n_;
};

}  // namespace cadmus::model
