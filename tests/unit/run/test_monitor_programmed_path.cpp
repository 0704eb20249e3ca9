// The CNC view's programmed path: read from the program a scenario's G-code position
// references name (programmed_path.hpp), and served in the layout (docs/monitor.md).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "cadmus/error.hpp"
#include "cadmus/model/trajectory/path_points.hpp"
#include "session/programmed_path.hpp"
#include "test_monitor_http_client.hpp"
#include "test_monitor_plant.hpp"

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

const fs::path cnc_folder = fs::path(CADMUS_SOURCE_DIR) / "scenarios" / "cnc";

cadmus::scenario::DisturbanceBinding gcode(const std::string& variable, const std::string& axis,
                                           const std::string& quantity, const std::string& file) {
  cadmus::scenario::DisturbanceBinding b;
  b.variable.name = variable;
  b.kind = cadmus::scenario::SourceKind::gcode;
  b.axis = axis;
  b.quantity = quantity;
  b.file = file;
  return b;
}

// The CNC scenarios' references: positions and speeds of the sample part, and a force.
cadmus::scenario::ScenarioSpec cnc_spec() {
  cadmus::scenario::ScenarioSpec spec;
  spec.folder = cnc_folder.string();
  cadmus::scenario::DisturbanceBinding force;
  force.variable.name = "fcut_x";
  force.kind = cadmus::scenario::SourceKind::float32_file;
  force.file = "forces/heavy_Fx.dat";
  spec.disturbances = {force, gcode("vref_x", "x", "velocity", "sample_part.ngc"),
                       gcode("x_ref", "x", "position", "sample_part.ngc"),
                       gcode("y_ref", "y", "position", "sample_part.ngc"),
                       gcode("z_ref", "z", "position", "sample_part.ngc")};
  return spec;
}

TEST(ProgrammedPath, IsTheProgramTheReferencesName) {
  const auto path = cadmus::programmed_path(cnc_spec());
  EXPECT_EQ(path.file, "sample_part.ngc");
  EXPECT_EQ(path.variables[0], "x_ref");
  EXPECT_EQ(path.variables[1], "y_ref");
  EXPECT_EQ(path.variables[2], "z_ref");
  EXPECT_EQ(path.chord_error_m, cadmus::programmed_path_chord_error_m);
  namespace t = cadmus::model::trajectory;
  const auto expected =
      t::path_points(t::read_gcode_file(cnc_folder / "sample_part.ngc"), path.chord_error_m);
  ASSERT_EQ(path.points.size(), expected.size());
  for (std::size_t i = 0; i < expected.size(); ++i) {
    EXPECT_EQ(path.points[i][0], expected[i].x_m) << i;
    EXPECT_EQ(path.points[i][1], expected[i].y_m) << i;
    EXPECT_EQ(path.points[i][2], expected[i].z_m) << i;
  }
  // The contour's corner at (40, 5) mm and the cut's depth, -1 mm, are on it.
  bool corner = false;
  for (const auto& p : path.points)
    corner = corner || (std::abs(p[0] - 0.040) < 1e-12 && std::abs(p[1] - 0.005) < 1e-12);
  EXPECT_TRUE(corner);
}

TEST(ProgrammedPath, EachCoordinateIsScaledAsItsReferenceIs) {
  auto spec = cnc_spec();
  spec.disturbances[3].scale = -2.0;  // y_ref
  const auto plain = cadmus::programmed_path(cnc_spec());
  const auto scaled = cadmus::programmed_path(spec);
  ASSERT_EQ(scaled.points.size(), plain.points.size());
  for (std::size_t i = 0; i < plain.points.size(); ++i) {
    EXPECT_EQ(scaled.points[i][0], plain.points[i][0]);
    EXPECT_EQ(scaled.points[i][1], -2.0 * plain.points[i][1]);
  }
}

TEST(ProgrammedPath, NoneWithoutAGcodePositionReference) {
  auto spec = cnc_spec();
  spec.disturbances.resize(2);  // the force and a speed reference only
  const auto path = cadmus::programmed_path(spec);
  EXPECT_TRUE(path.points.empty());
  EXPECT_TRUE(path.file.empty());
}

TEST(ProgrammedPath, AnAxisOnAnotherProgramNamesNoVariable) {
  const fs::path folder = fs::path(CADMUS_BINARY_DIR) / "tests" / "programmed_path";
  fs::create_directories(folder);
  std::ofstream(folder / "a.ngc") << "G1 X10 F600\n";
  std::ofstream(folder / "b.ngc") << "G1 Y10 F600\n";
  cadmus::scenario::ScenarioSpec spec;
  spec.folder = folder.string();
  spec.disturbances = {gcode("x_ref", "x", "position", "a.ngc"),
                       gcode("y_ref", "y", "position", "b.ngc")};
  const auto path = cadmus::programmed_path(spec);
  EXPECT_EQ(path.file, "a.ngc");
  EXPECT_EQ(path.variables[0], "x_ref");
  EXPECT_EQ(path.variables[1], "");
  ASSERT_EQ(path.points.size(), 2u);
  EXPECT_EQ(path.points[1][0], 0.010);
}

TEST(ProgrammedPath, AMissingProgramIsNamed) {
  auto spec = cnc_spec();
  for (auto& d : spec.disturbances) d.file = "no_such_part.ngc";
  try {
    (void)cadmus::programmed_path(spec);
    FAIL() << "no error for a missing program";
  } catch (const cadmus::Error& e) {
    EXPECT_NE(std::string(e.what()).find("no_such_part.ngc"), std::string::npos) << e.what();
  }
}

TEST(MonitorLayout, ServesTheProgrammedPath) {
  cadmus::monitor::MonitorOptions o;
  o.programmed_path = cadmus::programmed_path(cnc_spec());
  monitor_test::RunningMonitor m(o);
  const auto j = json::parse(monitor_test::http(m.port(), "GET", "/api/layout").body);
  const auto& p = j["programmed_path"];
  ASSERT_TRUE(p.is_object()) << j.dump();
  EXPECT_EQ(p["file"], "sample_part.ngc");
  EXPECT_EQ(p["variables"], json({{"x", "x_ref"}, {"y", "y_ref"}, {"z", "z_ref"}}));
  EXPECT_EQ(p["chord_error_m"], cadmus::programmed_path_chord_error_m);
  ASSERT_EQ(p["points"].size(), o.programmed_path.points.size());
  for (std::size_t i = 0; i < o.programmed_path.points.size(); ++i) {
    for (std::size_t a = 0; a < 3; ++a) {
      EXPECT_EQ(p["points"][i][a].get<double>(), o.programmed_path.points[i][a])
          << "exact through JSON";
    }
  }
}

TEST(MonitorLayout, HasNoProgrammedPathWithoutOne) {
  monitor_test::RunningMonitor m;
  const auto j = json::parse(monitor_test::http(m.port(), "GET", "/api/layout").body);
  EXPECT_TRUE(j["programmed_path"].is_null());
}

}  // namespace
