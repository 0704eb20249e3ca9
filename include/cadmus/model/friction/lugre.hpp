// LuGre friction (Canudas de Wit et al.), thesis eqs. 3.36-3.42: mean bristle deflection z,
// dz/dt = v - sigma0 |v| z / g(v), F = sigma0 z + sigma1(v) dz/dt + f(v).
#pragma once

#include <cmath>
#include <limits>

#include "cadmus/model/friction/common.hpp"

namespace cadmus::model {

// Designated initialisers read well here: {.stiffness_n_per_m = 1e7, ...}.
struct LuGreParameters {
  double stiffness_n_per_m = 0.0;      // sigma0 > 0, bristle stiffness
  double damping_n_s_per_m = 0.0;      // sigma1 >= 0, bristle damping at rest
  double viscous_n_s_per_m = 0.0;      // alpha2 >= 0, f(v) = alpha2 v
  double coulomb_force_n = 0.0;        // alpha0 > 0, g at high speed
  double stiction_force_n = 0.0;       // alpha0 + alpha1 >= alpha0, g at rest
  double stribeck_velocity_m_s = 0.0;  // v0 > 0
  // vd > 0 in sigma1(v) = sigma1 exp(-(v/vd)^2); the default infinity keeps sigma1 constant.
  double damping_velocity_m_s = std::numeric_limits<double>::infinity();
};

class LuGreFriction {
 public:
  // Throws cadmus::Error naming the parameter for any value outside the ranges above.
  explicit LuGreFriction(const LuGreParameters& p)
      : sigma0_(p.stiffness_n_per_m),
        sigma1_(p.damping_n_s_per_m),
        alpha2_(p.viscous_n_s_per_m),
        alpha0_(p.coulomb_force_n),
        alpha1_(p.stiction_force_n - p.coulomb_force_n),
        v0_(p.stribeck_velocity_m_s),
        vd_(p.damping_velocity_m_s) {
    constexpr const char* part = "LuGre friction";
    friction_detail::require_positive(part, "stiffness sigma0", p.stiffness_n_per_m, "N/m");
    friction_detail::require_nonnegative(part, "damping sigma1", p.damping_n_s_per_m, "N s/m");
    friction_detail::require_nonnegative(part, "viscous coefficient alpha2", p.viscous_n_s_per_m,
                                         "N s/m");
    // g(v) divides the deflection rate, so the Coulomb level must be strictly positive.
    friction_detail::require_positive(part, "Coulomb force alpha0", p.coulomb_force_n, "N");
    friction_detail::require_stiction_at_least_coulomb(part, p.stiction_force_n, p.coulomb_force_n);
    friction_detail::require_positive(part, "Stribeck velocity v0", p.stribeck_velocity_m_s, "m/s");
    if (!(p.damping_velocity_m_s > 0.0)) {
      friction_detail::refuse(part, "damping velocity vd", "positive (or infinite)",
                              p.damping_velocity_m_s, "m/s");
    }
  }

  // Eq. 3.38: the Stribeck curve, a force falling from alpha0 + alpha1 at rest to alpha0.
  [[nodiscard]] double stribeck_force_n(double velocity_m_s) const noexcept {
    const double r = velocity_m_s / v0_;
    return alpha0_ + alpha1_ * std::exp(-r * r);
  }

  // Eq. 3.40: damping that fades with speed (constant when vd is infinite).
  [[nodiscard]] double damping_n_s_per_m(double velocity_m_s) const noexcept {
    const double r = velocity_m_s / vd_;
    return sigma1_ * std::exp(-r * r);
  }

  // Eq. 3.36: the state derivative.
  [[nodiscard]] double deflection_rate_m_s(double deflection_m,
                                           double velocity_m_s) const noexcept {
    return velocity_m_s -
           sigma0_ * std::abs(velocity_m_s) * deflection_m / stribeck_force_n(velocity_m_s);
  }

  // Eqs. 3.37 and 3.39: the force opposing the motion, m a = F_applied - force_n(z, v).
  [[nodiscard]] double force_n(double deflection_m, double velocity_m_s) const noexcept {
    return sigma0_ * deflection_m +
           damping_n_s_per_m(velocity_m_s) * deflection_rate_m_s(deflection_m, velocity_m_s) +
           alpha2_ * velocity_m_s;
  }

  // Where dz/dt = 0 at constant v: z = g(v) sgn(v) / sigma0 (a plant may start from it).
  [[nodiscard]] double steady_state_deflection_m(double velocity_m_s) const noexcept {
    return stribeck_force_n(velocity_m_s) * friction_detail::sgn(velocity_m_s) / sigma0_;
  }

  // Eq. 3.42: F = g(v) sgn(v) + f(v) once z has settled at constant speed.
  [[nodiscard]] double steady_state_force_n(double velocity_m_s) const noexcept {
    return stribeck_force_n(velocity_m_s) * friction_detail::sgn(velocity_m_s) +
           alpha2_ * velocity_m_s;
  }

  [[nodiscard]] double stiffness_n_per_m() const noexcept { return sigma0_; }

 private:
  double sigma0_, sigma1_, alpha2_, alpha0_, alpha1_, v0_, vd_;
};

}  // namespace cadmus::model
