#include "command_json.hpp"

#include <fmt/core.h>

#include <cmath>
#include <initializer_list>
#include <limits>
#include <nlohmann/json.hpp>
#include <utility>
#include <vector>

#include "cadmus/link/register_map.hpp"
#include "scenario/scenario_spec.hpp"
#include "plantdef/names.hpp"

namespace cadmus::monitor {
namespace {

using nlohmann::json;
using plant::Kind;
using run::Command;
using run::CommandKind;

struct Refusal {
  int status;
  std::string reason;
};

ParsedCommand refuse(int status, std::string reason) {
  ParsedCommand p;
  p.status = status;
  p.reason = std::move(reason);
  return p;
}

ParsedCommand accept(Command c, std::string text) {
  ParsedCommand p;
  p.command = c;
  p.status = 202;
  p.text = std::move(text);
  return p;
}

// A field that is not one of `allowed`: a typo ("elemnt") must not be ignored silently.
std::optional<Refusal> only_fields(const json& body,
                                   std::initializer_list<std::string_view> allowed) {
  for (const auto& [key, value] : body.items()) {
    bool known = false;
    for (auto a : allowed) known = known || key == a;
    if (!known) return Refusal{400, "unknown field '" + key + "' for this command"};
  }
  return std::nullopt;
}

// "value": a JSON number that is finite.
std::optional<Refusal> read_value(const json& body, double& value) {
  const auto it = body.find("value");
  if (it == body.end()) return Refusal{400, "field 'value' is missing"};
  if (!it->is_number()) return Refusal{400, "field 'value' is not a number: " + it->dump()};
  value = it->get<double>();
  if (!std::isfinite(value)) return Refusal{400, "field 'value' is not finite"};
  return std::nullopt;
}

std::optional<Refusal> read_variable(const json& body,
                                     const std::vector<plant::VariableInfo>& variables,
                                     std::size_t& index) {
  const auto it = body.find("variable");
  if (it == body.end()) return Refusal{400, "field 'variable' is missing"};
  if (!it->is_string()) return Refusal{400, "field 'variable' is not a string"};
  const auto name = it->get<std::string>();
  std::vector<std::string> names;
  for (index = 0; index < variables.size(); ++index) {
    if (variables[index].name == name) return std::nullopt;
    names.push_back(variables[index].name);
  }
  const auto near = plantdef::closest(name, names);
  return Refusal{422, "the plant has no variable '" + name + "'" + (near.empty() ? "" : "; did you mean '" + near + "'?")};
}

std::optional<Refusal> read_element(const json& body, const plant::VariableInfo& v,
                                    std::uint32_t& element) {
  element = 0;
  const auto it = body.find("element");
  if (it == body.end()) return std::nullopt;
  if (!it->is_number_integer() || it->get<std::int64_t>() < 0) {
    return Refusal{400, "field 'element' is not a whole number >= 0: " + it->dump()};
  }
  const auto e = it->get<std::int64_t>();
  if (static_cast<std::uint64_t>(e) >= v.length) {
    return Refusal{422, fmt::format("element {} is beyond {}, which has {} element{}", e, v.name,
                                    v.length, v.length == 1 ? "" : "s")};
  }
  element = static_cast<std::uint32_t>(e);
  return std::nullopt;
}


std::optional<Refusal> settable(const plant::VariableInfo& v) {
  switch (v.kind) {
    case Kind::state:
    case Kind::input:
    case Kind::parameter:
    case Kind::variable:
      return std::nullopt;
    case Kind::disturbance:
      return Refusal{422,
                     v.name + " is a disturbance: its source writes it every step; use 'scale'"};
    case Kind::constant:
    case Kind::output:
      return Refusal{422, v.name + " is " +
                              (v.kind == Kind::constant ? "a constant" : "an output") +
                              ": it cannot be set"};
  }
  return Refusal{422, v.name + " cannot be set"};
}

std::string element_name(const plant::VariableInfo& v, std::uint32_t element) {
  return v.length > 1 ? fmt::format("{}[{}]", v.name, element) : v.name;
}

ParsedCommand parse_set(const json& body, bool offset,
                        const std::vector<plant::VariableInfo>& variables) {
  if (auto r = only_fields(body, {"command", "variable", "element", "value"}))
    return refuse(r->status, r->reason);
  Command c;
  c.kind = offset ? CommandKind::offset_variable : CommandKind::set_variable;
  std::size_t index = 0;
  if (auto r = read_variable(body, variables, index)) return refuse(r->status, r->reason);
  const auto& v = variables[index];
  c.variable = static_cast<std::uint32_t>(index);
  if (auto r = settable(v)) return refuse(r->status, r->reason);
  if (auto r = read_element(body, v, c.element)) return refuse(r->status, r->reason);
  if (auto r = read_value(body, c.value)) return refuse(r->status, r->reason);
  // A value the variable cannot take is refused, never clamped: the same rule
  // as --set, the scenario and the run API. An offset's result is the plant's
  // to hold; the offset itself must fit the storage type.
  const auto [lo, hi] = plant::storage_range(v.type);
  if (offset && (c.value < lo || c.value > hi)) {
    return refuse(422, fmt::format("offset {} is outside {}'s range [{}, {}]", c.value,
                                   element_name(v, c.element), lo, hi));
  }
  if (const auto problem = plant::range_problem(v, c.value); !offset && !problem.empty())
    return refuse(422, "value for " + element_name(v, c.element) + ": " + problem);
  return accept(c, fmt::format("{} {} {} {}", offset ? "offset" : "set", element_name(v, c.element),
                               offset ? "by" : "=", c.value));
}

ParsedCommand parse_scale(const json& body, const std::vector<plant::VariableInfo>& variables) {
  if (auto r = only_fields(body, {"command", "variable", "element", "value"}))
    return refuse(r->status, r->reason);
  Command c;
  c.kind = CommandKind::scale_disturbance;
  std::size_t index = 0;
  if (auto r = read_variable(body, variables, index)) return refuse(r->status, r->reason);
  const auto& v = variables[index];
  c.variable = static_cast<std::uint32_t>(index);
  if (v.kind != Kind::disturbance) {
    return refuse(422, v.name + " is a " + std::string(plant::to_string(v.kind)) +
                           ", not a disturbance: only a disturbance's source can be scaled");
  }
  if (auto r = read_element(body, v, c.element)) return refuse(r->status, r->reason);
  if (auto r = read_value(body, c.value)) return refuse(r->status, r->reason);
  return accept(c, fmt::format("scale {} by {}", element_name(v, c.element), c.value));
}

// "register": an id (0 .. register_count - 1), or a sensor register's name.
std::optional<Refusal> read_register(const json& body, const std::vector<SensorRegister>& sensors,
                                     int& id) {
  const auto it = body.find("register");
  if (it == body.end()) return Refusal{400, "field 'register' is missing"};
  if (it->is_string()) {
    for (const auto& s : sensors) {
      if (s.name == it->get<std::string>()) {
        id = s.register_id;
        return std::nullopt;
      }
    }
    return Refusal{422, "no sensor register is named '" + it->get<std::string>() + "'"};
  }
  if (!it->is_number_integer())
    return Refusal{400, "field 'register' is not an id or a name: " + it->dump()};
  const auto n = it->get<std::int64_t>();
  if (n < 0 || n >= link::register_count) {
    return Refusal{422, fmt::format("register {} is outside 0..{}", n, link::register_count - 1)};
  }
  id = static_cast<int>(n);
  if (sensors.empty()) return std::nullopt;
  for (const auto& s : sensors) {
    if (s.register_id == id) return std::nullopt;
  }
  return Refusal{422, fmt::format("register {} is not a sensor register of this scenario", n)};
}

ParsedCommand parse_fault(const json& body, const std::vector<SensorRegister>& sensors) {
  if (auto r = only_fields(body, {"command", "register", "kind", "value"}))
    return refuse(r->status, r->reason);
  Command c;
  c.kind = CommandKind::sensor_fault;
  if (auto r = read_register(body, sensors, c.register_id)) return refuse(r->status, r->reason);
  const auto kind = body.find("kind");
  if (kind == body.end()) return refuse(400, "field 'kind' is missing");
  if (!kind->is_string()) return refuse(400, "field 'kind' is not a string");
  c.fault = fault_from_name(kind->get<std::string>());
  if (c.fault < 0) {
    return refuse(422, "fault kind '" + kind->get<std::string>() +
                           "' is not bias, gain, frozen, noise or none");
  }
  // A frozen sensor holds its last value and a cleared one has none: value is optional there.
  const bool needs_value = c.fault != static_cast<int>(scenario::SensorFault::frozen) &&
                           c.fault != static_cast<int>(scenario::SensorFault::none);
  if (needs_value || body.contains("value")) {
    if (auto r = read_value(body, c.value)) return refuse(r->status, r->reason);
  }
  if (c.fault == static_cast<int>(scenario::SensorFault::noise) && c.value < 0.0) {
    return refuse(422, fmt::format("noise standard deviation {} is negative", c.value));
  }
  return accept(
      c, fmt::format("sensor register {}: {} {}", c.register_id, fault_name(c.fault), c.value));
}

}  // namespace

int fault_from_name(std::string_view name) noexcept {
  using scenario::SensorFault;
  constexpr std::pair<std::string_view, SensorFault> names[] = {{"none", SensorFault::none},
                                                                {"bias", SensorFault::bias},
                                                                {"gain", SensorFault::gain},
                                                                {"frozen", SensorFault::frozen},
                                                                {"noise", SensorFault::noise}};
  for (const auto& [n, f] : names) {
    if (n == name) return static_cast<int>(f);
  }
  return -1;
}

std::string_view fault_name(int fault) noexcept {
  for (std::string_view n : {"none", "bias", "gain", "frozen", "noise"}) {
    if (fault_from_name(n) == fault) return n;
  }
  return "?";
}

ParsedCommand parse_command(std::string_view body,
                            const std::vector<plant::VariableInfo>& variables,
                            const std::vector<SensorRegister>& sensors) {
  const json parsed = json::parse(body, nullptr, false);
  if (parsed.is_discarded()) return refuse(400, "the body is not JSON");
  if (!parsed.is_object()) return refuse(400, "the body is not a JSON object");
  const auto name = parsed.find("command");
  if (name == parsed.end() || !name->is_string())
    return refuse(400, "field 'command' (a string) is missing");
  const auto command = name->get<std::string>();
  constexpr std::pair<std::string_view, CommandKind> plain[] = {
      {"pause", CommandKind::pause},
      {"resume", CommandKind::resume},
      {"single_step", CommandKind::single_step},
      {"stop", CommandKind::stop}};
  for (const auto& [n, kind] : plain) {
    if (command != n) continue;
    if (auto r = only_fields(parsed, {"command"})) return refuse(r->status, r->reason);
    Command c;
    c.kind = kind;
    return accept(c, command);
  }
  if (command == "set" || command == "offset")
    return parse_set(parsed, command == "offset", variables);
  if (command == "scale") return parse_scale(parsed, variables);
  if (command == "fault") return parse_fault(parsed, sensors);
  return refuse(400, "unknown command '" + command +
                         "': one of pause, resume, single_step, stop, set, offset, scale, fault");
}

}  // namespace cadmus::monitor
