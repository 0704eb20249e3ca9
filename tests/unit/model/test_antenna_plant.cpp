// The antenna plant scenarios/antenna/antenna.yaml (thesis section 4.3), built through
// the plant compiler and run offline: stiction holds it exactly, the gear turns
// the antenna 30 times slower than the motor, the elevation stop pushes back, and
// one-axis mode puts the free axis on the satellite.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <filesystem>
#include <numbers>
#include <stdexcept>
#include <string>

#include "cadmus/plant/plant.hpp"
#include "plantdef/build_plant.hpp"
#include "plantdef/parse_plant.hpp"
#include "support/allocation_counter.hpp"

namespace fs = std::filesystem;
using cadmus::plant::Handle;
using cadmus::plant::Plant;

namespace {

constexpr double pi = std::numbers::pi;
constexpr double ratio = 30.0;
const std::array<const char*, 8> state_names = {"psi_m",   "omega_psi_m",   "psi",   "omega_psi",
                                                "theta_m", "omega_theta_m", "theta", "omega_theta"};

// Built once per test binary (a compile takes seconds); each test loads its own instance.
const fs::path& shared_object() {
  static const fs::path so = [] {
    const fs::path file = fs::path(CADMUS_SOURCE_DIR) / "scenarios/antenna/antenna.yaml";
    cadmus::plantdef::Diagnostics d(file.string());
    cadmus::plantdef::PlantSpec spec;
    if (!cadmus::plantdef::check_plant(file, d, spec)) throw std::runtime_error(d.format());
    auto options = cadmus::plantdef::default_build_options();
    options.cache_dir = fs::path(CADMUS_BINARY_DIR) / "tests" / "plant-cache";
    return cadmus::plantdef::build_plant(spec, options).shared_object;
  }();
  return so;
}

Plant calm_plant() {
  Plant p = Plant::load(shared_object());
  p.handle("wind_strength").set(0.0);
  return p;
}

void run(Plant& p, int steps) {
  for (int k = 0; k < steps; ++k) ASSERT_EQ(p.step(), -1) << "non-finite state at step " << k;
}

TEST(AntennaPlant, SamplesAtOneMillisecondWithTenSubsteps) {
  Plant p = Plant::load(shared_object());
  EXPECT_DOUBLE_EQ(p.sample_time_s(), 1e-3);
  EXPECT_EQ(p.substeps(), 10);
  for (const char* name : {"psi", "theta", "psi_ref", "theta_ref", "signal", "wind_yaw",
                           "wind_speed", "torque_az", "torque_el", "backlash", "axis_mode"}) {
    EXPECT_NO_THROW((void)p.index_of(name)) << name;
  }
  // t = 0 is the satellite's rise: -1 degree.
  EXPECT_NEAR(p.handle("theta_ref").get(), -pi / 180, 1e-13);
}

// No torque, no wind: every shaft is at rest under a load below its Coulomb
// level, so every speed is held at exactly zero and nothing moves, bit for bit.
TEST(AntennaPlant, StaysExactlyAtRestWithoutTorqueOrWind) {
  Plant p = calm_plant();
  run(p, 5000);
  for (const char* name : state_names) EXPECT_EQ(p.handle(name).get(), 0.0) << name;
  EXPECT_DOUBLE_EQ(p.time_s(), 5.0);
}

// 0.6 N m on the azimuth motor beats its own 0.1 N m Coulomb level but not the
// antenna's 36 N m through the gear: the motor crosses the play and winds the
// 10 N m/rad contact. Even the overshoot of a step load on a spring, twice the
// static wind-up (0.5 N m net), gives the antenna only N 2 x 0.5 = 30 N m plus
// the few uJ gained in the 70 urad play. The motor then sticks where the
// contact's torque is within 0.1 N m of 0.6 N m; the antenna never moves.
TEST(AntennaPlant, MotorTorqueBelowTheAntennaFrictionOnlyWindsTheContact) {
  Plant p = calm_plant();
  p.handle("torque_az").set(0.6);
  run(p, 2000);
  EXPECT_EQ(p.handle("psi").get(), 0.0);
  EXPECT_EQ(p.handle("omega_psi").get(), 0.0);
  EXPECT_EQ(p.handle("omega_psi_m").get(), 0.0) << "the motor must have stuck";
  const double half_play = 70e-6 / 2;
  const double lead = p.handle("psi_m").get();
  EXPECT_GE(lead, half_play + (0.6 - 0.1) / 10.0);
  EXPECT_LE(lead, half_play + (0.6 + 0.1) / 10.0);
}

// 5 N m on the azimuth motor: the pair accelerates until the drive's limit
// 30 x w_c / w meets the friction, T_c1 + T_c2/N + (b1 + b2/N^2) w at the motor.
// In that steady state the contact is wound by a constant amount, so the motor
// turns exactly N times as far as the antenna.
TEST(AntennaPlant, GearTurnsTheAntennaThirtyTimesSlowerThanTheMotor) {
  Plant p = calm_plant();
  p.handle("torque_az").set(5.0);
  Handle psi_m = p.handle("psi_m"), psi = p.handle("psi");
  run(p, 1000);  // 1 s: the slow mode's time constant is about 30 ms
  const double m1 = psi_m.get(), a1 = psi.get();
  run(p, 1000);
  const double m2 = psi_m.get(), a2 = psi.get();
  // Residual transient: the contact mode decays at (b1/J1)/2 = 15 /s, so after
  // 1 s its share of the 0.12 rad wind-up is below 1e-7 rad, against a travel of
  // about 1000 rad: 1e-10 relative. 1e-8 leaves room for RK4's rounding.
  EXPECT_NEAR((m2 - m1) / (a2 - a1), ratio, ratio * 1e-8);
  EXPECT_NEAR(p.handle("omega_psi_m").get() / p.handle("omega_psi").get(), ratio, ratio * 1e-8);
  // The terminal speed: 30 w_c / w - T_c1 - T_c2/N - b w = 0.
  const double wc = 1200 * pi / 30, b2 = 0.0026, b1 = b2 * (ratio - 1) / ratio;
  const double b = b1 + b2 / (ratio * ratio), friction = 0.1 + 36.0 / ratio;
  const double w = (-friction + std::sqrt(friction * friction + 4 * b * 30 * wc)) / (2 * b);
  EXPECT_NEAR(p.handle("omega_psi_m").get(), w, w * 1e-8);
  EXPECT_NEAR(p.handle("motor_torque_az").get(), 30 * wc / w, 1e-8);
}

// Driven down with 5 N m, the elevation passes 0 and the end stop's 2500 N m/rad
// pushes back: it comes to rest where the stop balances the gear's push within the
// antenna's 18 N m Coulomb level, not running away. Released, the stop throws it
// back up, no further than the stored energy can carry it against 18 N m.
TEST(AntennaPlant, ElevationStopPushesBackBelowZero) {
  Plant p = calm_plant();
  p.handle("torque_el").set(-5.0);
  Handle theta = p.handle("theta");
  run(p, 2000);
  const double pushed = theta.get();
  EXPECT_LT(pushed, 0.0);
  EXPECT_EQ(p.handle("omega_theta").get(), 0.0) << "at rest against the stop";
  // The gear's push is N tau with tau within T_c1 of 5 N m; the stop balances it
  // within T_c2.
  EXPECT_GE(-pushed, (ratio * (5.0 - 0.1) - 18.0) / 2500.0);
  EXPECT_LE(-pushed, (ratio * (5.0 + 0.1) + 18.0) / 2500.0);
  // Energy stored at rest: the stop's 2500 theta^2 / 2 and the contact's
  // tau^2 / (2 x 10), with tau at most 5.1 N m.
  const double stored = 2500.0 * pushed * pushed / 2 + 5.1 * 5.1 / 20.0;
  p.handle("torque_el").set(0.0);
  run(p, 3000);
  EXPECT_GT(theta.get(), pushed);
  EXPECT_LE(theta.get() - pushed, stored / 18.0);
  EXPECT_EQ(p.handle("omega_theta").get(), 0.0) << "at rest again";
}

// axis_mode 1: the azimuth is driven (here not at all), the elevation sits on the
// satellite exactly at every sample, its motor at N theta.
TEST(AntennaPlant, OneAxisModeKeepsTheOtherAxisOnTheSatellite) {
  Plant p = calm_plant();
  p.handle("axis_mode").set(1.0);
  Handle theta = p.handle("theta"), ref = p.handle("theta_ref"), motor = p.handle("theta_m");
  for (int k = 0; k < 3000; ++k) {
    ASSERT_EQ(p.step(), -1);
    ASSERT_EQ(theta.get(), ref.get()) << "at step " << k;
    ASSERT_EQ(motor.get(), ratio * ref.get());
  }
  EXPECT_GT(theta.get(), -pi / 180) << "rising";
  EXPECT_EQ(p.handle("psi").get(), 0.0);
  // Elevation right, azimuth 2.87 rad off: no signal to speak of.
  EXPECT_LT(p.handle("signal").get(), 1e-100);
}

// The wind is seeded: two plants with one seed see the same wind and move the
// same; another seed gives another wind.
TEST(AntennaPlant, WindIsReproducibleUnderASeed) {
  Plant a = Plant::load(shared_object()), b = Plant::load(shared_object()),
        c = Plant::load(shared_object());
  c.handle("wind_seed").set(99.0);
  c.reset();  // the seed reaches the wind model at reset
  bool differs = false;
  for (int k = 0; k < 20000; ++k) {
    ASSERT_EQ(a.step(), -1);
    ASSERT_EQ(b.step(), -1);
    ASSERT_EQ(c.step(), -1);
    ASSERT_EQ(a.handle("wind_speed").get(), b.handle("wind_speed").get());
    ASSERT_LE(a.handle("wind_speed").get(), 30.0);
    differs = differs || a.handle("wind_yaw").get() != c.handle("wind_yaw").get();
  }
  for (const char* name : state_names) EXPECT_EQ(a.handle(name).get(), b.handle(name).get());
  EXPECT_TRUE(differs);
  EXPECT_GT(a.handle("wind_speed").get(), 0.0);
}

// A step, wind and satellite included, allocates nothing (CONTRIBUTING: the
// real-time loop's budget). 20 s of gusting wind in both axes, driven.
TEST(AntennaPlant, StepsWithoutAllocating) {
  Plant p = Plant::load(shared_object());
  p.handle("torque_az").set(3.0);
  p.handle("torque_el").set(2.0);
  Handle signal = p.handle("signal");
  const long before = cadmus::test::thread_allocations;
  double sum = 0.0;
  for (int k = 0; k < 20000; ++k) {
    if (p.step() != -1) break;
    sum += signal.get();
  }
  EXPECT_EQ(cadmus::test::thread_allocations - before, 0);
  EXPECT_GE(sum, 0.0);
  EXPECT_EQ(p.step_index(), 20000);
  const long check = cadmus::test::thread_allocations;
  int* volatile probe = new int(1);  // volatile: not optimised out
  delete probe;
  EXPECT_GE(cadmus::test::thread_allocations - check, 1)
      << "the counting operator new is not in use";
}

}  // namespace
