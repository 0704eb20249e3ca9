// Haessig-Friedland reset-integrator friction, thesis eqs. 3.33-3.35: a strain state z
// that stops growing at +-z0, F = (1 + a(z)) sigma0(v) z + sigma1 dz/dt.
#pragma once

#include <algorithm>
#include <cmath>
#include <type_traits>
#include <utility>

#include "cadmus/model/friction/common.hpp"

namespace cadmus::model {

// sigma0(v) when it does not depend on the velocity. Implicit from a number on purpose,
// so that a plain stiffness can be passed where the model takes a function of v.
struct ConstantStiffness {
  constexpr ConstantStiffness(double value_n_per_m) noexcept : stiffness_n_per_m(value_n_per_m) {}
  constexpr double operator()(double /*velocity_m_s*/) const noexcept { return stiffness_n_per_m; }
  double stiffness_n_per_m;
};

// StiffnessFn: any callable double(double velocity_m_s) giving sigma0(v) in N/m, the
// sliding friction being sigma0(v) z0 (a Stribeck curve if it falls with speed). It is
// stored by value and called in the step: pass a lambda or a std::function built once.
template <class StiffnessFn = ConstantStiffness>
requires std::is_invocable_r_v<double, const StiffnessFn&, double>
class ResetIntegratorFriction {
  static constexpr bool nothrow = std::is_nothrow_invocable_v<const StiffnessFn&, double>;

 public:
  // damping sigma1 >= 0 in N s/m, stiction gain a >= 0 (break-away force is (1 + a) times
  // the sliding one), rupture deflection z0 > 0 in m. A constant sigma0 must be positive.
  ResetIntegratorFriction(StiffnessFn stiffness, double damping_n_s_per_m, double stiction_gain,
                          double rupture_deflection_m)
      : stiffness_(std::move(stiffness)),
        damping_n_s_per_m_(damping_n_s_per_m),
        stiction_gain_(stiction_gain),
        rupture_deflection_m_(rupture_deflection_m) {
    constexpr const char* part = "reset integrator friction";
    if constexpr (std::is_same_v<StiffnessFn, ConstantStiffness>) {
      friction_detail::require_positive(part, "stiffness sigma0", stiffness_.stiffness_n_per_m,
                                        "N/m");
    }
    friction_detail::require_nonnegative(part, "damping sigma1", damping_n_s_per_m, "N s/m");
    friction_detail::require_nonnegative(part, "stiction gain a", stiction_gain);
    friction_detail::require_positive(part, "rupture deflection z0", rupture_deflection_m, "m");
  }

  // Eq. 3.33: the state derivative. The strain follows the motion until it reaches z0 in
  // the direction of motion, then stays (the "reset" that replaces breaking bristles).
  [[nodiscard]] double deflection_rate_m_s(double deflection_m,
                                           double velocity_m_s) const noexcept {
    const bool saturated = (velocity_m_s > 0.0 && deflection_m >= rupture_deflection_m_) ||
                           (velocity_m_s < 0.0 && deflection_m <= -rupture_deflection_m_);
    return saturated ? 0.0 : velocity_m_s;
  }

  // Eqs. 3.34-3.35: the force opposing the motion, m a = F_applied - force_n(z, v).
  [[nodiscard]] double force_n(double deflection_m, double velocity_m_s) const noexcept(nothrow) {
    const double gain = std::abs(deflection_m) < rupture_deflection_m_ ? 1.0 + stiction_gain_ : 1.0;
    return gain * stiffness_(velocity_m_s) * deflection_m +
           damping_n_s_per_m_ * deflection_rate_m_s(deflection_m, velocity_m_s);
  }

  // An explicit step can carry z past z0 by up to h |v| before eq. 3.33 stops it; a plant
  // that wants the strain exactly on the limit applies this to the state between steps.
  [[nodiscard]] double clamp_deflection_m(double deflection_m) const noexcept {
    return std::clamp(deflection_m, -rupture_deflection_m_, rupture_deflection_m_);
  }

  [[nodiscard]] double stiffness_n_per_m(double velocity_m_s) const noexcept(nothrow) {
    return stiffness_(velocity_m_s);
  }
  [[nodiscard]] double damping_n_s_per_m() const noexcept { return damping_n_s_per_m_; }
  [[nodiscard]] double stiction_gain() const noexcept { return stiction_gain_; }
  [[nodiscard]] double rupture_deflection_m() const noexcept { return rupture_deflection_m_; }

 private:
  StiffnessFn stiffness_;
  double damping_n_s_per_m_;
  double stiction_gain_;
  double rupture_deflection_m_;
};

// A plain number for sigma0 selects the constant stiffness.
ResetIntegratorFriction(double, double, double, double)->ResetIntegratorFriction<ConstantStiffness>;

}  // namespace cadmus::model
