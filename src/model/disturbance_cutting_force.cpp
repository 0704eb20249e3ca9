// The cutting-force form (eqs. 6.15-6.17) and the three-axis record of the
// thesis's generator with departures D21-D22 of docs/sources.md (cutting_force.hpp,
// cutting_force_record.hpp).
#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "cadmus/error.hpp"
#include "cadmus/model/disturbance/checks.hpp"
#include "cadmus/model/disturbance/cutting_force.hpp"
#include "cadmus/model/disturbance/cutting_force_record.hpp"
#include "cadmus/solve/step_size.hpp"

namespace cadmus::model {
namespace {

using disturbance_detail::format_value;

constexpr const char* part = "cutting force";

void check_shape(const CuttingForceShape& s) {
  disturbance_detail::require_unit_interval(part, "c1 (mean weight)", s.mean_weight);
  disturbance_detail::require_unit_interval(part, "c2 (edge weight)", s.edge_weight);
  disturbance_detail::require_unit_interval(part, "c3 (eccentricity weight)",
                                            s.eccentricity_weight);
  // 1e-9 accepts weights typed as decimals (0.5 + 0.4 + 0.1 is not exactly 1
  // in binary for every triple) and refuses any real mistake.
  const double sum = s.mean_weight + s.edge_weight + s.eccentricity_weight;
  if (!(std::abs(sum - 1.0) <= 1e-9)) {
    throw Error(ErrorCode::invalid_argument,
                std::string(part) + ": c1 + c2 + c3 must be 1 (eq. 6.16), got " +
                    format_value(s.mean_weight) + " + " + format_value(s.edge_weight) + " + " +
                    format_value(s.eccentricity_weight) + " = " + format_value(sum));
  }
  if (s.cutting_edges < 1) {
    throw Error(ErrorCode::invalid_argument,
                std::string(part) + ": number of cutting edges N_c must be at least 1, got " +
                    std::to_string(s.cutting_edges));
  }
  disturbance_detail::require_positive(part, "spindle speed", s.spindle_speed_rad_s, "rad/s");
}

// A duration that is a whole number of steps, as a count.
std::int64_t sample_count(double duration_s, double step_s) {
  solve::require_valid_step(step_s, "cutting force record: step");
  solve::require_valid_step(duration_s, "cutting force record: duration");
  const double ratio = duration_s / step_s;
  const double n = std::round(ratio);
  if (!(n >= 1.0) || std::abs(ratio - n) > 1e-9 * n || n > 1e12) {
    throw Error(ErrorCode::invalid_argument,
                "cutting force record: duration " + format_value(duration_s) +
                    " s must be a positive whole number of steps of " + format_value(step_s) +
                    " s, got " + format_value(ratio) + " steps");
  }
  return static_cast<std::int64_t>(n);
}

}  // namespace

CuttingForceProfile::CuttingForceProfile(double peak_force_n, const CuttingForceShape& shape,
                                         double eccentricity_phase_rad)
    : peak_force_n_(peak_force_n), shape_(shape), phase_rad_(eccentricity_phase_rad) {
  disturbance_detail::require_positive(part, "peak force F_max", peak_force_n, "N");
  check_shape(shape);
  disturbance_detail::require_finite(part, "eccentricity phase", eccentricity_phase_rad, "rad");
}

double CuttingForceProfile::force_n(double time_s) const noexcept {
  const double spindle_angle_rad = shape_.spindle_speed_rad_s * time_s;
  const double edges = (std::sin(shape_.cutting_edges * spindle_angle_rad) + 1.0) / 2.0;
  const double eccentricity = (std::sin(spindle_angle_rad + phase_rad_) + 1.0) / 2.0;
  return peak_force_n_ * (shape_.mean_weight + shape_.edge_weight * edges +
                          shape_.eccentricity_weight * eccentricity);
}

double cutting_load_peak_force_n(CuttingLoad load) noexcept {
  switch (load) {
    case CuttingLoad::light:
      return 1000.0;
    case CuttingLoad::medium:
      return 2500.0;
    case CuttingLoad::heavy:
      return 4000.0;
  }
  return 0.0;
}

std::string_view cutting_load_name(CuttingLoad load) noexcept {
  switch (load) {
    case CuttingLoad::light:
      return "light";
    case CuttingLoad::medium:
      return "medium";
    case CuttingLoad::heavy:
      return "heavy";
  }
  return "unknown";
}

CuttingLoad parse_cutting_load(std::string_view name) {
  for (const auto load : {CuttingLoad::light, CuttingLoad::medium, CuttingLoad::heavy}) {
    if (name == cutting_load_name(load)) return load;
  }
  throw Error(
      ErrorCode::invalid_argument,
      "cutting force: load must be light, medium or heavy, got '" + std::string(name) + "'");
}

CuttingForceRecord generate_cutting_forces(const CuttingForceSettings& settings, double duration_s,
                                           double step_s) {
  disturbance_detail::require_positive(part, "z fraction", settings.z_fraction);
  const double f_max = settings.peak_resultant_n;
  const double quarter_turn = std::numbers::pi / 2.0;
  // x and y in quadrature: sin(w t + phi) and sin(w t + phi + 90 deg) = cos(w t + phi).
  const CuttingForceProfile x(f_max, settings.shape, settings.phase_rad);
  const CuttingForceProfile y(f_max, settings.shape, settings.phase_rad + quarter_turn);
  const CuttingForceProfile z(f_max * settings.z_fraction, settings.shape,
                              settings.phase_rad + quarter_turn);
  const std::int64_t n = sample_count(duration_s, step_s);

  CuttingForceRecord record;
  record.step_s = step_s;
  record.x_n.resize(static_cast<std::size_t>(n));
  record.y_n.resize(static_cast<std::size_t>(n));
  record.z_n.resize(static_cast<std::size_t>(n));
  double peak = 0.0;  // of the unscaled forms
  for (std::int64_t k = 0; k < n; ++k) {
    const double t = static_cast<double>(k) * step_s;
    const auto i = static_cast<std::size_t>(k);
    record.x_n[i] = x.force_n(t);
    record.y_n[i] = y.force_n(t);
    record.z_n[i] = z.force_n(t);
    peak = std::max(peak, std::hypot(record.x_n[i], record.y_n[i], record.z_n[i]));
  }
  // One factor for all three axes keeps the direction of the resultant; the
  // thesis's script (B.24) scaled x alone.
  record.scale = f_max / peak;
  for (auto* axis : {&record.x_n, &record.y_n, &record.z_n}) {
    for (double& f : *axis) f *= record.scale;
  }
  // Rescaled samples are rounded again, so the peak is looked up afresh.
  record.peak_resultant_n = 0.0;
  for (std::size_t i = 0; i < record.x_n.size(); ++i) {
    const double resultant = std::hypot(record.x_n[i], record.y_n[i], record.z_n[i]);
    if (resultant > record.peak_resultant_n) {
      record.peak_resultant_n = resultant;
      record.peak_step = static_cast<std::int64_t>(i);
    }
  }
  return record;
}

}  // namespace cadmus::model
