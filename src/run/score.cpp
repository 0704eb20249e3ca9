#include "score.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace cadmus::run {

using scenario::ScoreKind;

ScoreFigure::ScoreFigure(const scenario::ScoreSpec& spec, plant::Handle value, std::string unit)
    : name_(spec.name), unit_(std::move(unit)), variable_(spec.variable.text()), kind_(spec.kind),
      handle_(value), threshold_(spec.threshold), from_s_(spec.from_s), until_s_(spec.until_s) {}

void ScoreFigure::observe(double t) noexcept {
  // A step's end time is k h, rounded: a small tolerance keeps `from: 1`
  // from missing the step that ends at 1 s.
  constexpr double slack = 1e-9;
  if (t < from_s_ - slack || t > until_s_ + slack) return;
  const double v = handle_.get();
  switch (kind_) {
    case ScoreKind::mean: sum_ += v; break;
    case ScoreKind::rms: sum_ += v * v; break;
    case ScoreKind::max_abs: extreme_ = std::max(extreme_, std::abs(v)); break;
    case ScoreKind::max: extreme_ = count_ == 0 ? v : std::max(extreme_, v); break;
    case ScoreKind::min: extreme_ = count_ == 0 ? v : std::min(extreme_, v); break;
    case ScoreKind::fraction_above: sum_ += v > threshold_ ? 1.0 : 0.0; break;
    case ScoreKind::fraction_below: sum_ += v < threshold_ ? 1.0 : 0.0; break;
  }
  ++count_;
}

double ScoreFigure::value() const noexcept {
  if (count_ == 0) return std::numeric_limits<double>::quiet_NaN();
  const double n = static_cast<double>(count_);
  switch (kind_) {
    case ScoreKind::mean:
    case ScoreKind::fraction_above:
    case ScoreKind::fraction_below: return sum_ / n;
    case ScoreKind::rms: return std::sqrt(sum_ / n);
    case ScoreKind::max_abs:
    case ScoreKind::max:
    case ScoreKind::min: return extreme_;
  }
  return std::numeric_limits<double>::quiet_NaN();
}

std::string ScoreFigure::describe() const {
  std::string what;
  switch (kind_) {
    case ScoreKind::mean: what = "mean of " + variable_; break;
    case ScoreKind::rms: what = "rms of " + variable_; break;
    case ScoreKind::max_abs: what = "largest |" + variable_ + "|"; break;
    case ScoreKind::max: what = "largest " + variable_; break;
    case ScoreKind::min: what = "smallest " + variable_; break;
    case ScoreKind::fraction_above: what = fmt::format("fraction of steps with {} > {:g}", variable_, threshold_); break;
    case ScoreKind::fraction_below: what = fmt::format("fraction of steps with {} < {:g}", variable_, threshold_); break;
  }
  if (from_s_ > 0.0) what += fmt::format(" from {:g} s", from_s_);
  if (std::isfinite(until_s_)) what += fmt::format(" until {:g} s", until_s_);
  return what;
}

}  // namespace cadmus::run
