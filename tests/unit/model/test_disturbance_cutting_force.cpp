// Milling cutting forces (eqs. 6.15-6.18): the form's mean and harmonics, the
// three-axis record with its one common scale and peak resultant F_max, the
// quadrature of x and y, and the feed-direction rule.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <cstdint>
#include <limits>
#include <numbers>
#include <string>
#include <vector>

#include "cadmus/error.hpp"
#include "cadmus/model/disturbance/cutting_force.hpp"
#include "cadmus/model/disturbance/cutting_force_record.hpp"
#include "cadmus/model/disturbance/feed_direction.hpp"
#include "cadmus/model/disturbance/recorded_source.hpp"
#include "test_disturbance_support.hpp"

namespace {

using cadmus::model::CuttingForceProfile;
using cadmus::model::CuttingForceSettings;
using cadmus::model::CuttingForceShape;
using cadmus::model::CuttingLoad;
using cadmus::model::feed_opposing_force_n;
using cadmus::model::generate_cutting_forces;
constexpr double h = 1e-3;
constexpr double pi = std::numbers::pi;
constexpr double eps = std::numeric_limits<double>::epsilon();
// At 150 rpm one spindle turn is 0.4 s = 400 samples of 1 ms.
constexpr int samples_per_turn = 400;
constexpr double phi = 10.0 * pi / 180.0;

// Discrete Fourier coefficient of harmonic m (of the spindle turn) over one
// turn: (2/N) sum f_k e^{-i m theta_k}. Exact, up to rounding, for the
// harmonics 1 and N_c = 4 of a 400-sample turn (no aliasing below 200).
std::complex<double> harmonic(const std::vector<double>& f, int m, int first = 0) {
  std::complex<double> sum = 0.0;
  for (int k = 0; k < samples_per_turn; ++k) {
    const double theta = 2 * pi * k / samples_per_turn;
    sum += f[static_cast<std::size_t>(first + k)] * std::polar(1.0, -m * theta);
  }
  return sum * (2.0 / samples_per_turn);
}

double mean_of_turn(const std::vector<double>& f) {
  double sum = 0.0;
  for (int k = 0; k < samples_per_turn; ++k) sum += f[static_cast<std::size_t>(k)];
  return sum / samples_per_turn;
}

TEST(CuttingForceProfile, MeanAndHarmonicsAreTheWeights) {
  // F* = F (c1 + c2/2 + c3/2) + (c2 F / 2) sin(4 w t) + (c3 F / 2) sin(w t + phi):
  // mean 0.75 F, a 4th harmonic of amplitude 0.2 F, a 1st of 0.05 F at phase phi.
  const double f_max = 1000.0;
  const CuttingForceProfile p(f_max, CuttingForceShape{}, phi);
  std::vector<double> f(samples_per_turn);
  for (int k = 0; k < samples_per_turn; ++k) f[static_cast<std::size_t>(k)] = p.force_n(k * h);
  // Rounding: 400 terms of size ~1e3 summed, ~400 eps 1e3 = 1e-10 N.
  const double tol = 1e-9;
  EXPECT_NEAR(mean_of_turn(f), 750.0, tol);
  const auto first = harmonic(f, 1), fourth = harmonic(f, 4);
  // sin(x + phi) has coefficient e^{i(phi - pi/2)}.
  EXPECT_NEAR(std::abs(first), 50.0, tol);
  EXPECT_NEAR(std::arg(first), phi - pi / 2, tol);
  EXPECT_NEAR(std::abs(fourth), 200.0, tol);
  EXPECT_NEAR(std::arg(fourth), -pi / 2, tol);
  EXPECT_NEAR(std::abs(harmonic(f, 2)), 0.0, tol);
  EXPECT_NEAR(std::abs(harmonic(f, 3)), 0.0, tol);
}

TEST(CuttingForceProfile, StaysBetweenTheMeanWeightAndThePeak) {
  const CuttingForceProfile p(2500.0, CuttingForceShape{}, phi);
  for (int k = 0; k < 4000; ++k) {
    const double f = p.force_n(k * h);
    ASSERT_GE(f, 0.5 * 2500.0);  // c1 F_max
    ASSERT_LE(f, 2500.0);
  }
}

TEST(CuttingForceRecord, PeakResultantIsFmaxForEveryLoad) {
  for (const auto load : {CuttingLoad::light, CuttingLoad::medium, CuttingLoad::heavy}) {
    CuttingForceSettings s;
    s.peak_resultant_n = cadmus::model::cutting_load_peak_force_n(load);
    const auto r = generate_cutting_forces(s, 30.0, h);
    ASSERT_EQ(r.x_n.size(), 30000U);
    // The scale and hypot round a few times: 8 eps relative bounds it.
    EXPECT_NEAR(r.peak_resultant_n, s.peak_resultant_n, 8 * eps * s.peak_resultant_n)
        << cadmus::model::cutting_load_name(load);
    double peak = 0.0;
    for (std::size_t i = 0; i < r.x_n.size(); ++i) {
      peak = std::max(peak, std::hypot(r.x_n[i], r.y_n[i], r.z_n[i]));
    }
    EXPECT_EQ(peak, r.peak_resultant_n);
  }
  EXPECT_EQ(cadmus::model::cutting_load_peak_force_n(CuttingLoad::light), 1000.0);
  EXPECT_EQ(cadmus::model::cutting_load_peak_force_n(CuttingLoad::medium), 2500.0);
  EXPECT_EQ(cadmus::model::cutting_load_peak_force_n(CuttingLoad::heavy), 4000.0);
}

TEST(CuttingForceRecord, AllThreeAxesShareOneScale) {
  // The thesis's script rescaled x only (departure D21): here each axis is its
  // unscaled form times the same factor.
  const CuttingForceSettings s;
  const auto r = generate_cutting_forces(s, 1.0, h);
  const CuttingForceProfile x(1000.0, s.shape, phi), y(1000.0, s.shape, phi + pi / 2),
      z(100.0, s.shape, phi + pi / 2);
  for (std::size_t k = 0; k < r.x_n.size(); ++k) {
    const double t = static_cast<double>(k) * h;
    ASSERT_NEAR(r.x_n[k], r.scale * x.force_n(t), 4 * eps * r.x_n[k]) << k;
    ASSERT_NEAR(r.y_n[k], r.scale * y.force_n(t), 4 * eps * r.y_n[k]) << k;
    ASSERT_NEAR(r.z_n[k], r.scale * z.force_n(t), 4 * eps * r.z_n[k]) << k;
  }
  EXPECT_GT(r.scale, 0.5);
  EXPECT_LT(r.scale, 1.0 / std::sqrt(2.0) + 0.05);  // x and y each near F_max before scaling
}

TEST(CuttingForceRecord, XAndYInQuadratureZATenthInPhaseWithY) {
  const auto r = generate_cutting_forces(CuttingForceSettings{}, 0.4, h);
  const auto x1 = harmonic(r.x_n, 1), y1 = harmonic(r.y_n, 1), z1 = harmonic(r.z_n, 1);
  // Eccentricity terms: x sin(wt + phi), y cos(wt + phi) (leads x by 90 deg),
  // z sin(wt + phi + 90 deg) (the same phase as y) at a tenth of the amplitude.
  EXPECT_NEAR(std::arg(x1), phi - pi / 2, 1e-12);
  EXPECT_NEAR(std::arg(y1), phi, 1e-12);
  EXPECT_NEAR(std::arg(z1), phi, 1e-12);
  EXPECT_NEAR(std::abs(y1), std::abs(x1), 1e-12 * std::abs(x1));
  EXPECT_NEAR(std::abs(z1), 0.1 * std::abs(x1), 1e-12 * std::abs(x1));
  // The edge harmonic is the same on all three, in phase.
  EXPECT_NEAR(std::abs(harmonic(r.x_n, 4) - harmonic(r.y_n, 4)), 0.0, 1e-9);
  EXPECT_NEAR(std::abs(harmonic(r.z_n, 4) - 0.1 * harmonic(r.y_n, 4)), 0.0, 1e-9);
}

TEST(CuttingForceRecord, ThirtySecondsRepeatSeamlessly) {
  // 30 s at 150 rpm is 75 turns: n = 30000 samples (not the script's 30001)
  // makes sample 30000 of the repeated record equal the form at t = 30 s.
  CuttingForceSettings s;
  const auto r = generate_cutting_forces(s, 30.0, h);
  cadmus::model::RecordedSource x(r.x_n, {}, h, "x");
  const CuttingForceProfile form(1000.0, s.shape, phi);
  EXPECT_NEAR(x.sample(30000), r.scale * form.force_n(30.0), 1e-9);
  EXPECT_EQ(x.sample(30000), x.sample(0));
}

TEST(FeedDirection, OpposesTheFeedOnlyWhenPlantAndReferenceAgree) {
  const double f = 800.0;
  EXPECT_EQ(feed_opposing_force_n(f, 0.01, 0.02), -f);    // moving +, cutting: pushes back
  EXPECT_EQ(feed_opposing_force_n(f, -0.01, -0.5), f);    // moving -, pushes +
  EXPECT_EQ(feed_opposing_force_n(f, 0.01, -0.02), 0.0);  // overshoot: no cutting
  EXPECT_EQ(feed_opposing_force_n(f, -0.01, 0.02), 0.0);
  EXPECT_EQ(feed_opposing_force_n(f, 0.0, 0.02), 0.0);  // at rest
  EXPECT_EQ(feed_opposing_force_n(f, 0.01, 0.0), 0.0);  // reference stopped
  EXPECT_EQ(feed_opposing_force_n(f, 0.0, 0.0), 0.0);
  // The force always does negative work on the axis.
  for (const double v : {-1.0, -1e-9, 1e-9, 1.0}) {
    EXPECT_LE(feed_opposing_force_n(f, v, v) * v, 0.0);
  }
}

std::string refusal(double f_max, const CuttingForceShape& shape, double phase = phi) {
  return cadmus_test::invalid_argument_message([&] { CuttingForceProfile p(f_max, shape, phase); });
}
using cadmus_test::expect_contains;

TEST(CuttingForceProfile, RefusesWeightsOutsideEqs616And617) {
  expect_contains(
      refusal(1000, {.mean_weight = 0.5, .edge_weight = 0.4, .eccentricity_weight = 0.2}),
      "c1 + c2 + c3 must be 1 (eq. 6.16), got 0.5 + 0.4 + 0.2 = 1.1");
  expect_contains(
      refusal(1000, {.mean_weight = 1.2, .edge_weight = -0.1, .eccentricity_weight = -0.1}),
      "c1 (mean weight) must be in [0, 1], got 1.2");
  expect_contains(refusal(1000, {.cutting_edges = 0}), "N_c must be at least 1, got 0");
  expect_contains(refusal(1000, {.spindle_speed_rad_s = -1}), "spindle speed must be positive");
  expect_contains(refusal(0, {}), "peak force F_max must be positive, got 0 N");
  expect_contains(refusal(1000, {}, std::nan("")), "eccentricity phase must be finite");
  // Weights typed as decimals that do not add to 1 exactly in binary are fine.
  EXPECT_NO_THROW(CuttingForceProfile(
      1000, {.mean_weight = 0.7, .edge_weight = 0.2, .eccentricity_weight = 0.1}, 0.0));
}

TEST(CuttingForceRecord, RefusesARecordThatIsNotWholeSteps) {
  EXPECT_THROW((void)generate_cutting_forces({}, 30.0, 0.0007), cadmus::Error);
  EXPECT_THROW((void)generate_cutting_forces({}, 0.0, h), cadmus::Error);
  EXPECT_THROW((void)generate_cutting_forces({}, 30.0, -h), cadmus::Error);
  CuttingForceSettings flat;
  flat.z_fraction = 0.0;
  EXPECT_THROW((void)generate_cutting_forces(flat, 30.0, h), cadmus::Error);
  EXPECT_EQ(cadmus::model::parse_cutting_load("medium"), CuttingLoad::medium);
  EXPECT_THROW((void)cadmus::model::parse_cutting_load("extreme"), cadmus::Error);
}

}  // namespace
