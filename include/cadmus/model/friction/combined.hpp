// Combined dry, viscous and static friction, thesis eq. 3.28, with Karnopp's
// zero-velocity band [-eps, eps] standing in for "v = 0" in a simulation.
#pragma once

#include <cmath>

#include "cadmus/model/friction/common.hpp"
#include "cadmus/model/friction/coulomb.hpp"
#include "cadmus/model/friction/stiction.hpp"
#include "cadmus/model/friction/viscous.hpp"

namespace cadmus::model {

// Designated initialisers read well here: {.coulomb_force_n = 200, .stiction_force_n = 250, ...}.
struct CombinedFrictionParameters {
  double coulomb_force_n = 0.0;      // F_f, N (N m on a shaft)
  double stiction_force_n = 0.0;     // F_s >= F_f, the break-away force
  double viscous_coefficient = 0.0;  // b, N (s/m)^delta
  double viscous_exponent = 1.0;     // delta > 0
  double zero_band_m_s = 0.0;        // eps >= 0, half-width of Karnopp's band
};

// What the law decides for one evaluation. While `stuck`, force_n equals the applied
// force exactly, and the caller must hold the velocity at zero (see body_rates and
// CombinedFriction::hold_if_stuck).
struct FrictionResult {
  double force_n;  // opposes the motion: m a = F_applied - force_n
  bool stuck;
};

class CombinedFriction {
 public:
  // Throws cadmus::Error naming the parameter: negative levels or coefficient,
  // F_s < F_f, delta <= 0, eps < 0.
  explicit CombinedFriction(const CombinedFrictionParameters& p)
      : coulomb_(checked(p).coulomb_force_n),
        viscous_(p.viscous_coefficient, p.viscous_exponent),
        stiction_(p.stiction_force_n),
        zero_band_m_s_(p.zero_band_m_s) {}

  // Eq. 3.28 with |v| <= eps read as "at rest". applied_force_n is every force on the
  // body except this friction. Call it in the derivative, at every stage.
  [[nodiscard]] FrictionResult evaluate(double velocity_m_s,
                                        double applied_force_n) const noexcept {
    if (std::abs(velocity_m_s) <= zero_band_m_s_) {
      return {stiction_.force_n(applied_force_n), stiction_.holds(applied_force_n)};
    }
    return {coulomb_.force_n(velocity_m_s) + viscous_.force_n(velocity_m_s), false};
  }

  // Karnopp's rule, for a plant's pre-solve (between steps): a body found stuck has its
  // velocity state set to exactly zero, so no residual speed inside the band creeps the
  // position along. Returns the same decision as evaluate().
  FrictionResult hold_if_stuck(double& velocity_m_s, double applied_force_n) const noexcept {
    const FrictionResult r = evaluate(velocity_m_s, applied_force_n);
    if (r.stuck) velocity_m_s = 0.0;
    return r;
  }

  [[nodiscard]] const CoulombFriction& coulomb() const noexcept { return coulomb_; }
  [[nodiscard]] const ViscousFriction& viscous() const noexcept { return viscous_; }
  [[nodiscard]] const Stiction& stiction() const noexcept { return stiction_; }
  [[nodiscard]] double zero_band_m_s() const noexcept { return zero_band_m_s_; }

 private:
  // Runs before the members are built, so the message names this law, not a part of it.
  static const CombinedFrictionParameters& checked(const CombinedFrictionParameters& p) {
    constexpr const char* part = "combined friction";
    friction_detail::require_nonnegative(part, "Coulomb force", p.coulomb_force_n, "N");
    friction_detail::require_nonnegative(part, "stiction force", p.stiction_force_n, "N");
    friction_detail::require_stiction_at_least_coulomb(part, p.stiction_force_n, p.coulomb_force_n);
    friction_detail::require_nonnegative(part, "viscous coefficient b", p.viscous_coefficient);
    friction_detail::require_positive(part, "viscous exponent delta", p.viscous_exponent);
    friction_detail::require_nonnegative(part, "zero-velocity band eps", p.zero_band_m_s, "m/s");
    return p;
  }

  CoulombFriction coulomb_;
  ViscousFriction viscous_;
  Stiction stiction_;
  double zero_band_m_s_;
};

// The two rates of a body (position' and velocity') under the law's decision. A stuck
// body gets exactly 0.0 for both, not F_applied - F rounded: with the velocity held
// at zero between steps, every stage of a step then sees the same state, and the
// velocity stays exactly zero however long the body sticks.
struct BodyRates {
  double position_rate_m_s;  // dx/dt (rad/s on a shaft)
  double acceleration_m_s2;  // dv/dt (rad/s^2 on a shaft)
};

// mass_kg > 0 (inertia in kg m^2 on a shaft); not checked here, this runs in the step.
[[nodiscard]] constexpr BodyRates body_rates(const FrictionResult& friction, double velocity_m_s,
                                             double applied_force_n, double mass_kg) noexcept {
  if (friction.stuck) return {0.0, 0.0};
  return {velocity_m_s, (applied_force_n - friction.force_n) / mass_kg};
}

}  // namespace cadmus::model
