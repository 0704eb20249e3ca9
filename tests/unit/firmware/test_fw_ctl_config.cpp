// The reference controller's key = value configuration: every field read, later sources
// override earlier ones, and every mistake reported as source:line: message.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "cadmus_fw/ctl_file.h"

namespace {

const char* const kGood =
    "# two axes, as a test bench would have them\n"
    "transport = serial\n"
    "device = /dev/ttyUSB0   # the adapter\n"
    "period_s = 0.01\n"
    "\n"
    "axis0.sensor.register = 0\n"
    "axis0.sensor.encoding = signed\n"
    "axis0.sensor.scale = 0.0001\n"
    "axis0.reference = register\n"
    "axis0.reference.register = 2\n"
    "axis0.reference.scale = 0.0001\n"
    "axis0.command.register = 10\n"
    "axis0.command.encoding = unsigned\n"
    "axis0.command.offset = 512\n"
    "axis0.command.scale = 0.0625\n"
    "axis0.kp = 40\n"
    "axis0.ki = 5\n"
    "axis0.kd = 2.5\n"
    "axis0.derivative_filter_s = 0.005\n"
    "axis0.out_min = -30\n"
    "axis0.out_max = 30\n"
    "axis1.sensor.register = 1\n"
    "axis1.sensor.encoding = counter\n"
    "axis1.sensor.scale = 1.5707963e-4\n"
    "axis1.reference = ramp\n"
    "axis1.reference.value = -1\n"
    "axis1.reference.slope = 0.5\n"
    "axis1.reference.final = 2\n"
    "axis1.command.register = 11\n"
    "axis1.kp = 3\n";

class CtlConfig : public ::testing::Test {
 protected:
  void SetUp() override { cadmus_ctl_file_init(&f); }
  int parse(const std::string& text, const char* source = "bench.conf") {
    return cadmus_ctl_file_parse(&f, source, text.data(), text.size(), message, sizeof message);
  }
  int set(const char* assignment, uint32_t argument) {
    return cadmus_ctl_file_set(&f, "command line", argument, assignment, message, sizeof message);
  }
  int finish() { return cadmus_ctl_file_finish(&f, message, sizeof message); }
  // Parses text after the good file's first 4 lines (transport, device, period).
  int parse_with_header(const std::string& axes) {
    return parse("transport = serial\ndevice = /dev/ttyS0\nperiod_s = 0.01\n" + axes);
  }
  cadmus_ctl_file f{};
  char message[512] = {};
};

TEST_F(CtlConfig, GoodFileSetsEveryField) {
  ASSERT_EQ(parse(kGood), CADMUS_OK) << message;
  ASSERT_EQ(finish(), CADMUS_OK) << message;
  EXPECT_EQ(f.link.transport, CADMUS_TRANSPORT_SERIAL);
  EXPECT_STREQ(f.link.device, "/dev/ttyUSB0");
  EXPECT_EQ(f.control.period_s, 0.01);
  ASSERT_EQ(f.control.n_axes, 2);
  const cadmus_ctl_axis& a = f.control.axes[0];
  EXPECT_EQ(a.sensor.reg, 0);
  EXPECT_EQ(a.sensor.encoding, CADMUS_ENCODING_SIGNED);
  EXPECT_EQ(a.sensor.scale, 0.0001);
  EXPECT_EQ(a.reference, CADMUS_REFERENCE_REGISTER);
  EXPECT_EQ(a.reference_register.reg, 2);
  EXPECT_EQ(a.reference_register.encoding, CADMUS_ENCODING_SIGNED) << "the default";
  EXPECT_EQ(a.command.reg, 10);
  EXPECT_EQ(a.command.encoding, CADMUS_ENCODING_UNSIGNED);
  EXPECT_EQ(a.command.offset, 512);
  EXPECT_EQ(a.command.scale, 0.0625);
  EXPECT_EQ(a.kp, 40.0);
  EXPECT_EQ(a.ki, 5.0);
  EXPECT_EQ(a.kd, 2.5);
  EXPECT_EQ(a.derivative_filter_s, 0.005);
  EXPECT_EQ(a.out_min, -30.0);
  EXPECT_EQ(a.out_max, 30.0);
  const cadmus_ctl_axis& b = f.control.axes[1];
  EXPECT_EQ(b.sensor.encoding, CADMUS_ENCODING_COUNTER);
  EXPECT_EQ(b.sensor.scale, 1.5707963e-4);
  EXPECT_EQ(b.reference, CADMUS_REFERENCE_RAMP);
  EXPECT_EQ(b.reference_value, -1.0);
  EXPECT_EQ(b.ramp_slope_per_s, 0.5);
  EXPECT_EQ(b.ramp_final, 2.0);
  EXPECT_EQ(b.command.encoding, CADMUS_ENCODING_SIGNED);
  EXPECT_EQ(b.command.scale, 1.0);
  EXPECT_TRUE(std::isinf(b.out_max));
}

TEST_F(CtlConfig, LinkDefaults) {
  ASSERT_EQ(parse(kGood), CADMUS_OK) << message;
  EXPECT_EQ(f.link.baud, 115200u);
  EXPECT_EQ(f.link.parity, 'n');
  EXPECT_EQ(f.link.stop_bits, 1);
  EXPECT_STREQ(f.link.host, "127.0.0.1");
  EXPECT_EQ(f.link.port, 0);
  EXPECT_EQ(f.link.timeout_ms, 0u) << "0: the transport's default";
  EXPECT_EQ(f.link.retries, 3);
  EXPECT_EQ(f.link.first_sequence, 1u);
  EXPECT_EQ(f.link.cycles, 0u);
  EXPECT_STREQ(f.link.log, "");
}

TEST_F(CtlConfig, LinkKeys) {
  ASSERT_EQ(parse("transport = udp\nhost = sim.local\nport = 5020\ntimeout_ms = 250\n"
                  "retries = 5\nsequence = 1000\ncycles = 600\nlog = run.csv\nbaud = 9600\n"
                  "parity = even\nstop_bits = 2\n"),
            CADMUS_OK)
      << message;
  EXPECT_EQ(f.link.transport, CADMUS_TRANSPORT_UDP);
  EXPECT_STREQ(f.link.host, "sim.local");
  EXPECT_EQ(f.link.port, 5020);
  EXPECT_EQ(f.link.timeout_ms, 250u);
  EXPECT_EQ(f.link.retries, 5);
  EXPECT_EQ(f.link.first_sequence, 1000u);
  EXPECT_EQ(f.link.cycles, 600u);
  EXPECT_STREQ(f.link.log, "run.csv");
  EXPECT_EQ(f.link.baud, 9600u);
  EXPECT_EQ(f.link.parity, 'e');
  EXPECT_EQ(f.link.stop_bits, 2);
}

TEST_F(CtlConfig, CommandLineOverridesTheFile) {
  ASSERT_EQ(parse(kGood), CADMUS_OK) << message;
  ASSERT_EQ(set("device=/dev/pts/7", 3), CADMUS_OK) << message;
  ASSERT_EQ(set(" axis0.kp = 1.5 ", 4), CADMUS_OK) << message;
  ASSERT_EQ(finish(), CADMUS_OK) << message;
  EXPECT_STREQ(f.link.device, "/dev/pts/7");
  EXPECT_EQ(f.control.axes[0].kp, 1.5);
}

TEST_F(CtlConfig, KeyTwiceInOneSourceIsAnError) {
  EXPECT_EQ(parse("axis0.kp = 1\n# again\naxis0.kp = 2\n"), CADMUS_E_ARG);
  EXPECT_STREQ(message, "bench.conf:3: 'axis0.kp' is already set on line 1");
  cadmus_ctl_file_init(&f);
  ASSERT_EQ(set("cycles=5", 1), CADMUS_OK);
  EXPECT_EQ(set("cycles=6", 2), CADMUS_E_ARG);
  EXPECT_STREQ(message, "command line:2: 'cycles' is already set on line 1");
}

TEST_F(CtlConfig, WindowsLineEndingsAndCommentsAreFine) {
  ASSERT_EQ(parse("period_s = 0.5\r\n   # indented comment\r\n\r\naxis0.kp=2#trailing\r\n"),
            CADMUS_OK)
      << message;
  EXPECT_EQ(f.control.period_s, 0.5);
  EXPECT_EQ(f.control.axes[0].kp, 2.0);
}

struct BadLine {
  const char* line;
  const char* message;  // after "bench.conf:2: "
};

TEST_F(CtlConfig, EachBadLineIsNamedWithItsProblem) {
  const BadLine cases[] = {
      {"axis0.kp 4", "expected key = value"},
      {"= 4", "expected key = value: the key is missing"},
      {"axis0.kp =", "'axis0.kp' has no value"},
      {"axis0.kpp = 4", "unknown key 'axis0.kpp'"},
      {"speed = 4", "unknown key 'speed'"},
      {"axis8.kp = 4", "'axis8.kp': only axis0 .. axis7 exist"},
      {"axis12345.kp = 4", "'axis12345.kp': only axis0 .. axis7 exist"},
      {"axis0.kp = fast", "'axis0.kp' needs a finite number, got 'fast'"},
      {"axis0.kp = 4x", "'axis0.kp' needs a finite number, got '4x'"},
      {"axis0.kp = nan", "'axis0.kp' needs a finite number, got 'nan'"},
      {"axis0.out_max = inf", "'axis0.out_max' needs a finite number, got 'inf'"},
      {"axis0.sensor.register = 26", "'axis0.sensor.register' needs a register 0 .. 25, got '26'"},
      {"axis0.sensor.register = -1", "'axis0.sensor.register' needs a register 0 .. 25, got '-1'"},
      {"axis0.sensor.encoding = int16",
       "'axis0.sensor.encoding' needs unsigned, signed, counter or float32, got 'int16'"},
      {"axis0.reference = sine", "'axis0.reference' needs constant, ramp or register, got 'sine'"},
      {"axis0.command.offset = 70000",
       "'axis0.command.offset' needs an integer -65535 .. 65535, got '70000'"},
      {"transport = tcp", "'transport' needs serial or udp, got 'tcp'"},
      {"parity = mark", "'parity' needs none, even or odd, got 'mark'"},
      {"stop_bits = 3", "'stop_bits' needs 1 or 2, got '3'"},
      {"baud = 10", "'baud' needs a baud rate 50 .. 4000000, got '10'"},
      {"port = 0", "'port' needs a port 1 .. 65535, got '0'"},
      {"port = 65536", "'port' needs a port 1 .. 65535, got '65536'"},
      {"cycles = 99999999999", "'cycles' needs a count (0 = no limit), got '99999999999'"},
      {"timeout_ms = 0", "'timeout_ms' needs milliseconds 1 .. 600000, got '0'"},
      {"sequence = 0", "'sequence' needs 1 .. 4294967295, got '0'"},
      {"retries = 101", "'retries' needs 0 .. 100, got '101'"},
  };
  for (const BadLine& c : cases) {
    cadmus_ctl_file_init(&f);
    EXPECT_EQ(parse(std::string("# first\n") + c.line + "\n"), CADMUS_E_ARG) << c.line;
    EXPECT_EQ(std::string(message), std::string("bench.conf:2: ") + c.message);
  }
}

TEST_F(CtlConfig, OverlongValueIsRefused) {
  EXPECT_EQ(parse("device = /dev/" + std::string(300, 'x') + "\n"), CADMUS_E_ARG);
  EXPECT_STREQ(message, "bench.conf:1: line too long: keys and values have at most 255 characters");
  cadmus_ctl_file_init(&f);
  EXPECT_EQ(parse("host = " + std::string(200, 'h') + "\n"), CADMUS_E_ARG);
  EXPECT_EQ(std::string(message).rfind("bench.conf:1: 'host' needs a shorter value", 0), 0u)
      << message;
}

const char* const kOneAxis =
    "axis0.sensor.register = 0\n"  // line 4 after the header
    "axis0.command.register = 10\n";

TEST_F(CtlConfig, MinimalFileIsComplete) {
  ASSERT_EQ(parse_with_header(kOneAxis), CADMUS_OK) << message;
  ASSERT_EQ(finish(), CADMUS_OK) << message;
  EXPECT_EQ(f.control.n_axes, 1);
}

TEST_F(CtlConfig, MissingKeysAreNamedAtTheAxisOrTheFile) {
  ASSERT_EQ(parse_with_header("axis0.kp = 1\naxis0.command.register = 10\n"), CADMUS_OK);
  EXPECT_EQ(finish(), CADMUS_E_ARG);
  EXPECT_STREQ(message, "bench.conf:4: axis0.sensor.register is not set");

  cadmus_ctl_file_init(&f);
  ASSERT_EQ(parse("axis0.sensor.register = 0\naxis0.command.register = 10\n"), CADMUS_OK);
  ASSERT_EQ(set("device=/dev/ttyS0", 1), CADMUS_OK);
  EXPECT_EQ(finish(), CADMUS_E_ARG);
  EXPECT_STREQ(message, "bench.conf: period_s must be a positive number of seconds");

  cadmus_ctl_file_init(&f);
  ASSERT_EQ(parse("period_s = 0.01\n"), CADMUS_OK);
  EXPECT_EQ(finish(), CADMUS_E_ARG);
  EXPECT_STREQ(message, "bench.conf:1: no axis is configured (axis0.sensor.register and so on)");

  cadmus_ctl_file_init(&f);
  ASSERT_EQ(parse(std::string("period_s = 0.01\n") + kOneAxis), CADMUS_OK);
  EXPECT_EQ(finish(), CADMUS_E_ARG);
  EXPECT_STREQ(message, "bench.conf: device is not set (the serial device or pty path)");

  cadmus_ctl_file_init(&f);
  ASSERT_EQ(parse(std::string("period_s = 0.01\ntransport = udp\n") + kOneAxis), CADMUS_OK);
  EXPECT_EQ(finish(), CADMUS_E_ARG);
  EXPECT_STREQ(message, "bench.conf:2: port is not set (the simulator's UDP port)");
}

TEST_F(CtlConfig, AxesMustBeNumberedWithoutGaps) {
  ASSERT_EQ(parse_with_header(std::string(kOneAxis) +
                              "axis2.sensor.register = 1\naxis2.command.register = 11\n"),
            CADMUS_OK);
  EXPECT_EQ(finish(), CADMUS_E_ARG);
  EXPECT_STREQ(message,
               "bench.conf:6: axis2 is configured but axis1 is not (axes are numbered from 0 "
               "without gaps)");
}

struct BadAxis {
  const char* lines;  // appended to the header and kOneAxis (lines 4, 5)
  const char* message;
};

TEST_F(CtlConfig, ConsistencyProblemsNameTheOffendingLine) {
  const BadAxis cases[] = {
      {"period_s = 0\n", "bench.conf:6: 'period_s' is already set on line 3"},
      {"axis0.out_min = 5\naxis0.out_max = 5\n",
       "bench.conf:7: axis0.out_max must be above out_min"},
      {"axis0.command.encoding = unsigned\naxis0.command.offset = 512\naxis0.command.scale = "
       "0.0625\naxis0.out_min = 5000\n",
       "bench.conf:9: axis0.out_min is above what the command encoding can carry"},
      {"axis0.command.scale = 0.001\naxis0.out_max = -40\n",
       "bench.conf:7: axis0.out_max is below what the command encoding can carry"},
      {"axis0.command.encoding = counter\n",
       "bench.conf:6: axis0.command.encoding must not be counter (a sensor encoding)"},
      {"axis0.sensor.scale = 0\n", "bench.conf:6: axis0.sensor.scale must be finite and not 0"},
      {"axis0.derivative_filter_s = -1\n",
       "bench.conf:6: axis0.derivative_filter_s must be 0 or more"},
      {"axis0.reference = ramp\naxis0.reference.slope = 1\n",
       "bench.conf:4: axis0.reference.final is not set (a ramp needs it)"},
      {"axis0.reference = register\n", "bench.conf:4: axis0.reference.register is not set"},
      {"axis1.sensor.register = 1\naxis1.command.register = 10\n",
       "bench.conf:7: axis1.command.register is register 10, also axis0's command"},
      {"axis1.sensor.register = 10\naxis1.command.register = 11\n",
       "bench.conf:5: axis0.command.register is register 10, also axis1's sensor (a command "
       "register is written, never read)"},
      {"axis0.reference = register\naxis0.reference.register = 10\n",
       "bench.conf:5: axis0.command.register is register 10, also axis0's reference (a command "
       "register is written, never read)"},
      {"axis1.sensor.register = 25\naxis1.sensor.encoding = float32\naxis1.command.register = 11\n",
       "bench.conf:6: axis1.sensor.register must be 0 .. 24 (float32 also uses the next "
       "register)"},
      {"axis1.sensor.register = 9\naxis1.sensor.encoding = float32\naxis1.command.register = 11\n",
       "bench.conf:5: axis0.command.register is register 10, also axis1's sensor (a command "
       "register is written, never read)"},
  };
  for (const BadAxis& c : cases) {
    cadmus_ctl_file_init(&f);
    const int parsed = parse_with_header(std::string(kOneAxis) + c.lines);
    const int finished = parsed == CADMUS_OK ? finish() : parsed;
    EXPECT_EQ(finished, CADMUS_E_ARG) << c.lines;
    EXPECT_STREQ(message, c.message) << c.lines;
  }
}

TEST(CtlInit, MessagesNameTheKeyWithoutAFile) {
  cadmus_ctl_config cfg{};
  cadmus_ctl_config_defaults(&cfg);
  cfg.period_s = 0.01;
  cfg.n_axes = 2;
  cfg.axes[0].sensor.reg = 0;
  cfg.axes[0].command.reg = 10;
  cfg.axes[1].sensor.reg = 1;
  cfg.axes[1].command.reg = 10;
  static cadmus_ctl ctl;
  char message[200];
  EXPECT_EQ(cadmus_ctl_init(&ctl, &cfg, message, sizeof message), CADMUS_E_ARG);
  EXPECT_STREQ(message, "axis1.command.register is register 10, also axis0's command");
  EXPECT_EQ(ctl.n_writes, 0) << "an unusable controller writes nothing";
  cfg.axes[1].command.reg = 11;
  cfg.period_s = -1;
  EXPECT_EQ(cadmus_ctl_init(&ctl, &cfg, message, sizeof message), CADMUS_E_ARG);
  EXPECT_STREQ(message, "period_s must be a positive number of seconds");
  cfg.period_s = 0.01;
  EXPECT_EQ(cadmus_ctl_init(&ctl, &cfg, nullptr, 0), CADMUS_OK);
}

}  // namespace

namespace {

// Every example shipped in firmware/examples is a complete, valid configuration.
TEST(CtlConfigExamples, EveryExampleFileIsValid) {
  namespace fs = std::filesystem;
  int examples = 0;
  for (const auto& entry : fs::directory_iterator(fs::path(CADMUS_FIRMWARE_DIR) / "examples")) {
    if (entry.path().extension() != ".conf") continue;
    ++examples;
    std::ifstream in(entry.path());
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    static cadmus_ctl_file f;
    char message[512] = {};
    const std::string name = entry.path().string();
    cadmus_ctl_file_init(&f);
    ASSERT_EQ(cadmus_ctl_file_parse(&f, name.c_str(), text.data(), text.size(), message,
                                    sizeof message),
              CADMUS_OK)
        << message;
    ASSERT_EQ(cadmus_ctl_file_set(&f, "command line", 1, "device=/dev/null", message, sizeof message),
              CADMUS_OK);
    EXPECT_EQ(cadmus_ctl_file_finish(&f, message, sizeof message), CADMUS_OK) << message;
    static cadmus_ctl ctl;
    EXPECT_EQ(cadmus_ctl_init(&ctl, &f.control, message, sizeof message), CADMUS_OK) << message;
  }
  EXPECT_GE(examples, 3);
}

}  // namespace
