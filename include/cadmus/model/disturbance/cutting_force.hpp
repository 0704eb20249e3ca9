// The milling cutting-force form of thesis eqs. 6.15-6.17 (thesis chapter 6):
// F*(t) = F_max (c1 + c2 (sin(N_c w t) + 1)/2 + c3 (sin(w t + phi) + 1)/2).
#pragma once

#include <numbers>

namespace cadmus::model {

// c1 + c2 + c3 = 1 with each in [0, 1] (eqs. 6.16-6.17), so F* stays in
// [c1 F_max, F_max]. Defaults are the thesis generator's (listing B.24).
struct CuttingForceShape {
  double mean_weight = 0.5;          // c1, the steady part (feed)
  double edge_weight = 0.4;          // c2, the N_c-th harmonic (edges engaging, chip removal)
  double eccentricity_weight = 0.1;  // c3, the first harmonic (tool eccentricity)
  int cutting_edges = 4;             // N_c >= 1
  double spindle_speed_rad_s = 150.0 * 2.0 * std::numbers::pi / 60.0;  // w, 150 rpm
};

// One axis's force magnitude before the feed-direction rule (eq. 6.18,
// feed_direction.hpp) gives it a sign. `eccentricity_phase_rad` is phi, the
// angle between the first edge and the eccentricity; the generator gives each
// axis its own (cutting_force_record.hpp).
class CuttingForceProfile {
 public:
  // Throws cadmus::Error unless peak_force_n > 0, every weight is in [0, 1],
  // the weights sum to 1 within 1e-9, N_c >= 1, w > 0 and phi is finite.
  CuttingForceProfile(double peak_force_n, const CuttingForceShape& shape,
                      double eccentricity_phase_rad);

  // F*(t) of eq. 6.15 [N].
  [[nodiscard]] double force_n(double time_s) const noexcept;

  [[nodiscard]] double peak_force_n() const noexcept { return peak_force_n_; }
  [[nodiscard]] const CuttingForceShape& shape() const noexcept { return shape_; }
  [[nodiscard]] double eccentricity_phase_rad() const noexcept { return phase_rad_; }

 private:
  double peak_force_n_;
  CuttingForceShape shape_;
  double phase_rad_;
};

}  // namespace cadmus::model
