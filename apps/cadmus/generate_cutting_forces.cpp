// Writes <name>_Fx.dat, <name>_Fy.dat and <name>_Fz.dat, each axis to its own
// file with all three scaled by one factor (departures D21-D22 in docs/sources.md,
// listing B.24), and reports the peak resultant of the float32 values written.
#include "generate_cutting_forces.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <numbers>
#include <vector>

#include "cadmus/error.hpp"
#include "cadmus/model/disturbance/cutting_force_record.hpp"
#include "cadmus/model/disturbance/float32_file.hpp"

namespace cadmus::app {
namespace {

std::vector<float> to_float32(const std::vector<double>& values) {
  std::vector<float> out(values.size());
  std::transform(values.begin(), values.end(), out.begin(),
                 [](double v) { return static_cast<float>(v); });
  return out;
}

struct Peak {
  double resultant_n = 0.0;
  std::size_t sample = 0;
};

// What the plant will see: the resultant of the rounded values.
Peak peak_resultant(const std::array<std::vector<float>, 3>& axes) {
  Peak peak;
  for (std::size_t i = 0; i < axes[0].size(); ++i) {
    const double r = std::hypot(double{axes[0][i]}, double{axes[1][i]}, double{axes[2][i]});
    if (r > peak.resultant_n) peak = {r, i};
  }
  return peak;
}

}  // namespace

int run_cutting_forces(const CuttingForcesOptions& options) {
  const model::CuttingLoad load = model::parse_cutting_load(options.load);
  model::CuttingForceSettings settings;
  settings.peak_resultant_n = model::cutting_load_peak_force_n(load);
  const auto record = model::generate_cutting_forces(settings, options.duration_s, options.step_s);

  const std::filesystem::path dir(options.out_dir);
  std::error_code error;
  std::filesystem::create_directories(dir, error);
  if (error) {
    throw Error(ErrorCode::invalid_argument, "cutting forces: cannot create output folder '" +
                                                 dir.string() + "': " + error.message());
  }
  const std::string name = options.name.empty() ? options.load : options.name;
  const std::array<std::vector<float>, 3> axes{to_float32(record.x_n), to_float32(record.y_n),
                                               to_float32(record.z_n)};
  const std::array<const char*, 3> labels{"Fx", "Fy", "Fz"};

  const auto& shape = settings.shape;
  fmt::print("Cutting forces, thesis chapter 6 (eqs. 6.15-6.17): {} load, peak resultant {} N\n",
             options.load, settings.peak_resultant_n);
  fmt::print("c = ({}, {}, {}), N_c = {}, spindle {:.0f} rpm, phi = {:.0f} deg, z at 1/{:.0f}\n",
             shape.mean_weight, shape.edge_weight, shape.eccentricity_weight, shape.cutting_edges,
             shape.spindle_speed_rad_s * 60.0 / (2.0 * std::numbers::pi),
             settings.phase_rad * 180.0 / std::numbers::pi, 1.0 / settings.z_fraction);
  fmt::print("{} samples at {} s ({} s), common scale factor {:.9f}\n", record.x_n.size(),
             options.step_s, options.duration_s, record.scale);
  for (std::size_t a = 0; a < axes.size(); ++a) {
    const auto path = dir / (name + "_" + labels[a] + ".dat");
    model::write_float32_file(path, axes[a]);
    fmt::print("wrote {} ({} float32 samples, little-endian)\n", path.string(), axes[a].size());
  }
  const Peak peak = peak_resultant(axes);
  fmt::print("peak resultant |(Fx, Fy, Fz)| = {:.4f} N at t = {:.3f} s (float32 values)\n",
             peak.resultant_n, static_cast<double>(peak.sample) * options.step_s);
  return 0;
}

}  // namespace cadmus::app
