// How a run ended, in its own words, on the monitor: LiveStatus::end publishes the
// reason with the status, and the status document carries it once the run has ended.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "cadmus/run/live_status.hpp"
#include "test_monitor_http_client.hpp"
#include "test_monitor_plant.hpp"

namespace {

using cadmus::run::LiveStatus;
using cadmus::run::RunStatus;
using nlohmann::json;

json status_of(const monitor_test::RunningMonitor& m) {
  return json::parse(monitor_test::http(m.port(), "GET", "/api/status").body);
}

TEST(LiveStatusEnd, TheReasonShowsOnlyOnceTheRunHasEnded) {
  LiveStatus s;
  EXPECT_EQ(s.end_reason(), "");
  s.end(RunStatus::stalled, "no complete set of commands for 5 s");
  EXPECT_EQ(s.status.load(), RunStatus::stalled);
  EXPECT_EQ(s.end_reason(), "no complete set of commands for 5 s");
}

TEST(LiveStatusEnd, ARunEndsOnceTheFirstEndStands) {
  LiveStatus s;
  s.end(RunStatus::failed, "controller exited with 2");
  s.end(RunStatus::finished, "duration of 10 s reached");
  EXPECT_EQ(s.status.load(), RunStatus::failed);
  EXPECT_EQ(s.end_reason(), "controller exited with 2");
}

TEST(LiveStatusEnd, ALongReasonIsCutToFit) {
  LiveStatus s;
  const std::string long_reason(5000, 'x');
  s.end(RunStatus::failed, long_reason);
  const auto shown = s.end_reason();
  EXPECT_GT(shown.size(), 500u) << "a failure's message keeps its first lines";
  EXPECT_LT(shown.size(), long_reason.size());
  EXPECT_EQ(shown, long_reason.substr(0, shown.size()));
}

TEST(MonitorStatus, CarriesTheReasonOnceTheRunHasEnded) {
  monitor_test::RunningMonitor m;
  m.status.running = true;
  auto j = status_of(m);
  EXPECT_EQ(j["ended"], false);
  EXPECT_EQ(j["reason"], "") << "no reason while it runs";
  m.status.running = false;
  m.status.end(RunStatus::finished, "finish condition 'satellite_set > 0' holds");
  j = status_of(m);
  EXPECT_EQ(j["ended"], true);
  EXPECT_EQ(j["status"], "finished");
  EXPECT_EQ(j["reason"], "finish condition 'satellite_set > 0' holds");
}

TEST(MonitorStatus, AReasonThatIsNotUtf8StillMakesJson) {
  monitor_test::RunningMonitor m;
  m.status.end(RunStatus::failed, "plant 'a\xff' failed");  // a message quoting a bad file name
  const auto j = status_of(m);
  EXPECT_EQ(j["status"], "failed");
  EXPECT_NE(j["reason"].get<std::string>().find("failed"), std::string::npos);
}

// A monitor that stops as soon as the run has ended (no linger) still tells the open
// streams how it ended, and sends the last values, before it closes them.
TEST(MonitorStatus, StoppingSendsTheLastFramesAndTheFinalStatus) {
  monitor_test::RunningMonitor m;
  m.status.running = true;
  monitor_test::StreamClient client(m.port());
  ASSERT_TRUE(client.ok());
  const auto is = [](const char* name) {
    return [name](const monitor_test::SseEvent& e) { return e.event == name; };
  };
  ASSERT_TRUE(client.next(is("history")));
  ASSERT_TRUE(client.next(is("status")));
  const double last[] = {2.5, 7.0, 30.0, -1.0, 0.008, 66.8};
  ASSERT_TRUE(m.server.sink().push(last));
  m.server.sink().close();
  m.status.running = false;
  m.status.end(RunStatus::stalled, "no complete set of commands for 5 s");
  m.server.stop();
  bool frame = false;
  std::optional<json> ended;
  while (auto e = client.next([](const monitor_test::SseEvent&) { return true; })) {
    if (e->event == "frame") frame = frame || json::parse(e->data)["t"] == 2.5;
    if (e->event == "status" && json::parse(e->data)["ended"] == true) ended = json::parse(e->data);
  }
  EXPECT_TRUE(frame) << "the last record reached the stream";
  ASSERT_TRUE(ended) << "no final status before the stream closed";
  EXPECT_EQ((*ended)["status"], "stalled");
  EXPECT_EQ((*ended)["reason"], "no complete set of commands for 5 s");
}

}  // namespace
