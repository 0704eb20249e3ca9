// Modbus masters nobody on this project wrote (pymodbus, mbpoll) close the spindle speed loop
// over Modbus TCP on loopback and Modbus RTU on a pty pair, each through `cadmus run`; every
// recording must equal, sample for sample, the same loop run in-process. Also: malformed and
// refused requests are answered per the standard and counted while the run goes on, and a
// silent master ends a lockstep run as stalled with its recording complete.
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "support/in_process_loop.hpp"

namespace fs = std::filesystem;

namespace {

const fs::path source_dir = CADMUS_SOURCE_DIR;
const fs::path spindle = source_dir / "scenarios" / "spindle";
const fs::path test_scenarios = source_dir / "tests" / "scenarios";
const fs::path work_dir = fs::path(CADMUS_BINARY_DIR) / "tests" / "modbus-runs";

std::vector<std::string> lines_of(const fs::path& file) {
  std::ifstream in(file);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

// `cadmus run SCENARIO --record OUT EXTRA` in the scenario's folder: the exit status, and
// the output in `output`.
int cadmus_run(const fs::path& scenario, const fs::path& out, const std::string& extra, std::string& output) {
  const fs::path log = out.string() + ".log";
  const std::string command = "cd '" + scenario.parent_path().string() + "' && CADMUS_CACHE_DIR='" +
                              (work_dir / "cache").string() + "' '" + CADMUS_EXE + "' run '" +
                              scenario.filename().string() + "' --record '" + out.string() + "' " +
                              extra + " > '" + log.string() + "' 2>&1";
  const int status = std::system(command.c_str());
  std::ifstream in(log);
  std::stringstream s;
  s << in.rdbuf();
  output = s.str();
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// The scenario's in-process loop, then the run over its link, compared line by line.
void expect_equal_to_in_process(const fs::path& scenario, const std::string& name, double duration_s,
                                std::size_t steps, std::string& output) {
  const fs::path expected_file = work_dir / (name + ".in_process.csv");
  cadmus::test::run_in_process(scenario, spindle / "spindle_pid.conf", expected_file, work_dir / "cache",
                               duration_s);
  const std::string extra = duration_s > 0.0 ? "--duration " + std::to_string(duration_s) : "";
  ASSERT_EQ(cadmus_run(scenario, work_dir / (name + ".csv"), extra, output), 0) << output;
  const auto expected = lines_of(expected_file);
  const auto got = lines_of(work_dir / (name + ".csv"));
  ASSERT_EQ(expected.size(), steps + 2) << "header, the initial row and the steps";
  ASSERT_EQ(got.size(), expected.size()) << name << "\n" << output;
  for (std::size_t i = 0; i < expected.size(); ++i)
    ASSERT_EQ(got[i], expected[i]) << name << " differs at line " << i + 1;
}

void expect_master_saw_the_end(const std::string& output, std::size_t steps) {
  EXPECT_NE(output.find("modbus_pi_master: run over after " + std::to_string(steps + 1) + " cycles"),
            std::string::npos)
      << output;
}

bool has(const std::string& output, const std::string& text) { return output.find(text) != std::string::npos; }

class ModbusRuns : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { fs::create_directories(work_dir); }
};

TEST_F(ModbusRuns, PymodbusClosesTheLoopOverTcpAndRtuExactlyAsInProcess) {
  std::string output;
  expect_equal_to_in_process(spindle / "scenario_modbus_tcp.yaml", "pymodbus_tcp", 1.0, 1000, output);
  expect_master_saw_the_end(output, 1000);
  EXPECT_TRUE(has(output, "2000 requests, 2000 replies; exceptions: 0 illegal function")) << output;
  expect_equal_to_in_process(spindle / "scenario_modbus_rtu.yaml", "pymodbus_rtu", 1.0, 1000, output);
  expect_master_saw_the_end(output, 1000);
  EXPECT_TRUE(has(output, "dropped: 0 bad CRC, 0 malformed")) << output;
}

TEST_F(ModbusRuns, MbpollClosesTheLoopOverTcpAndRtuOneProcessPerRequest) {
  std::string output;
  expect_equal_to_in_process(test_scenarios / "spindle_modbus_tcp_mbpoll.yaml", "mbpoll_tcp", 0.0, 200, output);
  // Each mbpoll is a new connection: 400 requests, 400 masters come and gone.
  EXPECT_TRUE(has(output, "400 requests, 400 replies")) << output;
  EXPECT_TRUE(has(output, "masters: 400 connected")) << output;
  expect_master_saw_the_end(output, 200);
  expect_equal_to_in_process(test_scenarios / "spindle_modbus_rtu_mbpoll.yaml", "mbpoll_rtu", 0.0, 200, output);
  EXPECT_TRUE(has(output, "unit 7")) << output;
  expect_master_saw_the_end(output, 200);
}

// firmware/examples/modbus_plc_master.c: the reference law in a PLC-shaped scan on libmodbus.
TEST_F(ModbusRuns, TheCExamplePlcMasterClosesTheLoopOverTcpAndRtuExactlyAsInProcess) {
  std::string output;
  expect_equal_to_in_process(spindle / "scenario_modbus_plc.yaml", "plc_tcp", 1.0, 1000, output);
  EXPECT_TRUE(has(output, "run over after 1000 scans")) << output;
  expect_equal_to_in_process(test_scenarios / "spindle_modbus_rtu_plc.yaml", "plc_rtu", 0.5, 500, output);
  EXPECT_TRUE(has(output, "run over after 500 scans")) << output;
}

TEST_F(ModbusRuns, MalformedRequestsAreAnsweredPerTheStandardCountedAndTheRunGoesOn) {
  std::string output;
  const std::string standard =
      "exceptions: 2 illegal function, 4 illegal address (3 unmapped reads, 1 refused writes), "
      "3 illegal value (1 oversized)";
  expect_equal_to_in_process(test_scenarios / "spindle_modbus_tcp_faults.yaml", "faults_tcp", 0.0, 500, output);
  EXPECT_TRUE(has(output, "modbus_fault_master: every answer as the standard says")) << output;
  EXPECT_TRUE(has(output, standard)) << output;
  // The bad MBAP header closed one connection; two masters were served at once; one reconnected.
  EXPECT_TRUE(has(output, "1 malformed dropped; masters: 4 connected, 3 disconnected, 0 refused")) << output;
  expect_equal_to_in_process(test_scenarios / "spindle_modbus_rtu_faults.yaml", "faults_rtu", 0.0, 500, output);
  EXPECT_TRUE(has(output, "modbus_fault_master: every answer as the standard says")) << output;
  EXPECT_TRUE(has(output, standard)) << output;
  EXPECT_TRUE(has(output, "dropped: 1 bad CRC, 0 malformed, 0 for another unit")) << output;
}

// Realtime: the plant's clock, not the master, sets the steps; the master's writes still act.
TEST_F(ModbusRuns, InARealtimeRunTheMasterPollsAtItsOwnRate) {
  std::string output;
  ASSERT_EQ(cadmus_run(test_scenarios / "spindle_modbus_tcp_realtime.yaml", work_dir / "realtime.csv", "", output), 0)
      << output;
  EXPECT_TRUE(has(output, "3000 steps of 0.001 s")) << output;
  EXPECT_TRUE(has(output, "modbus_pi_master: run over after")) << output;
  const auto rows = lines_of(work_dir / "realtime.csv");
  ASSERT_EQ(rows.size(), 3002u);
  // Columns: time_s, theta, omega, torque_command, ...: the master's torque reached the plant.
  std::set<std::string> torques;
  for (std::size_t i = 1; i < rows.size(); ++i) {
    std::istringstream row(rows[i]);
    std::string cell;
    for (int c = 0; c < 4; ++c) std::getline(row, cell, ',');
    torques.insert(cell);
  }
  EXPECT_GT(torques.size(), 2u) << "the torque command changed as the master wrote it";
}

TEST_F(ModbusRuns, ASilentMasterEndsTheLockstepRunAsStalledWithTheRecordingComplete) {
  std::string output;
  EXPECT_EQ(cadmus_run(test_scenarios / "spindle_modbus_silent_master.yaml", work_dir / "silent.csv", "", output), 2)
      << output;
  EXPECT_TRUE(has(output, "run stalled: no complete set of commands for 1.5")) << output;
  const auto rows = lines_of(work_dir / "silent.csv");
  ASSERT_EQ(rows.size(), 302u) << "header, the initial row and the 300 steps the master drove";
  EXPECT_EQ(rows.back().rfind("0.3,", 0), 0u) << rows.back();
  const auto columns = std::count(rows.front().begin(), rows.front().end(), ',');
  EXPECT_EQ(std::count(rows.back().begin(), rows.back().end(), ','), columns) << "last row complete";
}

}  // namespace
