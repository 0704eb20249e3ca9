#include "cadmus/run/record_sink.hpp"

#include <fmt/core.h>

namespace cadmus::run {
namespace {

std::string variable_name(const EventRecord& e, const std::vector<plant::VariableInfo>& variables) {
  if (e.index >= variables.size()) return "variable #" + std::to_string(e.index);
  const auto& v = variables[e.index];
  return v.length > 1 ? fmt::format("{}[{}]", v.name, e.element) : v.name;
}

const char* fault_name(int fault) {
  constexpr const char* names[] = {"none", "bias", "gain", "frozen", "noise"};
  return fault >= 0 && fault < 5 ? names[fault] : "?";
}

}  // namespace

std::string describe(const EventRecord& e, const RecordLayout& layout,
                     const std::vector<plant::VariableInfo>& variables) {
  switch (e.kind) {
    case EventKind::scenario_event:
      return e.index < layout.scenario_events.size() ? layout.scenario_events[e.index]
                                                     : "scenario event #" + std::to_string(e.index);
    case EventKind::set_variable: return fmt::format("set {} = {}", variable_name(e, variables), e.value);
    case EventKind::offset_variable:
      return fmt::format("offset {} by {}", variable_name(e, variables), e.value);
    case EventKind::scale_disturbance:
      return fmt::format("scale {} by {}", variable_name(e, variables), e.value);
    case EventKind::sensor_fault:
      return fmt::format("sensor register {}: {} {}", e.register_id, fault_name(e.fault), e.value);
    case EventKind::pause: return "paused";
    case EventKind::resume: return "resumed";
    case EventKind::stop: return "stopped";
  }
  return "?";
}

}  // namespace cadmus::run
