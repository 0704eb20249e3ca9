#include "cadmus/record/dat_export.hpp"

#include <cmath>
#include <limits>

#include "cadmus/model/disturbance/float32_file.hpp"
#include "cadmus/record/matlab_names.hpp"

namespace cadmus::record {

float to_float32(double v) noexcept {
  constexpr double largest = std::numeric_limits<float>::max();
  // Halfway between the largest float and 2^128: from there on, round to
  // nearest even goes to infinity (the largest float's last bit is odd).
  constexpr double overflow = largest + 0x1p103;
  if (std::isnan(v)) return std::numeric_limits<float>::quiet_NaN();
  constexpr float infinity = std::numeric_limits<float>::infinity();
  if (std::fabs(v) >= overflow) return v > 0 ? infinity : -infinity;
  if (std::fabs(v) > largest) return static_cast<float>(std::copysign(largest, v));
  return static_cast<float>(v);
}

std::vector<std::filesystem::path> export_dat(const LogReader& log,
                                              const std::filesystem::path& prefix,
                                              const ExportSelection& selection) {
  const ExportPlan plan = plan_export(log, selection);
  const std::vector<std::string> names = matlab_names(plan.names, {});
  std::vector<std::filesystem::path> files;
  std::vector<float> samples;
  for (std::size_t i = 0; i < names.size(); ++i) {
    const std::vector<double> values = planned_column(log, plan, plan.positions[i]);
    samples.resize(values.size());
    for (std::size_t k = 0; k < values.size(); ++k) samples[k] = to_float32(values[k]);
    std::filesystem::path file = prefix;
    file += "_" + names[i] + ".dat";
    model::write_float32_file(file, samples);
    files.push_back(std::move(file));
  }
  return files;
}

}  // namespace cadmus::record
