// The double-precision spindle plant as scenarios/spindle/spindle_ode.yaml defines
// it: envelope-A motor deciding its torque from the speed at the start of the step
// and holding it, J w' = T_m - T_d - b w, theta' = w, by Cadmus's RK4 at 1 ms.
#pragma once

#include <array>

#include "cadmus/model/torque_envelope_a.hpp"
#include "cadmus/solve/rk4.hpp"
#include "spindle_coefficients.hpp"

namespace cadmus::hw {

class SpindleDoublePlant {
 public:
  void step(double torque_command_nm, double load_nm) {
    using namespace spindle;
    motor_torque_ = motor_.output_torque_nm(torque_command_nm, x_[1]);
    const double net = motor_torque_ - load_nm;
    auto f = [net](const std::array<double, 2>& x, std::array<double, 2>& dxdt, double) {
      dxdt[0] = x[1];
      dxdt[1] = (net - kB * x[1]) / kJ;
    };
    rk4_.do_step(f, x_, t_, kStepS);
    t_ += kStepS;
  }
  [[nodiscard]] double theta() const { return x_[0]; }
  [[nodiscard]] double omega() const { return x_[1]; }
  [[nodiscard]] double motor_torque() const { return motor_torque_; }

 private:
  model::TorqueEnvelopeA motor_{spindle::kRatedTorqueNm, spindle::kRatedSpeed, spindle::kPeakSpeed};
  solve::Rk4<std::array<double, 2>> rk4_;
  std::array<double, 2> x_{0.0, 0.0};
  double t_ = 0, motor_torque_ = 0;
};

}  // namespace cadmus::hw
