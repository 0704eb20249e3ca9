// The plant interface keeps its promise: whatever the plant's code throws
// comes back as a cadmus::Error with the plant's message (no exception crosses
// the C boundary, so nothing calls std::terminate); a shared object of
// another interface version is refused by name; constants cannot be set; an
// edited state starts ABM4's history again.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "cadmus/error.hpp"
#include "cadmus/plant/plant.hpp"
#include "plantdef/build_plant.hpp"
#include "plantdef/parse_plant.hpp"

namespace fs = std::filesystem;
using cadmus::plant::Plant;

namespace {

Plant build(const std::string& name) {
  const fs::path file = fs::path(CADMUS_SOURCE_DIR) / "tests/plantdef/abi" / name;
  cadmus::plantdef::Diagnostics d(file.string());
  cadmus::plantdef::PlantSpec spec;
  if (!cadmus::plantdef::check_plant(file, d, spec)) throw std::runtime_error(d.format());
  auto options = cadmus::plantdef::default_build_options();
  options.cache_dir = fs::path(CADMUS_BINARY_DIR) / "tests" / "plant-cache";
  return Plant::load(cadmus::plantdef::build_plant(spec, options).shared_object);
}

// The message of the cadmus::Error that f throws; fails the test if none.
template <class F>
std::string error_of(F&& f) {
  try {
    f();
  } catch (const cadmus::Error& e) {
    return e.what();
  }
  ADD_FAILURE() << "no cadmus::Error was thrown";
  return "";
}

TEST(PlantAbi, AModelThatThrowsAtResetIsAnErrorAndThePlantStaysWhole) {
  Plant p = build("throws.yaml");
  p.handle("table_size").set(1e30);  // saturates at 2^64 - 1: no vector that long
  const std::string message = error_of([&] { p.reset(); });
  EXPECT_EQ(message.rfind("plant 'throws': ", 0), 0u) << message;
  EXPECT_NE(message.find("vector"), std::string::npos) << message;  // the library's own words
  p.handle("table_size").set(8);
  p.reset();
  p.step_checked();
  EXPECT_EQ(p.step_index(), 1);
}

TEST(PlantAbi, AnEquationThatThrowsInAStepIsAnErrorWithTheStep) {
  Plant p = build("throws.yaml");
  std::string message;
  for (int k = 0; k < 20 && message.empty(); ++k) {
    try {
      p.step_checked();
    } catch (const cadmus::Error& e) {
      message = e.what();
    }
  }
  EXPECT_NE(message.find("plant 'throws': y left its table at t = 0.05 s"), std::string::npos)
      << message;
  EXPECT_NE(message.find("in step"), std::string::npos) << message;
  EXPECT_NE(message.find("t = 0.0"), std::string::npos) << message;
}

TEST(PlantAbi, SomethingThatIsNotAnExceptionIsCaughtToo) {
  Plant p = build("throws.yaml");
  p.handle("throw_at_step").set(2);
  p.step_checked();
  p.step_checked();
  const std::string message = error_of([&] { (void)p.step(); });
  EXPECT_NE(message.find("plant 'throws': it threw something that is not a std::exception"),
            std::string::npos)
      << message;
}

TEST(PlantAbi, AnOutputThatRefusesAnEditedStateIsAnError) {
  Plant p = build("throws.yaml");
  auto y = p.handle("y");
  const std::string message = error_of([&] { y.set(200.0); });
  EXPECT_NE(message.find("plant 'throws': y above 100 has no meaning (after a state was edited)"),
            std::string::npos)
      << message;
  y.set(2.0);
  EXPECT_EQ(p.handle("y_checked").get(), 2.0);  // taken in: the outputs follow the edit
}

TEST(PlantAbi, APlantOfAnotherInterfaceVersionIsRefusedByName) {
  const std::string message = error_of([] { (void)Plant::load(CADMUS_OLD_PLANT); });
  EXPECT_NE(message.find("plant 'old_spindle'"), std::string::npos) << message;
  EXPECT_NE(message.find(CADMUS_OLD_PLANT), std::string::npos) << message;
  EXPECT_NE(message.find("interface version 2; this cadmus loads version " +
                         std::to_string(CADMUS_PLANT_ABI_VERSION)),
            std::string::npos)
      << message;
  EXPECT_NE(message.find("rebuild it"), std::string::npos) << message;
}

TEST(PlantAbi, ConstantsAreReadOnlyThroughHandles) {
  Plant p = build("constants.yaml");
  auto k = p.handle("stiffness");
  EXPECT_FALSE(k.writable());
  EXPECT_TRUE(p.handle("damping").writable());
  EXPECT_EQ(k.get(), 40.0);
  const std::string message = error_of([&] { k.set(1.0); });
  EXPECT_NE(message.find("'stiffness' is a constant of plant 'edited'"), std::string::npos)
      << message;
  EXPECT_NE(message.find("declare it as a parameter"), std::string::npos) << message;
  EXPECT_EQ(k.get(), 40.0);
}

std::vector<std::array<double, 2>> trajectory(Plant& p, int steps) {
  std::vector<std::array<double, 2>> out;
  auto theta = p.handle("theta");
  auto omega = p.handle("omega");
  for (int k = 0; k < steps; ++k) {
    p.step_checked();
    out.push_back({theta.get(), omega.get()});
  }
  return out;
}

// The plant is autonomous, so after an edit it must follow the trajectory of
// a fresh plant started from the edited state, step for step. Without the
// restart ABM4 would extrapolate slopes of the trajectory before the edit.
TEST(PlantAbi, AnEditedStateUnderAbm4FollowsAFreshStartFromIt) {
  Plant edited = build("constants.yaml");
  edited.handle("theta").set(0.3);
  (void)trajectory(edited, 25);  // a history of slopes that the edit makes wrong
  edited.handle("theta").set(1.2);
  edited.handle("omega").set(-0.5);
  EXPECT_DOUBLE_EQ(edited.handle("energy").get(),
                   0.5 * 0.25 + 40.0 * (1.0 - std::cos(1.2)));  // outputs taken in at once
  const auto after_edit = trajectory(edited, 40);

  Plant fresh = build("constants.yaml");
  fresh.handle("theta").set(1.2);
  fresh.handle("omega").set(-0.5);
  const auto from_start = trajectory(fresh, 40);
  for (std::size_t k = 0; k < from_start.size(); ++k) {
    for (int i = 0; i < 2; ++i) {
      EXPECT_NEAR(after_edit[k][i], from_start[k][i], 1e-13) << "step " << k << " state " << i;
    }
  }
}

}  // namespace

namespace {

// Warnings are data as well as text: BuildResult::warnings holds them at the
// YAML line, without the generated code's context, and a cached build gives
// them again; the plant still builds.
TEST(PlantBuild, WarningsComeAtTheirYamlLineAndAgainFromTheCache) {
  const fs::path file = fs::path(CADMUS_SOURCE_DIR) / "tests/plantdef/warnings/unused_variable.yaml";
  cadmus::plantdef::Diagnostics d(file.string());
  cadmus::plantdef::PlantSpec spec;
  ASSERT_TRUE(cadmus::plantdef::check_plant(file, d, spec)) << d.format();
  auto options = cadmus::plantdef::default_build_options();
  options.cache_dir = fs::path(CADMUS_BINARY_DIR) / "tests" / "plant-cache";
  int reported = 0;
  options.report_warnings = [&](const std::string&) { ++reported; };
  for (int build = 0; build < 2; ++build) {
    const auto result = cadmus::plantdef::build_plant(spec, options);
    if (build == 1) {
      EXPECT_TRUE(result.cached);
    }
    EXPECT_NE(result.warnings.find(file.string() + ":13:16: warning: unused variable"),
              std::string::npos)
        << result.warnings;
    EXPECT_EQ(result.warnings.find("In member function"), std::string::npos) << result.warnings;
    EXPECT_EQ(result.warnings.find("plant.cpp"), std::string::npos) << result.warnings;
    EXPECT_TRUE(fs::exists(result.shared_object));
  }
  EXPECT_EQ(reported, 2);
}

TEST(PlantBuild, TheGeneratedCodeDrawsNoWarning) {
  const fs::path file = fs::path(CADMUS_SOURCE_DIR) / "tests/plantdef/good/every_feature.yaml";
  cadmus::plantdef::Diagnostics d(file.string());
  cadmus::plantdef::PlantSpec spec;
  ASSERT_TRUE(cadmus::plantdef::check_plant(file, d, spec)) << d.format();
  auto options = cadmus::plantdef::default_build_options();
  options.cache_dir = fs::path(CADMUS_BINARY_DIR) / "tests" / "plant-cache";
  EXPECT_EQ(cadmus::plantdef::build_plant(spec, options).warnings, "");
}

}  // namespace
