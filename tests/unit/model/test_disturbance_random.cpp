// Pseudo-random disturbances: moments over 10^6 draws, bounds, reproducibility
// and independence of streams, the normal quantile used for inversion, and the
// refusals of impossible parameters.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <string>
#include <vector>

#include "cadmus/error.hpp"
#include "cadmus/model/disturbance/counter_random.hpp"
#include "cadmus/model/disturbance/normal_distribution.hpp"
#include "cadmus/model/disturbance/random_source.hpp"
#include "test_disturbance_support.hpp"

namespace {

using cadmus::model::RandomDistribution;
using cadmus::model::RandomSource;
using cadmus::model::RandomSpec;
constexpr double h = 1e-3;
constexpr std::int64_t draws = 1'000'000;
constexpr double inf = std::numeric_limits<double>::infinity();

struct Moments {
  double mean = 0, variance = 0, fourth = 0, min = inf, max = -inf;
};

// Two passes (mean first) so that the central moments do not cancel.
Moments moments_of(RandomSource& s) {
  Moments m;
  for (std::int64_t k = 0; k < draws; ++k) m.mean += s.sample(k);
  m.mean /= draws;
  for (std::int64_t k = 0; k < draws; ++k) {
    const double x = s.sample(k);
    const double d2 = (x - m.mean) * (x - m.mean);
    m.variance += d2;
    m.fourth += d2 * d2;
    m.min = std::min(m.min, x);
    m.max = std::max(m.max, x);
  }
  m.variance /= draws - 1;
  m.fourth /= draws;
  return m;
}

// Standard errors over n independent draws of a distribution with standard
// deviation sigma and fourth central moment mu4:
//   mean:     sigma / sqrt(n)
//   variance: sqrt((mu4 - sigma^4) / n)   (large-n form of Var(s^2))
// Every check below allows 4 of them: a false alarm has probability 6e-5.
void expect_moments(const Moments& m, double mean, double sigma, double mu4) {
  const double n = static_cast<double>(draws);
  const double se_mean = sigma / std::sqrt(n);
  const double se_var = std::sqrt((mu4 - std::pow(sigma, 4)) / n);
  EXPECT_NEAR(m.mean, mean, 4 * se_mean);
  EXPECT_NEAR(m.variance, sigma * sigma, 4 * se_var);
}

TEST(RandomSource, UniformHasItsMeanAndSpread) {
  const double lo = -2.0, hi = 6.0;
  RandomSource s(
      {.distribution = RandomDistribution::uniform, .minimum = lo, .maximum = hi, .seed = 7}, h);
  const auto m = moments_of(s);
  // Uniform on [a, b]: sigma^2 = (b-a)^2 / 12, mu4 = (b-a)^4 / 80.
  expect_moments(m, 2.0, (hi - lo) / std::sqrt(12.0), std::pow(hi - lo, 4) / 80.0);
  EXPECT_GE(m.min, lo);
  EXPECT_LE(m.max, hi);
  EXPECT_LT(m.min, lo + 1e-4);  // it reaches both ends (1e6 draws: gaps ~ 8e-6)
  EXPECT_GT(m.max, hi - 1e-4);
  EXPECT_DOUBLE_EQ(s.expected_mean(), 2.0);
}

TEST(RandomSource, NormalHasItsMeanAndSpread) {
  const double mean = 10.0, sd = 3.0;
  RandomSource s({.distribution = RandomDistribution::normal,
                  .mean = mean,
                  .standard_deviation = sd,
                  .seed = 7},
                 h);
  const auto m = moments_of(s);
  expect_moments(m, mean, sd, 3 * std::pow(sd, 4));  // normal: mu4 = 3 sigma^4
  // About 63 of 10^6 draws beyond 4 sigma; none beyond the 8.3 sigma that a
  // 53-bit uniform can reach.
  EXPECT_LT(m.min, mean - 4 * sd);
  EXPECT_GT(m.max, mean + 4 * sd);
}

// The truncated normal's mean from its definition (Johnson, Kotz and
// Balakrishnan 1994, section 10.1): mean + sd (phi(a) - phi(b)) / Z. The mass Z
// is taken from the tail(s) outside the window, each by erfc of a positive
// argument, so that it keeps its precision for windows deep in a tail.
double truncated_normal_mean(double mean, double sd, double lo, double hi) {
  const double a = (lo - mean) / sd, b = (hi - mean) / sd;
  auto pdf = [](double x) { return std::isfinite(x) ? std::exp(-x * x / 2) : 0.0; };
  auto upper_tail = [](double x) { return 0.5 * std::erfc(x / std::numbers::sqrt2); };
  double mass = 0.0;
  if (b <= 0) {
    mass = upper_tail(-b) - upper_tail(-a);
  } else if (a >= 0) {
    mass = upper_tail(a) - upper_tail(b);
  } else {
    mass = 1.0 - upper_tail(-a) - upper_tail(b);
  }
  return mean + sd * (pdf(a) - pdf(b)) / (std::sqrt(2 * std::numbers::pi) * mass);
}

void expect_truncated_normal(double mean, double sd, double lo, double hi) {
  SCOPED_TRACE("normal(" + std::to_string(mean) + ", " + std::to_string(sd) + ") on [" +
               std::to_string(lo) + ", " + std::to_string(hi) + "]");
  RandomSource s({.distribution = RandomDistribution::truncated_normal,
                  .mean = mean,
                  .minimum = lo,
                  .maximum = hi,
                  .standard_deviation = sd,
                  .seed = 11,
                  .stream = 2},
                 h);
  const auto m = moments_of(s);
  EXPECT_GE(m.min, lo);
  EXPECT_LE(m.max, hi);
  const double analytic = truncated_normal_mean(mean, sd, lo, hi);
  EXPECT_NEAR(s.expected_mean(), analytic, 1e-12 * (std::abs(analytic) + sd));
  // The analytic spread is the source's own; mu4 is estimated from the draws
  // (consistent to O(n^-1/2), ample for a standard error).
  const double sigma = s.expected_standard_deviation();
  expect_moments(m, analytic, sigma, m.fourth);
  EXPECT_GT(m.mean, lo);
  EXPECT_LT(m.mean, hi);
}

TEST(RandomSource, TruncatedNormalStaysInsideAndHasTheAnalyticMean) {
  expect_truncated_normal(0.0, 1.0, -1.0, 2.0);        // asymmetric: mean 0.2288, not 0
  expect_truncated_normal(5.0, 2.0, 4.0, 6.0);         // symmetric, near uniform
  expect_truncated_normal(0.0, 1.0, 2.0, 5.0);         // the upper tail only
  expect_truncated_normal(0.0, 1.0, -inf, -6.0);       // deep lower tail, one-sided
  expect_truncated_normal(100.0, 10.0, 160.0, 170.0);  // 6 to 7 sigma above
}

TEST(RandomSource, SameSeedAndStreamRepeatExactlyInAnyOrder) {
  const RandomSpec spec{.distribution = RandomDistribution::normal,
                        .mean = 0,
                        .standard_deviation = 1,
                        .seed = 2010,
                        .stream = 4};
  RandomSource a(spec, h), b(spec, h);
  std::vector<double> forward;
  for (std::int64_t k = 0; k < 10'000; ++k) forward.push_back(a.sample(k));
  for (std::int64_t k = 9'999; k >= 0; --k) {
    ASSERT_EQ(b.sample(k), forward[static_cast<std::size_t>(k)]) << "step " << k;
    ASSERT_EQ(b.sample(k), b.sample(k)) << "re-sampling step " << k;
  }
}

// Fraction of equal values and the sample correlation of two streams over
// 10^5 steps; for independent streams r has standard error 1 / sqrt(n).
void expect_independent(const RandomSpec& one, const RandomSpec& other) {
  RandomSource a(one, h), b(other, h);
  constexpr std::int64_t n = 100'000;
  double sa = 0, sb = 0, saa = 0, sbb = 0, sab = 0;
  int equal = 0;
  for (std::int64_t k = 0; k < n; ++k) {
    const double x = a.sample(k), y = b.sample(k);
    equal += x == y;
    sa += x, sb += y, saa += x * x, sbb += y * y, sab += x * y;
  }
  const double cov = sab / n - sa / n * sb / n;
  const double r = cov / std::sqrt((saa / n - sa * sa / n / n) * (sbb / n - sb * sb / n / n));
  EXPECT_EQ(equal, 0);
  EXPECT_LT(std::abs(r), 4.0 / std::sqrt(static_cast<double>(n)));
}

TEST(RandomSource, SeedsAndStreamsGiveIndependentSequences) {
  const RandomSpec base{.distribution = RandomDistribution::uniform, .minimum = 0, .maximum = 1};
  RandomSpec seed1 = base, seed2 = base, stream1 = base;
  seed1.seed = 1;
  seed2.seed = 2;
  stream1.stream = 1;
  expect_independent(base, seed1);
  expect_independent(seed1, seed2);
  expect_independent(base, stream1);  // same seed, neighbouring stream ids
  // A stream must also not be a shifted copy of its neighbour.
  RandomSource a(base, h), b(stream1, h);
  int shifted = 0;
  for (std::int64_t k = 0; k < 1000; ++k) shifted += a.sample(k + 1) == b.sample(k);
  EXPECT_EQ(shifted, 0);
}

TEST(CounterRandom, IsSplitMix64) {
  // SplitMix64 seeded with 0 gives 0xe220a8397b1dcdaf, 0x6e789e6aa1b965f4,
  // 0x06c45d188009454f (Vigna's reference splitmix64.c); output i is
  // mix(seed + i gamma), i = 1, 2, 3.
  using cadmus::model::disturbance_detail::step_bits;
  EXPECT_EQ(step_bits(0, 1), 0xe220a8397b1dcdafULL);
  EXPECT_EQ(step_bits(0, 2), 0x6e789e6aa1b965f4ULL);
  EXPECT_EQ(step_bits(0, 3), 0x06c45d188009454fULL);
  using cadmus::model::disturbance_detail::open_unit_interval;
  EXPECT_EQ(open_unit_interval(0), 0x1p-54);
  EXPECT_EQ(open_unit_interval(~0ULL), 1.0 - 0x1p-54);
}

TEST(NormalQuantile, MatchesScipyNdtri) {
  // scipy.special.ndtri (Cephes) values; AS 241 is good to about 1e-16
  // relative, so 1e-15 (about 4 ulp) is the bound.
  const struct {
    double p, z;
  } cases[] = {{1e-300, -37.0470962993612},   {1e-20, -9.262340089798409},
               {1e-12, -7.034483825301131},   {0.001, -3.090232306167813},
               {0.075, -1.4395314709384563},  {0.2, -0.8416212335729142},
               {0.9, 1.2815515655446004},     {0.975, 1.959963984540054},
               {0.999999, 4.753424308817087}, {0.5, 0.0}};
  for (const auto& c : cases) {
    EXPECT_NEAR(cadmus::model::standard_normal_quantile(c.p), c.z, 1e-15 * std::abs(c.z))
        << "p = " << c.p;
  }
  EXPECT_EQ(cadmus::model::standard_normal_quantile(0.0), -inf);
  EXPECT_EQ(cadmus::model::standard_normal_quantile(1.0), inf);
}

TEST(NormalQuantile, InvertsTheCdf) {
  // A relative error d in z moves Phi by phi(z) |z| d, i.e. by about z^2 d
  // relative in a tail (Mills ratio); erfc adds a few ulp: bound (2 + z^2) 1e-15.
  for (double log10p = -300; log10p < -0.31; log10p += 0.37) {
    const double p = std::pow(10.0, log10p);
    const double z = cadmus::model::standard_normal_quantile(p);
    EXPECT_NEAR(cadmus::model::standard_normal_cdf(z), p, (2 + z * z) * 1e-15 * p) << "p = " << p;
  }
}

std::string refusal(const RandomSpec& spec) {
  return cadmus_test::invalid_argument_message([&] { RandomSource s(spec, h); });
}
using cadmus_test::expect_contains;

TEST(RandomSource, RefusesImpossibleParameters) {
  using D = RandomDistribution;
  expect_contains(refusal({.distribution = D::uniform, .minimum = 2, .maximum = 1}),
                  "uniform random source: minimum 2 exceeds maximum 1");
  expect_contains(refusal({.distribution = D::truncated_normal,
                           .mean = 0,
                           .minimum = 2,
                           .maximum = 1,
                           .standard_deviation = 1}),
                  "minimum 2 exceeds maximum 1");
  expect_contains(refusal({.distribution = D::normal, .mean = 0, .standard_deviation = -1}),
                  "standard deviation must be non-negative, got -1");
  expect_contains(refusal({.distribution = D::truncated_normal,
                           .mean = 0,
                           .minimum = -1,
                           .maximum = 1,
                           .standard_deviation = -0.5}),
                  "standard deviation must be positive, got -0.5");
  expect_contains(refusal({.distribution = D::normal, .standard_deviation = 1}),
                  "mean must be finite, got nan");
  expect_contains(
      refusal({.distribution = D::normal, .mean = 0, .minimum = -1, .standard_deviation = 1}),
      "truncated_normal");
  expect_contains(refusal({.distribution = D::uniform, .minimum = 0}), "maximum must be finite");
  expect_contains(refusal({.distribution = D::uniform, .mean = 1, .minimum = 0, .maximum = 4}),
                  "mean must be the midpoint 2");
  expect_contains(refusal({.distribution = D::truncated_normal,
                           .mean = 0,
                           .minimum = 40,
                           .maximum = 41,
                           .standard_deviation = 1}),
                  "probability is 0");
  EXPECT_THROW(RandomSource({.minimum = 0, .maximum = 1}, 0.0), cadmus::Error);
  // A consistent uniform mean and a zero-spread normal are fine.
  EXPECT_NO_THROW(RandomSource({.mean = 2, .minimum = 0, .maximum = 4}, h));
  RandomSource constant({.distribution = D::normal, .mean = 3, .standard_deviation = 0}, h);
  EXPECT_EQ(constant.sample(12), 3.0);
}

}  // namespace
