// Haessig-Friedland bristle model (eq. 3.32): N bristle springs whose bonds break at
// delta_s and re-form at random. Force bound, statistics, seeding and a sliding mass.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

#include "cadmus/model/friction/bristle.hpp"
#include "cadmus/solve/steppers.hpp"

namespace {

using cadmus::model::BristleFriction;

// 100 bristles of 6e5 N/m breaking at 10 um. As shown below, the mean sliding force
// is N sigma0 delta_s / 3 = 200 N, the CNC guideway level; the bound is 600 N.
constexpr int count = 100;
constexpr double sigma0 = 6e5;
constexpr double delta_s = 1e-5;
constexpr double mean_sliding_n = count * sigma0 * delta_s / 3.0;

TEST(BristleFriction, StartsRelaxedAndBreaksAwayAtTheFullBound) {
  BristleFriction b(count, sigma0, delta_s, 7);
  EXPECT_EQ(b.force_n(0.0), 0.0);
  EXPECT_DOUBLE_EQ(b.max_force_n(), 600.0);
  // All bristles stretch together: a spring of N sigma0, both ways.
  EXPECT_DOUBLE_EQ(b.force_n(0.5 * delta_s), 300.0);
  EXPECT_DOUBLE_EQ(b.force_n(-0.25 * delta_s), -150.0);
  b.update(0.999 * delta_s);
  EXPECT_EQ(b.break_count(), 0u);
  EXPECT_NEAR(b.force_n(0.999 * delta_s), 0.999 * 600.0, 1e-9);
  b.update(delta_s);  // every bond reaches delta_s at once and breaks
  EXPECT_EQ(b.break_count(), static_cast<std::uint64_t>(count));
  // Re-formed at random offsets: the force collapses (mean 0, standard deviation
  // sigma0 delta_s sqrt(N / 3) = 34.6 N; 150 N is more than four of those).
  EXPECT_LT(std::abs(b.force_n(delta_s)), 150.0);
}

// After every update each bristle is stretched by less than delta_s (unbroken) or by
// a fresh |u| < delta_s (re-formed), so |F| <= N sigma0 delta_s, whatever the motion.
TEST(BristleFriction, ForceIsBoundedByAllBristlesAtTheirBreakDeflection) {
  BristleFriction b(count, sigma0, delta_s, 11);
  double largest = 0.0;
  for (int k = 0; k < 100000; ++k) {
    const double x = 3e-4 * std::sin(1e-4 * k) + 1e-6 * std::sin(0.37 * k);  // slide + jitter
    b.update(x);
    largest = std::max(largest, std::abs(b.force_n(x)));
  }
  EXPECT_GT(b.break_count(), 10000u);
  EXPECT_LE(largest, b.max_force_n());
  EXPECT_GT(largest, 0.5 * b.max_force_n());  // the bound is not vacuous
}

std::vector<double> forces_along_a_slide(std::uint64_t seed) {
  BristleFriction b(count, sigma0, delta_s, seed);
  std::vector<double> forces;
  for (int k = 1; k <= 5000; ++k) {
    const double x = k * 1e-7;
    b.update(x);
    forces.push_back(b.force_n(x));
  }
  return forces;
}

TEST(BristleFriction, SameSeedSameRunOtherSeedOtherRun) {
  const auto a = forces_along_a_slide(2010);
  const auto again = forces_along_a_slide(2010);
  const auto other = forces_along_a_slide(2011);
  EXPECT_EQ(a, again);  // bit for bit
  int differ = 0;
  for (std::size_t i = 0; i < a.size(); ++i) differ += a[i] != other[i] ? 1 : 0;
  // Identical only up to x = delta_s (sample 100), before any bond has broken.
  EXPECT_GT(differ, 4800);
}

// The mean force while sliding. A bond re-forms with deflection s0 = -u, u uniform in
// (-d, d), and is dragged up to d: a cycle lasts (d - s0) of travel at mean deflection
// (d + s0)/2. Averaged over travel the deflection is E[d^2 - s0^2] / (2 E[d - s0]) = d/3,
// so F = N sigma0 d / 3. Its statistical error over n = L/d cycles per bristle is (delta
// method on the ratio of cycle sums) sqrt(8/135) d / sqrt(n) per bristle, a relative
// 0.730 / sqrt(N n) = 0.42 % for N = 100, n = 300; five of those plus 0.3 % for the
// deflection sampling (steps of d/1000) and the relaxed first cycle gives 2.5 %.
TEST(BristleFriction, MeanSlidingForceIsOneThirdOfTheBound) {
  for (const double direction : {1.0, -1.0}) {
    BristleFriction b(count, sigma0, delta_s, 99);
    const double dx = direction * delta_s / 1000.0;
    const long updates = 300000;  // 300 delta_s of travel
    double sum = 0.0;
    for (long k = 1; k <= updates; ++k) {
      const double x = static_cast<double>(k) * dx;
      b.update(x);
      sum += b.force_n(x);
    }
    EXPECT_NEAR(sum / updates, direction * mean_sliding_n, 0.025 * mean_sliding_n);
  }
}

// A 130 kg table on bristle friction, the plant pattern: RK4 with the bonds fixed, then
// update() after each step of h = 1e-5 s (h w = 0.0068 for w = sqrt(N sigma0 / m) =
// 679 rad/s). observer(x) sees the position after every step.
using TableState = std::array<double, 2>;  // position m, velocity m/s
constexpr double table_mass_kg = 130.0;
constexpr double table_h = 1e-5;

template <class Observer>
TableState push_table(BristleFriction& b, double push_n, int steps, Observer&& observer) {
  const auto rhs = [&](const TableState& s, TableState& d, double) {
    d[0] = s[1];
    d[1] = (push_n - b.force_n(s[0])) / table_mass_kg;
  };
  cadmus::solve::Rk4<TableState> rk4;
  TableState s{0.0, 0.0};
  for (int k = 0; k < steps; ++k) {
    rk4.do_step(rhs, s, k * table_h, table_h);
    b.update(s[0]);
    observer(s[0]);
  }
  return s;
}

// Pushed from rest with 0.4 of the bound the table oscillates on the N sigma0 spring
// between 0 and 2 F / (N sigma0) = 0.8 delta_s without breaking a bond (undamped, as
// the thesis warns, 3.3). RK4 keeps the amplitude to (h w)^6 and sampling the peak at steps
// loses (h w)^2 / 8 = 6e-6 of it: 1e-5 relative is allowed.
TEST(BristleFriction, TableBelowTheBoundOscillatesOnTheBristleSpring) {
  BristleFriction b(count, sigma0, delta_s, 5);
  double highest = 0.0, lowest = 0.0;
  push_table(b, 0.4 * b.max_force_n(), 20000, [&](double x) {  // 0.2 s, about 20 periods
    highest = std::max(highest, x);
    lowest = std::min(lowest, x);
  });
  EXPECT_EQ(b.break_count(), 0u);
  EXPECT_NEAR(highest, 0.8 * delta_s, 1e-5 * 0.8 * delta_s);
  EXPECT_NEAR(lowest, 0.0, 1e-5 * 0.8 * delta_s);
}

// Pushed with 900 N, beyond the 600 N bound, the table breaks away and slides; its
// speed after 20 ms tells the mean friction. Sliding contributes the 200 N of the
// kinematic test; the first delta_s of travel, about 2 ms under (900 - 300 N) / m, is
// resisted by the still-synchronous bristles at some 300 N on average, which adds about
// 100 N x 2 ms / 20 ms = 10 N. So the mean must lie in [200 N, 220 N].
TEST(BristleFriction, TableAboveTheBoundBreaksAwayAndSlides) {
  BristleFriction b(count, sigma0, delta_s, 5);
  const double push_n = 1.5 * b.max_force_n();
  const int steps = 2000;  // 20 ms
  const auto s = push_table(b, push_n, steps, [](double) {});
  EXPECT_GT(b.break_count(), 10u * count);
  EXPECT_GT(s[0], 100 * delta_s);
  const double mean_friction_n = push_n - table_mass_kg * s[1] / (steps * table_h);
  EXPECT_GT(mean_friction_n, mean_sliding_n);
  EXPECT_LT(mean_friction_n, 1.1 * mean_sliding_n);
}

TEST(BristleFriction, UpdateWithoutMotionChangesNothing) {
  BristleFriction b(count, sigma0, delta_s, 3);
  b.update(2.5e-4);  // slid, bonds random now
  const double f = b.force_n(2.5e-4);
  const auto breaks = b.break_count();
  b.update(2.5e-4);
  EXPECT_EQ(b.force_n(2.5e-4), f);
  EXPECT_EQ(b.break_count(), breaks);
}

}  // namespace
