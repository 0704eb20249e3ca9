// The monitor's sink and stream: records folded into frames (last, min, max), frames and
// events over server-sent events, and a client that vanishes mid-stream leaving the
// producer undisturbed. Every wait is bounded; nothing asserts on elapsed time.
#include <gtest/gtest.h>

#include <array>
#include <limits>
#include <nlohmann/json.hpp>

#include "cadmus/monitor/monitor_server.hpp"
#include "monitor/monitor_sink.hpp"
#include "test_monitor_http_client.hpp"
#include "test_monitor_plant.hpp"

using cadmus::monitor::MonitorOptions;
using cadmus::monitor::MonitorServer;
using cadmus::monitor::MonitorSink;
using cadmus::run::EventKind;
using cadmus::run::EventRecord;
using monitor_test::SseEvent;
using monitor_test::StreamClient;
using nlohmann::json;

namespace {

constexpr std::int64_t forever_ns = std::numeric_limits<std::int64_t>::max() / 2;

std::vector<double> pop(MonitorSink& sink) {
  std::vector<double> frame(sink.frame_size());
  return sink.pop_frame(frame) ? frame : std::vector<double>{};
}

struct Running {
  cadmus::run::CommandQueue commands;
  cadmus::run::LiveStatus status;
  MonitorServer server;
  Running()
      : server(MonitorOptions{}, monitor_test::layout(), monitor_test::variables(), commands,
               status) {}
  [[nodiscard]] int port() const { return server.port(); }
};

// [time, omega, torque_command, load_torque, b, speed_rpm] for step k.
std::array<double, 6> record(int k) {
  return {k * 0.001, 2.0 * k, 30.0, -1.0 * (k % 7), 0.008, 2.0 * k * 60 / 6.283185307179586};
}

auto is(const char* name) {
  return [name](const SseEvent& e) { return e.event == name; };
}

}  // namespace

TEST(MonitorSink, WithAZeroPeriodEveryRecordIsItsOwnFrame) {
  MonitorSink sink(2, 0);
  const double a[] = {0.001, 1.0, -2.0};
  const double b[] = {0.002, 3.0, -4.0};
  EXPECT_TRUE(sink.push(a));
  EXPECT_TRUE(sink.push(b));
  EXPECT_EQ(pop(sink), (std::vector<double>{0.001, 0.001, 1, 1.0, -2.0, 1.0, -2.0, 1.0, -2.0}));
  EXPECT_EQ(pop(sink), (std::vector<double>{0.002, 0.002, 1, 3.0, -4.0, 3.0, -4.0, 3.0, -4.0}));
  EXPECT_TRUE(pop(sink).empty());
  EXPECT_EQ(sink.written(), 2u);
  EXPECT_EQ(sink.lost(), 0u);
}

TEST(MonitorSink, AWindowKeepsItsLastValuesAndItsRange) {
  MonitorSink sink(2, forever_ns);
  // The first record is sent at once (no window has begun), then the window never ends
  // before close(), which sends what it gathered.
  for (int k = 0; k < 100; ++k) {
    const double r[] = {k * 0.01, static_cast<double>(k % 10), -static_cast<double>(k)};
    ASSERT_TRUE(sink.push(r));
  }
  EXPECT_EQ(pop(sink), (std::vector<double>{0.0, 0.0, 1, 0.0, -0.0, 0.0, -0.0, 0.0, -0.0}));
  EXPECT_TRUE(pop(sink).empty()) << "the second window is still open";
  EXPECT_EQ(sink.written(), 1u);
  sink.close();
  const auto f = pop(sink);
  ASSERT_EQ(f.size(), 9u);
  EXPECT_DOUBLE_EQ(f[0], 0.99);  // last time
  EXPECT_DOUBLE_EQ(f[1], 0.01);  // first time of the window
  EXPECT_EQ(f[2], 99.0);         // records in it
  EXPECT_EQ(f[3], 9.0);          // last values
  EXPECT_EQ(f[4], -99.0);
  EXPECT_EQ(f[5], 0.0);  // minima
  EXPECT_EQ(f[6], -99.0);
  EXPECT_EQ(f[7], 9.0);  // maxima
  EXPECT_EQ(f[8], -1.0);
  EXPECT_EQ(sink.written(), 100u);
  sink.close();
  EXPECT_TRUE(pop(sink).empty()) << "close() is idempotent";
  const double late[] = {1.0, 0.0, 0.0};
  EXPECT_FALSE(sink.push(late)) << "nothing is taken after close()";
}

TEST(MonitorSink, ANanDoesNotHideTheWindowsRange) {
  MonitorSink sink(1, forever_ns);
  const double first[] = {0.0, 0.0};
  sink.push(first);
  pop(sink);
  for (double v : {1.0, std::nan(""), -3.0}) {
    const double r[] = {0.1, v};
    sink.push(r);
  }
  sink.close();
  const auto f = pop(sink);
  EXPECT_EQ(f[4], -3.0);
  EXPECT_EQ(f[5], 1.0);
}

TEST(MonitorSink, AFullRingDropsAndCountsTheRecordsNeverBlocks) {
  MonitorSink sink(1, 0, 2);
  for (int k = 0; k < 5; ++k) {
    const double r[] = {k * 1.0, k * 1.0};
    sink.push(r);
  }
  EXPECT_EQ(sink.written(), 2u);
  EXPECT_EQ(sink.lost(), 3u);
  const double wrong_size[] = {0.0, 1.0, 2.0};
  EXPECT_FALSE(sink.push(wrong_size));
  EXPECT_EQ(sink.lost(), 4u);
  EXPECT_EQ(pop(sink)[3], 0.0) << "the oldest frames are kept, none is overwritten";
}

TEST(MonitorSink, EventsPassThroughTheirOwnQueue) {
  MonitorSink sink(1, 0);
  EventRecord e;
  e.kind = EventKind::set_variable;
  e.index = 5;
  e.value = 0.012;
  EXPECT_TRUE(sink.push_event(e));
  EventRecord out;
  ASSERT_TRUE(sink.pop_event(out));
  EXPECT_EQ(out.index, 5u);
  EXPECT_FALSE(sink.pop_event(out));
  for (int i = 0; i < 1024; ++i) ASSERT_TRUE(sink.push_event(e));
  EXPECT_FALSE(sink.push_event(e));
  EXPECT_EQ(sink.lost(), 1u);
}

TEST(MonitorStream, AStreamStartsWithHistoryThenCarriesFramesEventsAndStatus) {
  Running m;
  auto& sink = m.server.sink();
  for (int k = 0; k < 10; ++k) ASSERT_TRUE(sink.push(record(k)));
  // The first record made a frame at once; let the monitor thread take it.
  for (int i = 0; i < 200 && m.server.port() > 0; ++i) {
    const auto j = json::parse(monitor_test::http(m.port(), "GET", "/api/status").body);
    if (j["monitor"]["frames"].get<int>() > 0) break;
  }
  StreamClient client(m.port());
  ASSERT_TRUE(client.ok());
  const auto history = client.next(is("history"));
  ASSERT_TRUE(history);
  EXPECT_NE(client.head().find("Content-Type: text/event-stream"), std::string::npos);
  const auto h = json::parse(history->data);
  ASSERT_GE(h["frames"].size(), 1u);
  EXPECT_EQ(h["frames"][0]["v"][0], 0.0);
  ASSERT_TRUE(client.next(is("status")));

  // Later records reach the stream as frames. An event closes the window in progress, so
  // the frame before it carries the record pushed last.
  for (int k = 10; k < 1000; ++k) ASSERT_TRUE(sink.push(record(k)));
  const auto last = record(5000);
  ASSERT_TRUE(sink.push(last));
  EventRecord e;
  e.kind = EventKind::set_variable;
  e.step = 42;
  e.time_s = 0.042;
  e.index = 2;  // torque_command
  e.value = 30.0;
  ASSERT_TRUE(sink.push_event(e));
  std::optional<json> newest;
  const auto event = client.next([&](const SseEvent& s) {
    if (s.event == "frame") newest = json::parse(s.data);
    return s.event == "event";
  });
  ASSERT_TRUE(newest);
  ASSERT_EQ((*newest)["v"].size(), 5u);
  EXPECT_EQ((*newest)["v"][0], last[1]);
  EXPECT_EQ((*newest)["t"], last[0]);
  EXPECT_GE((*newest)["n"].get<int>(), 1);
  ASSERT_TRUE(event);
  const auto j = json::parse(event->data);
  EXPECT_EQ(j["kind"], "set_variable");
  EXPECT_EQ(j["variable"], "torque_command");
  EXPECT_EQ(j["step"], 42);
  EXPECT_EQ(j["value"], 30.0);
  EXPECT_EQ(j["text"], "set torque_command = 30");
}

TEST(MonitorStream, NonFiniteValuesTravelAsNull) {
  Running m;
  StreamClient client(m.port());
  ASSERT_TRUE(client.next(is("history")));
  auto r = record(1);
  r[1] = std::numeric_limits<double>::infinity();
  r[2] = std::nan("");
  m.server.sink().push(r);
  const auto f = client.next(is("frame"));
  ASSERT_TRUE(f);
  const auto j = json::parse(f->data);
  EXPECT_TRUE(j["v"][0].is_null());
  EXPECT_TRUE(j["v"][1].is_null());
  EXPECT_EQ(j["v"][2], r[3]);
}

// The producer pushes the whole time a client comes, reads a little and goes rudely;
// every push is taken (the monitor keeps draining), none blocks, and the server goes
// on serving others.
TEST(MonitorStream, AClientThatVanishesMidStreamLeavesTheProducerUndisturbed) {
  Running m;
  auto& sink = m.server.sink();
  std::uint64_t pushed = 0, refused = 0;
  const auto push_many = [&](int count) {
    for (int k = 0; k < count; ++k) {
      const bool ok = sink.push(record(static_cast<int>(pushed)));
      ++pushed;
      refused += ok ? 0 : 1;
    }
  };
  for (int round = 0; round < 3; ++round) {
    StreamClient client(m.port());
    ASSERT_TRUE(client.ok());
    push_many(20000);
    ASSERT_TRUE(client.next(is("history")));
    push_many(20000);
    if (round == 0) client.socket().reset();  // a reset
    if (round == 1) client.socket().close();  // an orderly end, unread data and all
    // round 2: the client stays, never reading again, to the end of the test
    push_many(200000);
    if (round == 2) break;
  }
  EXPECT_EQ(refused, 0u);
  EXPECT_EQ(sink.lost(), 0u);
  // The server still serves: a new stream gets frames with the newest values.
  StreamClient after(m.port());
  ASSERT_TRUE(after.next(is("history")));
  const auto last = record(123456);
  ASSERT_TRUE(sink.push(last));
  ASSERT_TRUE(sink.push_event(EventRecord{}));  // closes the window: `last` goes out
  std::optional<json> newest;
  ASSERT_TRUE(after.next([&](const SseEvent& s) {
    if (s.event == "frame") newest = json::parse(s.data);
    return s.event == "event";
  }));
  ASSERT_TRUE(newest);
  EXPECT_EQ((*newest)["v"][0], last[1]);
  const auto status = json::parse(monitor_test::http(m.port(), "GET", "/api/status").body);
  EXPECT_GE(status["monitor"]["clients"].get<int>(), 1);
  m.server.stop();  // with a client still connected and unread
}
