// A train of rectangular pulses switched on at a start time: the spindle's
// intermittent cutting torque of thesis chapter 5 (thesis Fig. 5.4) and the like.
#pragma once

#include <cmath>
#include <cstdint>
#include <string>

#include "cadmus/model/disturbance/checks.hpp"
#include "cadmus/model/disturbance/disturbance_source.hpp"

namespace cadmus::model {

struct PulseTrainSpec {
  double amplitude = 0.0;  // value while a pulse is on, in the disturbance's unit
  double period_s = 1.0;   // T > 0, from the start of one pulse to the next
  double duty = 0.5;       // fraction of T the pulse is on, in [0, 1]
  double start_s = 0.0;    // the first pulse's leading edge; zero before it
};

// Step k is on when t = k h lies in [start + n T, start + n T + duty T) for
// an integer n >= 0. The test runs in units of steps with a tolerance of 1e-6
// step, so edges given in decimal seconds (0.1 s, 8 s) fall on the step they
// name despite binary rounding: at h = 1 ms, start 8 s, T = 0.25 s, duty 0.4,
// steps 8000-8099 are on, 8100-8249 off, 8250 on again. The tolerance holds
// while k stays below about 1e9 (11 days at 1 ms).
class PulseTrain final : public DisturbanceSource {
 public:
  // Throws cadmus::Error unless the period is positive, the duty in [0, 1]
  // and amplitude and start finite.
  PulseTrain(const PulseTrainSpec& spec, double step_s)
      : DisturbanceSource(step_s),
        spec_(spec),
        start_steps_(spec.start_s / step_s),
        period_steps_(spec.period_s / step_s),
        on_steps_(spec.duty * spec.period_s / step_s) {
    using namespace disturbance_detail;
    require_finite("pulse train", "amplitude", spec.amplitude);
    require_positive("pulse train", "period", spec.period_s, "s");
    require_unit_interval("pulse train", "duty", spec.duty);
    require_finite("pulse train", "start time", spec.start_s, "s");
  }

  [[nodiscard]] double sample(std::int64_t step) noexcept override {
    return is_on(step) ? spec_.amplitude : 0.0;
  }

  [[nodiscard]] bool is_on(std::int64_t step) const noexcept {
    const double since_start = static_cast<double>(step) - start_steps_;
    if (since_start < -edge_tolerance_steps) return false;
    // The two ends exactly, without trusting the rounding of the phase.
    if (spec_.duty == 0.0) return false;
    if (spec_.duty == 1.0) return true;
    const double cycles = std::floor((since_start + edge_tolerance_steps) / period_steps_);
    const double phase = since_start - cycles * period_steps_;
    return phase < on_steps_ - edge_tolerance_steps;
  }

  [[nodiscard]] const PulseTrainSpec& spec() const noexcept { return spec_; }

 private:
  // Far below one step and far above the rounding of k - start/h for k < 1e9.
  static constexpr double edge_tolerance_steps = 1e-6;

  PulseTrainSpec spec_;
  double start_steps_;
  double period_steps_;
  double on_steps_;
};

}  // namespace cadmus::model
