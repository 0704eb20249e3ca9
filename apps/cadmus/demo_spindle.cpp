// The spindle drive (thesis chapter 5): J w' = T_m - T_d - b w, theta' = w, with
// the envelope-A motor (35 N m, 1500 rpm, 8000 rpm) sampled at 1 ms. The motor
// torque is decided once per sample from the speed at the sample's start and
// held (zero-order hold), so the RK4 ODE and the ZOH difference equations
// model the same sampled system and differ only by RK4's truncation error.
#include "demo_spindle.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <numbers>

#include "cadmus/model/torque_envelope_a.hpp"
#include "cadmus/solve/difference_equation.hpp"
#include "cadmus/solve/discretise.hpp"
#include "cadmus/solve/rk4.hpp"
#include "cadmus/solve/step_size.hpp"

namespace cadmus::app {
namespace {

constexpr double inertia_kgm2 = 0.07;
constexpr double viscous_nms = 0.008;
constexpr double sample_s = 1e-3;
constexpr double rpm = 60.0 / (2.0 * std::numbers::pi);  // rad/s -> rpm

const model::TorqueEnvelopeA& spindle_motor() {
  static const model::TorqueEnvelopeA motor(35.0, 1500.0 / rpm, 8000.0 / rpm);
  return motor;
}

using State = std::array<double, 2>;  // theta [rad], omega [rad/s]

}  // namespace

int run_spindle_demo(const SpindleDemoOptions& options) {
  solve::require_valid_step(options.duration_s, "duration");
  solve::require_valid_step(options.print_every_s, "print interval");
  const auto& motor = spindle_motor();

  // ODE form: torque held over the step via the captured variable.
  double ode_torque_nm = 0.0;
  auto spindle = [&](const State& x, State& dxdt, double) {
    dxdt[0] = x[1];
    dxdt[1] = (ode_torque_nm - viscous_nms * x[1]) / inertia_kgm2;
  };
  solve::Rk4<State> rk4;
  State ode{0.0, 0.0};

  // Difference-equation form: ZOH of omega/T and theta/T (thesis eqs. 5.1-5.2; departure D16).
  const auto speed_tf = solve::TransferFunction::continuous({1.0}, {inertia_kgm2, viscous_nms});
  const auto angle_tf =
      solve::TransferFunction::continuous({1.0}, {inertia_kgm2, viscous_nms, 0.0});
  solve::DifferenceEquation speed_ccde(solve::zoh(speed_tf, sample_s));
  solve::DifferenceEquation angle_ccde(solve::zoh(angle_tf, sample_s));

  const auto steps = static_cast<std::int64_t>(std::llround(options.duration_s / sample_s));
  const auto every = std::max<std::int64_t>(1, std::llround(options.print_every_s / sample_s));

  fmt::print("Spindle drive, thesis chapter 5: J = {} kg m^2, b = {} N m s/rad, T = {} ms\n",
             inertia_kgm2, viscous_nms, sample_s * 1e3);
  fmt::print("motor envelope A: 35 N m to 1500 rpm, constant {:.2f} kW to 8000 rpm\n",
             motor.rated_power_w() / 1e3);
  fmt::print("torque command {} N m, no disturbance, {} s\n\n", options.command_nm,
             options.duration_s);
  fmt::print("{:>7} {:>11} {:>11} {:>13} {:>13} {:>9}\n", "t [s]", "RK4 [rpm]", "ZOH [rpm]",
             "RK4 [rad]", "ZOH [rad]", "T_m [N m]");

  double max_speed_diff = 0.0;
  double max_angle_diff = 0.0;
  auto print_row = [&](std::int64_t k, double torque) {
    fmt::print("{:7.2f} {:11.3f} {:11.3f} {:13.4f} {:13.4f} {:9.3f}\n",
               static_cast<double>(k) * sample_s, ode[1] * rpm, speed_ccde.output() * rpm, ode[0],
               angle_ccde.output(), torque);
  };
  print_row(0, motor.output_torque_nm(options.command_nm, 0.0));

  const auto start = std::chrono::steady_clock::now();
  for (std::int64_t k = 0; k < steps; ++k) {
    ode_torque_nm = motor.output_torque_nm(options.command_nm, ode[1]);
    rk4.do_step(spindle, ode, static_cast<double>(k) * sample_s, sample_s);

    const double ccde_torque = motor.output_torque_nm(options.command_nm, speed_ccde.output());
    speed_ccde.advance(ccde_torque);
    angle_ccde.advance(ccde_torque);

    max_speed_diff = std::max(max_speed_diff, std::abs(ode[1] - speed_ccde.output()));
    max_angle_diff = std::max(max_angle_diff, std::abs(ode[0] - angle_ccde.output()));
    if ((k + 1) % every == 0) print_row(k + 1, ode_torque_nm);
  }
  const std::chrono::duration<double> wall = std::chrono::steady_clock::now() - start;

  fmt::print("\nsteady state predicted by the envelope: {:.1f} rpm (T_r w_r / w = b w)\n",
             std::sqrt(motor.rated_power_w() / viscous_nms) * rpm);
  fmt::print("max |RK4 - ZOH|: speed {:.3e} rad/s, position {:.3e} rad\n", max_speed_diff,
             max_angle_diff);
  fmt::print("{} samples of both forms in {:.3f} s ({:.0f} samples/s)\n", steps, wall.count(),
             static_cast<double>(steps) / wall.count());
  return 0;
}

}  // namespace cadmus::app
