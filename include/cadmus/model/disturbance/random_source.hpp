// Pseudo-random disturbances (thesis section 6.3.1: "a pseudo-random generator with
// mean, minimum, maximum and distribution"): uniform, normal, truncated normal.
#pragma once

#include <cstdint>
#include <limits>

#include "cadmus/model/disturbance/disturbance_source.hpp"

namespace cadmus::model {

enum class RandomDistribution {
  uniform,           // on [minimum, maximum]; its mean is the midpoint
  normal,            // mean, standard deviation; unbounded
  truncated_normal,  // a normal(mean, sd) restricted to [minimum, maximum]
};

// Designated initialisers read well here:
// {.distribution = RandomDistribution::truncated_normal, .mean = 0, .minimum = -1,
//  .maximum = 2, .standard_deviation = 1, .seed = 42, .stream = 3}.
struct RandomSpec {
  RandomDistribution distribution = RandomDistribution::uniform;
  // normal and truncated normal: the location of the (parent) normal, required.
  // The truncated distribution's own mean differs unless the window is
  // symmetric about it; see RandomSource::expected_mean(). uniform: optional
  // (NaN = not given); if given it must be the midpoint of [minimum, maximum].
  double mean = std::numeric_limits<double>::quiet_NaN();
  double minimum = -std::numeric_limits<double>::infinity();  // uniform, truncated normal
  double maximum = std::numeric_limits<double>::infinity();   // uniform, truncated normal
  double standard_deviation = 0.0;  // normal (>= 0), truncated normal (> 0)
  std::uint64_t seed = 0;           // the run's seed
  std::uint64_t stream = 0;         // one id per source, so sources are independent
};

// sample(k) is random access: a pure function of (seed, stream, k), computed
// by inversion from one counter-based uniform (counter_random.hpp). Any order
// of calls, and any number of repeats of the same k, give the same values; the
// same spec gives the same sequence on every machine with IEEE doubles and a
// correctly behaving std::log / std::erfc.
class RandomSource final : public DisturbanceSource {
 public:
  // Throws cadmus::Error (invalid_argument) for: minimum > maximum, a negative
  // standard deviation (zero for a truncated normal), a missing or non-finite
  // mean, non-finite bounds of a uniform, finite bounds on a plain normal
  // (that is a truncated normal), an inconsistent uniform mean, or a truncated
  // window holding no probability in double precision.
  RandomSource(const RandomSpec& spec, double step_s);

  [[nodiscard]] double sample(std::int64_t step) noexcept override;

  // The mean and standard deviation of the distribution actually sampled
  // (for a truncated normal, the truncated distribution's).
  [[nodiscard]] double expected_mean() const noexcept { return expected_mean_; }
  [[nodiscard]] double expected_standard_deviation() const noexcept { return expected_sd_; }
  [[nodiscard]] const RandomSpec& spec() const noexcept { return spec_; }

 private:
  RandomSpec spec_;
  std::uint64_t key_;
  // Inversion x = offset + scale * Phi^-1(p_low + p_width u) for the normals,
  // x = offset + scale * u for the uniform.
  double offset_ = 0.0;
  double scale_ = 1.0;
  double p_low_ = 0.0;
  double p_width_ = 1.0;
  double expected_mean_ = 0.0;
  double expected_sd_ = 0.0;
};

}  // namespace cadmus::model
