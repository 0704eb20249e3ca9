// scenario.yaml -> ScenarioSpec: the top level. Each top-level key goes to its
// section's reader (section_readers.hpp), in the order of the format table;
// what no section owns is an unknown key; what spans sections is checked last.
#include <filesystem>
#include <functional>

#include "format_table.hpp"
#include "parse_scenario.hpp"
#include "section_readers.hpp"

namespace cadmus::scenario {
namespace {

using Read = std::function<void(SectionReader&, const YAML::Node&, ScenarioSpec&)>;

struct Entry {
  std::string_view key;
  Read read;
  const char* missing = nullptr;  // the error when the key is absent and required
};

const std::vector<Entry>& entries() {
  static const std::vector<Entry> all = {
      {"plant", read_plant, "the scenario needs 'plant', the plant file it runs"},
      {"description", read_description},
      {"parameters", [](auto& r, auto& n, auto& s) { read_overrides(r, n, "parameters", s.parameters); }},
      {"initial", [](auto& r, auto& n, auto& s) { read_overrides(r, n, "initial", s.initial); }},
      {"inputs", [](auto& r, auto& n, auto& s) { read_overrides(r, n, "inputs", s.inputs); }},
      {"clock", [](auto& r, auto& n, auto& s) { read_clock(r, n, s.clock); }},
      {"link", [](auto& r, auto& n, auto& s) { read_link(r, n, s.link); }},
      {"registers", [](auto& r, auto& n, auto& s) { read_registers(r, n, s.link); }},
      {"disturbances", [](auto& r, auto& n, auto& s) { read_disturbances(r, n, s.disturbances); }},
      {"duration", read_duration},
      {"stop_when", [](auto& r, auto& n, auto& s) { read_conditions(r, n, "stop condition", s.stop_when); }},
      {"finish_when",
       [](auto& r, auto& n, auto& s) { read_conditions(r, n, "finish condition", s.finish_when); }},
      {"record", [](auto& r, auto& n, auto& s) { read_record(r, n, s.record); }},
      {"seed", read_seed},
      {"events", [](auto& r, auto& n, auto& s) { read_events(r, n, s.events); }},
      {"controller", read_controller},
      {"monitor", [](auto& r, auto& n, auto& s) { read_monitor(r, n, s.monitor); }},
      {"solver", [](auto& r, auto& n, auto& s) { read_solver(r, n, s.solver); }},
      {"score", [](auto& r, auto& n, auto& s) { read_score(r, n, s.score); }},
      {"fmu", [](auto& r, auto& n, auto& s) { read_fmu(r, n, s.fmu); }},
  };
  return all;
}

// What no single section can decide: how the run ends, and what needs a link.
void check_across(SectionReader& r, const YAML::Node& root, const ScenarioSpec& s) {
  if (!root["duration"] && !root["stop_when"] && !root["finish_when"] && s.clock.mode != ClockMode::lockstep) {
    r.error(root, "the scenario needs 'duration', 'finish_when' or 'stop_when' (only a lockstep run "
                  "may end on its controller alone)");
  }
  if (!s.link.registers.empty() && s.link.transport == Transport::none) {
    r.error(root["registers"], "registers need a link: add link: {transport: serial, udp, modbus_tcp or modbus_rtu, ...}");
  }
  if (s.clock.mode == ClockMode::lockstep && s.link.transport == Transport::none) {
    r.error(root["clock"] ? root["clock"] : root, "a lockstep clock needs a link: the controller is the timing master");
  }
}

void read_top(SectionReader& r, const YAML::Node& root, ScenarioSpec& s) {
  if (!root.IsMap()) return r.error(root, "a scenario file must be a mapping with plant, clock, link, ...");
  r.check_keys(root, "scenario", "the scenario");
  for (const auto& e : entries()) {
    if (const auto n = root[std::string(e.key)]) e.read(r, n, s);
    else if (e.missing) r.error(root, e.missing);
  }
  check_across(r, root, s);
}

}  // namespace

std::string VariableRef::text() const {
  return indexed ? name + "[" + std::to_string(element) + "]" : name;
}

std::optional<ScenarioSpec> parse_scenario(const std::filesystem::path& file,
                                           plantdef::Diagnostics& diagnostics) {
  std::error_code ec;
  if (!std::filesystem::exists(file, ec)) {
    diagnostics.error({0, 0}, "cannot open scenario file: no such file");
    return std::nullopt;
  }
  auto document = plantdef::load_yaml(file, "scenario file", diagnostics);
  if (!document) return std::nullopt;
  ScenarioSpec s;
  s.file = file.string();
  s.folder = file.parent_path().string();
  SectionReader reader(std::move(document->lines), diagnostics);
  read_top(reader, document->root, s);
  return s;
}

std::optional<ScenarioSpec> parse_scenario_text(const std::string& text, const std::filesystem::path& as_file,
                                                plantdef::Diagnostics& diagnostics) {
  auto document = plantdef::load_yaml_text(text, diagnostics);
  if (!document) return std::nullopt;
  ScenarioSpec s;
  s.file = as_file.string();
  s.folder = as_file.parent_path().string();
  SectionReader reader(std::move(document->lines), diagnostics);
  read_top(reader, document->root, s);
  return s;
}

std::optional<Condition> parse_condition(const std::string& text, const std::string& what,
                                         plantdef::Diagnostics& diagnostics) {
  SectionReader reader({}, diagnostics);
  return read_condition(reader, YAML::Node(text), what);
}

}  // namespace cadmus::scenario
