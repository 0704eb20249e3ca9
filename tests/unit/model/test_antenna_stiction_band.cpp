// The zero-speed bands that GearedAxis sizes from the solver step
// (docs/models/antenna.md, "Friction and stiction"): eps = 1.5 h T_c / J per
// shaft, wide enough to hold the speed change h 2 T_c / J of one step, and a
// shaft inside its band under a load below T_c held at exactly zero.
#include <gtest/gtest.h>

#include <array>
#include <cstdint>

#include "cadmus/model/antenna/geared_axis.hpp"
#include "cadmus/solve/rk4.hpp"

namespace {

using cadmus::model::antenna::AxisLoads;
using cadmus::model::antenna::AxisTable;
using cadmus::model::antenna::GearedAxis;

// Listing B.3's azimuth constants: total inertia, b2, T_c1, T_c2.
AxisTable azimuth() {
  return {.total_inertia_kg_m2 = 0.00017, .antenna_viscous_nm_s_per_rad = 0.0026,
          .motor_coulomb_nm = 0.1, .antenna_coulomb_nm = 36.0};
}

constexpr double step_s = 1e-4;  // antenna.yaml: 1 ms in 10 substeps

// The documented sizes, from the table alone: J1 = total / 2, J2 = N^2 J1.
double motor_band(double h) { return 1.5 * h * 0.1 / (0.00017 / 2.0); }
double antenna_band(double h) { return 1.5 * h * 36.0 / (0.00017 / 2.0 * 30.0 * 30.0); }

TEST(AntennaStictionBand, EachShaftsBandIsOnePointFiveHTcOverJ) {
  const GearedAxis axis(azimuth(), step_s);
  EXPECT_DOUBLE_EQ(axis.motor_friction().zero_band_m_s(), motor_band(step_s));
  EXPECT_DOUBLE_EQ(axis.antenna_friction().zero_band_m_s(), antenna_band(step_s));
  // docs/models/antenna.md's figures at h = 0.1 ms: 0.18 and 0.071 rad/s.
  EXPECT_NEAR(axis.motor_friction().zero_band_m_s(), 0.18, 0.005);
  EXPECT_NEAR(axis.antenna_friction().zero_band_m_s(), 0.071, 0.0005);
}

TEST(AntennaStictionBand, ScalesWithTheSolverStep) {
  for (const double h : {1e-3, 1e-4, 2.5e-5}) {
    const GearedAxis axis(azimuth(), h);
    EXPECT_DOUBLE_EQ(axis.motor_friction().zero_band_m_s(), motor_band(h)) << "h = " << h;
    EXPECT_DOUBLE_EQ(axis.antenna_friction().zero_band_m_s(), antenna_band(h)) << "h = " << h;
  }
}

TEST(AntennaStictionBand, HoldsTheLargestSpeedChangeOfOneStep) {
  const GearedAxis axis(azimuth(), step_s);
  // A stopping shaft under its friction T_c and a load below T_c changes speed
  // by less than h 2 T_c / J in one step; the band's width 2 eps must exceed it.
  const double motor_jump = step_s * 2.0 * 0.1 / axis.motor_inertia_kg_m2();
  const double antenna_jump = step_s * 2.0 * 36.0 / axis.antenna_inertia_kg_m2();
  EXPECT_GT(2.0 * axis.motor_friction().zero_band_m_s(), motor_jump);
  EXPECT_GT(2.0 * axis.antenna_friction().zero_band_m_s(), antenna_jump);
}

// State: motor angle, motor speed, antenna angle, antenna speed.
using State = std::array<double, 4>;

// RK4 steps of one axis under a held motor torque, the gears inside their play
// (delta = theta_m - 30 theta within 1 mrad of play: no mesh torque), the hold
// once per step before the solver.
State run_axis(const GearedAxis& axis, State x, double motor_torque_nm, int steps) {
  cadmus::solve::Rk4<State> rk4;
  constexpr double play_rad = 1e-3;
  const auto loads = [&](const State& s) {
    return axis.loads(motor_torque_nm, s[0], s[2], 0.0, play_rad);
  };
  const auto rhs = [&](const State& s, State& d, double /*t*/) {
    const auto r = axis.rates(loads(s), s[1], s[3]);
    d = {r.motor_speed_rad_s, r.motor_acceleration_rad_s2, r.antenna_speed_rad_s,
         r.antenna_acceleration_rad_s2};
  };
  for (std::int64_t k = 0; k < steps; ++k) {
    axis.hold_if_stuck(loads(x), x[1], x[3]);
    rk4.do_step(rhs, x, static_cast<double>(k) * step_s, step_s);
  }
  return x;
}

TEST(AntennaStictionBand, ShaftBelowItsBandUnderLoadBelowCoulombIsHeldAtExactlyZero) {
  const GearedAxis axis(azimuth(), step_s);
  const double eps_m = axis.motor_friction().zero_band_m_s();
  const double eps_a = axis.antenna_friction().zero_band_m_s();
  // Both shafts creeping inside their bands, the motor under 0.09 N m < T_c1.
  const State start{0.3, 0.5 * eps_m, 0.01, -0.5 * eps_a};
  const State end = run_axis(axis, start, 0.09, 1000);
  EXPECT_EQ(end[1], 0.0);
  EXPECT_EQ(end[3], 0.0);
  EXPECT_EQ(end[0], start[0]);  // not one rounding off: the rates are exactly 0
  EXPECT_EQ(end[2], start[2]);
}

TEST(AntennaStictionBand, ALoadAtCoulombOrAShaftOutsideTheBandIsNotHeld) {
  const GearedAxis axis(azimuth(), step_s);
  const double eps_m = axis.motor_friction().zero_band_m_s();
  // At rest under 0.11 N m > T_c1 the motor breaks away.
  const State broke = run_axis(axis, {0.3, 0.0, 0.01, 0.0}, 0.11, 10);
  EXPECT_GT(broke[1], 0.0);
  EXPECT_GT(broke[0], 0.3);
  // Just outside its band under a load below T_c the motor is not stopped at once:
  // the hold leaves it, and it slides one step before slowing into the band.
  double motor_speed = 1.01 * eps_m;
  double antenna_speed = 0.0;
  axis.hold_if_stuck(AxisLoads{.motor_nm = 0.09, .antenna_nm = 0.0}, motor_speed, antenna_speed);
  EXPECT_EQ(motor_speed, 1.01 * eps_m);
  const State slid = run_axis(axis, {0.3, 1.01 * eps_m, 0.01, 0.0}, 0.09, 1);
  EXPECT_GT(slid[0], 0.3);
}

}  // namespace
