// The test FMUs (tests/fmi/models) imported as plants, FMI 2.0 and 3.0, Model
// Exchange and Co-Simulation, each against its analytic solution; tolerances
// from the solver's order (a global error of C h^p, checked by halving h).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "cadmus/fmi/fmu_plant.hpp"
#include "cadmus/session.hpp"

namespace {

namespace fs = std::filesystem;
using cadmus::fmi::FmuOptions;
using cadmus::fmi::load_fmu;
using cadmus::plant::Kind;
using cadmus::plant::Plant;

const fs::path fmus = CADMUS_FMU_DIR;

fs::path fmu(const std::string& model, int version) {
  return fmus / (model + "_fmi" + std::to_string(version) + ".fmu");
}

FmuOptions options(const std::string& interface, double step, const std::string& solver = "rk4") {
  FmuOptions o;
  o.interface = interface;
  o.step_s = step;
  o.solver = solver;
  return o;
}

class Versions : public ::testing::TestWithParam<int> {};
INSTANTIATE_TEST_SUITE_P(Fmi, Versions, ::testing::Values(2, 3), [](const auto& info) {
  return "fmi" + std::to_string(info.param);
});

// x'' = -k x + u from x(0) = 1, v(0) = 0.
double oscillator(double t, double k, double u) {
  const double w = std::sqrt(k);
  return u / k + (1.0 - u / k) * std::cos(w * t);
}

double oscillator_error(int version, const std::string& interface, const std::string& solver, double h) {
  auto p = load_fmu(fmu("linear", version), options(interface, h, solver));
  p.handle("k").set(9.0);
  p.reset();
  p.handle("u").set(2.0);
  const auto x = p.handle("x");
  double worst = 0.0;
  while (p.time_s() < 2.0 - 1e-9) {
    p.step_checked();
    worst = std::max(worst, std::abs(x.get() - oscillator(p.time_s(), 9.0, 2.0)));
  }
  return worst;
}

TEST_P(Versions, LinearOdeModelExchangeConvergesAtEachSolversOrder) {
  struct Case {
    const char* solver;
    int order;
  };
  for (const auto [solver, order] : {Case{"euler", 1}, Case{"heun", 2}, Case{"rk4", 4}}) {
    const double h = order == 1 ? 1e-4 : 1e-3;
    const double coarse = oscillator_error(GetParam(), "model_exchange", solver, h);
    const double fine = oscillator_error(GetParam(), "model_exchange", solver, h / 2);
    const double ratio = coarse / fine;
    EXPECT_GT(ratio, 0.8 * std::pow(2.0, order)) << solver << ": " << coarse << " then " << fine;
    EXPECT_LT(ratio, 1.25 * std::pow(2.0, order)) << solver << ": " << coarse << " then " << fine;
  }
  // RK4's global error on the oscillator: T w^5 h^4 A / 120 (w = 3, A = 1 - u/k, T = 2 s).
  const double h = 0.01;
  const double bound = 2.0 * std::pow(3.0, 5) * std::pow(h, 4) * (7.0 / 9.0) / 120.0;
  EXPECT_LT(oscillator_error(GetParam(), "model_exchange", "rk4", h), bound);
}

TEST_P(Versions, LinearOdeCoSimulationFollowsTheAnalyticSolution) {
  // The FMU's own RK4 takes 100 substeps per doStep of 10 ms: (1e-4)^4 scale.
  EXPECT_LT(oscillator_error(GetParam(), "co_simulation", "rk4", 0.01), 1e-10);
}

TEST_P(Versions, VariablesKeepTheirNamesUnitsKindsAndRanges) {
  const auto me = load_fmu(fmu("linear", GetParam()), options("model_exchange", 0.01));
  const auto& x = me.variables()[me.index_of("x")];
  EXPECT_EQ(x.kind, Kind::state);
  EXPECT_EQ(x.unit, "m");
  const auto& u = me.variables()[me.index_of("u")];
  EXPECT_EQ(u.kind, Kind::input);
  EXPECT_EQ(u.min, -10.0);
  EXPECT_EQ(u.max, 10.0);
  EXPECT_EQ(me.variables()[me.index_of("k")].kind, Kind::parameter);
  EXPECT_EQ(me.variables()[me.index_of("der(x)")].kind, Kind::variable);
  EXPECT_THROW((void)me.index_of("time"), cadmus::Error) << "the independent variable is the record's own time";
  EXPECT_EQ(me.sample_time_s(), 0.01);
  const auto cs = load_fmu(fmu("linear", GetParam()), options("co_simulation", 0.02));
  EXPECT_EQ(cs.variables()[cs.index_of("x")].kind, Kind::output) << "Co-Simulation hides the states";
  EXPECT_EQ(cs.sample_time_s(), 0.02);
  EXPECT_EQ(load_fmu(fmu("linear", GetParam())).sample_time_s(), 0.01) << "the DefaultExperiment stepSize";
}

// Bounce n (from 1) of a ball dropped from 1 m, with restitution e.
std::vector<double> bounce_times(double g, double e, double until) {
  std::vector<double> t{std::sqrt(2.0 / g)};
  double v = g * t[0] * e;
  while (t.back() < until) {
    t.push_back(t.back() + 2.0 * v / g);
    v *= e;
  }
  t.pop_back();
  return t;
}

// How late bounce n may be found when each is found up to `late` after its
// crossing: a bounce found d late leaves the ball faster by g d, which makes
// the next flight longer by 2 e d, so the lateness grows by (1 + 2 e) a bounce.
double late_bound(double late, double e, std::size_t n) {
  double bound = 0.0, term = late;
  for (std::size_t i = 0; i <= n; ++i, term *= 1.0 + 2.0 * e + 0.1) bound += term;
  return bound + 1e-12;
}

TEST_P(Versions, BouncingBallStateEventsAreLocatedToTheTolerance) {
  for (const double tolerance : {1e-10, 1e-4}) {
    auto o = options("model_exchange", 0.01);
    o.event_tolerance_s = tolerance;
    auto p = load_fmu(fmu("bouncing_ball", GetParam()), o);
    const auto expected = bounce_times(9.81, 0.7, 2.0);
    const auto bounces = p.handle("bounces");
    const auto t_bounce = p.handle("t_bounce");
    std::vector<double> found;
    while (p.time_s() < 2.0 - 1e-9) {
      p.step_checked();
      if (bounces.get() > static_cast<double>(found.size())) found.push_back(t_bounce.get());
    }
    ASSERT_EQ(found.size(), expected.size()) << "tolerance " << tolerance;
    // RK4 follows a parabola exactly, so the first bounce is found at the
    // bisection's right end: after the crossing by at most the tolerance.
    EXPECT_GE(found[0] - expected[0], -1e-12);
    EXPECT_LE(found[0] - expected[0], tolerance + 1e-12);
    for (std::size_t i = 1; i < found.size(); ++i) {
      EXPECT_GE(found[i] - expected[i], -1e-12) << "bounce " << i << ": a bounce is never found early";
      EXPECT_LE(found[i] - expected[i], late_bound(tolerance, 0.7, i)) << "bounce " << i;
    }
  }
}

TEST_P(Versions, BouncingBallCoSimulationBouncesAtItsOwnSubsteps) {
  auto p = load_fmu(fmu("bouncing_ball", GetParam()), options("co_simulation", 0.01));
  const auto expected = bounce_times(9.81, 0.7, 1.5);
  while (p.time_s() < 1.5 - 1e-9) p.step_checked();
  EXPECT_EQ(p.handle("bounces").get(), static_cast<double>(expected.size()));
  const double late = p.handle("t_bounce").get() - expected.back();
  EXPECT_GE(late, -1e-12);
  EXPECT_LE(late, late_bound(1e-4, 0.7, expected.size() - 1)) << "the FMU finds events at its 0.1 ms substeps";
}

TEST_P(Versions, TimeEventsCutTheStepWhereTheyFall) {
  for (const char* interface : {"model_exchange", "co_simulation"}) {
    auto p = load_fmu(fmu("time_events", GetParam()), options(interface, 0.1));
    const auto x = p.handle("x");
    const auto count = p.handle("count");
    const bool me = std::string(interface) == "model_exchange";
    while (p.time_s() < 2.0 - 1e-9) {
      p.step_checked();
      const double t = p.time_s();
      const double n = std::floor(t / 0.25 + 1e-9);
      // An event on a period's end is handled at the start of the next under
      // Model Exchange (after its inputs are set): the record holds the value
      // before it. The Co-Simulation FMU handles it inside its doStep.
      const double shown = me ? std::floor(t / 0.25 - 1e-9) : n;
      EXPECT_EQ(count.get(), shown) << interface << " at t = " << t;
      EXPECT_NEAR(x.get(), 0.25 * n * (n - 1) / 2 + n * (t - n * 0.25), 1e-9) << interface << " at t = " << t;
    }
  }
}

// DefaultExperiment startTime = 0.6 s: the FMU's clock starts there while
// the run's starts at 0, so at run time t the staircase is floor((0.6 + t) /
// 0.25) and x, which starts at 0, its integral from 0.6 s.
TEST_P(Versions, TheDefaultExperimentStartTimeIsTheFmusTimeAtTheRunsStart) {
  for (const char* interface : {"model_exchange", "co_simulation"}) {
    auto p = load_fmu(fmu("time_events_start", GetParam()), options(interface, 0.1));
    EXPECT_EQ(p.handle("count").get(), 2.0) << interface << ": floor(0.6 / 0.25) at initialisation";
    const auto integral = [](double t) {  // of floor(s / 0.25) from 0 to t
      const double n = std::floor(t / 0.25 + 1e-9);
      return 0.25 * n * (n - 1) / 2 + n * (t - n * 0.25);
    };
    while (p.time_s() < 1.0 - 1e-9) {
      p.step_checked();
      const double t = p.time_s() + 0.6;
      const double shown = std::string(interface) == "model_exchange" ? std::floor(t / 0.25 - 1e-9)  // as above
                                                                       : std::floor(t / 0.25 + 1e-9);
      EXPECT_EQ(p.handle("count").get(), shown) << interface << " at FMU time " << t;
      EXPECT_NEAR(p.handle("x").get(), integral(t) - integral(0.6), 1e-9) << interface << " at FMU time " << t;
    }
  }
}

TEST_P(Versions, CoSimulationOnlyModelStepsWithTheScenarioPeriodAndSubsteps) {
  auto o = options("", 0.05);
  o.substeps = 4;
  auto p = load_fmu(fmu("first_order", GetParam()), o);
  EXPECT_EQ(p.solver(), "fmu co-simulation");
  p.handle("u").set(2.0);
  double y = 0.0, tau = 0.5, u = 2.0;
  for (int k = 1; k <= 40; ++k) {
    if (k == 21) {
      p.handle("u").set(-1.0);
      p.handle("tau").set(0.2);  // tunable: taken between steps
      u = -1.0;
      tau = 0.2;
    }
    p.step_checked();
    y = u + (y - u) * std::exp(-0.05 / tau);
    EXPECT_NEAR(p.handle("y").get(), y, 1e-12) << "step " << k;
    EXPECT_EQ(p.handle("steps").get(), 4.0 * k);
  }
  try {
    (void)load_fmu(fmu("first_order", GetParam()), options("model_exchange", 0.05));
    ADD_FAILURE() << "a Co-Simulation-only FMU was loaded for Model Exchange";
  } catch (const cadmus::Error& e) {
    EXPECT_NE(std::string(e.what()).find("offers no Model Exchange"), std::string::npos) << e.what();
  }
}

TEST_P(Versions, IntegerAndBooleanVariablesGoBothWays) {
  for (const char* interface : {"model_exchange", "co_simulation"}) {
    auto p = load_fmu(fmu("int_bool", GetParam()), options(interface, 0.1));
    EXPECT_EQ(p.variables()[p.index_of("n_in")].type, cadmus::plant::Type::i32);
    EXPECT_EQ(p.handle("n_out").get(), 2 * 1 + 3) << "start values: n_in = 1, offset = 3";
    p.handle("offset").set(10);
    p.reset();
    p.handle("n_in").set(5);
    for (int k = 0; k < 10; ++k) p.step_checked();
    EXPECT_EQ(p.handle("n_out").get(), 20.0) << interface;
    EXPECT_EQ(p.handle("active").get(), 1.0) << interface;
    EXPECT_NEAR(p.handle("x").get(), 5.0 * 1.0, 1e-9) << interface;
    p.handle("enable").set(0);
    p.handle("n_in").set(-2);
    for (int k = 0; k < 10; ++k) p.step_checked();
    EXPECT_EQ(p.handle("n_out").get(), 6.0) << interface;
    EXPECT_EQ(p.handle("active").get(), 0.0) << interface;
    EXPECT_NEAR(p.handle("x").get(), 5.0, 1e-9) << interface << ": disabled, x holds";
    p.handle("offset").set(0);
    try {
      p.step_checked();
      ADD_FAILURE() << "a fixed parameter changed during the run was taken";
    } catch (const cadmus::Error& e) {
      EXPECT_NE(std::string(e.what()).find("'offset' of the FMU is fixed"), std::string::npos) << e.what();
    }
  }
}

TEST(Fmi3, Int64AndEnumerationVariablesGoBothWays) {
  for (const char* interface : {"model_exchange", "co_simulation"}) {
    auto p = load_fmu(fmus / "int_bool_int64_fmi3.fmu", options(interface, 0.1));
    EXPECT_EQ(p.variables()[p.index_of("mode")].kind, Kind::parameter);
    EXPECT_EQ(p.variables()[p.index_of("mode")].type, cadmus::plant::Type::f64) << "held as a double";
    EXPECT_EQ(p.handle("mode_out").get(), 2.0) << interface << ": the start value went in and came back";
    p.handle("mode").set(5e9);  // past int32
    p.step_checked();
    EXPECT_EQ(p.handle("mode_out").get(), 5e9) << interface << ": a tunable Enumeration set during the run";
  }
}

// FMI 3 Float32 and the small integer types: each a Cadmus variable of the
// same storage type, so the storage range is the type's (range_problem), the
// start values reach the FMU and come back, and values set during the run
// go in through the type's own fmi3Set call.
TEST(Fmi3, Float32AndTheSmallIntegerTypesAreVariablesOfTheirOwnStorageType) {
  using cadmus::plant::Type;
  struct Expect {
    const char* name;
    Type type;
    double start, inside, outside;
  };
  const Expect cases[] = {
      {"f32", Type::f32, static_cast<double>(0.1f), 1.5, 1e39},
      {"i8", Type::i8, -100, 127, 128},
      {"u8", Type::u8, 200, 255, -1},
      {"i16", Type::i16, -30000, -32768, 40000},
      {"u16", Type::u16, 60000, 65535, 65536},
      {"u32", Type::u32, 4e9, 4294967295.0, 4294967296.0},
      {"u64", Type::u64, 9007199254740992.0, 1e19, -1},
  };
  for (const char* interface : {"model_exchange", "co_simulation"}) {
    auto p = load_fmu(fmus / "int_bool_narrow_fmi3.fmu", options(interface, 0.1));
    for (const auto& c : cases) {
      const std::string out = std::string(c.name) + "_out";
      const auto& v = p.variables()[p.index_of(c.name)];
      EXPECT_EQ(v.kind, Kind::parameter) << c.name;
      EXPECT_EQ(v.type, c.type) << c.name;
      EXPECT_EQ(p.variables()[p.index_of(out)].type, c.type) << out;
      EXPECT_EQ(p.handle(out).get(), c.start) << interface << " " << out << ": the start went in and came back";
      EXPECT_EQ(cadmus::plant::range_problem(v, c.inside), "") << c.name;
      EXPECT_NE(cadmus::plant::range_problem(v, c.outside), "") << c.name << " refuses " << c.outside;
      p.handle(c.name).set(c.inside);
    }
    p.step_checked();
    for (const auto& c : cases) {
      EXPECT_EQ(p.handle(std::string(c.name) + "_out").get(), c.inside) << interface << " " << c.name;
    }
  }
}

TEST_P(Versions, StatesSetFromOutsideAreTakenByTheFmu) {
  auto p = load_fmu(fmu("linear", GetParam()), options("model_exchange", 0.001));
  p.handle("x").set(0.5);
  for (int k = 0; k < 1000; ++k) p.step_checked();
  // k = 4, u = 0 from x = 0.5: x = 0.5 cos(2 t).
  EXPECT_NEAR(p.handle("x").get(), 0.5 * std::cos(2.0), 1e-9);
}

TEST_P(Versions, TheFmusLogReachesTheRunsLogWithTheInstanceName) {
  auto o = options("model_exchange", 0.01);
  o.logging = true;
  o.instance = "plant_under_test";
  testing::internal::CaptureStderr();
  { auto p = load_fmu(fmu("linear", GetParam()), o); }
  const std::string err = testing::internal::GetCapturedStderr();
  EXPECT_NE(err.find("fmu 'plant_under_test': [logEvents] ok: instantiated"), std::string::npos) << err;
}

std::vector<std::vector<double>> read_csv(const fs::path& file) {
  std::ifstream in(file);
  std::string line;
  std::getline(in, line);  // the header
  std::vector<std::vector<double>> rows;
  while (std::getline(in, line)) {
    std::vector<double> row;
    std::stringstream s(line);
    std::string cell;
    while (std::getline(s, cell, ',')) row.push_back(std::stod(cell));
    rows.push_back(row);
  }
  return rows;
}

TEST_P(Versions, AnErrorFromTheFmuFailsTheRunWithItsMessageAndTheRecordingUpToTheLastGoodStep) {
  const fs::path out = fs::path(CADMUS_BINARY_DIR) / "tests" / ("fmu_error_fmi" + std::to_string(GetParam()) + ".csv");
  fs::remove(out);
  const std::string yaml = "plant: linear_fmi" + std::to_string(GetParam()) +
                           ".fmu\nfmu: {step: 0.01, instance: failing}\nparameters: {fail_at: 0.5}\n"
                           "duration: 1\nrecord: {file: " + out.string() + ", variables: [x]}\n";
  auto s = cadmus::Session::open_text(yaml, fmus);
  const auto status = s.run();
  s.finish();
  EXPECT_EQ(status, cadmus::run::RunStatus::failed);
  const std::string reason = s.report().reason;
  EXPECT_NE(reason.find("fmu 'failing'"), std::string::npos) << reason;
  EXPECT_NE(reason.find(GetParam() == 2 ? "fmi2GetDerivatives" : "fmi3GetContinuousStateDerivatives"),
            std::string::npos)
      << reason;
  EXPECT_NE(reason.find("the derivatives fail from fail_at on"), std::string::npos) << reason;
  const auto rows = read_csv(out);
  ASSERT_FALSE(rows.empty());
  // The step from 0.49 s evaluates the derivatives at 0.5 s (RK4's last stage) and fails.
  EXPECT_NEAR(rows.back()[0], 0.49, 1e-9);
  EXPECT_NEAR(rows.back()[1], oscillator(0.49, 4.0, 0.0), 1e-7);
}

TEST_P(Versions, AScenarioRunsAnFmuPlant) {
  const std::string yaml = "plant: linear_fmi" + std::to_string(GetParam()) +
                           ".fmu\nfmu: {step: 0.005, substeps: 2}\ninputs: {u: 1}\nparameters: {k: 9}\nduration: 1\n";
  auto s = cadmus::Session::open_text(yaml, fmus);
  EXPECT_EQ(s.run(), cadmus::run::RunStatus::finished);
  EXPECT_NEAR(s.get("x"), oscillator(1.0, 9.0, 1.0), 1e-9);
  EXPECT_EQ(s.steps(), 200);
}

TEST_P(Versions, AnFmuPlantRunsUnderTheRealtimeAndScaledClocksWithItsStepInTheComputeHistogram) {
  for (const char* clock : {"realtime", "{mode: scaled, factor: 20}"}) {
    for (const char* interface : {"model_exchange", "co_simulation"}) {
      const std::string yaml = "plant: bouncing_ball_fmi" + std::to_string(GetParam()) + ".fmu\nfmu: {interface: " +
                               interface + ", step: 0.01}\nclock: " + clock + "\nduration: 0.2\n";
      auto s = cadmus::Session::open_text(yaml, fmus);
      EXPECT_EQ(s.run(), cadmus::run::RunStatus::finished) << clock << " " << interface;
      s.finish();
      EXPECT_EQ(s.steps(), 20) << clock << " " << interface;
      EXPECT_EQ(s.report().compute.count(), 20u) << "every FMU step is timed";
      EXPECT_NEAR(s.get("h"), 1.0 - 0.5 * 9.81 * 0.04, 1e-9) << clock << " " << interface;
    }
  }
}

TEST(FmuScenario, SolverSectionIsRefusedForAnFmuAndFmuSectionForAPlantFile) {
  try {
    (void)cadmus::Session::open_text("plant: linear_fmi2.fmu\nsolver: {step: 0.01}\nduration: 1\n", fmus);
    ADD_FAILURE() << "solver: was taken for an FMU";
  } catch (const cadmus::Error& e) {
    EXPECT_NE(std::string(e.what()).find("fmu: {step, substeps}"), std::string::npos) << e.what();
  }
  try {
    (void)cadmus::Session::open_text("plant: spindle_ode.yaml\nfmu: {step: 0.01}\nduration: 1\n",
                                     fs::path(CADMUS_SOURCE_DIR) / "scenarios" / "spindle");
    ADD_FAILURE() << "fmu: was taken for a plant file";
  } catch (const cadmus::Error& e) {
    EXPECT_NE(std::string(e.what()).find("fmu: applies to an FMU plant"), std::string::npos) << e.what();
  }
}

}  // namespace
