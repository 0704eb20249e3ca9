// The CCDE block: history, reset, feedthrough, validation, high order.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "cadmus/error.hpp"
#include "cadmus/solve/difference_equation.hpp"
#include "cadmus/solve/discretise.hpp"

namespace {

using cadmus::solve::DifferenceEquation;
using cadmus::solve::TransferFunction;

TEST(DifferenceEquation, FollowsTheRecurrenceByHand) {
  // x(k) = 0.5 x(k-1) - 0.25 x(k-2) + 1 u(k) + 2 u(k-1)
  DifferenceEquation d({0.5, -0.25}, {1.0, 2.0});
  const double u[] = {1.0, 0.0, 3.0, -1.0};
  double x1 = 0.0, x2 = 0.0, u1 = 0.0;
  for (double uk : u) {
    const double expected = 0.5 * x1 - 0.25 * x2 + uk + 2.0 * u1;
    EXPECT_DOUBLE_EQ(d.step(uk), expected);
    x2 = x1;
    x1 = expected;
    u1 = uk;
  }
  EXPECT_FALSE(d.strictly_proper());
}

TEST(DifferenceEquation, AdvanceAnswersTheHeldInputAtTheNextInstant) {
  // x(k+1) = 0.9 x(k) + 0.1 u(k): the first advance already sees u.
  DifferenceEquation d({0.9}, {0.0, 0.1});
  EXPECT_DOUBLE_EQ(d.advance(1.0), 0.1);
  EXPECT_DOUBLE_EQ(d.advance(1.0), 0.9 * 0.1 + 0.1);
  EXPECT_DOUBLE_EQ(d.output(), 0.19);
}

TEST(DifferenceEquation, ResetForgetsHistory) {
  const auto g = cadmus::solve::zoh(TransferFunction::continuous({1.0}, {1.0, 1.0, 1.0}), 0.1);
  DifferenceEquation d(g);
  std::vector<double> first, second;
  for (int k = 0; k < 50; ++k) first.push_back(d.advance(1.0));
  d.reset();
  EXPECT_EQ(d.output(), 0.0);
  for (int k = 0; k < 50; ++k) second.push_back(d.advance(1.0));
  EXPECT_EQ(first, second);
}

TEST(DifferenceEquation, ResetToEquilibriumStaysThere) {
  // G(1) = 0.1 / (1 - 0.9) = 1: output 5 under input 5 is an equilibrium.
  DifferenceEquation d({0.9}, {0.0, 0.1});
  d.reset(5.0, 5.0);
  for (int k = 0; k < 100; ++k) EXPECT_DOUBLE_EQ(d.advance(5.0), 5.0);
}

TEST(DifferenceEquation, RefusesContinuousModelsAndBadCoefficients) {
  EXPECT_THROW(DifferenceEquation(TransferFunction::continuous({1.0}, {1.0, 1.0})),
               cadmus::Error);
  EXPECT_THROW(DifferenceEquation({0.5}, {1.0, 2.0, 3.0}), cadmus::Error);
  EXPECT_THROW(DifferenceEquation({std::nan("")}, {1.0}), cadmus::Error);
}

// Order 16 as one CCDE against the same poles as 16 first-order sections in
// cascade. The poles are distinct and spread over (-0.9, 0.9) (Chebyshev
// nodes): repeated poles would make the expanded polynomial so sensitive that
// rounding alone moves them outside the unit circle, a property of the direct
// form that holds for any implementation.
TEST(DifferenceEquation, SixteenthOrderEqualsACascadeOfSixteenSections) {
  constexpr int n = 16;
  std::vector<double> poles;
  for (int i = 0; i < n; ++i) poles.push_back(0.9 * std::cos(M_PI * (i + 0.5) / n));
  std::vector<double> den{1.0};
  for (double p : poles) {  // multiply by (z - p)
    std::vector<double> next(den.size() + 1, 0.0);
    for (std::size_t j = 0; j < den.size(); ++j) {
      next[j] += den[j];
      next[j + 1] -= p * den[j];
    }
    den = next;
  }
  std::vector<double> num(n + 1, 0.0);
  num[n] = 1.0;  // G(z) = 1 / prod (z - p_i)
  DifferenceEquation whole(TransferFunction::discrete(num, den, 1e-3));
  ASSERT_EQ(whole.order(), 16u);
  std::vector<DifferenceEquation> cascade;
  for (double p : poles) cascade.emplace_back(std::vector<double>{p}, std::vector<double>{0.0, 1.0});
  double worst = 0.0, scale = 0.0;
  for (int k = 0; k < 2000; ++k) {
    double u = (k / 50) % 2 ? 1.0 : -1.0;  // a square wave keeps every mode busy
    const double direct = whole.step(u);
    for (auto& section : cascade) u = section.step(u);
    worst = std::max(worst, std::abs(direct - u));
    scale = std::max(scale, std::abs(u));
  }
  // Rounding in the direct form grows with the coefficients' size (up to
  // about 2^16 here), so the agreement is relative, at 1e-9.
  EXPECT_LT(worst / scale, 1e-9) << worst << " of " << scale;
}

}  // namespace
