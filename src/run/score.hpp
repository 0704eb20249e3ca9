// The end-of-run score (docs/scenario-format.md, `score:`): figures such as
// the mean signal strength or the RMS tracking error, accumulated by the
// executive after every step from the plant's own values, so they cover
// every step whatever the recording keeps. Observing allocates nothing.
#pragma once

#include <string>
#include <vector>

#include "cadmus/plant/plant.hpp"
#include "scenario/scenario_spec.hpp"

namespace cadmus::run {

class ScoreFigure {
 public:
  ScoreFigure(const scenario::ScoreSpec& spec, plant::Handle value, std::string unit);

  // After a step that ended at time t.
  void observe(double t) noexcept;
  // NaN when no step fell in the window.
  [[nodiscard]] double value() const noexcept;
  [[nodiscard]] const std::string& name() const noexcept { return name_; }
  [[nodiscard]] const std::string& unit() const noexcept { return unit_; }
  // "rms of error_az from 1 s" - what the figure measures, for the printout.
  [[nodiscard]] std::string describe() const;

 private:
  std::string name_;
  std::string unit_;
  std::string variable_;
  scenario::ScoreKind kind_;
  plant::Handle handle_;
  double threshold_, from_s_, until_s_;
  double sum_ = 0.0, extreme_ = 0.0;
  long long count_ = 0;
};


}  // namespace cadmus::run
