// Dead-zone backlash contact (thesis eq. 3.5, also 6.3): no force inside the gap
// |d| <= D/2, a linear spring k beyond it; optional damping only while in contact.
#pragma once

#include <algorithm>
#include <string>
#include <string_view>

#include "cadmus/model/transmission/parameter_checks.hpp"

namespace cadmus::model {

// The dead-zone law itself, in any consistent units (m and N/m along a pitch
// line or screw axis; rad and N m/rad for a torsional play):
//   F = k (d - D/2) for d > D/2,  0 for |d| <= D/2,  k (d + D/2) for d < -D/2.
// Continuous at d = +-D/2, so a stepper never sees a force jump at contact.
[[nodiscard]] constexpr double dead_zone_force(double offset, double backlash,
                                               double stiffness) noexcept {
  const double half_gap = backlash / 2;
  if (offset > half_gap) return stiffness * (offset - half_gap);
  if (offset < -half_gap) return stiffness * (offset + half_gap);
  return 0.0;
}

// The law with validated parameters, the spring energy, and optional contact
// damping c: F = k (d -+ D/2) + c d' while in contact. The sum is clamped to the
// spring's sign because a contact can push but never pull; with c = 0 (the
// default, as in the thesis) the clamp never acts and F is eq. 3.5 exactly.
class DeadZone {
 public:
  // `part` names the owner in error messages ("ball screw", "gear backlash").
  DeadZone(std::string_view part, double backlash_m, double stiffness_n_per_m,
           double damping_n_s_per_m = 0.0)
      : backlash_m_(backlash_m),
        stiffness_n_per_m_(stiffness_n_per_m),
        damping_n_s_per_m_(damping_n_s_per_m) {
    drive_checks::require_non_negative(part, "backlash", backlash_m, "m");
    drive_checks::require_non_negative(part, "contact stiffness", stiffness_n_per_m, "N/m");
    drive_checks::require_non_negative(part, "contact damping", damping_n_s_per_m, "N s/m");
  }

  [[nodiscard]] bool in_contact(double offset_m) const noexcept {
    return offset_m > backlash_m_ / 2 || offset_m < -backlash_m_ / 2;
  }

  // Contact force [N] for the offset d [m] and its rate d' [m/s].
  [[nodiscard]] double force_n(double offset_m, double offset_rate_m_s = 0.0) const noexcept {
    const double spring = dead_zone_force(offset_m, backlash_m_, stiffness_n_per_m_);
    if (damping_n_s_per_m_ == 0.0 || !in_contact(offset_m)) return spring;
    const double total = spring + damping_n_s_per_m_ * offset_rate_m_s;
    return offset_m > 0.0 ? std::max(total, 0.0) : std::min(total, 0.0);
  }

  // Energy [J] stored in the compressed contact, k (|d| - D/2)^2 / 2 outside the gap.
  [[nodiscard]] double energy_j(double offset_m) const noexcept {
    const double compression = dead_zone_force(offset_m, backlash_m_, 1.0);
    return 0.5 * stiffness_n_per_m_ * compression * compression;
  }

  [[nodiscard]] double backlash_m() const noexcept { return backlash_m_; }
  [[nodiscard]] double stiffness_n_per_m() const noexcept { return stiffness_n_per_m_; }
  [[nodiscard]] double damping_n_s_per_m() const noexcept { return damping_n_s_per_m_; }

 private:
  double backlash_m_;
  double stiffness_n_per_m_;
  double damping_n_s_per_m_;
};

}  // namespace cadmus::model
