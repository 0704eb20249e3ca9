// The monitor's changes through the run API: offset, scale a disturbance's
// source, falsify a sensor register; each checked with a reason and, during
// the run, an API event in the report.
#include <gtest/gtest.h>
#include <stdlib.h>

#include <filesystem>
#include <functional>
#include <string>

#include "cadmus/session.hpp"

namespace {

namespace fs = std::filesystem;
using cadmus::ErrorCode;
using cadmus::Session;
using cadmus::run::RunStatus;

const fs::path spindle = fs::path(CADMUS_SOURCE_DIR) / "scenarios" / "spindle";

class SessionCommandsTest : public ::testing::Test {
 protected:
  void SetUp() override { setenv("CADMUS_CACHE_DIR", CADMUS_TEST_CACHE, 1); }
};

// The spindle with its load pulse (10 N m from 3 s, 40 % of each 0.25 s period).
Session loaded(const std::string& extra = "") {
  return Session::open_text(
      "plant: spindle_ode.yaml\nclock: {mode: offline}\nduration: 4\n"
      "disturbances:\n  load_torque: {source: pulse, amplitude: 10, period: 0.25, duty: 0.4, start: 3}\n" + extra,
      spindle);
}

std::string error_text(const std::function<void()>& f, ErrorCode code = ErrorCode::validation) {
  try {
    f();
  } catch (const cadmus::Error& e) {
    EXPECT_EQ(e.code(), code) << e.what();
    return e.what();
  }
  ADD_FAILURE() << "no cadmus::Error was thrown";
  return {};
}

TEST_F(SessionCommandsTest, AnOffsetAddsToTheValueAndIsAnEvent) {
  auto s = loaded();
  s.offset("torque_command", 4.0);  // before the start: the initial value
  EXPECT_DOUBLE_EQ(s.get("torque_command"), 4.0);
  s.step(10);
  s.offset("torque_command", 2.5);
  EXPECT_DOUBLE_EQ(s.get("torque_command"), 6.5);
  const auto range = error_text([&] { s.offset("torque_command", 30.0); });
  EXPECT_NE(range.find("offset torque_command: 36.5 is outside the range [-35, 35]"), std::string::npos) << range;
  EXPECT_DOUBLE_EQ(s.get("torque_command"), 6.5) << "a refused offset changes nothing";
  EXPECT_NE(error_text([&] { s.offset("speed_rpm", 1.0); }).find("an output cannot be set"), std::string::npos);
  s.run();
  const auto& r = s.finish();
  ASSERT_EQ(r.events.size(), 1u);
  EXPECT_EQ(r.events[0].text, "offset torque_command by 2.5");
  EXPECT_EQ(r.events[0].step, 10);
  EXPECT_EQ(r.events[0].source, cadmus::run::EventSource::api);
  error_text([&] { s.offset("torque_command", 1.0); }, ErrorCode::state_machine);
}

TEST_F(SessionCommandsTest, ScalingADisturbanceToZeroRemovesItsLoad) {
  auto plain = loaded();
  auto scaled = loaded();
  scaled.scale_disturbance("load_torque", 0.0);
  EXPECT_EQ(plain.step(3050), RunStatus::running);  // 1 ms periods: 3.05 s
  EXPECT_EQ(scaled.step(3050), RunStatus::running);
  EXPECT_DOUBLE_EQ(plain.get("load_torque"), 10.0) << "inside the pulse";
  EXPECT_DOUBLE_EQ(scaled.get("load_torque"), 0.0);
  const auto& r = scaled.finish();
  ASSERT_EQ(r.events.size(), 1u);
  EXPECT_EQ(r.events[0].text, "scale load_torque by 0");
  EXPECT_EQ(r.events[0].step, 0);
}

TEST_F(SessionCommandsTest, ScalingRefusesWhatNoSourceFeeds) {
  auto s = loaded();
  const auto kind = error_text([&] { s.scale_disturbance("omega", 2.0); });
  EXPECT_NE(kind.find("omega is a state, not a disturbance"), std::string::npos) << kind;
  const auto typo = error_text([&] { s.scale_disturbance("load_torqe", 2.0); });
  EXPECT_NE(typo.find("did you mean 'load_torque'"), std::string::npos) << typo;
  auto unfed = Session::open_text("plant: spindle_ode.yaml\nclock: {mode: offline}\nduration: 1\n", spindle);
  const auto none = error_text([&] { unfed.scale_disturbance("load_torque", 2.0); });
  EXPECT_NE(none.find("no source feeds load_torque"), std::string::npos) << none;
}

TEST_F(SessionCommandsTest, AFaultNeedsASensorRegisterOfTheScenario) {
  auto s = loaded();
  EXPECT_TRUE(s.sensor_registers().empty());
  const auto none = error_text([&] { s.sensor_fault(1, "bias", 1.0); });
  EXPECT_NE(none.find("fault on sensor register 1: not a sensor register of this scenario; the scenario has none"),
            std::string::npos)
      << none;
  EXPECT_NE(error_text([&] { (void)s.sensor_register("omega"); }).find("sensor register 'omega'"), std::string::npos);
  EXPECT_EQ(s.clock(), "offline");
}

// Over UDP with the reference PI controller: a bias on the speed register
// makes the controller hold the spindle that much slower.
TEST_F(SessionCommandsTest, ABiasedSpeedSensorIsFollowedByTheController) {
  cadmus::SessionOptions o;
  o.record = "";
  auto s = Session::open(spindle / "scenario_lockstep_udp.yaml", std::move(o));
  ASSERT_EQ(s.sensor_registers().size(), 2u);
  EXPECT_EQ(s.sensor_register("omega"), 1);
  EXPECT_EQ(s.sensor_register("2"), 2);
  EXPECT_NE(error_text([&] { s.sensor_fault(1, "drift", 1.0); }).find("is not bias, gain, frozen, noise or none"),
            std::string::npos);
  EXPECT_NE(error_text([&] { s.sensor_fault(1, "noise", -1.0); }).find("negative"), std::string::npos);
  EXPECT_EQ(s.step(2800), RunStatus::running);  // the ramp to 125.66 rad/s ends at 2.5 s
  const double settled = s.get("omega");
  s.sensor_fault(1, "bias", 20.0);  // the controller reads omega + 20 rad/s
  EXPECT_EQ(s.run(), RunStatus::finished);
  EXPECT_LT(s.get("omega"), settled - 10.0) << "settled at " << settled;
  const auto& r = s.finish();
  ASSERT_EQ(r.events.size(), 1u);
  EXPECT_EQ(r.events[0].text, "sensor register 1: bias 20");
}

}  // namespace
