// The scenario reader on real files: the keys it accepts are the format table's,
// an unknown one names the nearest, a choice's values are the table's, and every
// time, seed and stream read is range-checked where it was written.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "scenario/clock_check.hpp"
#include "scenario/format_table.hpp"
#include "scenario/parse_scenario.hpp"

namespace {

namespace fs = std::filesystem;
namespace format = cadmus::scenario::format;
using cadmus::plantdef::Diagnostics;
using cadmus::scenario::ClockMode;
using cadmus::scenario::ClockSpec;

struct Read {
  std::optional<cadmus::scenario::ScenarioSpec> spec;
  std::string errors;  // file:line:column: message lines
};

Read read(const std::string& text) {
  const fs::path dir = fs::temp_directory_path() / ("cadmus_reader_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const fs::path file = dir / "scenario.yaml";
  std::ofstream(file) << text;
  Diagnostics d(file.string());
  Read r;
  r.spec = cadmus::scenario::parse_scenario(file, d);
  r.errors = d.format();
  const std::string prefix = file.string() + ":";
  for (std::size_t p; (p = r.errors.find(prefix)) != std::string::npos;) r.errors.erase(p, prefix.size());
  return r;
}

// A scenario with `key: value` placed in the section's own mapping (for a disturbance, of
// the given source), everything else valid, so that only that key's problems show.
std::string in_section(std::string_view section, const std::string& key, const std::string& value,
                       std::string_view variant = {}) {
  const std::string head = "plant: p.yaml\nduration: 1\n";
  const std::string kv = key + ": " + value;
  const std::string s(section);
  if (s == "scenario") return head + kv + "\n";
  if (s == "clock") return head + "clock: {" + (key == "mode" ? "" : "mode: offline, ") + kv + "}\n";
  if (s == "link") return head + "link: {" + (key == "transport" ? "" : "transport: udp, ") + kv + "}\n";
  if (s == "register") return head + "link: {transport: udp}\nregisters: {0: {" + kv + "}}\n";
  if (s == "encoder")
    return head + "link: {transport: udp}\nregisters: {0: {direction: sensor, encoding: counter, variable: a, "
                  "encoder: {" + kv + "}}}\n";
  if (s == "pwm")
    return head + "link: {transport: udp}\nregisters: {0: {direction: sensor, encoding: pwm, variable: a, "
                  "pwm: {" + kv + "}}}\n";
  if (s == "emulator")
    return head + "link: {transport: udp}\nregisters: {0: {direction: sensor, encoding: pwm, variable: a, "
                  "encoder: {pulses_per_rev: 1024}, pwm: {clock_hz: 50.0e6, frequency_hz: 1000}, "
                  "emulator: {" + kv + "}}}\n";
  if (s == "disturbance") {
    if (key == "source") return head + "disturbances: {a: {" + kv + "}}\n";
    return head + "disturbances: {a: {source: " + std::string(variant) + ", " + kv + "}}\n";
  }
  if (s == "event") return head + "events: [{" + kv + "}]\n";
  if (s == "fault") return head + "events: [{at: 1, fault: {" + kv + "}}]\n";
  if (s == "score") return head + "score: {s: {" + kv + "}}\n";
  return head + s + ": {" + kv + "}\n";  // record, controller, monitor, solver
}

std::vector<std::string_view> variants(const format::Section& s, const format::Key& k) {
  if (s.name != "disturbance") return {""};
  if (!k.only_for.empty()) return k.only_for;
  return format::section("disturbance").keys.front().allowed;  // every source
}

TEST(SectionReaders, AcceptEveryKeyOfTheFormatTable) {
  for (const auto& s : format::sections()) {
    for (const auto& k : s.keys) {
      for (const auto v : variants(s, k)) {
        const auto r = read(in_section(s.name, std::string(k.name), "~", v));
        EXPECT_EQ(r.errors.find("unknown field '" + std::string(k.name) + "'"), std::string::npos)
            << s.name << "." << k.name << " (" << v << "): " << r.errors;
      }
    }
  }
}

TEST(SectionReaders, RefuseAKeyOneLetterOffNamingTheTablesKey) {
  for (const auto& s : format::sections()) {
    for (const auto& k : s.keys) {
      const std::string wrong = std::string(k.name) + "q";
      const auto r = read(in_section(s.name, wrong, "1", variants(s, k).front()));
      EXPECT_NE(r.errors.find("unknown field '" + wrong + "'"), std::string::npos) << s.name << ": " << r.errors;
      EXPECT_NE(r.errors.find("(did you mean '" + std::string(k.name) + "'?)"), std::string::npos)
          << s.name << ": " << r.errors;
    }
  }
}

TEST(SectionReaders, AKeyOfAnotherSourceIsUnknownToADisturbance) {
  const auto r = read("plant: p.yaml\nduration: 1\ndisturbances:\n  a: {source: constant, amplitude: 3}\n");
  EXPECT_NE(r.errors.find("4:25: unknown field 'amplitude' in disturbance 'a'"), std::string::npos) << r.errors;
}

// A wrong value lists the table's values, in its order; each of them is accepted.
TEST(SectionReaders, ChoicesAreTheTablesAllowedValues) {
  for (const auto& s : format::sections()) {
    for (const auto& k : s.keys) {
      if (k.allowed.empty()) continue;
      std::string list;
      for (const auto a : k.allowed) list += (list.empty() ? "" : ", ") + std::string(a);
      const auto v = variants(s, k).front();
      const auto wrong = read(in_section(s.name, std::string(k.name), "zzz", v));
      EXPECT_NE(wrong.errors.find("'zzz'; one of " + list + "\n"), std::string::npos)
          << s.name << "." << k.name << ": " << wrong.errors;
      for (const auto a : k.allowed) {
        const auto right = read(in_section(s.name, std::string(k.name), std::string(a), v));
        EXPECT_EQ(right.errors.find("'" + std::string(a) + "'; one of"), std::string::npos)
            << s.name << "." << k.name << ": " << right.errors;
      }
    }
  }
}


// Every time that becomes a timeout or a count of steps, with the column its value is at.
const std::vector<std::pair<std::string, int>> time_fields = {
    {"clock: {mode: lockstep, stall_timeout: VALUE}\nlink: {transport: udp}\n", 40},
    {"clock: {mode: lockstep, start_timeout: VALUE}\nlink: {transport: udp}\n", 40},
    {"link: {transport: serial, device: pty, inter_byte_timeout: VALUE}\n", 60},
    {"controller: {command: [x], exit_timeout: VALUE}\n", 42},
    {"monitor: {linger: VALUE}\n", 19},
    {"solver: {step: VALUE}\n", 16},
};

TEST(SectionReaders, TimesBeyondTheLimitNegativeOrInfiniteAreRefusedAtTheirPlace) {
  for (const auto& [text, column] : time_fields) {
    for (const std::string bad : {"1e10", ".inf", "-2"}) {
      std::string yaml = text;
      yaml.replace(yaml.find("VALUE"), 5, bad);
      const auto r = read("plant: p.yaml\nduration: 1\n" + yaml);
      EXPECT_NE(r.errors.find("3:" + std::to_string(column) + ": "), std::string::npos) << yaml << r.errors;
      // A negative time some fields refused before keeps its message; the rest name the value.
      if (bad != "-2") {
        EXPECT_NE(r.errors.find("got " + bad), std::string::npos) << yaml << r.errors;
      }
    }
    std::string yaml = text;
    yaml.replace(yaml.find("VALUE"), 5, "1e7");  // the limit itself is a time
    EXPECT_EQ(read("plant: p.yaml\nduration: 1\n" + yaml).errors, "") << yaml;
  }
}

TEST(SectionReaders, TheStallTimeoutThatOverflowedIsRefusedNamingIt) {
  const auto r = read("plant: p.yaml\nlink: {transport: udp}\nclock:\n  mode: lockstep\n  stall_timeout: 1e10\n");
  EXPECT_EQ(r.errors, "5:18: stall_timeout must be a time from 0 to 1e7 s (about 116 days), got 1e10\n");
}

TEST(SectionReaders, ADurationBeyondTheLimitIsRefused) {
  EXPECT_EQ(read("plant: p.yaml\nduration: 2e7\n").errors,
            "2:11: duration must be a time from 0 to 1e7 s (about 116 days), got 2e7\n");
  EXPECT_EQ(read("plant: p.yaml\nduration: 1e7\n").errors, "");
}

TEST(SectionReaders, ANegativeSeedIsRefusedNotWrapped) {
  const auto r = read("plant: p.yaml\nduration: 1\nseed: -1\n");
  EXPECT_EQ(r.errors, "3:7: seed must be a whole number from 0 to 2^53, got -1\n");
  EXPECT_EQ(read("plant: p.yaml\nduration: 1\nseed: 0\n").spec->seed, 0u);
  EXPECT_EQ(read("plant: p.yaml\nduration: 1\nseed: 9007199254740992\n").spec->seed, 9007199254740992u);
}

TEST(SectionReaders, ANegativeRandomStreamIsRefused) {
  const auto r = read("plant: p.yaml\nduration: 1\ndisturbances:\n  a: {source: random, stream: -3}\n");
  EXPECT_EQ(r.errors, "4:31: stream must be a whole number from 0 to 2^53, got -3\n");
}

TEST(SectionReaders, AMissingFileIsNamedAsSuch) {
  Diagnostics d("/no/such/scenario.yaml");
  EXPECT_FALSE(cadmus::scenario::parse_scenario("/no/such/scenario.yaml", d));
  EXPECT_EQ(d.format(), "/no/such/scenario.yaml: cannot open scenario file: no such file\n");
}

TEST(SectionReaders, AYamlSyntaxErrorIsReportedAtItsLine) {
  const auto r = read("plant: p.yaml\nclock: {mode: offline\nduration: 1\n");
  EXPECT_EQ(r.errors, "3:9: not valid YAML: end of map flow not found\n");
}

TEST(RunFileKind, TellsScenarioPlantAndUnreadableApart) {
  using cadmus::scenario::RunFileKind;
  using cadmus::scenario::run_file_kind;
  const fs::path dir = fs::temp_directory_path() / ("cadmus_kind_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  std::ofstream(dir / "s.yaml") << "plant: p.yaml\n";
  std::ofstream(dir / "p.yaml") << "name: spindle\n";
  std::ofstream(dir / "bad.yaml") << "plant: {a\n";
  EXPECT_EQ(run_file_kind(dir / "s.yaml"), RunFileKind::scenario);
  EXPECT_EQ(run_file_kind(dir / "p.yaml"), RunFileKind::plant);
  EXPECT_EQ(run_file_kind(dir / "bad.yaml"), RunFileKind::unreadable);
  EXPECT_EQ(run_file_kind(dir / "missing.yaml"), RunFileKind::unreadable);
}

TEST(ClockCheck, AScaledWallPeriodThatRoundsToZeroIsRefusedAtTheFactor) {
  ClockSpec c;
  c.mode = ClockMode::scaled;
  c.factor = 1e7;
  c.factor_at = {3, 31};
  Diagnostics d("s.yaml");
  cadmus::scenario::check_wall_period(c, 0.001, d);
  EXPECT_EQ(d.format(), "s.yaml:3:31: a scaled clock of factor 1e+07 runs a sampling period of 0.001 s in 0.1 ns "
                        "of wall time, which rounds to 0 ns: at most factor 2e+06 for this plant\n");
  Diagnostics ok("s.yaml");
  c.factor = 2e6;  // 0.5 ns: rounds to 1
  cadmus::scenario::check_wall_period(c, 0.001, ok);
  EXPECT_TRUE(ok.empty()) << ok.format();
}

TEST(ClockCheck, AWallPeriodBeyondTheLimitAndASubNanosecondRealtimeStepAreRefused) {
  ClockSpec c;
  c.mode = ClockMode::scaled;
  c.factor = 1e-9;
  Diagnostics d("s.yaml");
  cadmus::scenario::check_wall_period(c, 0.1, d);
  EXPECT_NE(d.format().find("beyond 1e7 s"), std::string::npos) << d.format();
  c.mode = ClockMode::realtime;
  Diagnostics r("s.yaml");
  cadmus::scenario::check_wall_period(c, 1e-10, r);
  EXPECT_NE(r.format().find("a realtime clock runs a sampling period of 1e-10 s"), std::string::npos) << r.format();
  c.mode = ClockMode::offline;  // no wall clock, nothing to check
  Diagnostics o("s.yaml");
  cadmus::scenario::check_wall_period(c, 1e-10, o);
  EXPECT_TRUE(o.empty());
}

}  // namespace
