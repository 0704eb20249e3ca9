// Haessig-Friedland bristle friction, thesis eq. 3.32: F = sum_i sigma0 (x - b_i); a bond
// stretched to |x - b_i| >= delta_s breaks and re-forms at a random offset (seeded RNG).
#pragma once

#include <cmath>
#include <cstdint>
#include <random>
#include <span>
#include <string>
#include <vector>

#include "cadmus/model/friction/common.hpp"

namespace cadmus::model {

// The bonds are discrete state that the steppers cannot integrate: they change only in
// update(), which the plant calls between steps (post-solve). During a step the bonds
// are fixed and force_n(x) is a linear spring of stiffness N sigma0, so a bristle may be
// stretched past delta_s by at most the distance moved in one step.
class BristleFriction {
 public:
  // bristle_count N >= 1, stiffness sigma0 per bristle in N/m, break deflection delta_s in m.
  // All bristles start relaxed (bonded at initial_position_m, zero force); the only
  // allocation is here.
  BristleFriction(int bristle_count, double stiffness_n_per_m, double break_deflection_m,
                  std::uint64_t seed, double initial_position_m = 0.0)
      : deflections_m_(checked_count(bristle_count), 0.0),
        stiffness_n_per_m_(stiffness_n_per_m),
        break_deflection_m_(break_deflection_m),
        reference_position_m_(initial_position_m),
        rng_(seed) {
    constexpr const char* part = "bristle friction";
    friction_detail::require_positive(part, "bristle stiffness sigma0", stiffness_n_per_m, "N/m");
    friction_detail::require_positive(part, "break deflection delta_s", break_deflection_m, "m");
    if (!std::isfinite(initial_position_m)) {
      friction_detail::refuse(part, "initial position", "finite", initial_position_m, "m");
    }
  }

  // Moves the contact to position_m, breaks every bond now stretched to |x - b_i| >= delta_s
  // and re-bonds it at x + u, u uniform in (-delta_s, delta_s). No allocation.
  void update(double position_m) noexcept {
    const double moved_m = position_m - reference_position_m_;
    double sum_m = 0.0;
    for (double& s : deflections_m_) {
      s += moved_m;
      if (std::abs(s) >= break_deflection_m_) {
        s = -random_offset_m();  // deflection x - b for b = x + u
        ++break_count_;
      }
      sum_m += s;
    }
    deflection_sum_m_ = sum_m;  // summed afresh each time, so rounding cannot accumulate
    reference_position_m_ = position_m;
  }

  // Eq. 3.32 at position_m with the bonds of the last update: sigma0 sum (x - b_i).
  // Opposes the motion: m a = F_applied - force_n(x). O(1): bonds are kept as deflections
  // relative to the last update position, which also keeps the precision independent
  // of how far the contact has travelled.
  [[nodiscard]] double force_n(double position_m) const noexcept {
    const double n = static_cast<double>(deflections_m_.size());
    return stiffness_n_per_m_ * (n * (position_m - reference_position_m_) + deflection_sum_m_);
  }

  // Largest |force_n(x)| right after update(x): every bristle at its break deflection.
  [[nodiscard]] double max_force_n() const noexcept {
    return static_cast<double>(deflections_m_.size()) * stiffness_n_per_m_ * break_deflection_m_;
  }

  // x_ref - b_i for each bristle, x_ref = reference_position_m() (the last update).
  [[nodiscard]] std::span<const double> deflections_m() const noexcept { return deflections_m_; }
  [[nodiscard]] double reference_position_m() const noexcept { return reference_position_m_; }
  [[nodiscard]] std::uint64_t break_count() const noexcept { return break_count_; }
  [[nodiscard]] int bristle_count() const noexcept {
    return static_cast<int>(deflections_m_.size());
  }

 private:
  static std::size_t checked_count(int bristle_count) {
    if (bristle_count < 1) {
      throw Error(ErrorCode::invalid_argument,
                  "bristle friction: bristle count N must be at least 1, got " +
                      std::to_string(bristle_count));
    }
    return static_cast<std::size_t>(bristle_count);
  }

  // Built from the raw 64-bit engine output, whose sequence the standard fixes, rather
  // than std::uniform_real_distribution, whose algorithm differs between libraries: the
  // same seed then gives the same run everywhere. 53 random bits, centred in their
  // interval, give r in (0, 1) and so |u| < delta_s strictly.
  double random_offset_m() noexcept {
    const double r = (static_cast<double>(rng_() >> 11) + 0.5) * 0x1.0p-53;
    return break_deflection_m_ * (2.0 * r - 1.0);
  }

  std::vector<double> deflections_m_;
  double stiffness_n_per_m_;
  double break_deflection_m_;
  double reference_position_m_;
  double deflection_sum_m_ = 0.0;
  std::uint64_t break_count_ = 0;
  std::mt19937_64 rng_;
};

}  // namespace cadmus::model
