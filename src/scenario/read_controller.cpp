// `controller:` {command: [program, args...], exit_timeout: s}, the program Cadmus
// starts at the link's other end.
#include "section_readers.hpp"

namespace cadmus::scenario {

void read_controller(SectionReader& r, const YAML::Node& n, ScenarioSpec& s) {
  ControllerSpec c;
  c.where = SectionReader::at(n);
  if (!r.expect_map(n, "controller")) return;
  r.check_keys(n, "controller", "controller");
  const auto cmd = n["command"];
  if (!cmd || !cmd.IsSequence() || cmd.size() == 0) {
    return r.error(cmd ? cmd : n, "controller needs 'command', a list: [program, arg, ...]");
  }
  c.program_at = SectionReader::at(cmd[0]);
  for (const auto& a : cmd) c.command.push_back(r.scalar(a, "a controller argument").value_or(""));
  if (const auto t = n["exit_timeout"]) {
    if (const auto v = r.number(t, "exit timeout")) {
      c.exit_timeout_s = *v;
      r.seconds_in_range(t, "exit_timeout", *v);
    }
  }
  s.controller = c;
}

}  // namespace cadmus::scenario
