// The executive over real links, judged against the same loop run in-process:
// the spindle ramp closed by the reference controller's control law called
// directly must equal, sample for sample, the runs over a pty pair and over
// UDP on loopback (each through `cadmus run` with the reference controller
// program at the link's far end). Also: a controller that exits ends the run as
// failed at once with its recording complete; scripted events act at their step.
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <thread>

#include "cadmus/link/link.hpp"
#include "cadmus/link/register_map.hpp"
#include "cadmus_fw/controller.h"
#include "cadmus_fw/ctl_file.h"
#include "support/in_process_loop.hpp"
#include "plantdef/build_plant.hpp"
#include "plantdef/parse_plant.hpp"
#include "cadmus/record/recording.hpp"
#include "run/executive.hpp"
#include "run/resolved_scenario.hpp"
#include "scenario/parse_scenario.hpp"

namespace fs = std::filesystem;

namespace {

const fs::path source_dir = CADMUS_SOURCE_DIR;
const fs::path work_dir = fs::path(CADMUS_BINARY_DIR) / "tests" / "executive-runs";

std::vector<std::string> lines_of(const fs::path& file) {
  std::ifstream in(file);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

// Runs `cadmus run SCENARIO --record OUT` in the scenario's folder; returns
// the exit status and keeps the output for messages.
int cadmus_run(const fs::path& scenario, const fs::path& out, std::string& output) {
  const fs::path log = out.string() + ".log";
  const std::string command = "cd '" + scenario.parent_path().string() + "' && CADMUS_CACHE_DIR='" +
                              (work_dir / "cache").string() + "' '" + CADMUS_EXE + "' run '" +
                              scenario.filename().string() + "' --record '" + out.string() +
                              "' > '" + log.string() + "' 2>&1";
  const int status = std::system(command.c_str());
  std::ifstream in(log);
  std::stringstream s;
  s << in.rdbuf();
  output = s.str();
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// The scenario run by the library's executive with the in-process controller.
void run_in_process(const fs::path& scenario_file, const fs::path& conf, const fs::path& out) {
  cadmus::test::run_in_process(scenario_file, conf, out, work_dir / "cache");
}

class ExecutiveRuns : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { fs::create_directories(work_dir); }
};

TEST_F(ExecutiveRuns, PtyAndUdpRunsEqualTheInProcessLoopSampleForSample) {
  const fs::path spindle = source_dir / "scenarios" / "spindle";
  run_in_process(spindle / "scenario_lockstep_pty.yaml", spindle / "spindle_pid.conf",
                 work_dir / "in_process.csv");
  std::string output;
  ASSERT_EQ(cadmus_run(spindle / "scenario_lockstep_pty.yaml", work_dir / "pty.csv", output), 0) << output;
  ASSERT_EQ(cadmus_run(spindle / "scenario_lockstep_udp.yaml", work_dir / "udp.csv", output), 0) << output;
  const auto expected = lines_of(work_dir / "in_process.csv");
  ASSERT_EQ(expected.size(), 5002u) << "header, the initial row and 5000 steps";
  for (const char* transport : {"pty.csv", "udp.csv"}) {
    const auto got = lines_of(work_dir / transport);
    ASSERT_EQ(got.size(), expected.size()) << transport;
    for (std::size_t i = 0; i < expected.size(); ++i) {
      ASSERT_EQ(got[i], expected[i]) << transport << " differs at line " << i + 1;
    }
  }
  // And the loop did its job: the speed is on the 1200 rpm plateau at the end.
  std::istringstream last(expected.back());
  std::vector<std::string> cells;
  for (std::string cell; std::getline(last, cell, ',');) cells.push_back(cell);
  EXPECT_NEAR(std::stod(cells[2]), 125.66, 3.0);
}

TEST_F(ExecutiveRuns, AControllerThatExitsEndsTheRunAtOnceWithTheRecordingComplete) {
  std::string output;
  const fs::path scenario = source_dir / "tests" / "scenarios" / "spindle_exiting_controller.yaml";
  EXPECT_EQ(cadmus_run(scenario, work_dir / "exited.csv", output), 1) << output;
  EXPECT_NE(output.find("run failed: controller exited with 0"), std::string::npos) << output;
  const auto rows = lines_of(work_dir / "exited.csv");
  ASSERT_EQ(rows.size(), 302u) << "header, the initial row and the 300 steps the controller drove";
  EXPECT_EQ(rows.back().rfind("0.3,", 0), 0u) << rows.back();
  const auto columns = std::count(rows.front().begin(), rows.front().end(), ',');
  EXPECT_EQ(std::count(rows.back().begin(), rows.back().end(), ','), columns) << "last row complete";
}

std::vector<std::string> cells(const std::string& row) {
  std::vector<std::string> out;
  std::istringstream in(row);
  for (std::string cell; std::getline(in, cell, ',');) out.push_back(cell);
  return out;
}

// Columns: time_s, theta, omega, torque_command, load_torque, motor_torque, speed_rpm, event.
TEST_F(ExecutiveRuns, ScriptedEventsActAtTheirStepAndAppearInTheRecording) {
  std::string output;
  const fs::path folder = source_dir / "tests" / "scenarios";
  ASSERT_EQ(cadmus_run(folder / "spindle_no_events.yaml", work_dir / "no_events.csv", output), 0) << output;
  ASSERT_EQ(cadmus_run(folder / "spindle_fault_events.yaml", work_dir / "events.csv", output), 0) << output;
  EXPECT_NE(output.find("event at t = 1 s (step 1000): speed sensor reads 5 rad/s high"), std::string::npos);
  const auto base = lines_of(work_dir / "no_events.csv");
  const auto run = lines_of(work_dir / "events.csv");
  ASSERT_EQ(base.size(), run.size());
  // Row i + 1 (after the header) is the state after step i. Up to the end of
  // step 1000 nothing differs; the bias is in the sensors published then, so
  // the first command computed from them acts in step 1001 (row for t = 1.002).
  for (std::size_t i = 1; i <= 1001; ++i) {
    const auto a = cells(base[i]), b = cells(run[i]);
    ASSERT_EQ(std::vector(a.begin(), a.begin() + 7), std::vector(b.begin(), b.begin() + 7)) << "row " << i;
  }
  EXPECT_EQ(cells(run[1002]).at(7), "speed sensor reads 5 rad/s high");
  EXPECT_LT(std::stod(cells(run[1003])[3]), std::stod(cells(base[1003])[3]))
      << "a speed that reads high makes the PI controller cut the torque";
  // The kick is applied to the state before step 2000: the row after it jumps by 10 rad/s.
  const auto before = cells(run[2001]), after = cells(run[2002]);
  EXPECT_EQ(after.at(7), "spindle kicked by 10 rad/s");
  EXPECT_NEAR(std::stod(after[2]) - std::stod(before[2]), 10.0, 0.01);
  for (std::size_t i = 1; i < run.size(); ++i) {
    if (i != 1002 && i != 2002) {
      EXPECT_EQ(cells(run[i]).size(), 7u) << "no event text at row " << i;
    }
  }
}

// An offline run owes no deadline, so a recorder that falls behind is waited
// for, never dropped from: with a ring of 16 records, 20,000 steps all arrive.
// The spindle scenario with every feature, without its link (and without the
// events, whose faults name the link's registers), bound to its built plant
// for a run in this process of `duration_s`.
struct InProcessRun {
  std::optional<cadmus::scenario::ScenarioSpec> spec;
  cadmus::plant::Plant plant;
  std::optional<cadmus::run::ResolvedScenario> resolved;
};

InProcessRun in_process_run(double duration_s) {
  const fs::path file = source_dir / "tests" / "scenarios" / "spindle_offline_everything.yaml";
  cadmus::plantdef::Diagnostics d(file.string());
  auto spec = cadmus::scenario::parse_scenario(file, d);
  if (!spec || !d.empty()) throw std::runtime_error(d.format());
  spec->link = {};
  spec->events.clear();
  spec->duration_s = duration_s;
  cadmus::plantdef::PlantSpec plant_spec;
  if (!cadmus::plantdef::check_plant(fs::path(spec->folder) / spec->plant_file, d, plant_spec)) {
    throw std::runtime_error(d.format());
  }
  auto options = cadmus::plantdef::default_build_options();
  options.cache_dir = work_dir / "cache";
  InProcessRun run{spec, cadmus::plant::Plant::load(cadmus::plantdef::build_plant(plant_spec, options).shared_object),
                   std::nullopt};
  run.resolved = cadmus::run::resolve_scenario(*run.spec, run.plant, d);
  if (!run.resolved) throw std::runtime_error(d.format());
  return run;
}

TEST_F(ExecutiveRuns, AnOfflineRunWaitsForItsRecorderInsteadOfLosingRecords) {
  auto run = in_process_run(20.0);
  auto& spec = run.spec;
  auto& plant = run.plant;
  auto& resolved = run.resolved;
  cadmus::record::RecordingOptions small;
  small.capacity = 16;
  cadmus::record::Recording recorder(work_dir / "backpressure.csv",
                                     cadmus::run::record_layout(*spec, plant, *resolved), plant.variables(),
                                     small);
  cadmus::run::ExecutiveOptions eo;
  eo.clock = spec->clock;  // offline
  cadmus::run::Executive executive(plant, *resolved, nullptr, nullptr, {&recorder}, eo);
  const auto result = executive.run();
  EXPECT_EQ(result.status, cadmus::run::RunStatus::finished) << result.reason;
  EXPECT_EQ(result.reason, "duration of 20 s reached") << "a run that ends on its duration says so";
  EXPECT_EQ(result.lost_records, 0u);
  recorder.close();
  EXPECT_EQ(recorder.written(), 20001u);
  EXPECT_EQ(recorder.csv_rows(), 20001u);
  EXPECT_EQ(lines_of(work_dir / "backpressure.csv").size(), 20002u);
}

// Commands from another thread, as the monitor sends them: a paused run
// steps only when told to, a set command reaches the plant before the next
// step and is logged as an event, stop ends the run. Every wait is bounded.
TEST_F(ExecutiveRuns, CommandsPauseStepChangeAndStopARun) {
  auto run = in_process_run(1000.0);
  auto& spec = run.spec;
  auto& plant = run.plant;
  auto& resolved = run.resolved;
  cadmus::record::Recording recorder(work_dir / "commands.csv",
                                     cadmus::run::record_layout(*spec, plant, *resolved), plant.variables());
  cadmus::run::CommandQueue commands;
  cadmus::run::LiveStatus live;
  cadmus::run::ExecutiveOptions eo;
  eo.clock = spec->clock;
  eo.commands = &commands;
  eo.live = &live;
  eo.start_paused = true;
  cadmus::run::Executive executive(plant, *resolved, nullptr, nullptr, {&recorder}, eo);
  cadmus::run::RunResult result;
  std::thread runner([&] { result = executive.run(); });

  auto wait_for_steps = [&](std::int64_t n) {
    for (int i = 0; i < 5000 && live.steps.load() < n; ++i) std::this_thread::sleep_for(std::chrono::milliseconds(1));
    return live.steps.load();
  };
  using cadmus::run::Command;
  using cadmus::run::CommandKind;
  const auto torque = static_cast<std::uint32_t>(plant.index_of("torque_command"));
  ASSERT_TRUE(commands.push({CommandKind::single_step}));
  EXPECT_EQ(wait_for_steps(1), 1);
  std::this_thread::sleep_for(std::chrono::milliseconds(50));
  EXPECT_EQ(live.steps.load(), 1) << "a paused run must not step by itself";
  ASSERT_TRUE(commands.push({CommandKind::set_variable, torque, 0, -1, 0, 7.5}));
  ASSERT_TRUE(commands.push({CommandKind::single_step}));
  EXPECT_EQ(wait_for_steps(2), 2);
  ASSERT_TRUE(commands.push({CommandKind::resume}));
  EXPECT_GE(wait_for_steps(100), 100);
  ASSERT_TRUE(commands.push({CommandKind::set_variable, 9999, 0, -1, 0, 1.0}));  // no such variable
  ASSERT_TRUE(commands.push({CommandKind::stop}));
  runner.join();
  recorder.close();
  EXPECT_EQ(result.status, cadmus::run::RunStatus::stopped);
  EXPECT_EQ(result.reason, "stopped from the monitor");
  EXPECT_EQ(live.status.load(), cadmus::run::RunStatus::stopped);
  EXPECT_EQ(live.end_reason(), "stopped from the monitor") << "the monitor shows the run's own reason";
  EXPECT_EQ(result.commands_refused, 1u);
  const auto rows = lines_of(work_dir / "commands.csv");
  ASSERT_GE(rows.size(), 4u);
  EXPECT_NE(rows[3].find("set torque_command = 7.5"), std::string::npos) << rows[3];
  EXPECT_EQ(cells(rows[2]).at(3), "5") << "the first step ran with the scenario's input";
  EXPECT_EQ(cells(rows[3]).at(3), "7.5") << "the second with the commanded one";
}

}  // namespace
