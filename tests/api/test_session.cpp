// The run API on the spindle plant: every problem as data, stepping by
// periods and to conditions, changes between steps as reported events, pause
// and stop from another thread, and the report.
#include <gtest/gtest.h>
#include <stdlib.h>

#include <atomic>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include "cadmus/session.hpp"

namespace {

namespace fs = std::filesystem;
using cadmus::ErrorCode;
using cadmus::Session;
using cadmus::run::RunStatus;

const fs::path spindle = fs::path(CADMUS_SOURCE_DIR) / "scenarios" / "spindle";

class SessionTest : public ::testing::Test {
 protected:
  void SetUp() override { setenv("CADMUS_CACHE_DIR", CADMUS_TEST_CACHE, 1); }
};

Session offline(const std::string& extra = "", cadmus::SessionOptions o = {}) {
  return Session::open_text("plant: spindle_ode.yaml\nclock: {mode: offline}\nduration: 1\n" + extra, spindle,
                            std::move(o));
}

cadmus::Error error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const cadmus::Error& e) {
    return e;
  }
  ADD_FAILURE() << "no cadmus::Error was thrown";
  return cadmus::Error(ErrorCode::invalid_argument, "none");
}

TEST_F(SessionTest, AMissingFileIsSaidToBeMissing) {
  const auto e = error_of([] { (void)Session::open("/no/such/scenario.yaml"); });
  EXPECT_EQ(e.code(), ErrorCode::file_not_found);
  EXPECT_EQ(e.error_code().category().name(), std::string("cadmus"));
  EXPECT_NE(std::string(e.what()).find("/no/such/scenario.yaml: no such file"), std::string::npos) << e.what();
}

TEST_F(SessionTest, ProblemsInTheScenarioComeAsDiagnosticsWithTheirLines) {
  const auto syntax = error_of([] { (void)offline("record: {file: [unclosed\n"); });
  EXPECT_EQ(syntax.code(), ErrorCode::parse);
  ASSERT_FALSE(syntax.diagnostics().empty());
  EXPECT_GE(syntax.diagnostics()[0].line, 4) << "where yaml-cpp found the flow unclosed";

  const auto unknown = error_of([] { (void)offline("stop_when: [omeg > 3]\n"); });
  EXPECT_EQ(unknown.code(), ErrorCode::validation);
  ASSERT_EQ(unknown.diagnostics().size(), 1u) << unknown.what();
  const auto& d = unknown.diagnostics()[0];
  EXPECT_EQ(d.file, (spindle / "scenario.yaml").string());
  EXPECT_EQ(d.line, 4);
  EXPECT_GT(d.column, 0);
  EXPECT_NE(d.message.find("omeg"), std::string::npos) << d.message;
}

TEST_F(SessionTest, StepsExactlyTheAskedPeriodsAndRunsToItsEnd) {
  auto s = offline("inputs: {torque_command: 10}\n");
  EXPECT_EQ(s.step(5), RunStatus::running);
  EXPECT_EQ(s.steps(), 5);
  EXPECT_DOUBLE_EQ(s.time_s(), 0.005);
  EXPECT_EQ(s.step(994), RunStatus::running);
  EXPECT_EQ(s.step(10), RunStatus::finished);  // the duration ends it after the 1000th step
  EXPECT_EQ(s.run(), RunStatus::finished);
  EXPECT_EQ(s.steps(), 1000);
  EXPECT_EQ(s.step(), RunStatus::finished);  // an ended run takes no more steps
  const auto& r = s.finish();
  EXPECT_EQ(r.status, RunStatus::finished);
  EXPECT_EQ(r.steps, 1000);
  EXPECT_DOUBLE_EQ(r.simulated_s, 1.0);
  EXPECT_EQ(r.compute.count(), 1000u);
  EXPECT_EQ(r.clock, "offline");
}

TEST_F(SessionTest, RunsUntilAConditionHolds) {
  auto s = offline("inputs: {torque_command: 20}\n");
  EXPECT_EQ(s.run_until("omega > 100"), RunStatus::running);
  const double omega = s.get("omega");
  EXPECT_GT(omega, 100.0);
  s.step();  // the step before it had not passed 100 rad/s: the condition stopped at the first
  EXPECT_GT(s.get("omega"), omega);
  const auto bad = error_of([&] { (void)s.run_until("omega >> 3"); });
  EXPECT_EQ(bad.code(), ErrorCode::validation);
  const auto unknown = error_of([&] { (void)s.run_until("speed > 3"); });
  EXPECT_NE(std::string(unknown.what()).find("speed"), std::string::npos) << unknown.what();
}

TEST_F(SessionTest, AScenarioValueOutsideItsRangeIsRefusedAtItsLine) {
  // The same rule as --set and set(): an override or an event's set outside the
  // declared range is an error at the scenario's line, never clamped.
  const auto input = error_of([&] { (void)offline("inputs: {torque_command: 50}\n"); });
  EXPECT_NE(std::string(input.what()).find(":4:"), std::string::npos) << input.what();
  EXPECT_NE(std::string(input.what()).find("override: torque_command = 50 is outside the range [-35, 35] N m"),
            std::string::npos)
      << input.what();
  const auto event = error_of([&] { (void)offline("events:\n  - {at: 0.5, set: {torque_command: -40}}\n"); });
  EXPECT_NE(std::string(event.what()).find(":5:"), std::string::npos) << event.what();
  EXPECT_NE(std::string(event.what()).find("event: torque_command = -40 is outside the range [-35, 35] N m"),
            std::string::npos)
      << event.what();
  EXPECT_NO_THROW((void)offline("inputs: {torque_command: 35}\n"));  // the range's ends are in it
}

TEST_F(SessionTest, RefusesWhatCannotBeSetAndSaysWhy) {
  auto s = offline();
  EXPECT_EQ(s.variable("torque_command").unit, "N m");
  const auto range = error_of([&] { s.set("torque_command", 50.0); });
  EXPECT_EQ(range.code(), ErrorCode::validation);
  EXPECT_NE(std::string(range.what()).find("outside the range [-35, 35]"), std::string::npos) << range.what();
  EXPECT_DOUBLE_EQ(s.get("torque_command"), 0.0) << "a refused value is not applied, not even clamped";
  const auto output = error_of([&] { s.set("speed_rpm", 1.0); });
  EXPECT_NE(std::string(output.what()).find("an output cannot be set"), std::string::npos) << output.what();
  const auto unknown = error_of([&] { (void)s.get("nothing"); });
  EXPECT_NE(std::string(unknown.what()).find("nothing"), std::string::npos);
  const auto element = error_of([&] { (void)s.get("omega[3]"); });
  EXPECT_EQ(element.code(), ErrorCode::validation);
}

TEST_F(SessionTest, ASetDuringTheRunIsAnEventInTheReportAndTheRecording) {
  const fs::path csv = fs::path(CADMUS_BINARY_DIR) / "tests" / "api_events.csv";
  cadmus::SessionOptions o;
  o.record = csv.string();
  auto s = offline("", std::move(o));
  s.set("torque_command", 10.0);  // before the start: the run's initial value, no event
  s.step(100);
  s.set("torque_command", -10.0);
  s.run();
  const auto& r = s.finish();
  ASSERT_EQ(r.events.size(), 1u);
  EXPECT_EQ(r.events[0].source, cadmus::run::EventSource::api);
  EXPECT_EQ(r.events[0].step, 100);
  EXPECT_EQ(r.events[0].text, "set torque_command = -10");
  ASSERT_EQ(r.recordings.size(), 2u);  // the binary log and the CSV beside it
  for (const auto& rec : r.recordings) EXPECT_EQ(rec.lost, 0u) << rec.path;
  std::ifstream in(csv);
  std::stringstream text;
  text << in.rdbuf();
  EXPECT_NE(text.str().find("set torque_command = -10"), std::string::npos) << "the CSV's event column";
  // The spindle decelerates after the set: omega at the end is below its peak.
  EXPECT_LT(s.get("omega"), 10.0 / 0.008);
}

TEST_F(SessionTest, CallbacksSeeEveryRecord) {
  auto s = offline();
  std::vector<double> times;
  s.on_record([&](std::span<const double> record) { times.push_back(record[0]); });
  ASSERT_FALSE(s.layout().columns.empty());
  s.run();
  ASSERT_EQ(times.size(), 1001u);
  for (std::size_t k = 0; k < times.size(); ++k) EXPECT_NEAR(times[k], 0.001 * static_cast<double>(k), 1e-12);
  const auto late = error_of([&] { s.on_record([](std::span<const double>) {}); });
  EXPECT_EQ(late.code(), ErrorCode::state_machine);
}

TEST_F(SessionTest, PauseAndStopFromAnotherThread) {
  // A realtime clock: the run takes a second of wall time, long enough to reach it.
  auto s = Session::open_text("plant: spindle_ode.yaml\nclock: {mode: realtime}\nduration: 10\n", spindle);
  std::thread pauser([&] {
    while (s.progress().steps < 20) std::this_thread::sleep_for(std::chrono::milliseconds(1));
    s.pause();
  });
  EXPECT_EQ(s.run(), RunStatus::running);
  pauser.join();
  const auto paused_at = s.steps();
  EXPECT_GE(paused_at, 20);
  EXPECT_LT(paused_at, 10000);
  std::thread stopper([&] {
    while (s.progress().steps < paused_at + 20) std::this_thread::sleep_for(std::chrono::milliseconds(1));
    s.stop();
  });
  EXPECT_EQ(s.run(), RunStatus::stopped);
  stopper.join();
  const auto& r = s.finish();
  EXPECT_EQ(r.status, RunStatus::stopped);
  EXPECT_EQ(r.reason, "stopped through the API");
  EXPECT_GT(r.latency.count(), 0u) << "a realtime run measures its wake-ups";
}

TEST_F(SessionTest, FinishingANeverStartedSessionSaysSo) {
  auto s = offline();
  const auto& r = s.finish();
  EXPECT_EQ(r.status, RunStatus::stopped);
  EXPECT_EQ(r.steps, 0);
  EXPECT_EQ(&s.finish(), &r) << "finish() is idempotent";
}

TEST_F(SessionTest, APlantAloneRunsOfflineWithEveryVariableRecorded) {
  cadmus::SessionOptions o;
  o.plant_offline = true;
  o.duration_s = 0.5;
  o.sets = {"torque_command=10", "omega=5"};
  auto s = Session::open(spindle / "spindle_ode.yaml", std::move(o));
  EXPECT_DOUBLE_EQ(s.get("omega"), 5.0) << "a state from --set";
  EXPECT_EQ(s.run(), RunStatus::finished);
  EXPECT_EQ(s.steps(), 500);
  EXPECT_DOUBLE_EQ(s.get("torque_command"), 10.0);
  EXPECT_GT(s.get("omega"), 5.0);
  cadmus::SessionOptions constant;
  constant.plant_offline = true;
  constant.duration_s = 0.5;
  constant.sets = {"b=0.016"};
  const auto e = error_of([&] { (void)Session::open(spindle / "spindle_ode.yaml", std::move(constant)); });
  EXPECT_NE(std::string(e.what()).find("a constant cannot be set"), std::string::npos) << e.what();
  bool has_omega = false;
  for (const auto& c : s.layout().columns) has_omega = has_omega || c.name == "omega";
  EXPECT_TRUE(has_omega);
}

}  // namespace
