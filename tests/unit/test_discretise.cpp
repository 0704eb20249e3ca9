// ZOH and Tustin against facts that need no library: the thesis's printed
// spindle coefficients (thesis eqs. 5.1-5.2, departure D16) and closed-form sampled responses.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <numbers>

#include "cadmus/solve/difference_equation.hpp"
#include "cadmus/solve/discretise.hpp"

namespace {

using cadmus::solve::DifferenceEquation;
using cadmus::solve::TransferFunction;
using cadmus::solve::tustin;
using cadmus::solve::zoh;

// x rounded to n significant decimal digits, as a printed figure is.
double round_significant(double x, int n) {
  const double scale = std::pow(10.0, n - 1 - static_cast<int>(std::floor(std::log10(std::abs(x)))));
  return std::round(x * scale) / scale;
}

// Spindle: J = 0.07 kg m^2, b = 0.008 N m s/rad, T = 1 ms (thesis section 5.2.1).
TEST(ZohSpindle, SpeedTransferFunctionMatchesEveryPrintedDigit) {
  const auto g = zoh(TransferFunction::continuous({1.0}, {0.07, 0.008}), 1e-3);
  ASSERT_EQ(g.order(), 1u);
  EXPECT_EQ(g.numerator()[0], 0.0);
  // Thesis eq. 5.1: 0.01428 / (z - 0.9999); exact ZOH 0.0142849 / (z - 0.9998857).
  EXPECT_DOUBLE_EQ(round_significant(g.numerator()[1], 4), 0.01428);
  EXPECT_DOUBLE_EQ(round_significant(-g.denominator()[1], 4), 0.9999);
  EXPECT_DOUBLE_EQ(round_significant(g.numerator()[1], 6), 0.0142849);
  EXPECT_DOUBLE_EQ(round_significant(-g.denominator()[1], 7), 0.9998857);
}

TEST(ZohSpindle, PositionTransferFunctionMatchesEveryPrintedDigit) {
  const auto g = zoh(TransferFunction::continuous({1.0}, {0.07, 0.008, 0.0}), 1e-3);
  ASSERT_EQ(g.order(), 2u);
  // Thesis eq. 5.2: (7.143e-6 z + 7.142e-6) / (z^2 - 2 z + 0.9999).
  EXPECT_EQ(g.numerator()[0], 0.0);
  EXPECT_DOUBLE_EQ(round_significant(g.numerator()[1], 4), 7.143e-6);
  EXPECT_DOUBLE_EQ(round_significant(g.numerator()[2], 4), 7.142e-6);
  EXPECT_DOUBLE_EQ(round_significant(-g.denominator()[1], 4), 2.0);
  EXPECT_DOUBLE_EQ(round_significant(g.denominator()[2], 4), 0.9999);
}

TEST(Zoh, IntegratorPoleStaysExactlyAtOne) {
  const auto g = zoh(TransferFunction::continuous({1.0}, {1.0, 0.0}), 0.25);
  EXPECT_EQ(g.denominator()[1], -1.0);
  EXPECT_DOUBLE_EQ(g.numerator()[1], 0.25);  // sum of held input times T
}

// A CCDE built from the ZOH model must reproduce the continuous system's step
// response at the sampling instants: ZOH is exact for a held input, so the
// only differences are rounding (about 1e-15 per step), far below 1e-9.
struct SampledStep {
  const char* name;
  TransferFunction g;
  double sample_time_s;
  double (*step_response)(double t);
};

double first_order(double t) { return 2.0 * (1.0 - std::exp(-t / 0.5)); }  // 4 / (s + 2)

double underdamped(double t) {  // w^2 / (s^2 + 2 z w s + w^2), w = 5, z = 0.2
  const double w = 5.0, z = 0.2, wd = w * std::sqrt(1 - z * z);
  return 1.0 - std::exp(-z * w * t) * (std::cos(wd * t) + z / std::sqrt(1 - z * z) * std::sin(wd * t));
}

double third_order(double t) {  // 6 / ((s + 1)(s + 2)(s + 3)): partial fractions
  return 1.0 - 3.0 * std::exp(-t) + 3.0 * std::exp(-2 * t) - std::exp(-3 * t);
}

double spindle_speed(double t) {  // 1 N m on J w' = T - b w
  return (1.0 - std::exp(-0.008 / 0.07 * t)) / 0.008;
}

TEST(ZohDifferenceEquation, ReproducesSampledStepResponsesTo1e9) {
  const SampledStep cases[] = {
      {"4/(s+2)", TransferFunction::continuous({4.0}, {1.0, 2.0}), 0.01, first_order},
      {"25/(s^2+2s+25)", TransferFunction::continuous({25.0}, {1.0, 2.0, 25.0}), 0.005,
       underdamped},
      {"6/((s+1)(s+2)(s+3))", TransferFunction::continuous({6.0}, {1.0, 6.0, 11.0, 6.0}), 0.02,
       third_order},
      {"spindle speed 1/(Js+b)", TransferFunction::continuous({1.0}, {0.07, 0.008}), 1e-3,
       spindle_speed},
  };
  for (const auto& c : cases) {
    DifferenceEquation ccde(zoh(c.g, c.sample_time_s));
    ASSERT_TRUE(ccde.strictly_proper()) << c.name;
    double worst = 0.0, scale = 0.0;
    for (int k = 1; k <= 20000; ++k) {
      const double x = ccde.advance(1.0);  // unit step held from t = 0
      const double exact = c.step_response(k * c.sample_time_s);
      worst = std::max(worst, std::abs(x - exact));
      scale = std::max(scale, std::abs(exact));
    }
    EXPECT_LT(worst / scale, 1e-9) << c.name << ": worst " << worst << " of " << scale;
  }
}

// Tustin maps s = 0 to z = 1 exactly, so the DC gain is preserved, and
// s = j w_a to the unit circle at w_d with w_a = (2/T) tan(w_d T / 2).
TEST(Tustin, PreservesDcGainAndWarpsFrequencyAsTheory) {
  const auto g = TransferFunction::continuous({3.0, 1.0}, {1.0, 0.4, 9.0});
  const double t = 0.05;
  const auto gz = tustin(g, t);
  auto eval = [](const std::vector<double>& p, std::complex<double> z) {
    std::complex<double> r = 0.0;
    for (double c : p) r = r * z + c;
    return r;
  };
  EXPECT_NEAR(std::abs(eval(gz.numerator(), 1.0) / eval(gz.denominator(), 1.0)), 1.0 / 9.0, 1e-14);
  const double wd = 7.0;
  const double wa = 2.0 / t * std::tan(wd * t / 2.0);
  const auto z = std::polar(1.0, wd * t);
  const auto s = std::complex<double>(0.0, wa);
  const auto discrete = eval(gz.numerator(), z) / eval(gz.denominator(), z);
  const auto continuous = eval(g.numerator(), s) / eval(g.denominator(), s);
  EXPECT_NEAR(std::abs(discrete - continuous), 0.0, 1e-12);
}

}  // namespace
