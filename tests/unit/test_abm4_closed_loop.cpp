// ABM4 under a sampled-data controller. The controller applies a new held
// input at every period boundary, so the right-hand side changes there; slopes
// taken in earlier periods belong to another right-hand side. This measures
// three ways of carrying ABM4 across a boundary against a reference, on a
// smooth closed loop, halving h four times:
//   keep     the history as it is (what the generated plant did before): the
//            extrapolated old slopes make the method first order;
//   restart  three RK4 steps at the start of every period: order 4;
//   refresh  the stored slopes evaluated again at their states with the new
//            input: cheaper, but those states lie on the old trajectory, so
//            an O(h) error in each slope leaves the method second order.
// The same loop with RK4 is the yardstick. The figures in docs/solvers.md
// come from this test, which prints them.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <functional>

#include "cadmus/solve/steppers.hpp"

namespace {

using State = std::array<double, 2>;
using cadmus::solve::Abm4;
using cadmus::solve::Rk4;

constexpr double period_s = 0.02;  // the controller's sampling period
constexpr int periods = 100;       // 2 s: the loop settles from a step in the reference

// A damped pendulum driven by a held torque: smooth, nonlinear, its own
// frequency near 7 rad/s, closed to about 12 rad/s by the controller below.
struct Pendulum {
  double torque = 0.0;  // held over the period
  long* evaluations = nullptr;
  void operator()(const State& x, State& d, double) const {
    ++*evaluations;
    d[0] = x[1];
    d[1] = torque - 0.8 * x[1] - 50.0 * std::sin(x[0]);
  }
};

// A discrete PD controller: its command from the state at the period's start.
double controller(const State& x) { return 90.0 * (1.0 - x[0]) - 6.0 * x[1]; }

// ABM4 whose stored slopes are evaluated again at their own states when the
// held input changes: the "refresh" way, for comparison.
class RefreshedAbm4 {
 public:
  void do_step(const Pendulum& f, State& x, double t, double h) {
    if (stored_ < 3) {  // RK4 start-up, remembering the states and slopes
      remember(f, x, t);
      rk4_.do_step(f, x, slopes_[0], t, h);
      ++stored_;
      return;
    }
    remember(f, x, t);
    const State &f0 = slopes_[0], &f1 = slopes_[1], &f2 = slopes_[2], &f3 = slopes_[3];
    State xp, fp;
    for (int i = 0; i < 2; ++i) xp[i] = x[i] + h / 24 * (55 * f0[i] - 59 * f1[i] + 37 * f2[i] - 9 * f3[i]);
    f(xp, fp, t + h);
    for (int i = 0; i < 2; ++i) x[i] += h / 24 * (9 * fp[i] + 19 * f0[i] - 5 * f1[i] + f2[i]);
  }
  // The held input changed: the three slopes the next step will use as
  // f[n-1], f[n-2], f[n-3], again at their states and times.
  void refresh(const Pendulum& f) {
    for (int j = 0; j < std::min(stored_, 3); ++j) f(states_[j], slopes_[j], times_[j]);
  }

 private:
  void remember(const Pendulum& f, const State& x, double t) {
    for (int j = 3; j > 0; --j) {
      states_[j] = states_[j - 1];
      slopes_[j] = slopes_[j - 1];
      times_[j] = times_[j - 1];
    }
    states_[0] = x;
    times_[0] = t;
    f(x, slopes_[0], t);
  }
  Rk4<State> rk4_;
  std::array<State, 4> states_{}, slopes_{};
  std::array<double, 4> times_{};
  int stored_ = 0;
};

enum class Way { rk4, keep, restart, refresh };

struct Run {
  std::array<double, periods + 1> theta{};
  long evaluations_per_period = 0;  // in the last period, long after the start-up
};

Run closed_loop(Way way, int substeps) {
  long evaluations = 0;
  Pendulum plant{0.0, &evaluations};
  Rk4<State> rk4;
  Abm4<State> abm4;
  RefreshedAbm4 refreshed;
  State x{0.0, 0.0};
  Run run;
  const double h = period_s / substeps;
  for (int k = 0; k < periods; ++k) {
    run.theta[k] = x[0];
    if (k == periods - 1) evaluations = 0;
    plant.torque = controller(x);  // a new held input at every boundary
    if (way == Way::restart) cadmus::solve::held_inputs_changed(abm4);
    if (way == Way::refresh) refreshed.refresh(plant);
    const double t0 = k * period_s;
    for (int i = 0; i < substeps; ++i) {
      const double t = t0 + i * h;
      if (way == Way::rk4) rk4.do_step(plant, x, t, h);
      else if (way == Way::refresh) refreshed.do_step(plant, x, t, h);
      else abm4.do_step(plant, x, t, h);
    }
  }
  run.theta[periods] = x[0];
  run.evaluations_per_period = evaluations;
  return run;
}

double max_error(const Run& run, const Run& reference) {
  double worst = 0.0;
  for (int k = 0; k <= periods; ++k) worst = std::max(worst, std::abs(run.theta[k] - reference.theta[k]));
  return worst;
}

const Run& reference() {
  static const Run r = closed_loop(Way::rk4, 2048);  // h = 1e-5 s: error near rounding
  return r;
}

// Errors at 4, 8, 16, 32 and 64 substeps per period, printed with their ratios.
std::array<double, 5> errors(Way way, const char* name) {
  std::array<double, 5> e{};
  for (int j = 0; j < 5; ++j) {
    const int n = 4 << j;
    const Run run = closed_loop(way, n);
    e[j] = max_error(run, reference());
    std::printf("%-8s substeps %3d  evaluations/period %4ld  max error %.3e  ratio %s%.2f\n", name,
                n, run.evaluations_per_period, e[j], j ? "" : "-", j ? e[j - 1] / e[j] : 0.0);
  }
  return e;
}

TEST(Abm4ClosedLoop, TheReferenceHasConverged) {
  const double e = max_error(closed_loop(Way::rk4, 1024), reference());
  EXPECT_LT(e, 1e-13);
  EXPECT_GT(std::abs(reference().theta[periods] - reference().theta[periods / 4]), 1e-3)
      << "the loop must still move over the interval, or the errors say nothing";
}

TEST(Abm4ClosedLoop, Rk4IsFourthOrder) {
  const auto e = errors(Way::rk4, "rk4");
  for (int j = 2; j < 5; ++j) EXPECT_NEAR(e[j - 1] / e[j], 16.0, 3.0) << "halving " << j;
}

TEST(Abm4ClosedLoop, KeepingTheHistoryAcrossPeriodsIsFirstOrder) {
  const auto e = errors(Way::keep, "keep");
  for (int j = 2; j < 5; ++j) EXPECT_NEAR(e[j - 1] / e[j], 2.0, 0.5) << "halving " << j;
}

TEST(Abm4ClosedLoop, RestartingEachPeriodIsFourthOrder) {
  // Each period's three RK4 steps and its N - 3 Adams steps have different
  // error constants, so the ratio reaches 16 as N grows (3.1, 11, 14, 15).
  const auto e = errors(Way::restart, "restart");
  for (int j = 2; j < 5; ++j) EXPECT_GT(e[j - 1] / e[j], e[j - 2] / e[j - 1]) << "halving " << j;
  for (int j = 3; j < 5; ++j) EXPECT_NEAR(e[j - 1] / e[j], 16.0, 3.0) << "halving " << j;
  EXPECT_EQ(closed_loop(Way::restart, 16).evaluations_per_period, 2 * 16 + 6)
      << "three RK4 steps of four evaluations, the rest two";
}

TEST(Abm4ClosedLoop, AOneStepMethodIsNotChangedByBeingTold) {
  long evaluations = 0;
  Pendulum plant{1.0, &evaluations};
  Rk4<State> told, untold;
  State a{0.1, 0.0}, b = a;
  for (int k = 0; k < 10; ++k) {
    cadmus::solve::held_inputs_changed(told);
    told.do_step(plant, a, k * 1e-3, 1e-3);
    untold.do_step(plant, b, k * 1e-3, 1e-3);
  }
  EXPECT_EQ(a, b);
}

TEST(Abm4ClosedLoop, RefreshingTheSlopesIsSecondOrder) {
  const auto e = errors(Way::refresh, "refresh");
  for (int j = 2; j < 5; ++j) EXPECT_NEAR(e[j - 1] / e[j], 4.0, 1.0) << "halving " << j;
  EXPECT_EQ(closed_loop(Way::refresh, 16).evaluations_per_period, 2 * 16 + 3)
      << "two per step and three more at each boundary";
}

}  // namespace
