// POST /api/command over real loopback HTTP: every valid command pushes exactly the
// expected run::Command; every invalid one gets a 4xx with a JSON reason and pushes nothing.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "cadmus/monitor/monitor_server.hpp"
#include "test_monitor_http_client.hpp"
#include "test_monitor_plant.hpp"

using cadmus::monitor::MonitorOptions;
using cadmus::monitor::MonitorServer;
using cadmus::run::Command;
using cadmus::run::CommandKind;
using monitor_test::post_json;
using nlohmann::json;

namespace {

struct Running : monitor_test::RunningMonitor {
  using RunningMonitor::RunningMonitor;

  // Everything queued, in order.
  std::vector<Command> drain() {
    std::vector<Command> out;
    for (Command c; commands.pop(c);) out.push_back(c);
    return out;
  }
};

MonitorOptions with_sensors() {
  MonitorOptions o;
  o.sensors = {{3, "speed", "omega"}, {5, "angle", "theta"}};
  return o;
}

struct Valid {
  const char* body;
  Command expected;
};

Command make(CommandKind kind, std::uint32_t variable = 0, std::uint32_t element = 0,
             double value = 0.0, std::int32_t register_id = -1, std::int32_t fault = 0) {
  Command c;
  c.kind = kind;
  c.variable = variable;
  c.element = element;
  c.value = value;
  c.register_id = register_id;
  c.fault = fault;
  return c;
}

void expect_same(const Command& a, const Command& b, const std::string& context) {
  EXPECT_EQ(a.kind, b.kind) << context;
  EXPECT_EQ(a.variable, b.variable) << context;
  EXPECT_EQ(a.element, b.element) << context;
  EXPECT_EQ(a.register_id, b.register_id) << context;
  EXPECT_EQ(a.fault, b.fault) << context;
  EXPECT_EQ(a.value, b.value) << context;
}

}  // namespace

TEST(MonitorCommands, EachValidCommandPushesExactlyTheExpectedCommand) {
  Running m(with_sensors());
  // Variable indices from test_monitor_plant.hpp; faults as scenario::SensorFault.
  const Valid cases[] = {
      {R"({"command":"pause"})", make(CommandKind::pause)},
      {R"({"command":"resume"})", make(CommandKind::resume)},
      {R"({"command":"single_step"})", make(CommandKind::single_step)},
      {R"({"command":"stop"})", make(CommandKind::stop)},
      {R"({"command":"set","variable":"torque_command","value":30})",
       make(CommandKind::set_variable, 2, 0, 30.0)},
      {R"({"command":"set","variable":"torque_command","value":-35})",
       make(CommandKind::set_variable, 2, 0, -35.0)},
      {R"({"command":"set","variable":"b","element":0,"value":0.012})",
       make(CommandKind::set_variable, 5, 0, 0.012)},
      {R"({"command":"set","variable":"taps","element":2,"value":200})",
       make(CommandKind::set_variable, 6, 2, 200.0)},
      {R"({"command":"set","variable":"omega","value":-12.5})",
       make(CommandKind::set_variable, 1, 0, -12.5)},
      {R"({"command":"set","variable":"motor_torque","value":1e-3})",
       make(CommandKind::set_variable, 7, 0, 1e-3)},
      {R"({"command":"offset","variable":"theta","value":0.25})",
       make(CommandKind::offset_variable, 0, 0, 0.25)},
      {R"({"command":"offset","variable":"torque_command","value":100})",
       make(CommandKind::offset_variable, 2, 0, 100.0)},
      {R"({"command":"scale","variable":"load_torque","value":2.5})",
       make(CommandKind::scale_disturbance, 3, 0, 2.5)},
      {R"({"command":"fault","register":3,"kind":"bias","value":0.5})",
       make(CommandKind::sensor_fault, 0, 0, 0.5, 3, 1)},
      {R"({"command":"fault","register":"angle","kind":"gain","value":1.1})",
       make(CommandKind::sensor_fault, 0, 0, 1.1, 5, 2)},
      {R"({"command":"fault","register":3,"kind":"frozen"})",
       make(CommandKind::sensor_fault, 0, 0, 0.0, 3, 3)},
      {R"({"command":"fault","register":3,"kind":"noise","value":0.2})",
       make(CommandKind::sensor_fault, 0, 0, 0.2, 3, 4)},
      {R"({"command":"fault","register":3,"kind":"none"})",
       make(CommandKind::sensor_fault, 0, 0, 0.0, 3, 0)},
  };
  for (const auto& c : cases) {
    const auto r = post_json(m.port(), c.body);
    ASSERT_EQ(r.status, 202) << c.body << " -> " << r.body;
    EXPECT_FALSE(json::parse(r.body).value("accepted", "").empty()) << r.body;
    const auto queued = m.drain();
    ASSERT_EQ(queued.size(), 1u) << c.body;
    expect_same(queued[0], c.expected, c.body);
  }
}

TEST(MonitorCommands, TheReplySaysWhatWasQueued) {
  Running m;
  const auto r =
      post_json(m.port(), R"({"command":"set","variable":"taps","element":1,"value":7})");
  ASSERT_EQ(r.status, 202);
  EXPECT_EQ(json::parse(r.body)["accepted"], "set taps[1] = 7");
}

TEST(MonitorCommands, InvalidCommandsGetA4xxWithAReasonAndPushNothing) {
  Running m(with_sensors());
  const std::pair<const char*, int> cases[] = {
      // Not the shape of a command: 400.
      {"", 400},
      {"not json", 400},
      {R"({"command":"pause")", 400},
      {R"(["pause"])", 400},
      {R"({})", 400},
      {R"({"command":7})", 400},
      {R"({"command":"explode"})", 400},
      {R"({"command":"pause","now":true})", 400},
      {R"({"command":"set","variable":"torque_command"})", 400},
      {R"({"command":"set","value":1})", 400},
      {R"({"command":"set","variable":3,"value":1})", 400},
      {R"({"command":"set","variable":"torque_command","value":"NaN"})", 400},
      {R"({"command":"set","variable":"torque_command","value":"12"})", 400},
      {R"({"command":"set","variable":"torque_command","value":true})", 400},
      {R"({"command":"set","variable":"torque_command","value":null})", 400},
      {R"({"command":"set","variable":"torque_command","value":1e999})", 400},
      {R"({"command":"set","variable":"torque_command","value":NaN})", 400},
      {R"({"command":"set","variable":"torque_command","value":1,"elemnt":0})", 400},
      {R"({"command":"set","variable":"taps","element":-1,"value":1})", 400},
      {R"({"command":"set","variable":"taps","element":1.5,"value":1})", 400},
      {R"({"command":"fault","register":3,"value":1})", 400},
      {R"({"command":"fault","register":3.5,"kind":"bias","value":1})", 400},
      {R"({"command":"fault","register":3,"kind":"bias"})", 400},
      // Names, kinds or values the run cannot take: 422.
      {R"({"command":"set","variable":"nothing","value":1})", 422},
      {R"({"command":"set","variable":"J","value":1})", 422},
      {R"({"command":"set","variable":"speed_rpm","value":1})", 422},
      {R"({"command":"set","variable":"load_torque","value":1})", 422},
      {R"({"command":"offset","variable":"J","value":1})", 422},
      {R"({"command":"set","variable":"taps","element":3,"value":1})", 422},
      {R"({"command":"set","variable":"torque_command","value":35.5})", 422},
      {R"({"command":"set","variable":"taps","element":0,"value":256})", 422},
      {R"({"command":"set","variable":"taps","element":0,"value":-1})", 422},
      {R"({"command":"set","variable":"mode","value":200})", 422},
      {R"({"command":"scale","variable":"b","value":2})", 422},
      {R"({"command":"scale","variable":"nothing","value":2})", 422},
      {R"({"command":"fault","register":3,"kind":"melted","value":1})", 422},
      {R"({"command":"fault","register":26,"kind":"bias","value":1})", 422},
      {R"({"command":"fault","register":-1,"kind":"bias","value":1})", 422},
      {R"({"command":"fault","register":4,"kind":"bias","value":1})", 422},
      {R"({"command":"fault","register":"torque","kind":"bias","value":1})", 422},
      {R"({"command":"fault","register":3,"kind":"noise","value":-0.1})", 422},
  };
  for (const auto& [body, status] : cases) {
    const auto r = post_json(m.port(), body);
    EXPECT_EQ(r.status, status) << body << " -> " << r.body;
    const auto j = json::parse(r.body, nullptr, false);
    ASSERT_TRUE(j.is_object()) << body << " -> " << r.body;
    EXPECT_FALSE(j.value("error", "").empty()) << body;
    EXPECT_EQ(j.value("status", 0), status) << body;
    EXPECT_TRUE(m.drain().empty()) << body << " pushed a command";
  }
}

TEST(MonitorCommands, ReasonsNameTheCulprit) {
  Running m;
  const auto reason = [&](const char* body) {
    return json::parse(post_json(m.port(), body).body).value("error", std::string());
  };
  EXPECT_NE(reason(R"({"command":"set","variable":"J","value":1})").find("J is a constant"),
            std::string::npos);
  EXPECT_NE(reason(R"({"command":"set","variable":"speed_rpm","value":1})")
                .find("speed_rpm is an output"),
            std::string::npos);
  EXPECT_NE(reason(R"({"command":"set","variable":"nothing","value":1})").find("'nothing'"),
            std::string::npos);
  EXPECT_NE(reason(R"({"command":"set","variable":"torque_command","value":50})").find("[-35, 35]"),
            std::string::npos);
  EXPECT_NE(
      reason(R"({"command":"set","variable":"taps","element":3,"value":1})").find("3 elements"),
      std::string::npos);
  EXPECT_NE(reason(R"({"command":"set","variable":"b","value":1,"typo":1})").find("'typo'"),
            std::string::npos);
  // The same words as --set and the scenario: the nearest name, the integer rule before the range.
  EXPECT_NE(reason(R"({"command":"set","variable":"torque_comand","value":1})")
                .find("no variable 'torque_comand'; did you mean 'torque_command'?"),
            std::string::npos);
  const auto fraction = reason(R"({"command":"set","variable":"taps","element":0,"value":2.5})");
  EXPECT_NE(fraction.find("2.5 is not a whole number ('taps' is uint8)"), std::string::npos) << fraction;
  EXPECT_EQ(fraction.find("range"), std::string::npos) << fraction;
}

TEST(MonitorCommands, WithoutKnownSensorsAnyRegisterIdIsPassedOn) {
  Running m;
  EXPECT_EQ(
      post_json(m.port(), R"({"command":"fault","register":25,"kind":"bias","value":1})").status,
      202);
  EXPECT_EQ(
      post_json(m.port(), R"({"command":"fault","register":26,"kind":"bias","value":1})").status,
      422);
  EXPECT_EQ(m.drain().size(), 1u);
}

TEST(MonitorCommands, OnlyJsonFromTheMonitorsOwnOriginIsTaken) {
  Running m;
  const std::string body = R"({"command":"pause"})";
  auto r =
      monitor_test::http(m.port(), "POST", "/api/command", body, {{"Content-Type", "text/plain"}});
  EXPECT_EQ(r.status, 415);
  r = monitor_test::http(m.port(), "POST", "/api/command", body);
  EXPECT_EQ(r.status, 415);
  r = post_json(m.port(), body, {{"Origin", "http://attacker.example"}});
  EXPECT_EQ(r.status, 403);
  EXPECT_TRUE(m.drain().empty());
  const auto own = "http://127.0.0.1:" + std::to_string(m.port());
  r = post_json(m.port(), body, {{"Origin", own}});
  EXPECT_EQ(r.status, 202);
  r = monitor_test::http(m.port(), "POST", "/api/command", body,
                         {{"Content-Type", "application/json; charset=utf-8"}});
  EXPECT_EQ(r.status, 202);
  EXPECT_EQ(m.drain().size(), 2u);
}

TEST(MonitorCommands, AFullQueueIsRefusedWith503AndChangesNothing) {
  Running m;
  // The queue holds 256; nothing pops it here, as an executive that has stopped taking them.
  for (int i = 0; i < 256; ++i) {
    ASSERT_EQ(post_json(m.port(), R"({"command":"single_step"})").status, 202) << i;
  }
  const auto r = post_json(m.port(), R"({"command":"stop"})");
  EXPECT_EQ(r.status, 503);
  EXPECT_NE(json::parse(r.body).value("error", "").find("full"), std::string::npos);
  const auto queued = m.drain();
  ASSERT_EQ(queued.size(), 256u);
  for (const auto& c : queued) EXPECT_EQ(c.kind, CommandKind::single_step);
}

TEST(MonitorCommands, AnEndedRunTakesNoMoreCommands) {
  Running m;
  m.status.status = cadmus::run::RunStatus::finished;
  const auto r = post_json(m.port(), R"({"command":"resume"})");
  EXPECT_EQ(r.status, 409);
  EXPECT_TRUE(m.drain().empty());
}
