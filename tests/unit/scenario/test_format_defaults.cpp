// The defaults the format table (and so docs/scenario-format.md) states are the
// ones a scenario that leaves the key out really gets.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>

#include "scenario/format_table.hpp"
#include "scenario/parse_scenario.hpp"

namespace {

namespace fs = std::filesystem;
namespace format = cadmus::scenario::format;
using cadmus::scenario::ScenarioSpec;

// Every section present, no key of its own given (a disturbance of each source).
ScenarioSpec bare() {
  const fs::path dir = fs::temp_directory_path() / ("cadmus_defaults_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const fs::path file = dir / "scenario.yaml";
  std::ofstream(file) << "plant: p.yaml\nduration: 1\nlink: {transport: udp}\nclock: {mode: scaled}\n"
                         "record: {file: r.csv}\ncontroller: {command: [x]}\nmonitor: {}\n"
                         "disturbances:\n  p: {source: pulse}\n  g: {source: gcode, file: a.ngc, axis: x}\n"
                         "  c: {source: csv, file: a.csv, column: x}\n  r: {source: random}\n";
  cadmus::plantdef::Diagnostics d(file.string());
  auto s = cadmus::scenario::parse_scenario(file, d);
  EXPECT_TRUE(s && d.empty()) << d.format();
  return s ? *s : ScenarioSpec{};
}

std::string text(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%g", v);
  return b;
}

struct Default {
  std::string_view section, key;
  std::function<std::string(const ScenarioSpec&)> read;
};

const std::vector<Default> defaults = {
    {"scenario", "seed", [](const ScenarioSpec& s) { return std::to_string(s.seed); }},
    {"scenario", "monitor", [](const ScenarioSpec&) { return std::string(ScenarioSpec{}.monitor.enabled ? "true" : "false"); }},
    {"clock", "factor", [](const ScenarioSpec& s) { return text(s.clock.factor); }},
    {"clock", "stall_timeout", [](const ScenarioSpec& s) { return text(s.clock.stall_timeout_s); }},
    {"clock", "pace", [](const ScenarioSpec& s) { return text(s.clock.pace); }},
    {"clock", "priority", [](const ScenarioSpec& s) { return std::to_string(s.clock.priority); }},
    {"clock", "cpu", [](const ScenarioSpec& s) { return std::to_string(s.clock.cpu); }},
    {"link", "baud", [](const ScenarioSpec& s) { return std::to_string(s.link.baud); }},
    {"link", "data_bits", [](const ScenarioSpec& s) { return std::to_string(s.link.data_bits); }},
    {"link", "stop_bits", [](const ScenarioSpec& s) { return std::to_string(s.link.stop_bits); }},
    {"link", "parity", [](const ScenarioSpec& s) { return std::string(s.link.parity == 'N' ? "none" : "?"); }},
    {"link", "bind", [](const ScenarioSpec& s) { return s.link.bind_address; }},
    {"link", "port", [](const ScenarioSpec& s) { return std::to_string(s.link.port); }},
    {"link", "inter_byte_timeout", [](const ScenarioSpec& s) { return text(s.link.inter_byte_timeout_s); }},
    {"record", "every", [](const ScenarioSpec& s) { return std::to_string(s.record.every); }},
    {"controller", "exit_timeout", [](const ScenarioSpec& s) { return text(s.controller->exit_timeout_s); }},
    {"monitor", "enabled", [](const ScenarioSpec& s) { return std::string(s.monitor.enabled ? "true" : "false"); }},
    {"monitor", "bind", [](const ScenarioSpec& s) { return s.monitor.bind_address; }},
    {"monitor", "port", [](const ScenarioSpec& s) { return std::to_string(s.monitor.port); }},
    {"monitor", "rate", [](const ScenarioSpec& s) { return text(s.monitor.rate_hz); }},
    {"monitor", "start_paused", [](const ScenarioSpec& s) { return std::string(s.monitor.start_paused ? "true" : "false"); }},
    {"monitor", "linger", [](const ScenarioSpec& s) { return text(s.monitor.linger_s); }},
    {"disturbance", "scale", [](const ScenarioSpec& s) { return text(s.disturbances[0].scale); }},
    {"disturbance", "amplitude", [](const ScenarioSpec& s) { return text(s.disturbances[0].amplitude); }},
    {"disturbance", "period", [](const ScenarioSpec& s) { return text(s.disturbances[0].period_s); }},
    {"disturbance", "duty", [](const ScenarioSpec& s) { return text(s.disturbances[0].duty); }},
    {"disturbance", "start", [](const ScenarioSpec& s) { return text(s.disturbances[0].start_s); }},
    {"disturbance", "quantity", [](const ScenarioSpec& s) { return s.disturbances[1].quantity; }},
    {"disturbance", "acceleration", [](const ScenarioSpec& s) { return text(s.disturbances[1].acceleration); }},
    {"disturbance", "rapid", [](const ScenarioSpec& s) { return text(s.disturbances[1].rapid); }},
    {"disturbance", "header", [](const ScenarioSpec& s) { return std::string(s.disturbances[2].header ? "true" : "false"); }},
    {"disturbance", "delimiter", [](const ScenarioSpec& s) { return std::string(1, s.disturbances[2].delimiter); }},
    {"disturbance", "decimal", [](const ScenarioSpec& s) { return std::string(1, s.disturbances[2].decimal); }},
    {"disturbance", "start_sample", [](const ScenarioSpec& s) { return std::to_string(s.disturbances[2].start_sample); }},
    {"disturbance", "count", [](const ScenarioSpec& s) { return std::to_string(s.disturbances[2].count); }},
    {"disturbance", "end", [](const ScenarioSpec& s) { return std::string(s.disturbances[2].hold_last ? "hold" : "repeat"); }},
    {"disturbance", "distribution", [](const ScenarioSpec& s) { return s.disturbances[3].distribution; }},
    {"disturbance", "std", [](const ScenarioSpec& s) { return text(s.disturbances[3].standard_deviation); }},
    {"disturbance", "stream", [](const ScenarioSpec& s) { return std::to_string(s.disturbances[3].stream); }},
};

TEST(ScenarioFormatDefaults, TheTablesDefaultsAreWhatTheReaderGives) {
  const ScenarioSpec s = bare();
  ASSERT_EQ(s.disturbances.size(), 4u);
  for (const auto& d : defaults) {
    const format::Key* key = nullptr;
    for (const auto& k : format::section(d.section).keys) {
      if (k.name == d.key) key = &k;
    }
    ASSERT_NE(key, nullptr) << d.section << "." << d.key;
    EXPECT_EQ(std::string(key->fallback), d.read(s)) << d.section << "." << d.key;
  }
}

}  // namespace
