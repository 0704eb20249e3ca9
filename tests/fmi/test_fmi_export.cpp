// Exported plants imported back: the three thesis plants (spindle, CNC
// machine, antenna) written as FMUs by export_fmu, FMI 2.0 and 3.0, run by
// Cadmus's importer through Co-Simulation and, where the FMU offers it, Model
// Exchange, against the same plant run natively. Co-Simulation runs the very
// compiled plant; Model Exchange has the importer's RK4 at the plant's period
// integrate the plant's own derivatives, the same recurrence as the plant's
// RK4, so both agree with the native run to rounding, inputs changed during
// the run included.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "cadmus/error.hpp"
#include "cadmus/fmi/export_fmu.hpp"
#include "cadmus/fmi/fmu_plant.hpp"
#include "cadmus/plantdef/plant_file.hpp"

namespace {

namespace fs = std::filesystem;
using cadmus::plant::Kind;
using cadmus::plant::Plant;

struct Case {
  const char* file;
  std::vector<std::pair<std::string, double>> inputs;
  int steps;
};

class Export : public ::testing::TestWithParam<int> {
 protected:
  void SetUp() override { setenv("CADMUS_CACHE_DIR", (fs::path(CADMUS_BINARY_DIR) / "tests/plant-cache").c_str(), 1); }
};
INSTANTIATE_TEST_SUITE_P(Fmi, Export, ::testing::Values(2, 3), [](const auto& info) {
  return "fmi" + std::to_string(info.param);
});

// Every variable of `fmu` against `native`'s. Under Model Exchange the event
// at a period's end is handled at the start of the next, after its inputs are
// set, so the variables pre_solve sets are the native record's too.
int compare_all(Plant& native, Plant& fmu, const std::string& what) {
  int compared = 0;
  for (std::size_t i = 0; i < native.variables().size(); ++i) {
    const auto& v = native.variables()[i];
    for (std::size_t e = 0; e < v.length; ++e) {
      const std::string name = v.length == 1 ? v.name : v.name + "[" + std::to_string(e) + "]";
      const double want = native.handle(i, e).get();
      const double got = fmu.handle(name).get();
      EXPECT_NEAR(got, want, 1e-12 * std::max(1.0, std::abs(want))) << what << " " << name;
      ++compared;
    }
  }
  return compared;
}

TEST_P(Export, ThesisPlantsExportedAndImportedBackMatchTheNativeRun) {
  struct Expected {
    Case c;
    const char* co_simulation_only;  // what export_fmu says, "" for both interfaces
  };
  const Expected cases[] = {
      {{"scenarios/spindle/spindle_ode.yaml", {{"torque_command", 10.0}, {"load_torque", 1.0}}, 1000}, ""},
      {{"scenarios/cnc/cnc_3axis_backlash.yaml", {{"torque_x", 2.0}, {"torque_y", -3.0}, {"torque_z", 4.0}}, 500},
       ""},
      {{"scenarios/antenna/antenna.yaml", {}, 500}, "model 'azimuth' is called by the derivatives"},
  };
  const fs::path dir = fs::path(CADMUS_BINARY_DIR) / "tests" / "exported";
  fs::create_directories(dir);
  for (const auto& [c, only] : cases) {
    const fs::path file = fs::path(CADMUS_SOURCE_DIR) / c.file;
    const fs::path out = dir / (file.stem().string() + "_fmi" + std::to_string(GetParam()) + ".fmu");
    const std::string said = cadmus::fmi::export_fmu(file, out, GetParam());
    const bool me = std::string(only).empty();
    if (me) EXPECT_EQ(said, "") << c.file;
    else EXPECT_NE(said.find(std::string("Co-Simulation only, no Model Exchange: ") + only), std::string::npos) << said;
    const auto shared_object = cadmus::plant::build_file(file).shared_object;
    auto native = Plant::load(shared_object);
    for (const char* interface : {"model_exchange", "co_simulation"}) {
      cadmus::fmi::FmuOptions o;
      o.interface = interface;
      const bool model_exchange = std::string(interface) == "model_exchange";
      if (model_exchange && !me) {
        EXPECT_THROW(cadmus::fmi::load_fmu(out, o), cadmus::Error) << c.file;
        continue;
      }
      auto fmu = cadmus::fmi::load_fmu(out, o);
      native.reset();
      EXPECT_EQ(fmu.sample_time_s(), native.sample_time_s()) << c.file;
      for (const auto& [name, value] : c.inputs) {
        native.handle(name).set(value);
        fmu.handle(name).set(value);
      }
      for (int k = 0; k < c.steps; ++k) {
        native.step_checked();
        fmu.step_checked();
        // The command changes at a sampling instant: pre_solve must take it
        // there, natively and in the FMU alike.
        if (k == c.steps / 2) {
          for (const auto& [name, value] : c.inputs) {
            native.handle(name).set(0.5 * value);
            fmu.handle(name).set(0.5 * value);
          }
        }
      }
      EXPECT_GT(compare_all(native, fmu, std::string(c.file) + " " + interface), 3);
    }
  }
}

TEST_P(Export, TheModelDescriptionCarriesUnitsCausalityAndRanges) {
  const fs::path file = fs::path(CADMUS_SOURCE_DIR) / "scenarios/spindle/spindle_ode.yaml";
  const fs::path out = fs::path(CADMUS_BINARY_DIR) / "tests" / ("spindle_desc_fmi" + std::to_string(GetParam()) + ".fmu");
  cadmus::fmi::export_fmu(file, out, GetParam());
  const auto p = cadmus::fmi::load_fmu(out);
  const auto& torque = p.variables()[p.index_of("torque_command")];
  EXPECT_EQ(torque.kind, Kind::input);
  EXPECT_EQ(torque.unit, "N m");
  EXPECT_EQ(torque.min, -35.0);
  EXPECT_EQ(torque.max, 35.0);
  EXPECT_EQ(p.variables()[p.index_of("speed_rpm")].kind, Kind::output);
  EXPECT_EQ(p.variables()[p.index_of("J")].kind, Kind::constant);
  EXPECT_EQ(p.sample_time_s(), 0.001) << "the DefaultExperiment stepSize is the plant's period";
}

// The FMU's plant carries the model library inside it (the CNC plant calls its
// backlash and friction code) and offers a host no symbol of Cadmus's but its
// entry point: a host that has loaded a libcadmus_core.so of its own, Cadmus
// itself, must not bind the FMU's plant to that one.
TEST_P(Export, ThePlantInsideTheFmuOffersNothingOfCadmusButItsEntry) {
  const fs::path file = fs::path(CADMUS_SOURCE_DIR) / "scenarios/cnc/cnc_3axis_backlash.yaml";
  const fs::path dir = fs::path(CADMUS_BINARY_DIR) / "tests" / ("cnc_symbols_fmi" + std::to_string(GetParam()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  cadmus::fmi::export_fmu(file, dir / "cnc.fmu", GetParam());
  const std::string unzip = "python3 -c 'import sys, zipfile; zipfile.ZipFile(sys.argv[1]).extractall(sys.argv[2])' " +
                            (dir / "cnc.fmu").string() + " " + (dir / "x").string();
  ASSERT_EQ(std::system(unzip.c_str()), 0);
  EXPECT_FALSE(fs::exists(dir / "x/resources/libcadmus_core.so"));
  const std::string nm = "nm -D --defined-only " + (dir / "x/resources/plant.so").string();
  FILE* pipe = popen(nm.c_str(), "r");
  ASSERT_NE(pipe, nullptr);
  std::vector<std::string> offered;
  char line[4096];
  while (std::fgets(line, sizeof line, pipe)) {
    std::string s(line);
    if (s.find("cadmus") != std::string::npos) offered.push_back(s.substr(s.rfind(' ') + 1));
  }
  ASSERT_EQ(pclose(pipe), 0) << nm;
  ASSERT_EQ(offered.size(), 1u) << "first: " << offered.front();
  EXPECT_EQ(offered.front(), "cadmus_plant_entry\n");
}

}  // namespace
