// The monitor's HTTP server over real loopback sockets: the layout and status documents,
// static files, malformed requests, and the token rule.
#include <gtest/gtest.h>

#include <limits>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "cadmus/error.hpp"
#include "cadmus/monitor/monitor_server.hpp"
#include "monitor/access_token.hpp"
#include "test_monitor_http_client.hpp"
#include "test_monitor_plant.hpp"

namespace fs = std::filesystem;
using cadmus::monitor::MonitorOptions;
using cadmus::monitor::MonitorServer;
using monitor_test::http;
using nlohmann::json;

namespace {

using Running = monitor_test::RunningMonitor;

json body_json(const monitor_test::Reply& r) { return json::parse(r.body, nullptr, false); }

fs::path web_root(const std::string& name) {
  const auto root = fs::path(CADMUS_BINARY_DIR) / "tests" / "monitor" / name;
  fs::create_directories(root / "assets");
  std::ofstream(root / "index.html") << "<!doctype html><title>ui</title>";
  std::ofstream(root / "assets" / "app.js") << "console.log('app');";
  std::ofstream(root / ".hidden") << "secret";
  return root;
}

}  // namespace

TEST(MonitorServer, LayoutDescribesColumnsVariablesAndEvents) {
  Running m;
  const auto r = http(m.port(), "GET", "/api/layout");
  ASSERT_EQ(r.status, 200);
  EXPECT_EQ(r.headers.at("content-type"), "application/json");
  const auto j = body_json(r);
  ASSERT_TRUE(j.is_object()) << r.body;
  EXPECT_EQ(j["plant"], "spindle_test");
  EXPECT_EQ(j["scenario"], "scenarios/spindle/test.yaml");
  EXPECT_EQ(j["seed"], 42);
  EXPECT_DOUBLE_EQ(j["step_s"].get<double>(), 0.001);
  ASSERT_EQ(j["columns"].size(), 5u);
  EXPECT_EQ(j["columns"][1]["name"], "torque_command");
  EXPECT_EQ(j["columns"][1]["kind"], "input");
  EXPECT_EQ(j["columns"][1]["unit"], "N m");
  EXPECT_EQ(j["columns"][1]["type"], "double");
  ASSERT_EQ(j["variables"].size(), 10u);
  const auto& taps = j["variables"][6];
  EXPECT_EQ(taps["name"], "taps");
  EXPECT_EQ(taps["length"], 3);
  EXPECT_EQ(taps["type"], "uint8");
  EXPECT_TRUE(taps["min"].is_null()) << "an unbounded range is null, JSON has no infinity";
  EXPECT_EQ(j["variables"][2]["min"], -35.0);
  EXPECT_EQ(j["variables"][2]["max"], 35.0);
  EXPECT_EQ(j["events"], json({"load step at 1 s", "stop the load"}));
  EXPECT_EQ(j["stream_rate_hz"], 30.0);
}

TEST(MonitorServer, StatusShowsTheLiveCountersAndHistograms) {
  Running m;
  m.status.steps = 1000;
  m.status.simulated_s = 1.0;
  m.status.wall_s = 2.0;
  m.status.overruns = 3;
  m.status.missed_periods = 4;
  m.status.lost_records = 5;
  m.status.paused = true;
  m.status.running = true;
  m.status.compute.add(1500);  // bit_width(1500) = 11: bin 10, [1024, 2048) ns
  m.status.latency.add(0);
  const auto r = http(m.port(), "GET", "/api/status");
  ASSERT_EQ(r.status, 200);
  const auto j = body_json(r);
  EXPECT_EQ(j["steps"], 1000);
  EXPECT_DOUBLE_EQ(j["real_time_factor"].get<double>(), 0.5);
  EXPECT_DOUBLE_EQ(j["steps_per_s"].get<double>(), 500.0);
  EXPECT_EQ(j["overruns"], 3);
  EXPECT_EQ(j["missed_periods"], 4);
  EXPECT_EQ(j["lost_records"], 5);
  EXPECT_EQ(j["paused"], true);
  EXPECT_EQ(j["running"], true);
  EXPECT_EQ(j["status"], "running");
  EXPECT_EQ(j["ended"], false);
  ASSERT_EQ(j["compute"]["counts"].size(), cadmus::run::LiveHistogram::bins);
  EXPECT_EQ(j["compute"]["counts"][10], 1);
  EXPECT_EQ(j["latency"]["counts"][0], 1);
  EXPECT_EQ(j["monitor"]["lost"], 0);
}

TEST(MonitorServer, StatusBeforeTheFirstStepHasNoRealTimeFactor) {
  Running m;
  const auto j = body_json(http(m.port(), "GET", "/api/status"));
  EXPECT_TRUE(j["real_time_factor"].is_null());
  EXPECT_EQ(j["running"], false);
}

TEST(MonitorServer, StatusNamesHowTheRunEnded) {
  Running m;
  m.status.status = cadmus::run::RunStatus::stopped;
  const auto j = body_json(http(m.port(), "GET", "/api/status"));
  EXPECT_EQ(j["status"], "stopped");
  EXPECT_EQ(j["ended"], true);
}

TEST(MonitorServer, StatusCarriesTheScoreOnceSet) {
  Running m;
  EXPECT_TRUE(body_json(http(m.port(), "GET", "/api/status"))["score"].is_null());
  m.server.set_score({{"mean_signal", "V", "mean of signal", 9.5},
                      {"empty", "", "mean of x from 9 s", std::numeric_limits<double>::quiet_NaN()}});
  const auto score = body_json(http(m.port(), "GET", "/api/status"))["score"];
  ASSERT_TRUE(score.is_array());
  ASSERT_EQ(score.size(), 2u);
  EXPECT_EQ(score[0]["name"], "mean_signal");
  EXPECT_EQ(score[0]["unit"], "V");
  EXPECT_EQ(score[0]["what"], "mean of signal");
  EXPECT_DOUBLE_EQ(score[0]["value"].get<double>(), 9.5);
  EXPECT_TRUE(score[1]["value"].is_null());
}

TEST(MonitorServer, ServesTheUiFilesAndNothingOutsideTheirFolder) {
  MonitorOptions o;
  o.web_root = web_root("static");
  Running m(o);
  auto r = http(m.port(), "GET", "/");
  ASSERT_EQ(r.status, 200);
  EXPECT_EQ(r.headers.at("content-type"), "text/html; charset=utf-8");
  EXPECT_EQ(r.body, "<!doctype html><title>ui</title>");
  r = http(m.port(), "GET", "/assets/app.js");
  ASSERT_EQ(r.status, 200);
  EXPECT_EQ(r.headers.at("content-type"), "text/javascript; charset=utf-8");
  EXPECT_EQ(r.body, "console.log('app');");
  for (const char* path : {"/../static/index.html", "/assets/../index.html", "/%2e%2e/x",
                           "/.hidden", "/assets//app.js", "/missing.js", "/assets/"}) {
    r = http(m.port(), "GET", path);
    EXPECT_EQ(r.status, 404) << path;
    EXPECT_TRUE(body_json(r).contains("error")) << path;
  }
}

TEST(MonitorServer, WithoutABuiltUiServesAPlainPageThatSaysSo) {
  MonitorOptions o;
  o.web_root = fs::path(CADMUS_BINARY_DIR) / "tests" / "monitor" / "no-such-folder";
  Running m(o);
  const auto r = http(m.port(), "GET", "/");
  ASSERT_EQ(r.status, 200);
  EXPECT_NE(r.body.find("UI was not built"), std::string::npos) << r.body;
  EXPECT_EQ(http(m.port(), "GET", "/assets/app.js").status, 404);
  EXPECT_EQ(http(m.port(), "GET", "/api/layout").status, 200) << "the API works without the UI";
}

TEST(MonitorServer, UnknownPathsAndWrongMethodsAreRefusedWithAReason) {
  Running m;
  EXPECT_EQ(http(m.port(), "GET", "/api/%FF%FE").status, 404) << "a path that is not UTF-8";
  EXPECT_EQ(http(m.port(), "GET", "/%FF").status, 404);
  auto r = http(m.port(), "GET", "/api/nothing");
  EXPECT_EQ(r.status, 404);
  EXPECT_NE(body_json(r)["error"].get<std::string>().find("/api/nothing"), std::string::npos);
  r = http(m.port(), "POST", "/api/layout", "{}", {{"Content-Type", "application/json"}});
  EXPECT_EQ(r.status, 405);
  EXPECT_EQ(r.headers.at("allow"), "GET");
  r = http(m.port(), "GET", "/api/command");
  EXPECT_EQ(r.status, 405);
  EXPECT_EQ(r.headers.at("allow"), "POST");
  EXPECT_EQ(http(m.port(), "DELETE", "/").status, 405);
}

TEST(MonitorServer, MalformedRequestsGetA4xxWithAReason) {
  Running m;
  using monitor_test::exchange_raw;
  const std::string host = "Host: 127.0.0.1\r\n";
  const std::pair<std::string, int> cases[] = {
      {"GARBAGE\r\n\r\n", 400},
      {"GET /api/layout\r\n\r\n", 400},
      {"GET api/layout HTTP/1.1\r\n\r\n", 400},
      {"GET /api/layout HTTP/2.0\r\n\r\n", 505},
      {"GET /api/%zzlayout HTTP/1.1\r\n" + host + "\r\n", 400},
      {"GET /api/layout?token=%4 HTTP/1.1\r\n" + host + "\r\n", 400},
      {"GET /api/layout HTTP/1.1\r\nno colon here\r\n\r\n", 400},
      {"POST /api/command HTTP/1.1\r\n" + host + "Content-Length: ten\r\n\r\n", 400},
      {"POST /api/command HTTP/1.1\r\n" + host + "Content-Length: 1\r\nContent-Length: 1\r\n\r\nx",
       400},
      {"POST /api/command HTTP/1.1\r\n" + host + "Transfer-Encoding: chunked\r\n\r\n0\r\n\r\n",
       501},
      {"POST /api/command HTTP/1.1\r\n" + host + "Content-Length: 999999\r\n\r\n", 413},
      {"GET / HTTP/1.1\r\nX-Long: " + std::string(20000, 'a') + "\r\n\r\n", 431},
  };
  for (const auto& [raw, status] : cases) {
    const auto r = exchange_raw(m.port(), raw);
    EXPECT_EQ(r.status, status) << raw.substr(0, 60);
    EXPECT_FALSE(body_json(r).value("error", "").empty()) << raw.substr(0, 60);
  }
  cadmus::run::Command c;
  EXPECT_FALSE(m.commands.pop(c)) << "a malformed request must push nothing";
  EXPECT_EQ(http(m.port(), "GET", "/api/layout").status, 200) << "and the server goes on";
}

// A request that arrives a few bytes at a time is assembled, not refused.
TEST(MonitorServer, ARequestArrivingInPiecesIsAnswered) {
  Running m;
  monitor_test::Socket s(m.port());
  ASSERT_TRUE(s.ok());
  const std::string request = "GET /api/layout HTTP/1.1\r\nHost: 127.0.0.1\r\n\r\n";
  std::string received;
  for (std::size_t at = 0; at < request.size(); at += 7) {
    ASSERT_TRUE(s.send_all(request.substr(at, 7)));
    s.receive(received, monitor_test::Clock::now() + std::chrono::milliseconds(5));
  }
  const auto until = monitor_test::Clock::now() + std::chrono::seconds(5);
  while (monitor_test::Clock::now() < until && s.receive(received, until)) {
  }
  const auto r = monitor_test::parse_reply(received);
  EXPECT_EQ(r.status, 200);
  EXPECT_EQ(body_json(r)["plant"], "spindle_test");
}

TEST(MonitorServer, OnLoopbackAHostHeaderOfAnotherNameIsRefused) {
  Running m;
  const auto r = http(m.port(), "GET", "/api/layout", "", {{"Host", "attacker.example:8080"}});
  EXPECT_EQ(r.status, 403);
  EXPECT_NE(r.body.find("loopback"), std::string::npos) << r.body;
  EXPECT_EQ(http(m.port(), "GET", "/api/layout", "", {{"Host", "localhost:1"}}).status, 200);
  EXPECT_EQ(http(m.port(), "GET", "/api/layout", "", {{"Host", "[::1]:1"}}).status, 200);
}

TEST(MonitorServer, NoTokenIsNeededOnLoopbackByDefault) {
  Running m;
  EXPECT_TRUE(m.server.token().empty());
  EXPECT_EQ(m.server.url(), "http://127.0.0.1:" + std::to_string(m.port()) + "/");
  EXPECT_EQ(http(m.port(), "GET", "/api/status").status, 200);
}

TEST(MonitorServer, AGivenTokenMustComeWithEveryRequest) {
  MonitorOptions o;
  o.token = "s3cret-token";
  o.web_root = web_root("token");
  Running m(o);
  EXPECT_EQ(m.server.url(),
            "http://127.0.0.1:" + std::to_string(m.port()) + "/?token=s3cret-token");
  for (const char* path : {"/api/layout", "/api/status", "/api/stream", "/", "/assets/app.js"}) {
    const auto r = http(m.port(), "GET", path);
    EXPECT_EQ(r.status, 401) << path;
    EXPECT_NE(body_json(r)["error"].get<std::string>().find("token"), std::string::npos);
  }
  auto r = monitor_test::post_json(m.port(), R"({"command":"pause"})");
  EXPECT_EQ(r.status, 401);
  EXPECT_EQ(http(m.port(), "GET", "/api/layout?token=wrong-token").status, 403);
  EXPECT_EQ(
      http(m.port(), "GET", "/api/layout", "", {{"Authorization", "Bearer wrong-token"}}).status,
      403);
  cadmus::run::Command c;
  EXPECT_FALSE(m.commands.pop(c)) << "a refused request must push nothing";

  EXPECT_EQ(
      http(m.port(), "GET", "/api/layout", "", {{"Authorization", "Bearer s3cret-token"}}).status,
      200);
  EXPECT_EQ(http(m.port(), "GET", "/api/layout", "", {{"X-Cadmus-Token", "s3cret-token"}}).status,
            200);
  // The page opened from the printed URL gets a cookie, which its files then carry.
  r = http(m.port(), "GET", "/?token=s3cret-token");
  ASSERT_EQ(r.status, 200);
  const auto cookie = r.headers.at("set-cookie");
  const auto name = "cadmus_token_" + std::to_string(m.port());
  EXPECT_EQ(cookie, name + "=s3cret-token; Path=/; HttpOnly; SameSite=Strict");
  EXPECT_EQ(
      http(m.port(), "GET", "/assets/app.js", "", {{"Cookie", "a=b; " + name + "=s3cret-token"}})
          .status,
      200);
  EXPECT_EQ(http(m.port(), "GET", "/assets/app.js", "", {{"Cookie", name + "=nope-nope"}}).status,
            403);
  r = monitor_test::post_json(m.port(), R"({"command":"pause"})",
                              {{"Authorization", "Bearer s3cret-token"}});
  EXPECT_EQ(r.status, 202);
  ASSERT_TRUE(m.commands.pop(c));
  EXPECT_EQ(c.kind, cadmus::run::CommandKind::pause);
}

TEST(MonitorServer, AForcedTokenIsGeneratedWhenNoneIsGiven) {
  MonitorOptions o;
  o.require_token = true;
  Running m(o);
  const auto& token = m.server.token();
  ASSERT_EQ(token.size(), 32u);
  EXPECT_EQ(token.find_first_not_of("0123456789abcdef"), std::string::npos);
  EXPECT_NE(m.server.url().find("?token=" + token), std::string::npos);
  EXPECT_EQ(http(m.port(), "GET", "/api/layout").status, 401);
  EXPECT_EQ(http(m.port(), "GET", "/api/layout?token=" + token).status, 200);
  Running other(o);
  EXPECT_NE(other.server.token(), token) << "each server draws its own";
}

// A wildcard bind listens beyond loopback, so it must demand a token by itself. The
// requests still go to 127.0.0.1 only.
TEST(MonitorServer, ANonLoopbackBindRequiresAToken) {
  MonitorOptions o;
  o.bind_address = "0.0.0.0";
  Running m(o);
  ASSERT_FALSE(m.server.token().empty());
  EXPECT_EQ(http(m.port(), "GET", "/api/status").status, 401);
  EXPECT_EQ(http(m.port(), "GET", "/api/status?token=" + m.server.token()).status, 200);
  EXPECT_FALSE(cadmus::monitor::is_loopback_address("0.0.0.0"));
  EXPECT_FALSE(cadmus::monitor::is_loopback_address("::"));
  EXPECT_FALSE(cadmus::monitor::is_loopback_address("192.168.1.4"));
  EXPECT_TRUE(cadmus::monitor::is_loopback_address("127.0.0.1"));
  EXPECT_TRUE(cadmus::monitor::is_loopback_address("127.1.2.3"));
  EXPECT_TRUE(cadmus::monitor::is_loopback_address("::1"));
  EXPECT_TRUE(cadmus::monitor::is_loopback_address("localhost"));
}

TEST(MonitorServer, BadOptionsThrowNamingTheCulprit) {
  const auto message = [](MonitorOptions o) -> std::string {
    cadmus::run::CommandQueue q;
    cadmus::run::LiveStatus s;
    try {
      MonitorServer server(std::move(o), monitor_test::layout(), monitor_test::variables(), q, s);
    } catch (const cadmus::Error& e) {
      EXPECT_EQ(e.code(), cadmus::ErrorCode::invalid_argument);
      return e.what();
    }
    return "";
  };
  MonitorOptions o;
  o.port = 70000;
  EXPECT_NE(message(o).find("port 70000"), std::string::npos);
  o = {};
  o.stream_rate_hz = 0.0;
  EXPECT_NE(message(o).find("stream rate"), std::string::npos);
  o.stream_rate_hz = std::nan("");
  EXPECT_NE(message(o).find("stream rate"), std::string::npos);
  o = {};
  o.bind_address = "not-an-address";
  EXPECT_NE(message(o).find("'not-an-address'"), std::string::npos);
  o = {};
  o.token = "short";
  EXPECT_NE(message(o).find("token"), std::string::npos);
  o.token = "has space in it";
  EXPECT_NE(message(o).find("token"), std::string::npos);
  o = {};
  o.sensors = {{30, "speed", "omega"}};
  EXPECT_NE(message(o).find("register 30"), std::string::npos);
  Running first;
  o = {};
  o.port = first.port();
  EXPECT_NE(message(o).find("port " + std::to_string(first.port())), std::string::npos)
      << "a port in use is named";
}

TEST(MonitorServer, StopIsIdempotentAndClosesTheListener) {
  auto m = std::make_unique<Running>();
  const int port = m->port();
  m->server.stop();
  m->server.stop();
  EXPECT_EQ(http(port, "GET", "/api/status").status, 0) << "nobody listens after stop()";
}
