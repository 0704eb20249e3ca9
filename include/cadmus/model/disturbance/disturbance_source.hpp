// The one interface every disturbance source offers (thesis section 6.3.1): a value
// sampled once per solver step by the step index k, at simulated time k h.
#pragma once

#include <cstdint>

#include "cadmus/solve/step_size.hpp"

namespace cadmus::model {

// A plant's executive asks each source for sample(k) once per step and holds
// the value over the step (zero-order hold, thesis section 3.4). Time is always
// k * step_s(), never an accumulated sum. The sources in this folder are pure
// functions of k: repeated or out-of-order calls with the same k give the same
// value, so an executive that re-samples a step (a retry, a monitor) is safe.
class DisturbanceSource {
 public:
  virtual ~DisturbanceSource() = default;

  // The disturbance at step k (time k * step_s()), in the source's own unit
  // (N, N m, ...). Never allocates, locks or does I/O.
  [[nodiscard]] virtual double sample(std::int64_t step) noexcept = 0;

  // The solver step h the source was built for [s].
  [[nodiscard]] double step_s() const noexcept { return step_s_; }

  // Simulated time of step k [s]: k h, one rounding however large k is.
  [[nodiscard]] double time_s(std::int64_t step) const noexcept {
    return static_cast<double>(step) * step_s_;
  }

 protected:
  // Throws cadmus::Error unless h is positive and finite.
  explicit DisturbanceSource(double step_s) : step_s_(step_s) {
    solve::require_valid_step(step_s, "disturbance source: step");
  }
  DisturbanceSource(const DisturbanceSource&) = default;
  DisturbanceSource(DisturbanceSource&&) = default;
  DisturbanceSource& operator=(const DisturbanceSource&) = default;
  DisturbanceSource& operator=(DisturbanceSource&&) = default;

 private:
  double step_s_;
};

}  // namespace cadmus::model
