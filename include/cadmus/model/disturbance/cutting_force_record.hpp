// The three-axis cutting-force record of the thesis's generator (listing B.24,
// eqs. 6.15-6.17), with departures D21-D22 of docs/sources.md: all axes scaled, each kept apart.
#pragma once

#include <cstdint>
#include <numbers>
#include <string_view>
#include <vector>

#include "cadmus/model/disturbance/cutting_force.hpp"

namespace cadmus::model {

// The thesis's three scenarios (section 6.2.2), by the peak resultant force.
enum class CuttingLoad { light, medium, heavy };

// 1000, 2500 and 4000 N.
[[nodiscard]] double cutting_load_peak_force_n(CuttingLoad load) noexcept;
[[nodiscard]] std::string_view cutting_load_name(CuttingLoad load) noexcept;
// "light", "medium" or "heavy"; throws cadmus::Error for anything else.
[[nodiscard]] CuttingLoad parse_cutting_load(std::string_view name);

// Before scaling, x and y have amplitude F_max and z F_max * z_fraction; the
// eccentricity terms are sin(w t + phi) on x, cos(w t + phi) = sin(w t + phi +
// 90 deg) on y (x and y in quadrature) and sin(w t + phi + 90 deg) on z. The
// N_c-th harmonic sin(N_c w t) is common to all three. Defaults: the script's.
struct CuttingForceSettings {
  double peak_resultant_n = 1000.0;  // F_max: the record's peak |(Fx, Fy, Fz)|
  CuttingForceShape shape{};
  double phase_rad = 10.0 * std::numbers::pi / 180.0;  // phi
  double z_fraction = 0.1;                             // z amplitude / x amplitude, > 0
};

// Sample k is t = k h, k = 0 .. n-1 with n = duration / h (a whole number):
// a record of 30 s at 1 ms is 30000 samples and, at 150 rpm (75 turns), repeats
// seamlessly. The three axes are multiplied by one factor `scale` so that the
// largest resultant over the samples is F_max.
struct CuttingForceRecord {
  std::vector<double> x_n, y_n, z_n;
  double scale = 1.0;             // F_max / peak resultant of the unscaled forms
  double peak_resultant_n = 0.0;  // after scaling: F_max to rounding
  std::int64_t peak_step = 0;     // the sample where it occurs
  double step_s = 0.0;
};

// Throws cadmus::Error for bad settings (those of CuttingForceProfile, and
// a z_fraction that is not positive), a step that is not positive, or a duration that
// is not a positive whole number of steps (within 1e-9 relative).
[[nodiscard]] CuttingForceRecord generate_cutting_forces(const CuttingForceSettings& settings,
                                                         double duration_s, double step_s);

}  // namespace cadmus::model
