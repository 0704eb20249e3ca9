// The run and its controller in the realtime and scaled clocks: the clock starts
// at the first complete set of commands (unless `start: now`), within
// start_timeout; a controller Cadmus started that exits ends the run at once,
// saying how it exited, whatever the clock.
#include <gtest/gtest.h>
#include <stdlib.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "cadmus/session.hpp"

namespace {

namespace fs = std::filesystem;
using cadmus::Session;
using cadmus::run::RunStatus;

const fs::path spindle = fs::path(CADMUS_SOURCE_DIR) / "scenarios" / "spindle";

class SessionController : public ::testing::Test {
 protected:
  void SetUp() override { setenv("CADMUS_CACHE_DIR", CADMUS_TEST_CACHE, 1); }
};

// The spindle over UDP on any free port, its torque a command register.
std::string udp_scenario(const std::string& clock, const std::string& extra) {
  return "plant: spindle_ode.yaml\nclock: " + clock +
         "\nlink: {transport: udp, bind: 127.0.0.1, port: 0}\n"
         "registers:\n"
         "  0: {direction: command, encoding: unsigned, offset: 512, scale: 0.0625, variable: torque_command}\n"
         "  1: {direction: sensor, encoding: signed, scale: 0.01, variable: omega}\n" +
         extra;
}

cadmus::run::RunReport run(const std::string& yaml) {
  cadmus::SessionOptions o;
  o.record = "";
  auto s = Session::open_text(yaml, spindle, std::move(o));
  s.start();
  s.run();
  return s.finish();
}

TEST_F(SessionController, ARealtimeRunWaitsForTheFirstCommandsBeforeItsFirstStep) {
  // Nobody sends: the run ends at its start timeout without a step, where it
  // used to run its whole second with the initial torque.
  for (const char* clock : {"{mode: realtime, start_timeout: 0.3}", "{mode: scaled, factor: 2, start_timeout: 0.3}"}) {
    const auto r = run(udp_scenario(clock, "duration: 1\n"));
    EXPECT_EQ(r.status, RunStatus::stalled) << clock << ": " << r.reason;
    EXPECT_EQ(r.reason, "no first complete set of commands for 0.3 s") << clock;
    EXPECT_EQ(r.steps, 0) << clock;
  }
}

TEST_F(SessionController, StartNowRunsTheClockWithoutCommands) {
  const auto r = run(udp_scenario("{mode: scaled, factor: 20, start: now}", "duration: 1\n"));
  EXPECT_EQ(r.status, RunStatus::finished) << r.reason;
  EXPECT_EQ(r.steps, 1000);
}

TEST_F(SessionController, AControllerThatExitsBeforeItsFirstCommandsEndsTheRunSayingHow) {
  const auto r = run(udp_scenario("{mode: realtime}", "duration: 30\ncontroller: {command: [/bin/sh, -c, 'exit 3']}\n"));
  EXPECT_EQ(r.status, RunStatus::failed) << r.reason;
  EXPECT_EQ(r.reason, "controller exited with 3");
  EXPECT_EQ(r.steps, 0);
}

TEST_F(SessionController, AControllerThatExitsMidRunEndsItInEveryClock) {
  // The reference PI controller stops after 300 cycles and exits with 0: the
  // run ends then, failed, not at its duration or after a stall timeout.
  const std::string controller =
      "controller: {command: [cadmus_reference_controller, --config, spindle_pid.conf, --udp, "
      "'127.0.0.1:{port}', cycles=300]}\n";
  for (const char* clock : {"{mode: realtime}", "{mode: scaled, factor: 0.5}", "{mode: lockstep, stall_timeout: 60}"}) {
    const auto r = run(udp_scenario(clock, "duration: 100\n" + controller));
    EXPECT_EQ(r.status, RunStatus::failed) << clock << ": " << r.reason;
    EXPECT_EQ(r.reason, "controller exited with 0") << clock;
    EXPECT_GT(r.steps, 0) << clock;
    EXPECT_LT(r.steps, 100000) << clock;
    EXPECT_EQ(r.controller_ending, "exited with 0") << clock;
  }
}

TEST_F(SessionController, AControllerPathWithASlashIsFoundFromTheScenariosFolder) {
  // The scenario and its controller script in one folder, the run started from another.
  const fs::path folder = fs::path(testing::TempDir()) / "controller_path";
  fs::create_directories(folder / "bin");
  fs::copy_file(spindle / "spindle_ode.yaml", folder / "spindle_ode.yaml", fs::copy_options::overwrite_existing);
  { std::ofstream(folder / "bin" / "ctl.sh") << "#!/bin/sh\nexit 7\n"; }
  fs::permissions(folder / "bin" / "ctl.sh", fs::perms::owner_all);
  cadmus::SessionOptions o;
  o.record = "";
  auto s = Session::open_text(udp_scenario("{mode: realtime}", "duration: 30\ncontroller: {command: [bin/ctl.sh]}\n"),
                              folder, std::move(o));
  s.start();
  s.run();
  const auto r = s.finish();
  EXPECT_EQ(r.reason, "controller exited with 7") << "found from the scenario's folder, not the current one";
}

}  // namespace
