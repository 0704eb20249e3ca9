// Uniform, normal and truncated-normal disturbances drawn by inversion from a
// counter-based uniform (random_source.hpp): one uniform per step, so every
// step costs the same and sample(k) depends on k alone.
#include <cmath>
#include <string>

#include "cadmus/error.hpp"
#include "cadmus/model/disturbance/checks.hpp"
#include "cadmus/model/disturbance/counter_random.hpp"
#include "cadmus/model/disturbance/normal_distribution.hpp"
#include "cadmus/model/disturbance/random_source.hpp"

namespace cadmus::model {
namespace {

using disturbance_detail::format_value;
using disturbance_detail::refuse;

const char* name_of(RandomDistribution d) {
  switch (d) {
    case RandomDistribution::uniform:
      return "uniform random source";
    case RandomDistribution::normal:
      return "normal random source";
    case RandomDistribution::truncated_normal:
      return "truncated normal random source";
  }
  return "random source";
}

void require_ordered_bounds(const RandomSpec& s) {
  if (s.minimum > s.maximum) {
    throw Error(ErrorCode::invalid_argument, std::string(name_of(s.distribution)) + ": minimum " +
                                                 format_value(s.minimum) + " exceeds maximum " +
                                                 format_value(s.maximum));
  }
}

void check(const RandomSpec& s) {
  const std::string part = name_of(s.distribution);
  if (std::isnan(s.minimum)) refuse(part, "minimum", "a number", s.minimum);
  if (std::isnan(s.maximum)) refuse(part, "maximum", "a number", s.maximum);
  require_ordered_bounds(s);
  if (s.distribution == RandomDistribution::uniform) {
    disturbance_detail::require_finite(part, "minimum", s.minimum);
    disturbance_detail::require_finite(part, "maximum", s.maximum);
    const double midpoint = 0.5 * (s.minimum + s.maximum);
    const double slack = 1e-12 * (std::abs(s.minimum) + std::abs(s.maximum));
    if (!std::isnan(s.mean) && !(std::abs(s.mean - midpoint) <= slack)) {
      refuse(part, "mean", ("the midpoint " + format_value(midpoint) + " of [min, max]").c_str(),
             s.mean);
    }
    return;
  }
  disturbance_detail::require_finite(part, "mean", s.mean);
  if (s.distribution == RandomDistribution::normal) {
    disturbance_detail::require_nonnegative(part, "standard deviation", s.standard_deviation);
    if (std::isfinite(s.minimum) || std::isfinite(s.maximum)) {
      throw Error(ErrorCode::invalid_argument,
                  part +
                      ": minimum and maximum must be left infinite (a bounded normal is "
                      "RandomDistribution::truncated_normal), got [" +
                      format_value(s.minimum) + ", " + format_value(s.maximum) + "]");
    }
    return;
  }
  disturbance_detail::require_positive(part, "standard deviation", s.standard_deviation);
  if (!(s.minimum < s.maximum)) {
    throw Error(ErrorCode::invalid_argument, part + ": need minimum < maximum, got [" +
                                                 format_value(s.minimum) + ", " +
                                                 format_value(s.maximum) + "]");
  }
}

}  // namespace

RandomSource::RandomSource(const RandomSpec& spec, double step_s)
    : DisturbanceSource(step_s),
      spec_(spec),
      key_(disturbance_detail::stream_key(spec.seed, spec.stream)) {
  check(spec);
  const double sd = spec.standard_deviation;
  switch (spec.distribution) {
    case RandomDistribution::uniform: {
      offset_ = spec.minimum;
      scale_ = spec.maximum - spec.minimum;
      expected_mean_ = 0.5 * (spec.minimum + spec.maximum);
      expected_sd_ = scale_ / std::sqrt(12.0);
      return;
    }
    case RandomDistribution::normal: {
      offset_ = spec.mean;
      scale_ = sd;
      expected_mean_ = spec.mean;
      expected_sd_ = sd;
      return;
    }
    case RandomDistribution::truncated_normal:
      break;
  }
  // Standardised window [a, b]. Phi is accurate in the lower tail only, so a
  // window above the mean is mirrored below it and the draw negated back.
  double a = (spec.minimum - spec.mean) / sd;
  double b = (spec.maximum - spec.mean) / sd;
  const bool mirror = a > 0.0;
  if (mirror) {
    const double lower = -b;
    b = -a;
    a = lower;
  }
  p_low_ = standard_normal_cdf(a);
  p_width_ = standard_normal_cdf(b) - p_low_;
  if (!(p_width_ > 0.0)) {
    throw Error(ErrorCode::invalid_argument,
                std::string(name_of(spec.distribution)) + ": the window [" +
                    format_value(spec.minimum) + ", " + format_value(spec.maximum) +
                    "] lies so far in the tail of normal(" + format_value(spec.mean) + ", " +
                    format_value(sd) + ") that its probability is 0 in double precision");
  }
  offset_ = spec.mean;
  scale_ = mirror ? -sd : sd;
  // Moments of the standard normal truncated to [a, b] (Johnson, Kotz and
  // Balakrishnan): mean (phi(a) - phi(b)) / Z, variance 1 + (a phi(a) - b phi(b)) / Z - mean^2.
  // An infinite bound contributes x phi(x) = 0.
  const double pa = standard_normal_pdf(a);
  const double pb = standard_normal_pdf(b);
  const double apa = std::isfinite(a) ? a * pa : 0.0;
  const double bpb = std::isfinite(b) ? b * pb : 0.0;
  const double m = (pa - pb) / p_width_;
  expected_mean_ = offset_ + scale_ * m;
  expected_sd_ = sd * std::sqrt(1.0 + (apa - bpb) / p_width_ - m * m);
}

double RandomSource::sample(std::int64_t step) noexcept {
  const double u =
      disturbance_detail::open_unit_interval(disturbance_detail::step_bits(key_, step));
  const double x = spec_.distribution == RandomDistribution::uniform
                       ? offset_ + scale_ * u
                       : offset_ + scale_ * standard_normal_quantile(p_low_ + p_width_ * u);
  // Rounding can put x a hair outside the bounds; the bounds are a promise.
  // (For a plain normal they are infinite and this does nothing.)
  return x < spec_.minimum ? spec_.minimum : (x > spec_.maximum ? spec_.maximum : x);
}

}  // namespace cadmus::model
