// Dead-zone backlash law (eq. 3.5) and the gear pair with backlash (eqs. 3.4-3.7).
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <limits>
#include <string>

#include "cadmus/error.hpp"
#include "cadmus/model/transmission/dead_zone.hpp"
#include "cadmus/model/transmission/gear_backlash.hpp"
#include "cadmus/solve/rk4.hpp"

namespace {

using cadmus::model::dead_zone_force;
using cadmus::model::DeadZone;
using cadmus::model::GearBacklash;

constexpr double eps = std::numeric_limits<double>::epsilon();
constexpr double gap_m = 2e-4;  // total backlash D
constexpr double half_gap_m = gap_m / 2;
constexpr double k_n_per_m = 1e7;

TEST(DeadZoneLaw, NoForceAnywhereInsideTheGap) {
  for (double d : {0.0, 0.3 * half_gap_m, -0.7 * half_gap_m, half_gap_m * (1 - 1e-12),
                   -half_gap_m * (1 - 1e-12), half_gap_m, -half_gap_m}) {
    EXPECT_EQ(dead_zone_force(d, gap_m, k_n_per_m), 0.0) << "d = " << d;
  }
}

TEST(DeadZoneLaw, ContinuousOnBothSidesOfEachEdge) {
  // Just outside an edge by e the force is k e; the only error is the rounding of
  // d -+ D/2, at most an ulp of D/2 each, hence the 2 eps D/2 k bound.
  const double e = 1e-9;
  const double rounding_n = 2 * eps * half_gap_m * k_n_per_m;
  for (double edge : {half_gap_m, -half_gap_m}) {
    const double outward = edge > 0 ? 1.0 : -1.0;
    EXPECT_EQ(dead_zone_force(edge - outward * e, gap_m, k_n_per_m), 0.0);
    EXPECT_EQ(dead_zone_force(edge, gap_m, k_n_per_m), 0.0);
    EXPECT_NEAR(dead_zone_force(edge + outward * e, gap_m, k_n_per_m), outward * k_n_per_m * e,
                rounding_n);
  }
}

TEST(DeadZoneLaw, LinearWithSlopeKOutsideTheGapAndOdd) {
  for (double beyond : {1e-7, 1e-5, 3e-4, 0.01}) {
    const double d = half_gap_m + beyond;
    EXPECT_NEAR(dead_zone_force(d, gap_m, k_n_per_m), k_n_per_m * beyond, 4 * eps * k_n_per_m * d);
    EXPECT_EQ(dead_zone_force(-d, gap_m, k_n_per_m), -dead_zone_force(d, gap_m, k_n_per_m));
    // Slope between two points on the same side: k, to the rounding of the difference.
    const double step = 1e-6;
    const double slope =
        (dead_zone_force(d + step, gap_m, k_n_per_m) - dead_zone_force(d, gap_m, k_n_per_m)) / step;
    EXPECT_NEAR(slope, k_n_per_m, 8 * eps * k_n_per_m * d / step);
  }
}

TEST(DeadZoneLaw, WithoutBacklashIsAPlainSpring) {
  for (double d : {-1e-3, -1e-9, 0.0, 2e-6, 5e-2}) {
    EXPECT_EQ(dead_zone_force(d, 0.0, k_n_per_m), k_n_per_m * d);
  }
}

TEST(DeadZoneContact, DampingIsOffByDefault) {
  const DeadZone contact("test", gap_m, k_n_per_m);
  EXPECT_EQ(contact.damping_n_s_per_m(), 0.0);
  for (double d : {-3e-4, -1e-4, 0.0, 5e-5, 2e-4}) {
    EXPECT_EQ(contact.force_n(d, 0.7), dead_zone_force(d, gap_m, k_n_per_m));
  }
}

TEST(DeadZoneContact, DampingActsOnlyInContactAndNeverPulls) {
  const double c = 2e3;
  const DeadZone contact("test", gap_m, k_n_per_m, c);
  EXPECT_EQ(contact.force_n(0.5 * half_gap_m, 1.0), 0.0);  // free flight: no drag
  const double d = half_gap_m + 1e-5;
  EXPECT_DOUBLE_EQ(contact.force_n(d, 0.01), k_n_per_m * 1e-5 + c * 0.01);
  EXPECT_DOUBLE_EQ(contact.force_n(-d, -0.01), -(k_n_per_m * 1e-5 + c * 0.01));
  // Separating fast: spring 100 N, damper -2000 N; a contact cannot pull, so 0.
  EXPECT_EQ(contact.force_n(d, -1.0), 0.0);
  EXPECT_EQ(contact.force_n(-d, 1.0), 0.0);
}

TEST(DeadZoneContact, EnergyIsTheIntegralOfTheForce) {
  const DeadZone contact("test", gap_m, k_n_per_m);
  EXPECT_EQ(contact.energy_j(0.9 * half_gap_m), 0.0);
  const double c = 3e-5;
  EXPECT_DOUBLE_EQ(contact.energy_j(half_gap_m + c), 0.5 * k_n_per_m * c * c);
  EXPECT_DOUBLE_EQ(contact.energy_j(-half_gap_m - c), 0.5 * k_n_per_m * c * c);
}

TEST(DeadZoneContact, RefusesNegativeOrNanParametersByName) {
  try {
    DeadZone("gear backlash", -0.001, k_n_per_m);
    FAIL() << "negative backlash accepted";
  } catch (const cadmus::Error& e) {
    EXPECT_EQ(e.code(), cadmus::ErrorCode::invalid_argument);
    EXPECT_EQ(std::string(e.what()), "gear backlash: backlash must be non-negative, got -0.001 m");
  }
  EXPECT_THROW(DeadZone("x", gap_m, -1.0), cadmus::Error);
  EXPECT_THROW(DeadZone("x", gap_m, k_n_per_m, std::nan("")), cadmus::Error);
  EXPECT_THROW(DeadZone("x", std::numeric_limits<double>::infinity(), k_n_per_m), cadmus::Error);
  EXPECT_NO_THROW(DeadZone("x", 0.0, 0.0, 0.0));
}

// Antenna-like mesh (listing B.3): pinion 5 mm, wheel 150 mm.
constexpr double r1_m = 0.005;
constexpr double r2_m = 0.150;

TEST(GearBacklash, OffsetIsAlongThePitchLine) {
  const GearBacklash mesh(r1_m, r2_m, 1e-6, 1e5);
  // Not at 0.3 and 0.01, where the two terms cancel to a few 1e-20 m whose
  // sign depends on the compiler's rounding of the products.
  EXPECT_DOUBLE_EQ(mesh.offset_m(0.3, 0.002), r1_m * 0.3 - r2_m * 0.002);
  EXPECT_DOUBLE_EQ(mesh.offset_rate_m_s(2.0, -1.0), r1_m * 2.0 + r2_m * 1.0);
}

TEST(GearBacklash, DrivingGearThatLeadsIsHeldBackAndPushesTheOther) {
  const double d_gap = 1e-6, k = 1e5;
  const GearBacklash mesh(r1_m, r2_m, d_gap, k);
  const double theta1 = (d_gap / 2 + 2e-6) / r1_m;  // 2 um past contact, wheel at 0
  const double f = mesh.force_n(theta1, 0.0);
  EXPECT_NEAR(f, k * 2e-6, 4 * eps * k * r1_m * theta1);
  const auto t = mesh.torques_nm(theta1, 0.0);
  EXPECT_LT(t.input_nm, 0.0);   // resists the drive
  EXPECT_GT(t.output_nm, 0.0);  // drives the wheel along
  EXPECT_DOUBLE_EQ(t.input_nm, -f * r1_m);
  EXPECT_DOUBLE_EQ(t.output_nm, f * r2_m);
  EXPECT_DOUBLE_EQ(t.output_nm / -t.input_nm, r2_m / r1_m);  // the mesh's torque ratio

  const auto back = mesh.torques_nm(-theta1, 0.0);  // other flank
  EXPECT_GT(back.input_nm, 0.0);
  EXPECT_LT(back.output_nm, 0.0);

  const auto free = mesh.torques_nm(0.4 * d_gap / r1_m, 0.0);  // inside the play
  EXPECT_EQ(free.input_nm, 0.0);
  EXPECT_EQ(free.output_nm, 0.0);
}

TEST(GearBacklash, TorquesAreMinusTheGradientOfTheContactEnergy) {
  // A wrong sign on either shaft would make the mesh create energy. The energy is
  // quadratic in the angles away from the edges, so a central difference is exact
  // but for rounding: eps E / delta per evaluation.
  const GearBacklash mesh(r1_m, r2_m, 1e-6, 1e5);
  const double th1 = 0.002, th2 = 0.00003;  // input leads: d = 5.5 um
  const double delta = 1e-7;
  const double e0 = mesh.energy_j(th1, th2);
  ASSERT_GT(e0, 0.0);
  const double tol_nm = 8 * eps * e0 / delta;
  const auto t = mesh.torques_nm(th1, th2);
  const double de_dth1 =
      (mesh.energy_j(th1 + delta, th2) - mesh.energy_j(th1 - delta, th2)) / (2 * delta);
  const double de_dth2 =
      (mesh.energy_j(th1, th2 + delta) - mesh.energy_j(th1, th2 - delta)) / (2 * delta);
  EXPECT_NEAR(t.input_nm, -de_dth1, tol_nm);
  EXPECT_NEAR(t.output_nm, -de_dth2, tol_nm);
}

// Two free shafts meeting across the play: an elastic impact. Without friction
// and contact damping the mesh must hand the relative pitch-line speed back
// reversed, keep the energy, and keep J1 w1 / r1 + J2 w2 / r2 (the mesh applies
// equal and opposite pitch-line forces).
struct FreeMesh {
  const GearBacklash& mesh;
  double j1_kg_m2, j2_kg_m2;
  void operator()(const std::array<double, 4>& x, std::array<double, 4>& dxdt, double) const {
    const auto t = mesh.torques_nm(x[0], x[2], x[1], x[3]);
    dxdt = {x[1], t.input_nm / j1_kg_m2, x[3], t.output_nm / j2_kg_m2};
  }
  [[nodiscard]] double energy_j(const std::array<double, 4>& x) const {
    return 0.5 * j1_kg_m2 * x[1] * x[1] + 0.5 * j2_kg_m2 * x[3] * x[3] + mesh.energy_j(x[0], x[2]);
  }
  [[nodiscard]] double momentum(const std::array<double, 4>& x) const {
    return j1_kg_m2 * x[1] / r1_m + j2_kg_m2 * x[3] / r2_m;
  }
};

TEST(GearBacklash, ImpactAcrossThePlayIsElasticUnderRk4) {
  const double j1 = 1e-4, j2 = j1 * 30 * 30;  // equal inertia reflected to the pitch line
  const double d_gap = r1_m * 70e-6;          // 70 urad at the motor shaft
  const double k = 10.0 / (r1_m * r1_m);      // 10 N m/rad at the motor shaft
  const GearBacklash mesh(r1_m, r2_m, d_gap, k);
  const FreeMesh plant{mesh, j1, j2};
  // Contact frequency of the relative coordinate: d'' = -F (r1^2/J1 + r2^2/J2).
  const double w_contact = std::sqrt(k * (r1_m * r1_m / j1 + r2_m * r2_m / j2));
  const double h = 1e-5;
  const double wh = w_contact * h;

  std::array<double, 4> x{0.0, 1.0, 0.0, 0.0};  // centred in the play, pinion moving
  const double v_rel0 = mesh.offset_rate_m_s(x[1], x[3]);
  const double e0 = plant.energy_j(x), p0 = plant.momentum(x);
  cadmus::solve::Rk4<std::array<double, 4>> rk4;
  // The gap closes after 35 us and the contact lasts pi/w, about 7 ms; stop at
  // the first step that ends released, before the teeth cross the 70 us play.
  bool touched = false, released = false;
  int steps = 0;
  for (; steps < 5000 && !released; ++steps) {
    rk4.do_step(plant, x, steps * h, h);
    const bool contact = mesh.contact().in_contact(mesh.offset_m(x[0], x[2]));
    released = touched && !contact;
    touched = touched || contact;
  }
  ASSERT_TRUE(released) << "no complete impact in " << steps << " steps";

  // A linear invariant: RK4 keeps it exactly; only rounding of each step remains.
  EXPECT_NEAR(plant.momentum(x), p0, steps * 4 * eps * std::abs(p0));
  // The force is continuous but its slope jumps at contact and at release. A step
  // across such a kink misses at most h^2/2 times the jump w^2 |v| of d''', so the
  // rebound speed is off by at most (w h)^2 |v| over both kinks and the energy
  // of relative motion by twice that share; the smooth contact phase adds O((w h)^4).
  const double v_rel = mesh.offset_rate_m_s(x[1], x[3]);
  EXPECT_NEAR(v_rel, -v_rel0, wh * wh * std::abs(v_rel0));
  EXPECT_NEAR(plant.energy_j(x), e0, 2 * wh * wh * e0);
}

TEST(GearBacklash, ContactDampingMakesTheImpactInelastic) {
  const double j1 = 1e-4, j2 = j1 * 900;
  const double k = 10.0 / (r1_m * r1_m);
  const GearBacklash mesh(r1_m, r2_m, r1_m * 70e-6, k, 20.0);
  const FreeMesh plant{mesh, j1, j2};
  std::array<double, 4> x{0.0, 1.0, 0.0, 0.0};
  const double e0 = plant.energy_j(x), v_rel0 = mesh.offset_rate_m_s(x[1], x[3]);
  cadmus::solve::Rk4<std::array<double, 4>> rk4;
  bool touched = false, released = false;
  for (int n = 0; n < 5000 && !released; ++n) {
    rk4.do_step(plant, x, n * 1e-5, 1e-5);
    const bool contact = mesh.contact().in_contact(mesh.offset_m(x[0], x[2]));
    released = touched && !contact;
    touched = touched || contact;
  }
  ASSERT_TRUE(released);
  const double v_rel = mesh.offset_rate_m_s(x[1], x[3]);
  EXPECT_LT(plant.energy_j(x), e0);
  EXPECT_LT(v_rel, 0.0);                         // still bounces back
  EXPECT_LT(std::abs(v_rel), std::abs(v_rel0));  // but slower
}

TEST(GearBacklash, PlayAndStiffnessGivenAtTheInputShaft) {
  // Listing B.3: 70 urad of play and 10 N m/rad, both at the motor shaft.
  const auto mesh = GearBacklash::from_input_shaft(r1_m, r2_m, 70e-6, 10.0);
  EXPECT_DOUBLE_EQ(mesh.contact().backlash_m(), r1_m * 70e-6);
  const double theta1 = 35e-6 + 1e-4;  // 100 urad past the half-play, wheel held at 0
  // Torque on the motor: -k_rot (theta1 - D_rad/2), to the rounding of the offset.
  EXPECT_NEAR(mesh.torques_nm(theta1, 0.0).input_nm, -10.0 * 1e-4, 16 * eps * 10.0 * theta1);
  EXPECT_EQ(mesh.torques_nm(34e-6, 0.0).input_nm, 0.0);
  EXPECT_THROW((void)GearBacklash::from_input_shaft(0.0, r2_m, 70e-6, 10.0), cadmus::Error);
  EXPECT_THROW((void)GearBacklash::from_input_shaft(r1_m, r2_m, -1e-6, 10.0), cadmus::Error);
  EXPECT_THROW((void)GearBacklash::from_input_shaft(r1_m, r2_m, 70e-6, -10.0), cadmus::Error);
}

TEST(GearBacklash, RefusesBadGeometryByName) {
  try {
    GearBacklash(0.0, r2_m, 1e-6, 1e5);
    FAIL() << "zero radius accepted";
  } catch (const cadmus::Error& e) {
    EXPECT_EQ(std::string(e.what()), "gear backlash: input pitch radius must be positive, got 0 m");
  }
  EXPECT_THROW(GearBacklash(r1_m, -0.1, 1e-6, 1e5), cadmus::Error);
  EXPECT_THROW(GearBacklash(r1_m, r2_m, -1e-6, 1e5), cadmus::Error);
  EXPECT_THROW(GearBacklash(r1_m, r2_m, 1e-6, -1e5), cadmus::Error);
  EXPECT_THROW(GearBacklash(r1_m, r2_m, 1e-6, 1e5, -1.0), cadmus::Error);
}

}  // namespace
