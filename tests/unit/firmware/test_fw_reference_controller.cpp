// The reference controller program end to end: run against a lockstep simulator stand-in
// over a real pty and over UDP on 127.0.0.1, its commands must equal, sample for sample,
// those of cadmus_ctl_cycle run in-process on the same plant. Every wait is bounded.
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "cadmus_fw/ctl_file.h"
#include "fw_support.hpp"

extern char** environ;

namespace {

namespace fs = std::filesystem;
using Regs = std::array<uint16_t, 26>;

// ---- the plant: two toy servo axes, explicit Euler at the controller's period ---------
// Written without the library's encoders, so that the library is checked, not echoed.
class Plant {
 public:
  static constexpr double h = 0.01;
  static constexpr double kCountRad = 2.0 * M_PI / 4000.0;  // encoder of axis 1

  // Registers 0 (axis 0 angle, 1e-4 rad), 1 (axis 1 encoder counts), 2 (axis 0's
  // reference angle, 1e-4 rad: a "navigation computer" that moves every step).
  void sensors(Regs& regs) const {
    regs[0] = signed_raw(x0_ / 1e-4);
    const int64_t counts = -6 + std::llround(x1_ / kCountRad);  // starts at raw 65530
    regs[1] = static_cast<uint16_t>(counts & 0xFFFF);
    regs[2] = signed_raw((0.2 + 0.3 * std::sin(0.5 * h * static_cast<double>(k_))) / 1e-4);
  }
  // Commands: register 10 unsigned (raw - 512) x 0.0625 N m, register 11 signed 0.001 N m.
  void step(const Regs& regs) {
    const double u0 = (static_cast<double>(regs[10]) - 512.0) * 0.0625;
    const double u1 = static_cast<int16_t>(regs[11]) * 0.001;
    v0_ += h * (u0 - 0.1 * v0_) / 0.05;
    x0_ += h * v0_;
    v1_ += h * (u1 - 0.02 * v1_) / 0.01;
    x1_ += h * v1_;
    ++k_;
  }

 private:
  static uint16_t signed_raw(double x) { return static_cast<uint16_t>(std::lround(x) & 0xFFFF); }
  double x0_ = 0.1, v0_ = 0.0, x1_ = 0.0, v1_ = 0.0;
  uint64_t k_ = 0;
};

const char* const kControl =
    "period_s = 0.01\n"
    "axis0.sensor.register = 0\n"
    "axis0.sensor.scale = 0.0001\n"
    "axis0.reference = register\n"
    "axis0.reference.register = 2\n"
    "axis0.reference.scale = 0.0001\n"
    "axis0.command.register = 10\n"
    "axis0.command.encoding = unsigned\n"
    "axis0.command.offset = 512\n"
    "axis0.command.scale = 0.0625\n"
    "axis0.kp = 20\n"
    "axis0.ki = 4\n"
    "axis0.kd = 0.5\n"
    "axis0.derivative_filter_s = 0.02\n"
    "axis0.out_min = -30\n"
    "axis0.out_max = 30\n"
    "axis1.sensor.register = 1\n"
    "axis1.sensor.encoding = counter\n"
    "axis1.sensor.scale = 0.0015707963267948966\n"
    "axis1.reference = ramp\n"
    "axis1.reference.slope = 0.5\n"
    "axis1.reference.final = 0.3\n"
    "axis1.command.register = 11\n"
    "axis1.command.scale = 0.001\n"
    "axis1.kp = 5\n"
    "axis1.kd = 0.2\n"
    "axis1.out_min = -2\n"
    "axis1.out_max = 2\n";

// The commands the in-process controller computes on the plant, cycle by cycle, and
// the engineering values it logged.
struct InProcess {
  std::vector<std::pair<uint16_t, uint16_t>> commands;
  std::vector<std::array<double, 6>> samples;  // reference, measurement, command per axis
};

InProcess run_in_process(int cycles) {
  static cadmus_ctl_file file;
  static cadmus_ctl ctl;
  char message[256];
  cadmus_ctl_file_init(&file);
  const std::string text = std::string(kControl) + "device = unused\n";
  EXPECT_EQ(
      cadmus_ctl_file_parse(&file, "in-process", text.data(), text.size(), message, sizeof message),
      CADMUS_OK)
      << message;
  EXPECT_EQ(cadmus_ctl_file_finish(&file, message, sizeof message), CADMUS_OK) << message;
  EXPECT_EQ(cadmus_ctl_init(&ctl, &file.control, message, sizeof message), CADMUS_OK) << message;
  InProcess out;
  Plant plant;
  Regs regs{};
  plant.sensors(regs);
  for (int k = 0; k < cycles; ++k) {
    cadmus_ctl_cycle(&ctl, regs.data(), regs.data());  // commands land in 10 and 11
    out.commands.emplace_back(regs[10], regs[11]);
    out.samples.push_back({ctl.last[0].reference, ctl.last[0].measurement, ctl.last[0].command,
                           ctl.last[1].reference, ctl.last[1].measurement, ctl.last[1].command});
    plant.step(regs);
    plant.sensors(regs);
  }
  return out;
}

// ---- the program as a child process ----------------------------------------------------

class Program {
 public:
  explicit Program(const std::vector<std::string>& args) {
    int out[2], err[2];
    if (pipe(out) != 0 || pipe(err) != 0) throw std::runtime_error("pipe failed");
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_adddup2(&actions, out[1], 1);
    posix_spawn_file_actions_adddup2(&actions, err[1], 2);
    posix_spawn_file_actions_addclose(&actions, out[0]);
    posix_spawn_file_actions_addclose(&actions, err[0]);
    std::vector<std::string> all{CADMUS_REFERENCE_CONTROLLER};
    all.insert(all.end(), args.begin(), args.end());
    std::vector<char*> argv;
    for (auto& a : all) argv.push_back(a.data());
    argv.push_back(nullptr);
    if (posix_spawn(&pid_, argv[0], &actions, nullptr, argv.data(), environ) != 0)
      throw std::runtime_error("cannot start the reference controller");
    posix_spawn_file_actions_destroy(&actions);
    close(out[1]);
    close(err[1]);
    out_ = out[0];
    err_ = err[0];
  }
  ~Program() {
    if (!done_) {
      kill(pid_, SIGKILL);
      waitpid(pid_, nullptr, 0);
    }
    close(out_);
    close(err_);
  }
  Program(const Program&) = delete;
  Program& operator=(const Program&) = delete;

  // True once the program has exited (then exit_code() and the output are final).
  bool exited() {
    if (done_) return true;
    int status = 0;
    if (waitpid(pid_, &status, WNOHANG) != pid_) return false;
    done_ = true;
    code_ = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    stdout_ = drain(out_);
    stderr_ = drain(err_);
    return true;
  }
  // Waits at most 400 x 25 ms for a program that needs no simulator.
  bool wait() {
    for (int i = 0; i < 400 && !exited(); ++i) poll(nullptr, 0, 25);
    return done_;
  }
  [[nodiscard]] int exit_code() const { return code_; }
  [[nodiscard]] const std::string& out() const { return stdout_; }
  [[nodiscard]] const std::string& err() const { return stderr_; }

 private:
  static std::string drain(int fd) {
    std::string s;
    char buf[4096];
    for (ssize_t n; (n = read(fd, buf, sizeof buf)) > 0;) s.append(buf, static_cast<size_t>(n));
    return s;
  }
  pid_t pid_ = -1;
  int out_ = -1, err_ = -1;
  bool done_ = false;
  int code_ = -1;
  std::string stdout_, stderr_;
};

class ReferenceController : public ::testing::Test {
 protected:
  void SetUp() override {
    char pattern[] = "/tmp/cadmus_fw_XXXXXX";
    ASSERT_NE(mkdtemp(pattern), nullptr);
    dir = pattern;
  }
  void TearDown() override { fs::remove_all(dir); }
  std::string write_config(const std::string& text) {
    const fs::path path = dir / "controller.conf";
    std::ofstream(path) << text;
    return path.string();
  }
  // The log's rows: cycle, then reference, measurement, command per axis.
  std::vector<std::vector<double>> read_log() const {
    std::ifstream in(dir / "run.csv");
    std::string line;
    std::getline(in, line);
    EXPECT_EQ(line,
              "cycle,axis0.reference,axis0.measurement,axis0.command,axis1.reference,"
              "axis1.measurement,axis1.command");
    std::vector<std::vector<double>> rows;
    while (std::getline(in, line)) {
      std::vector<double> row;
      std::stringstream cells(line);
      for (std::string cell; std::getline(cells, cell, ',');)
        row.push_back(std::strtod(cell.c_str(), nullptr));
      rows.push_back(row);
    }
    return rows;
  }
  // The logged values must be the in-process ones exactly (%.17g round-trips a double).
  void expect_log_matches(const InProcess& expected, size_t rows_expected) const {
    const auto rows = read_log();
    ASSERT_EQ(rows.size(), rows_expected);
    for (size_t k = 0; k < rows.size() && k < expected.samples.size(); ++k) {
      ASSERT_EQ(rows[k].size(), 7u);
      EXPECT_EQ(rows[k][0], static_cast<double>(k));
      for (size_t i = 0; i < 6; ++i)
        EXPECT_EQ(rows[k][i + 1], expected.samples[k][i]) << k << " " << i;
    }
  }
  fs::path dir;
};

// Plays the simulator on the pty master in lockstep: a step when registers 10 and 11
// have both been written since the last one; silent after `steps` steps.
std::vector<std::pair<uint16_t, uint16_t>> serve_serial(fwtest::PtyPair& pty, Program& program,
                                                        int steps) {
  std::vector<std::pair<uint16_t, uint16_t>> received;
  fwtest::Protoc16Responder sim;
  Plant plant;
  plant.sensors(sim.regs);
  bool w10 = false, w11 = false;
  for (int i = 0; i < 4000 && !program.exited(); ++i) {  // at most 100 s
    for (uint8_t byte : fwtest::read_some(pty.master(), 25)) {
      int reg = -1;
      const auto reply = sim.feed(byte, &reg);
      if (!reply.empty()) fwtest::write_all(pty.master(), reply);
      w10 = w10 || reg == 10;
      w11 = w11 || reg == 11;
      if (!(w10 && w11)) continue;
      w10 = w11 = false;
      if (static_cast<int>(received.size()) == steps) {
        sim.silent = true;  // the run is over: the simulator stops answering
        continue;
      }
      received.emplace_back(sim.regs[10], sim.regs[11]);
      plant.step(sim.regs);
      plant.sensors(sim.regs);
    }
  }
  return received;
}

TEST_F(ReferenceController, SerialRunMatchesTheInProcessControllerSampleForSample) {
  constexpr int kSteps = 150;
  fwtest::PtyPair pty(false);  // cooked: the program must make it raw
  // The silence that ends the run is 1 s: long enough that a loaded machine's stall is
  // not taken for it.
  const std::string config = write_config(std::string(kControl) + "timeout_ms = 1000\n");
  Program program(
      {"-c", config, "device=" + pty.slave_path(), "log=" + (dir / "run.csv").string()});
  const auto received = serve_serial(pty, program, kSteps);
  ASSERT_TRUE(program.exited()) << "the controller did not stop";
  EXPECT_EQ(program.exit_code(), 0) << program.err();
  EXPECT_NE(program.out().find("cycles: 150\nstop: no answer\n"), std::string::npos)
      << program.out();

  const InProcess expected = run_in_process(kSteps + 1);
  ASSERT_EQ(received.size(), static_cast<size_t>(kSteps));
  for (int k = 0; k < kSteps; ++k) {
    ASSERT_EQ(received[k], expected.commands[k]) << "cycle " << k;
  }
  // The log also holds cycle 150, computed and sent but never answered.
  expect_log_matches(expected, kSteps + 1);
}

TEST_F(ReferenceController, SerialRunStopsAtTheCycleLimit) {
  fwtest::PtyPair pty;
  const std::string config = write_config(kControl);
  // The options a scenario's controller command line uses (docs/scenario-format.md).
  Program program({"--config", config, "--serial", pty.slave_path(), "cycles=20"});
  const auto received = serve_serial(pty, program, 1000);
  ASSERT_TRUE(program.exited());
  EXPECT_EQ(program.exit_code(), 0) << program.err();
  EXPECT_NE(program.out().find("cycles: 20\nstop: cycle limit\n"), std::string::npos)
      << program.out();
  EXPECT_EQ(received.size(), 20u);
}

// Plays the simulator over UDP in lockstep; finished after `steps` steps. The reply to
// the request with sequence drop_sequence is lost once: the resend must be answered from
// the same values without a second step.
struct UdpRun {
  std::vector<std::pair<uint16_t, uint16_t>> received;
  int resends_seen = 0;
  std::vector<uint32_t> sequences;
};

UdpRun serve_udp(fwtest::UdpServer& server, Program& program, uint32_t steps,
                 uint32_t drop_sequence) {
  UdpRun run;
  Regs regs{};
  Plant plant;
  plant.sensors(regs);
  bool w10 = false, w11 = false, dropped = false;
  std::optional<uint32_t> last_sequence;
  std::vector<uint8_t> last_reply;
  for (int i = 0; i < 4000 && !program.exited(); ++i) {  // at most 100 s
    const auto d = server.receive(25);
    if (!d) continue;
    const fwtest::Request r = fwtest::parse_request(*d);
    if (!r.ok) continue;
    run.sequences.push_back(r.sequence);
    if (last_sequence == r.sequence) {
      ++run.resends_seen;
      server.reply(last_reply);
      continue;
    }
    for (auto [reg, value] : r.writes) {
      regs[reg] = value;
      w10 = w10 || reg == 10;
      w11 = w11 || reg == 11;
    }
    if (w10 && w11 && run.received.size() < steps) {
      w10 = w11 = false;
      run.received.emplace_back(regs[10], regs[11]);
      plant.step(regs);
      plant.sensors(regs);
    }
    const uint8_t status = run.received.size() >= steps ? 1 : 0;
    last_sequence = r.sequence;
    last_reply = fwtest::build_reply(r.sequence, static_cast<uint32_t>(run.received.size()), status,
                                     0, r.reads, regs);
    if (r.sequence == drop_sequence && !dropped) {
      dropped = true;
      continue;
    }
    server.reply(last_reply);
  }
  return run;
}

TEST_F(ReferenceController, UdpRunMatchesTheInProcessControllerSampleForSample) {
  constexpr uint32_t kSteps = 120;
  fwtest::UdpServer server;
  const std::string config =
      write_config(std::string(kControl) + "timeout_ms = 1000\nretries = 5\nsequence = 500\n");
  Program program({"-c", config, "--udp", "127.0.0.1:" + std::to_string(server.port()),
                   "log=" + (dir / "run.csv").string()});
  const UdpRun run = serve_udp(server, program, kSteps, 540);
  ASSERT_TRUE(program.exited()) << "the controller did not stop";
  EXPECT_EQ(program.exit_code(), 0) << program.err();
  EXPECT_NE(program.out().find("cycles: 120\nstop: finished\n"), std::string::npos)
      << program.out();
  EXPECT_NE(program.out().find("step_mismatches: 0\n"), std::string::npos) << program.out();
  // At least the lost reply was resent; a stall of the loaded machine may add more, and
  // every resend reached the simulator with its sequence number.
  const size_t at = program.out().find("resends: ");
  ASSERT_NE(at, std::string::npos) << program.out();
  const int resends = std::atoi(program.out().c_str() + at + 9);
  EXPECT_GE(resends, 1);
  EXPECT_EQ(run.resends_seen, resends);
  // One read-only exchange, then one per cycle, numbered from 500, plus the resends.
  ASSERT_EQ(run.sequences.size(), kSteps + 1 + static_cast<size_t>(resends));
  EXPECT_EQ(run.sequences.front(), 500u);
  EXPECT_EQ(run.sequences.back(), 500u + kSteps);

  const InProcess expected = run_in_process(static_cast<int>(kSteps));
  ASSERT_EQ(run.received.size(), kSteps);
  for (uint32_t k = 0; k < kSteps; ++k) {
    ASSERT_EQ(run.received[k], expected.commands[k]) << "cycle " << k;
  }
  expect_log_matches(expected, kSteps);
}

TEST_F(ReferenceController, BadConfigurationNamesTheFileAndLine) {
  const std::string config =
      write_config("period_s = 0.01\naxis0.sensor.register = 0\naxis0.kp = x\n");
  Program program({"-c", config});
  ASSERT_TRUE(program.wait());
  EXPECT_EQ(program.exit_code(), 2);
  EXPECT_EQ(program.err(), config + ":3: 'axis0.kp' needs a finite number, got 'x'\n");
}

TEST_F(ReferenceController, CommandLineErrorsNameTheArgument) {
  const std::string config = write_config(std::string(kControl) + "device = /dev/null\n");
  Program program({"-c", config, "cycles=10", "axis1.command.register=10"});
  ASSERT_TRUE(program.wait());
  EXPECT_EQ(program.exit_code(), 2);
  EXPECT_EQ(program.err(),
            "command line:4: axis1.command.register is register 10, also axis0's command\n");
}

TEST_F(ReferenceController, MissingDeviceAndSilentSimulatorAreReported) {
  {
    Program program(
        {"-c", write_config(std::string(kControl) + "device = " + (dir / "none").string() + "\n")});
    ASSERT_TRUE(program.wait());
    EXPECT_EQ(program.exit_code(), 3);
    EXPECT_NE(program.err().find("cannot open serial device '" + (dir / "none").string()),
              std::string::npos)
        << program.err();
  }
  fwtest::PtyPair pty;
  Program program({"-c", write_config(kControl), "device=" + pty.slave_path(), "timeout_ms=50"});
  ASSERT_TRUE(program.wait());
  EXPECT_EQ(program.exit_code(), 3) << "nobody answered the first read";
  EXPECT_NE(program.err().find("no answer from '" + pty.slave_path() + "' within 50 ms"),
            std::string::npos)
      << program.err();
}

TEST_F(ReferenceController, HelpAndUnknownArguments) {
  Program help({"--help"});
  ASSERT_TRUE(help.wait());
  EXPECT_EQ(help.exit_code(), 0);
  EXPECT_EQ(help.out().rfind("usage: cadmus_reference_controller", 0), 0u);
  Program bad({"--verbose"});
  ASSERT_TRUE(bad.wait());
  EXPECT_EQ(bad.exit_code(), 2);
  EXPECT_EQ(bad.err().rfind("unknown argument '--verbose'", 0), 0u);
}

}  // namespace
