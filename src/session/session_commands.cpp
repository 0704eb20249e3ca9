// The monitor's changes through the API: offset a variable, scale a
// disturbance's source, falsify a sensor register. Each is checked here,
// where the caller can be told why (the executive only counts a bad command
// as refused), then applied between steps as an API event.
#include <fmt/core.h>

#include <algorithm>
#include <charconv>
#include <cmath>

#include "assignment.hpp"
#include "cadmus/session.hpp"
#include "session_impl.hpp"

namespace cadmus {
namespace {

[[noreturn]] void refuse(const std::string& origin, const std::string& why) {
  throw Error(ErrorCode::validation, origin + ": " + why);
}

void check_finite(const std::string& origin, double value) {
  if (!std::isfinite(value)) refuse(origin, fmt::format("{} is not a finite number", value));
}

// The names a sensor_fault() kind may have, as the scenario's `fault:` and the monitor take them.
int fault_kind(std::string_view kind, const std::string& origin) {
  using scenario::SensorFault;
  constexpr std::pair<std::string_view, SensorFault> kinds[] = {{"none", SensorFault::none},
                                                                {"bias", SensorFault::bias},
                                                                {"gain", SensorFault::gain},
                                                                {"frozen", SensorFault::frozen},
                                                                {"noise", SensorFault::noise}};
  for (const auto& [n, f] : kinds) {
    if (n == kind) return static_cast<int>(f);
  }
  refuse(origin, "fault kind '" + std::string(kind) + "' is not bias, gain, frozen, noise or none");
}

std::string listed(const std::vector<Session::SensorRegister>& sensors) {
  std::string out;
  for (const auto& s : sensors) {
    out += (out.empty() ? "" : ", ") + std::to_string(s.id) + (s.name.empty() ? "" : " '" + s.name + "'") +
           " (" + s.variable + ")";
  }
  return out.empty() ? "the scenario has none" : "the scenario's are " + out;
}

}  // namespace

void Session::offset(std::string_view name, double delta) {
  auto& s = *impl_;
  const std::string origin = "offset " + std::string(name);
  if (s.finished || (s.executive && s.executive->ended())) throw Error(ErrorCode::state_machine, origin + ": the run has ended");
  auto a = resolve_name(*s.plant, name, origin);
  check_finite(origin, delta);
  a.value = s.plant->handle(a.variable, a.element).get() + delta;
  check_assignment(*s.plant, a, origin);  // the same kinds and range as a set
  if (!s.executive) {
    s.plant->handle(a.variable, a.element).set(a.value);
    s.plant->refresh_outputs();
    return;
  }
  s.executive->apply(variable_command(run::CommandKind::offset_variable, a, delta), run::EventSource::api);
}

void Session::scale_disturbance(std::string_view name, double factor) {
  auto& s = *impl_;
  const std::string origin = "scale " + std::string(name);
  if (s.finished || (s.executive && s.executive->ended())) throw Error(ErrorCode::state_machine, origin + ": the run has ended");
  const auto a = resolve_name(*s.plant, name, origin);
  if (a.kind != plant::Kind::disturbance) {
    refuse(origin, fmt::format("{} is a {}, not a disturbance: only a disturbance's source can be scaled", a.name,
                               plant::to_string(a.kind)));
  }
  check_finite(origin, factor);
  const auto target = s.plant->handle(a.variable, a.element);
  const auto& feeds = s.resolved->disturbances;
  if (std::none_of(feeds.begin(), feeds.end(), [&](const auto& d) { return d.target.same_storage(target); })) {
    refuse(origin, "no source feeds " + std::string(name) + " in this scenario (its `disturbances:` names none)");
  }
  start();
  s.executive->apply(variable_command(run::CommandKind::scale_disturbance, a, factor), run::EventSource::api);
}

void Session::sensor_fault(int register_id, std::string_view kind, double value) {
  auto& s = *impl_;
  const std::string origin = fmt::format("fault on sensor register {}", register_id);
  if (s.finished || (s.executive && s.executive->ended())) throw Error(ErrorCode::state_machine, origin + ": the run has ended");
  const auto sensors = sensor_registers();
  if (std::none_of(sensors.begin(), sensors.end(), [&](const auto& r) { return r.id == register_id; })) {
    refuse(origin, "not a sensor register of this scenario; " + listed(sensors));
  }
  const int fault = fault_kind(kind, origin);
  check_finite(origin, value);
  if (fault == static_cast<int>(scenario::SensorFault::noise) && value < 0.0) {
    refuse(origin, fmt::format("noise standard deviation {} is negative", value));
  }
  start();
  run::Command c;
  c.kind = run::CommandKind::sensor_fault;
  c.register_id = register_id;
  c.fault = fault;
  c.value = value;
  s.executive->apply(c, run::EventSource::api);
}

std::vector<Session::SensorRegister> Session::sensor_registers() const {
  std::vector<SensorRegister> out;
  for (const auto& b : impl_->spec.link.registers) {
    if (b.spec.direction == link::Direction::sensor) out.push_back({b.spec.id, b.spec.name, b.variable.text()});
  }
  return out;
}

int Session::sensor_register(std::string_view name) const {
  const auto sensors = sensor_registers();
  int id = -1;
  const auto [end, ec] = std::from_chars(name.data(), name.data() + name.size(), id);
  const bool numeric = ec == std::errc() && end == name.data() + name.size();
  for (const auto& r : sensors) {
    if ((numeric && r.id == id) || (!numeric && (r.name == name || r.variable == name))) return r.id;
  }
  refuse("sensor register '" + std::string(name) + "'", "no such sensor register; " + listed(sensors));
}

std::string Session::clock() const { return impl_->report.clock; }

}  // namespace cadmus
