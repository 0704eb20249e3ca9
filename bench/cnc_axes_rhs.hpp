// Right-hand side of the 3-axis CNC milling centre with backlash (thesis
// chapter 6), written out by hand. It is what the steppers are benchmarked on, and the
// reference a generated plant is to be checked against, so it favours a literal
// reading of the equations over speed.
//
// Per axis a (0 = x, 1 = y, 2 = z) four states, at index 4a + offset:
//   theta  [rad]    screw angle                 (offset 0)
//   omega  [rad/s]  screw speed, theta'         (offset 1)
//   pos    [m]      table position, x           (offset 2)
//   vel    [m/s]    table speed, x'             (offset 3)
//
// Equations per axis (thesis numbering, chapter 6):
//   (6.2)  J theta'' = T_m - h_s/(2 pi eta_s) F_s - (b |theta'|^(2/3) + T_f) sgn(theta')
//          ((6.9) prints |theta'|^2; departure D19 in docs/sources.md: 2/3 on all axes)
//   (6.1)  m x'' = F_s - F_cut - F_f sgn(x')        (z also - W, W = m_z g, 6.10/6.13)
//   (6.3)  F_s = k (d - D/2)  for d >  D/2
//              = 0            for |d| <= D/2
//              = k (d + D/2)  for d < -D/2,   d = h_s theta/(2 pi) - x
//
// Inputs (motor torques, cutting forces) are public members the caller sets
// between steps; a stepper sees them constant over a step (zero-order hold).
#pragma once

#include <array>
#include <cmath>
#include <cstddef>
#include <numbers>

namespace cadmus::bench {

struct CncAxesRhs {
  static constexpr std::size_t axes = 3;
  static constexpr std::size_t states_per_axis = 4;
  using State = std::array<double, axes * states_per_axis>;

  // Offsets of an axis's states within its block of four.
  static constexpr std::size_t theta_rad = 0;
  static constexpr std::size_t omega_rad_s = 1;
  static constexpr std::size_t pos_m = 2;
  static constexpr std::size_t vel_m_s = 3;

  static constexpr std::size_t z_axis = 2;

  // thesis Table 6.1, in axis order x, y, z.
  static constexpr std::array<double, axes> mass_kg{130.0, 331.97, 260.0};
  static constexpr std::array<double, axes> dry_friction_force_n{200.0, 200.0, 200.0};
  static constexpr std::array<double, axes> inertia_kg_m2{7.9941e-3, 16.4838e-3, 19.7446e-3};
  static constexpr std::array<double, axes> dry_friction_torque_nm{1.1, 1.5, 2.1};
  static constexpr double viscous_nm_s_per_rad = 0.0005;
  static constexpr double screw_lead_m = 0.010;  // table travel per screw revolution
  static constexpr double screw_efficiency = 0.95;
  static constexpr double gravity_m_s2 = 9.80665;
  // Table travel [m] per radian of screw rotation, h_s / (2 pi).
  static constexpr double lead_m_per_rad = screw_lead_m / (2 * std::numbers::pi);

  // Backlash width D and contact stiffness k are NOT from the source (the
  // thesis does not give them; docs/sources.md). These are benchmark choices, not
  // validated parameters of the machine; with them the contact mode is about
  // 280 rad/s, well inside RK4's stability limit at h = 1 ms.
  static constexpr double backlash_m = 20e-6;
  static constexpr double contact_stiffness_n_per_m = 1e7;

  // Inputs, held constant over a step.
  std::array<double, axes> motor_torque_nm{};
  std::array<double, axes> cutting_force_n{};

  void operator()(const State& x, State& dxdt, double /*t_s*/) const {
    for (std::size_t a = 0; a < axes; ++a) axis_rhs(a, x, dxdt);
  }

  // sgn with sgn(0) = 0, so an axis at rest feels no dry friction
  // (std::copysign would give it the full friction of either sign).
  [[nodiscard]] static constexpr double sgn(double v) noexcept {
    return static_cast<double>((v > 0.0) - (v < 0.0));
  }

  // Screw-to-table force of the dead-zone backlash law (6.3), for the
  // compression d [m] of the screw-nut contact.
  [[nodiscard]] static constexpr double screw_force_n(double d_m) noexcept {
    constexpr double half_gap = backlash_m / 2;
    if (d_m > half_gap) return contact_stiffness_n_per_m * (d_m - half_gap);
    if (d_m < -half_gap) return contact_stiffness_n_per_m * (d_m + half_gap);
    return 0.0;
  }

 private:
  void axis_rhs(std::size_t a, const State& x, State& dxdt) const {
    const std::size_t i = a * states_per_axis;
    const double theta = x[i + theta_rad];
    const double omega = x[i + omega_rad_s];
    const double pos = x[i + pos_m];
    const double vel = x[i + vel_m_s];

    const double f_screw = screw_force_n(lead_m_per_rad * theta - pos);

    // (6.2): the screw force seen at the shaft, h_s/(2 pi eta_s) F_s.
    const double load_torque = lead_m_per_rad / screw_efficiency * f_screw;
    const double friction_torque =
        (viscous_nm_s_per_rad * std::pow(std::abs(omega), 2.0 / 3.0) +
         dry_friction_torque_nm[a]) *
        sgn(omega);
    const double omega_dot =
        (motor_torque_nm[a] - load_torque - friction_torque) / inertia_kg_m2[a];

    // (6.1), with the headstock weight on the z axis only.
    const double weight_n = a == z_axis ? mass_kg[a] * gravity_m_s2 : 0.0;
    const double vel_dot = (f_screw - cutting_force_n[a] -
                            dry_friction_force_n[a] * sgn(vel) - weight_n) /
                           mass_kg[a];

    dxdt[i + theta_rad] = omega;
    dxdt[i + omega_rad_s] = omega_dot;
    dxdt[i + pos_m] = vel;
    dxdt[i + vel_m_s] = vel_dot;
  }
};

}  // namespace cadmus::bench
