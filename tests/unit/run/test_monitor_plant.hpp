// A plant's variables and a record layout for the monitor's tests: one of every kind the
// commands care about (thesis sections 4.3.3 and 6.3.1), without loading a compiled plant.
#pragma once

#include <limits>
#include <vector>

#include "cadmus/plant/plant.hpp"
#include "cadmus/monitor/monitor_server.hpp"
#include "cadmus/run/command_queue.hpp"
#include "cadmus/run/live_status.hpp"
#include "cadmus/run/record_sink.hpp"

namespace monitor_test {

using cadmus::plant::Kind;
using cadmus::plant::Type;
using cadmus::plant::VariableInfo;

inline constexpr double inf = std::numeric_limits<double>::infinity();

// Indices: 0 theta, 1 omega, 2 torque_command, 3 load_torque, 4 J, 5 b, 6 taps,
// 7 motor_torque, 8 speed_rpm, 9 mode.
inline std::vector<VariableInfo> variables() {
  return {
      {"theta", "rad", Kind::state, Type::f64, 1, -inf, inf},
      {"omega", "rad/s", Kind::state, Type::f64, 1, -inf, inf},
      {"torque_command", "N m", Kind::input, Type::f64, 1, -35.0, 35.0},
      {"load_torque", "N m", Kind::disturbance, Type::f64, 1, -inf, inf},
      {"J", "kg m^2", Kind::constant, Type::f64, 1, -inf, inf},
      {"b", "N m s/rad", Kind::parameter, Type::f64, 1, -inf, inf},
      {"taps", "", Kind::parameter, Type::u8, 3, -inf, inf},
      {"motor_torque", "N m", Kind::variable, Type::f64, 1, -inf, inf},
      {"speed_rpm", "rpm", Kind::output, Type::f64, 1, -inf, inf},
      {"mode", "", Kind::variable, Type::i8, 1, -inf, inf},
  };
}

// Records: [time_s, omega, torque_command, load_torque, b, speed_rpm].
inline cadmus::run::RecordLayout layout() {
  cadmus::run::RecordLayout l;
  l.plant_name = "spindle_test";
  l.scenario_file = "scenarios/spindle/test.yaml";
  l.seed = 42;
  l.step_s = 0.001;
  l.columns = {{"omega", "rad/s", Kind::state, Type::f64},
               {"torque_command", "N m", Kind::input, Type::f64},
               {"load_torque", "N m", Kind::disturbance, Type::f64},
               {"b", "N m s/rad", Kind::parameter, Type::f64},
               {"speed_rpm", "rpm", Kind::output, Type::f64}};
  l.scenario_events = {"load step at 1 s", "stop the load"};
  return l;
}

// A monitor on a free loopback port with its own queue and status.
struct RunningMonitor {
  cadmus::run::CommandQueue commands;
  cadmus::run::LiveStatus status;
  cadmus::monitor::MonitorServer server;
  explicit RunningMonitor(cadmus::monitor::MonitorOptions options = {})
      : server(std::move(options), layout(), variables(), commands, status) {}
  [[nodiscard]] int port() const { return server.port(); }
};

}  // namespace monitor_test
