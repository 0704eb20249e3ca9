// The monitor's replay of a recording over real loopback sockets: a spindle run recorded
// through the Session API (offline, with an event), then served by ReplayServer whole, cut
// short and with a damaged chunk: the layout with the run's span and events and the
// scenario's plots, the data in buckets and at full resolution checked against the log
// read back independently, the record at a time, how the recording ends, and the access
// rule and refusals the live monitor has.
#include <gtest/gtest.h>
#include <stdlib.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <nlohmann/json.hpp>
#include <regex>
#include <string>
#include <vector>

#include "cadmus/error.hpp"
#include "cadmus/monitor/replay_server.hpp"
#include "cadmus/record/log_reader.hpp"
#include "cadmus/session.hpp"
#include "test_monitor_http_client.hpp"

namespace {

namespace fs = std::filesystem;
using cadmus::monitor::ReplayOptions;
using cadmus::monitor::ReplayServer;
using cadmus::record::LogReader;
using monitor_test::http;
using nlohmann::json;

// A folder of this process's own: ctest runs each test in its own process, two at a
// time, and each records the run below (a shared file would be read while another
// process rewrites it). Removed when the process ends.
struct Scratch {
  fs::path path = fs::path(CADMUS_BINARY_DIR) / "tests" / "monitor_replay" / std::to_string(::getpid());
  ~Scratch() {
    std::error_code ignored;
    fs::remove_all(path, ignored);
  }
};
const Scratch scratch_folder;
const fs::path& scratch = scratch_folder.path;

// A 20 s offline spindle run at 1 ms, every step recorded (20001 records, about five
// chunks of 256 KiB), one scenario event at 0.5 s; its
// scenario is a real file (the log names it), with a monitor section.
fs::path record_a_run() {
  static const fs::path log = [] {
    setenv("CADMUS_CACHE_DIR", (fs::path(CADMUS_BINARY_DIR) / "tests" / "plant-cache").c_str(), 1);
    fs::create_directories(scratch);
    const auto scenario = scratch / "spindle_replay.yaml";
    const auto out = scratch / "spindle_replay.cadlog";
    std::ofstream(scenario) << "plant: " << (fs::path(CADMUS_SOURCE_DIR) / "scenarios/spindle/spindle_ode.yaml").string()
                            << "\nclock: {mode: offline}\nduration: 20\n"
                               "inputs: {torque_command: 20}\n"
                               "events:\n  - {at: 0.5, offset: {omega: -10}, note: a jam}\n"
                               "record: {file: "
                            << out.string()
                            << "}\nmonitor: {enabled: false, view: cnc, plots: [[omega], [speed_rpm]]}\n";
    auto session = cadmus::Session::open(scenario);
    session.run();
    session.finish();
    return out;
  }();
  return log;
}

std::vector<char> bytes_of(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

void write_bytes(const fs::path& p, const std::vector<char>& bytes, std::size_t size) {
  std::ofstream(p, std::ios::binary | std::ios::trunc).write(bytes.data(), static_cast<std::streamsize>(size));
}

// Where each chunk of records starts: its magic "CHNK", type 1 at byte 8 (docs/recording.md).
std::vector<std::size_t> record_chunk_offsets(const std::vector<char>& bytes) {
  std::vector<std::size_t> out;
  const std::string magic = "CHNK";
  for (auto it = bytes.begin(); (it = std::search(it, bytes.end(), magic.begin(), magic.end())) != bytes.end(); ++it) {
    const auto at = static_cast<std::size_t>(it - bytes.begin());
    if (at + 10 <= bytes.size() && bytes[at + 8] == 1 && bytes[at + 9] == 0) out.push_back(at);
  }
  return out;
}

// The page's own choice of plots and view comes from the scenario the log names.
ReplayOptions from_recorded_scenario(const fs::path& log) {
  ReplayOptions o;
  o.layout_for = [log](const std::string& named) {
    const auto found = cadmus::monitor::find_recorded_scenario(named, log);
    return found.empty() ? cadmus::monitor::ScenarioMonitorLayout{} : cadmus::monitor::scenario_monitor_layout(found);
  };
  return o;
}

json get(const ReplayServer& s, const std::string& target) {
  const auto r = http(s.port(), "GET", target);
  EXPECT_EQ(r.status, 200) << target << ": " << r.body;
  return json::parse(r.body, nullptr, false);
}

std::size_t column_of(const LogReader& log, const std::string& name) {
  const auto& c = log.header().layout.columns;
  return static_cast<std::size_t>(std::find_if(c.begin(), c.end(), [&](const auto& x) { return x.name == name; }) - c.begin());
}

}  // namespace

TEST(MonitorReplay, TheLayoutIsTheLiveOnesWithTheRunsSpanEventsAndTheScenariosPlots) {
  const auto file = record_a_run();
  const LogReader log(file);
  ASSERT_TRUE(log.complete());
  ReplayServer server(file, from_recorded_scenario(file));
  const auto j = get(server, "/api/layout");
  EXPECT_EQ(j["plant"], "spindle_ode");
  EXPECT_EQ(j["columns"].size(), log.header().layout.columns.size());
  EXPECT_EQ(j["columns"][column_of(log, "omega")]["unit"], "rad/s");
  EXPECT_EQ(j["view"], "cnc") << "the scenario's monitor.view";
  EXPECT_EQ(j["default_plots"], json({{"omega"}, {"speed_rpm"}}));
  EXPECT_TRUE(server.unknown_plot_names().empty());
  const auto& r = j["replay"];
  EXPECT_EQ(r["records"], log.record_count());
  EXPECT_DOUBLE_EQ(r["from"].get<double>(), log.record(0)[0]);
  EXPECT_DOUBLE_EQ(r["to"].get<double>(), log.record(log.record_count() - 1)[0]);
  EXPECT_NEAR(r["record_step_s"].get<double>(), log.header().layout.step_s, 1e-12);
  ASSERT_EQ(r["events"].size(), log.events().size());
  ASSERT_GE(r["events"].size(), 1u);
  const auto& jam = r["events"][0];
  EXPECT_EQ(jam["kind"], "scenario_event");
  EXPECT_NEAR(jam["t"].get<double>(), 0.5, 0.5e-3);
  EXPECT_NE(jam["text"].get<std::string>().find("a jam"), std::string::npos) << jam.dump();
}

TEST(MonitorReplay, APlotNameTheLogDoesNotHoldIsDroppedAndNamed) {
  const auto file = record_a_run();
  ReplayOptions o;
  o.layout_for = [](const std::string&) {
    return cadmus::monitor::ScenarioMonitorLayout{{{"omega", "edited_since"}, {"gone"}}, "antenna"};
  };
  ReplayServer server(file, o);
  const auto j = get(server, "/api/layout");
  EXPECT_EQ(j["default_plots"], json({{"omega"}}));
  EXPECT_EQ(j["view"], "antenna");
  EXPECT_EQ(server.unknown_plot_names(), (std::vector<std::string>{"edited_since", "gone"}));
}

TEST(MonitorReplay, StatusSaysTheRecordingWasClosedCleanly) {
  const auto file = record_a_run();
  const LogReader log(file);
  ReplayServer server(file, {});
  const auto s = get(server, "/api/status");
  EXPECT_EQ(s["replay"], true);
  EXPECT_EQ(s["ended"], true);
  EXPECT_EQ(s["running"], false);
  EXPECT_EQ(s["complete"], true);
  const auto last = log.record(log.record_count() - 1)[0];
  const auto step = std::llround(last / log.header().layout.step_s);
  EXPECT_EQ(s["steps"], step);
  EXPECT_EQ(s["message"].get<std::string>().rfind("closed cleanly at step " + std::to_string(step) + ", t = 20 s", 0), 0u)
      << s["message"];
  EXPECT_TRUE(server.complete());
}

TEST(MonitorReplay, AWholeRunComesInBucketsOfItsLastLowestAndHighestValues) {
  const auto file = record_a_run();
  const LogReader log(file);
  ReplayServer server(file, {});
  const std::size_t budget = 50;
  const auto j = get(server, "/api/data?points=" + std::to_string(budget) + "&columns=omega,motor_torque");
  EXPECT_EQ(j["records"], log.record_count());
  EXPECT_EQ(j["full"], false);
  const auto& frames = j["frames"];
  // Buckets of ceil(n / budget) records on a grid from record 0: the budget, and one more
  // for the partial bucket at the end.
  const std::size_t size = (log.record_count() + budget - 1) / budget;
  EXPECT_EQ(j["bucket"], size);
  ASSERT_GE(frames.size(), budget - 1);
  ASSERT_LE(frames.size(), budget + 1);
  const std::size_t omega = column_of(log, "omega") + 1, torque = column_of(log, "motor_torque") + 1;
  std::size_t first = 0;
  for (const auto& f : frames) {
    const std::size_t n = f["n"];
    ASSERT_GT(n, 0u);
    double lo = INFINITY, hi = -INFINITY;
    for (std::size_t i = first; i < first + n; ++i) {
      lo = std::min(lo, log.record(i)[omega]);
      hi = std::max(hi, log.record(i)[omega]);
    }
    const auto last = log.record(first + n - 1);
    EXPECT_EQ(f["t"].get<double>(), last[0]);
    EXPECT_EQ(f["t0"].get<double>(), log.record(first)[0]);
    EXPECT_EQ(f["v"][0].get<double>(), last[omega]);
    EXPECT_EQ(f["v"][1].get<double>(), last[torque]);
    EXPECT_EQ(f["lo"][0].get<double>(), lo);
    EXPECT_EQ(f["hi"][0].get<double>(), hi);
    first += n;
  }
  EXPECT_EQ(first, log.record_count()) << "every record is in one bucket";
}

TEST(MonitorReplay, AZoomHoldingFewerRecordsThanTheBudgetComesAtFullResolution) {
  const auto file = record_a_run();
  const LogReader log(file);
  ReplayServer server(file, {});
  const auto j = get(server, "/api/data?from=0.4995&to=0.6&points=2000&columns=omega");
  EXPECT_EQ(j["full"], true);
  const auto& frames = j["frames"];
  const std::size_t omega = column_of(log, "omega") + 1;
  // Every record from 0.4995 to 0.6 s, and one on either side.
  std::size_t i = 0;
  while (log.record(i)[0] < 0.4995) ++i;
  const std::size_t before = i - 1;
  std::size_t in_range = 0;
  for (; log.record(before + in_range + 1)[0] <= 0.6; ++in_range) {
  }
  EXPECT_EQ(j["records"], in_range);
  ASSERT_EQ(frames.size(), in_range + 2);
  for (std::size_t k = 0; k < frames.size(); ++k) {
    const auto r = log.record(before + k);
    EXPECT_EQ(frames[k]["n"], 1u);
    EXPECT_EQ(frames[k]["t"].get<double>(), r[0]);
    EXPECT_EQ(frames[k]["v"][0].get<double>(), r[omega]);
    EXPECT_EQ(frames[k]["lo"][0].get<double>(), r[omega]);
  }
  // The jam at 0.5 s shows as a drop of 10 rad/s between two records.
  double largest_drop = 0.0;
  for (std::size_t k = 1; k < frames.size(); ++k)
    largest_drop = std::max(largest_drop, frames[k - 1]["v"][0].get<double>() - frames[k]["v"][0].get<double>());
  EXPECT_GT(largest_drop, 9.0);
}

TEST(MonitorReplay, TheRecordAtATimeIsTheLastOneAtOrBeforeIt) {
  const auto file = record_a_run();
  const LogReader log(file);
  ReplayServer server(file, {});
  const std::size_t k = 1234;
  const double t = log.record(k)[0];
  // At its time, a hair before it (a slider's rounding), and halfway to the next one.
  for (const double at : {t, t - 1e-12, 0.5 * (t + log.record(k + 1)[0])}) {
    const auto j = get(server, "/api/record?t=" + json(at).dump());
    EXPECT_EQ(j["index"], k);
    EXPECT_EQ(j["t"].get<double>(), t);
    ASSERT_EQ(j["v"].size(), log.record_size() - 1);
    for (std::size_t c = 1; c < log.record_size(); ++c) {
      const double expected = log.record(k)[c];
      if (std::isfinite(expected)) {
        EXPECT_EQ(j["v"][c - 1].get<double>(), expected) << c;
      }
    }
  }
  EXPECT_EQ(get(server, "/api/record?t=-5")["index"], 0u) << "before the run: the first record";
}

TEST(MonitorReplay, ACutShortLogIsServedToItsLastWholeChunkAndSaysWhereItStops) {
  const auto file = record_a_run();
  const auto bytes = bytes_of(file);
  const auto cut = scratch / "cut.cadlog";
  write_bytes(cut, bytes, bytes.size() * 6 / 10);
  const LogReader log(cut);
  ASSERT_FALSE(log.end().has_value());
  ASSERT_GT(log.record_count(), 0u);
  ReplayServer server(cut, {});
  EXPECT_FALSE(server.complete());
  const auto s = get(server, "/api/status");
  EXPECT_EQ(s["complete"], false);
  EXPECT_EQ(s["status"], "cut short");
  const double last = log.record(log.record_count() - 1)[0];
  const auto step = std::to_string(std::llround(last / log.header().layout.step_s));
  const auto message = s["message"].get<std::string>();
  EXPECT_EQ(message.rfind("ends at step " + step + ", t = ", 0), 0u) << message;
  EXPECT_NE(message.find(": the file stops after step " + step), std::string::npos) << message;
  EXPECT_NE(message.find("no end marker"), std::string::npos) << message;
  const auto layout = get(server, "/api/layout");
  EXPECT_DOUBLE_EQ(layout["replay"]["to"].get<double>(), last);
  const auto j = get(server, "/api/data?columns=omega&points=20000");
  EXPECT_EQ(j["frames"].back()["t"].get<double>(), last);
}

TEST(MonitorReplay, ADamagedChunkIsSkippedNamedAndShownAsAGapInTheData) {
  const auto file = record_a_run();
  auto bytes = bytes_of(file);
  const auto chunks = record_chunk_offsets(bytes);
  ASSERT_GE(chunks.size(), 4u) << "a 20001-record run spans several chunks";
  const std::size_t bad = chunks[chunks.size() / 2];
  bytes[bad + 40] = static_cast<char>(bytes[bad + 40] ^ 0x10);  // inside its payload
  const auto damaged = scratch / "damaged.cadlog";
  write_bytes(damaged, bytes, bytes.size());
  const LogReader log(damaged);
  ASSERT_TRUE(log.damaged());
  ASSERT_EQ(log.gaps().size(), 1u);
  const auto& gap = log.gaps()[0];
  ReplayServer server(damaged, {});
  const auto s = get(server, "/api/status");
  EXPECT_EQ(s["status"], "damaged");
  ASSERT_EQ(s["gaps"].size(), 1u);
  EXPECT_EQ(s["gaps"][0]["text"], gap.describe());
  const double before = log.record(gap.records_before - 1)[0];
  const auto before_step = std::to_string(std::llround(before / log.header().layout.step_s));
  const auto message = s["message"].get<std::string>();
  EXPECT_NE(message.find("has a damaged chunk after step " + before_step), std::string::npos) << message;
  EXPECT_NE(message.find(gap.describe()), std::string::npos) << message;
  // At full resolution, a frame of nulls between the records on either side of the gap.
  const double after = log.record(gap.records_before)[0];
  const auto j = get(server, "/api/data?columns=omega&from=" + json(before - 0.01).dump() + "&to=" + json(after + 0.01).dump());
  EXPECT_EQ(j["full"], true);
  const auto& frames = j["frames"];
  const auto hole = std::find_if(frames.begin(), frames.end(), [](const json& f) { return f["v"][0].is_null(); });
  ASSERT_NE(hole, frames.end()) << j.dump();
  EXPECT_EQ((hole - 1)->at("t").get<double>(), before);
  EXPECT_EQ((hole + 1)->at("t").get<double>(), after);
  EXPECT_GT(hole->at("t").get<double>(), before);
  EXPECT_LT(hole->at("t").get<double>(), after);
  // Coarse buckets end at the gap too: none holds records from both sides.
  const auto coarse = get(server, "/api/data?columns=omega&points=10");
  bool saw_hole = false;
  for (const auto& f : coarse["frames"]) {
    if (f["v"][0].is_null()) saw_hole = true;
    else EXPECT_FALSE(f["t0"].get<double>() <= before && f["t"].get<double>() >= after) << f.dump();
  }
  EXPECT_TRUE(saw_hole);
}

TEST(MonitorReplay, CommandsAndTheLiveStreamAreRefusedAndBadQueriesNamed) {
  const auto file = record_a_run();
  ReplayServer server(file, {});
  const int port = server.port();
  EXPECT_EQ(monitor_test::post_json(port, R"({"command":"pause"})").status, 409);
  EXPECT_EQ(http(port, "GET", "/api/stream").status, 404);
  EXPECT_EQ(http(port, "POST", "/api/data").status, 405);
  for (const char* target : {"/api/data?points=0", "/api/data?points=1.5", "/api/data?from=x",
                             "/api/data?from=2&to=1", "/api/data?columns=omega,nope", "/api/record",
                             "/api/record?t=inf"}) {
    const auto r = http(port, "GET", target);
    EXPECT_EQ(r.status, 400) << target;
    EXPECT_TRUE(json::parse(r.body, nullptr, false).contains("error")) << target << r.body;
  }
  EXPECT_NE(http(port, "GET", "/api/data?columns=nope").body.find("'nope'"), std::string::npos);
  // Files only from the UI folder (none here: the plain page), as the live monitor's.
  EXPECT_EQ(http(port, "GET", "/../etc/passwd").status, 404);
  EXPECT_EQ(http(port, "GET", "/").status, 200);
}

TEST(MonitorReplay, ATokenIsRequiredAsForTheLiveMonitor) {
  const auto file = record_a_run();
  ReplayOptions o;
  o.require_token = true;
  ReplayServer server(file, o);
  ASSERT_EQ(server.token().size(), 32u);
  EXPECT_NE(server.url().find("?token=" + server.token()), std::string::npos);
  EXPECT_EQ(http(server.port(), "GET", "/api/layout").status, 401);
  EXPECT_EQ(http(server.port(), "GET", "/api/layout", "", {{"X-Cadmus-Token", "wrong-token-1234"}}).status, 403);
  const auto r = http(server.port(), "GET", "/api/layout?token=" + server.token());
  EXPECT_EQ(r.status, 200);
  EXPECT_NE(r.headers.at("set-cookie").find("cadmus_token_" + std::to_string(server.port())), std::string::npos);
}

TEST(MonitorReplay, ALogThatCannotBeReadIsAnErrorNamingIt) {
  fs::create_directories(scratch);
  const auto junk = scratch / "junk.cadlog";
  std::ofstream(junk) << "not a log at all";
  try {
    ReplayServer server(junk, {});
    FAIL() << "served a file that is no log";
  } catch (const cadmus::Error& e) {
    EXPECT_NE(std::string(e.what()).find(junk.string()), std::string::npos) << e.what();
  }
}

TEST(MonitorReplay, TheRecordedScenarioIsFoundAsNamedOrBesideTheLog) {
  const auto file = record_a_run();
  const auto beside = scratch / "spindle_replay.yaml";
  EXPECT_EQ(cadmus::monitor::find_recorded_scenario(beside.string(), file), beside);
  // A run started in another folder names its scenario relative to that folder.
  EXPECT_EQ(cadmus::monitor::find_recorded_scenario("some/other/folder/spindle_replay.yaml", file), beside);
  EXPECT_TRUE(cadmus::monitor::find_recorded_scenario("no_such_scenario.yaml", file).empty());
  EXPECT_TRUE(cadmus::monitor::find_recorded_scenario("", file).empty());
  const auto layout = cadmus::monitor::scenario_monitor_layout(beside);
  EXPECT_EQ(layout.view, "cnc");
  EXPECT_EQ(layout.plots, (std::vector<std::vector<std::string>>{{"omega"}, {"speed_rpm"}}));
  const auto broken = scratch / "broken.yaml";
  std::ofstream(broken) << "plant: x.yaml\nmonitor: {view: sideways}\n";
  try {
    (void)cadmus::monitor::scenario_monitor_layout(broken);
    FAIL() << "read a monitor view that is not one of antenna, cnc, none";
  } catch (const cadmus::Error& e) {
    EXPECT_NE(std::string(e.what()).find("broken.yaml:2"), std::string::npos) << e.what();
  }
}
