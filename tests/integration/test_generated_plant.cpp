// A plant built from YAML, through the real compiler and loader: it must be
// the same system as the hand-written one, and its interface must behave as
// documented (handles, reset, clamping, arrays and integer types).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "cadmus/error.hpp"
#include "cadmus/plant/plant.hpp"
#include "cadmus/solve/rk4.hpp"
#include "cnc_axes_rhs.hpp"
#include "plantdef/build_plant.hpp"
#include "plantdef/parse_plant.hpp"

namespace fs = std::filesystem;
using cadmus::plant::Plant;

namespace {

Plant build(const std::string& relative) {
  const fs::path file = fs::path(CADMUS_SOURCE_DIR) / relative;
  cadmus::plantdef::Diagnostics d(file.string());
  cadmus::plantdef::PlantSpec spec;
  if (!cadmus::plantdef::check_plant(file, d, spec)) throw std::runtime_error(d.format());
  auto options = cadmus::plantdef::default_build_options();
  options.cache_dir = fs::path(CADMUS_BINARY_DIR) / "tests" / "plant-cache";
  return Plant::load(cadmus::plantdef::build_plant(spec, options).shared_object);
}

// The generated 3-axis CNC plant and bench/cnc_axes_rhs.hpp, both stepped by
// RK4 from the same moving state for 1000 steps (1 s), agree to rounding:
// the same equations in the same order, so any difference is the compiler's
// freedom with floating point, bounded here at 1e-12 relative.
TEST(GeneratedPlant, CncEqualsTheHandWrittenRightHandSide) {
  using cadmus::bench::CncAxesRhs;
  Plant plant = build("scenarios/cnc/cnc_3axis_backlash.yaml");
  CncAxesRhs rhs;
  rhs.motor_torque_nm = {5.0, 8.0, 12.0};
  rhs.cutting_force_n = {1000.0, 800.0, 100.0};
  const char* axes[] = {"x", "y", "z"};
  const char* states[] = {"theta_", "omega_", "pos_", "vel_"};
  CncAxesRhs::State x{};
  std::vector<cadmus::plant::Handle> handles;
  for (int a = 0; a < 3; ++a) {
    plant.handle(std::string("torque_") + axes[a]).set(rhs.motor_torque_nm[a]);
    plant.handle(std::string("cut_") + axes[a]).set(rhs.cutting_force_n[a]);
    const double theta = 1.0 + a, omega = 80.0 + 20.0 * a;
    const double start[] = {theta, omega, CncAxesRhs::lead_m_per_rad * theta,
                            0.9 * CncAxesRhs::lead_m_per_rad * omega};
    for (int s = 0; s < 4; ++s) {
      x[4 * a + s] = start[s];
      handles.push_back(plant.handle(std::string(states[s]) + axes[a]));
      handles.back().set(start[s]);
    }
  }
  cadmus::solve::Rk4<CncAxesRhs::State> rk4;
  double worst = 0.0;
  for (int k = 0; k < 1000; ++k) {
    rk4.do_step(rhs, x, k * 1e-3, 1e-3);
    ASSERT_EQ(plant.step(), -1) << "non-finite state at step " << k;
    for (std::size_t i = 0; i < 12; ++i) {
      worst = std::max(worst, std::abs(handles[i].get() - x[i]) / std::max(1e-3, std::abs(x[i])));
    }
  }
  EXPECT_LT(worst, 1e-12);
  EXPECT_DOUBLE_EQ(plant.time_s(), 1.0);
}

TEST(GeneratedPlant, MetadataDescribesEveryDeclaration) {
  Plant p = build("tests/plantdef/good/every_feature.yaml");
  EXPECT_EQ(p.name(), "every_feature");
  EXPECT_EQ(p.solver(), "abm4");
  EXPECT_DOUBLE_EQ(p.sample_time_s(), 0.002);
  EXPECT_EQ(p.substeps(), 4);
  const auto& v = p.variables()[p.index_of("weights")];
  EXPECT_EQ(v.kind, cadmus::plant::Kind::constant);
  EXPECT_EQ(v.type, cadmus::plant::Type::f32);
  EXPECT_EQ(v.length, 3u);
  const auto& force = p.variables()[p.index_of("force")];
  EXPECT_EQ(force.unit, "N");
  EXPECT_EQ(force.min, -10.0);
  EXPECT_EQ(force.max, 10.0);
  EXPECT_EQ(p.variables()[p.index_of("energy")].kind, cadmus::plant::Kind::output);
  EXPECT_THROW((void)p.index_of("nothing"), cadmus::Error);
  EXPECT_THROW((void)p.handle("weights", 3), cadmus::Error);
}

TEST(GeneratedPlant, HandlesReadAndWriteEveryTypeAndElement) {
  Plant p = build("tests/plantdef/good/every_feature.yaml");
  EXPECT_EQ(p.handle("code").get(), -300.0);                // int16 constant
  EXPECT_FLOAT_EQ(static_cast<float>(p.handle("weights", 1).get()), 0.25f);
  auto tap = p.handle("taps", 2);                            // uint8 parameter
  EXPECT_EQ(tap.get(), 3.0);
  tap.set(200.0);
  EXPECT_EQ(tap.get(), 200.0);
  EXPECT_EQ(p.handle("taps", 1).get(), 2.0) << "the neighbour element must be untouched";
  tap.set(300.0);
  EXPECT_EQ(tap.get(), 255.0) << "an integer saturates at its type's end";
  tap.set(-4.0);
  EXPECT_EQ(tap.get(), 0.0);
  tap.set(std::nan(""));
  EXPECT_EQ(tap.get(), 0.0);
  auto samples = p.handle("samples");  // uint32
  samples.set(1e12);
  EXPECT_EQ(samples.get(), 4294967295.0);
  EXPECT_DOUBLE_EQ(p.handle("x").get(), 0.1);                // state initial value
  // Outputs are computed at creation, before any step.
  EXPECT_DOUBLE_EQ(p.handle("energy").get(), 0.5 * 40.0 * 0.1 * 0.1);
}

TEST(GeneratedPlant, InputsAreClampedToTheirDeclaredRange) {
  Plant p = build("tests/plantdef/good/every_feature.yaml");
  auto force = p.handle("force");
  force.set(25.0);
  p.step_checked();
  EXPECT_EQ(force.get(), 10.0);
}

TEST(GeneratedPlant, ResetRestoresStatesAndVariablesButKeepsParameters) {
  Plant p = build("tests/plantdef/good/every_feature.yaml");
  p.handle("stiffness").set(55.0);
  p.handle("force").set(2.0);
  std::vector<double> first;
  for (int k = 0; k < 50; ++k) {
    p.step_checked();
    first.push_back(p.handle("x").get());
  }
  EXPECT_EQ(p.handle("samples").get(), 50.0);
  EXPECT_EQ(p.step_index(), 50);
  p.reset();
  EXPECT_EQ(p.step_index(), 0);
  EXPECT_EQ(p.handle("samples").get(), 0.0);
  EXPECT_DOUBLE_EQ(p.handle("x").get(), 0.1);
  EXPECT_EQ(p.handle("stiffness").get(), 55.0);
  EXPECT_EQ(p.handle("force").get(), 2.0);
  // Same trajectory again, ABM4's start-up included: the stepper was reset too.
  for (int k = 0; k < 50; ++k) {
    p.step_checked();
    EXPECT_EQ(p.handle("x").get(), first[k]) << "step " << k;
  }
}

}  // namespace

// Values set before the first step reach the outputs, not only after a step:
// the first record of a run must agree with what was set. A state set is
// taken in at once (the plant is told of the edit); a parameter when asked.
TEST(GeneratedPlant, RefreshedOutputsFollowValuesSetBetweenSteps) {
  Plant p = build("scenarios/spindle/spindle_ode.yaml");
  p.handle("omega").set(10.0);
  EXPECT_DOUBLE_EQ(p.handle("speed_rpm").get(), 10.0 * 60.0 / (2.0 * 3.14159265358979323846));

  Plant q = build("tests/plantdef/good/every_feature.yaml");
  q.handle("stiffness").set(80.0);
  EXPECT_DOUBLE_EQ(q.handle("energy").get(), 0.5 * 40.0 * 0.1 * 0.1);  // as computed at creation
  q.refresh_outputs();
  EXPECT_DOUBLE_EQ(q.handle("energy").get(), 0.5 * 80.0 * 0.1 * 0.1);
}

// A model that refuses its parameters at reset is an error naming the model's
// complaint, and the plant stays usable: the orbit that never rises.
TEST(GeneratedPlant, AResetRefusedByAModelThrowsAndLeavesThePlantWhole) {
  Plant p = build("scenarios/antenna/antenna.yaml");
  p.handle("altitude").set(100e3);
  p.handle("inclination").set(0.5);
  p.handle("node_longitude").set(1.5707963);
  try {
    p.reset();
    FAIL() << "the reset was accepted";
  } catch (const cadmus::Error& e) {
    EXPECT_NE(std::string(e.what()).find("plant 'antenna': satellite: the orbit never rises"), std::string::npos)
        << e.what();
  }
  p.handle("altitude").set(200e3);
  p.handle("inclination").set(0.2617993877991494);
  p.handle("node_longitude").set(3.151592653589793);
  p.reset();
  p.step_checked();
  EXPECT_GT(p.handle("pass_length").get(), 155.0);
}
