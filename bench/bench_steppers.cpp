// Cost of one fixed step of the 3-axis CNC plant with backlash (12 states) for
// each of Cadmus's steppers, with Boost.Odeint's RK4 on the same right-hand
// side as the yardstick for ours. One benchmark iteration is one step, so the
// reported time per iteration is the time per step.
#include <benchmark/benchmark.h>

#include <array>
#include <boost/numeric/odeint.hpp>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "cadmus/solve/abm4.hpp"
#include "cadmus/solve/euler.hpp"
#include "cadmus/solve/heun.hpp"
#include "cadmus/solve/rk4.hpp"
#include "cnc_axes_rhs.hpp"

namespace {

using cadmus::bench::CncAxesRhs;
using State = CncAxesRhs::State;

constexpr double step_s = 1e-3;  // the runtime's 1 ms step (thesis chapter 6)

// Steps before state and stepper go back to their saved start: long enough
// (1 s of machine time) for the axes to pass through backlash and friction
// regimes, short enough that millions of iterations replay a bounded
// trajectory instead of accelerating the tables without limit.
constexpr std::int64_t steps_per_replay = 1000;

// Cutting on all three axes with the motors pushing harder than the load, so
// every axis keeps moving forward through the replay.
CncAxesRhs loaded_plant() {
  CncAxesRhs plant;
  plant.motor_torque_nm = {5.0, 8.0, 12.0};
  plant.cutting_force_n = {1000.0, 800.0, 100.0};
  return plant;
}

// A state in motion: each screw turning (at a different speed per axis), the
// nut centred in its backlash gap and the table moving at 90 % of the speed the
// screw would give it. The screw closes the gap within a few steps and the
// undamped contact then makes the nut rattle, so over a replay the force law
// takes all three branches (with RK4, 7 to 18 % of a replay's steps fall in
// the gap, depending on the axis) while nonzero speeds keep pow() and both
// sgn() terms on the hot path.
State moving_state() {
  constexpr std::array<double, CncAxesRhs::axes> omega_rad_s{80.0, 100.0, 120.0};
  constexpr double table_speed_fraction = 0.9;
  State x{};
  for (std::size_t a = 0; a < CncAxesRhs::axes; ++a) {
    const std::size_t i = a * CncAxesRhs::states_per_axis;
    const double theta_rad = 1.0 + static_cast<double>(a);
    x[i + CncAxesRhs::theta_rad] = theta_rad;
    x[i + CncAxesRhs::omega_rad_s] = omega_rad_s[a];
    x[i + CncAxesRhs::pos_m] = CncAxesRhs::lead_m_per_rad * theta_rad;  // d = 0
    x[i + CncAxesRhs::vel_m_s] = table_speed_fraction * CncAxesRhs::lead_m_per_rad * omega_rad_s[a];
  }
  return x;
}

// The loop every benchmark shares, so that they differ only in the stepper.
// A replay restores the stepper as well as the state: for ABM4 that keeps the
// slope history in step with the state it continues, and the others are
// treated the same. The restore is one copy per 1000 steps, so its share of
// the time per step is far below the noise.
template <class Stepper>
void step_replaying(benchmark::State& bench, const Stepper& start_stepper, const State& start_x,
                    double start_t_s) {
  const CncAxesRhs plant = loaded_plant();
  Stepper stepper = start_stepper;
  State x = start_x;
  std::int64_t k = 0;
  for (auto _ : bench) {
    if (k == steps_per_replay) {
      stepper = start_stepper;
      x = start_x;
      k = 0;
    }
    // Time as start + k h, not an accumulated sum, as Cadmus's drivers do.
    stepper.do_step(plant, x, start_t_s + static_cast<double>(k) * step_s, step_s);
    ++k;
    benchmark::DoNotOptimize(x);
  }
  bench.SetItemsProcessed(bench.iterations());
}

// Steps taken before timing, from the moving state at t = 0; the replay
// starts where they end. ABM4 needs its three RK4 start-up steps here, so that
// every timed step is a true predictor-corrector step with a history that
// belongs to its trajectory. The others take one, which also fills their
// scratch: Odeint leaves its std::array scratch uninitialised, and a stepper
// is copied at every replay.
template <class Stepper>
constexpr int untimed_steps = 1;
template <>
constexpr int untimed_steps<cadmus::solve::Abm4<State>> = cadmus::solve::Abm4<State>::startup_steps;

template <class Stepper>
void step_from_moving_state(benchmark::State& bench) {
  const CncAxesRhs plant = loaded_plant();
  Stepper stepper{};
  State x = moving_state();
  for (int k = 0; k < untimed_steps<Stepper>; ++k) {
    stepper.do_step(plant, x, static_cast<double>(k) * step_s, step_s);
  }
  step_replaying(bench, stepper, x, static_cast<double>(untimed_steps<Stepper>) * step_s);
}

void BM_Rk4_Cadmus(benchmark::State& bench) {
  step_from_moving_state<cadmus::solve::Rk4<State>>(bench);
}

void BM_Rk4_Odeint(benchmark::State& bench) {
  step_from_moving_state<boost::numeric::odeint::runge_kutta4<State>>(bench);
}

void BM_Abm4_Cadmus(benchmark::State& bench) {
  step_from_moving_state<cadmus::solve::Abm4<State>>(bench);
}

void BM_Heun_Cadmus(benchmark::State& bench) {
  step_from_moving_state<cadmus::solve::Heun<State>>(bench);
}

// Forward Euler is unstable on this plant at 1 ms: the contact mode, about
// 280 rad/s, grows by |1 + i w h| = 1.04 a step, and the state reaches 1e16
// within a replay (still finite). Its figure is the cost of the arithmetic,
// not of a stepper usable at this h.
void BM_Euler_Cadmus(benchmark::State& bench) {
  step_from_moving_state<cadmus::solve::Euler<State>>(bench);
}

BENCHMARK(BM_Rk4_Cadmus);
BENCHMARK(BM_Rk4_Odeint);
BENCHMARK(BM_Abm4_Cadmus);
BENCHMARK(BM_Heun_Cadmus);
BENCHMARK(BM_Euler_Cadmus);

// Flags a bare run starts from: repetitions interleaved in random order, so a
// slow spell on a shared machine falls on all benchmarks alike rather than on
// whichever ran then, and only the aggregates (the median is what to compare)
// are reported. Flags on the command line come after these and win.
std::vector<char*> with_default_flags(int argc, char** argv) {
  static char repetitions[] = "--benchmark_repetitions=5";
  static char interleave[] = "--benchmark_enable_random_interleaving=true";
  static char aggregates[] = "--benchmark_report_aggregates_only=true";
  std::vector<char*> args{argv[0], repetitions, interleave, aggregates};
  for (int i = 1; i < argc; ++i) args.push_back(argv[i]);
  args.push_back(nullptr);  // argv[argc] is a null pointer by convention
  return args;
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<char*> args = with_default_flags(argc, argv);
  int count = static_cast<int>(args.size()) - 1;
  benchmark::Initialize(&count, args.data());
  if (benchmark::ReportUnrecognizedArguments(count, args.data())) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
