// `events:` a list of {at: time or when: condition, and what to do: set, offset, scale, fault}.
#include "section_readers.hpp"

namespace cadmus::scenario {
namespace {

void value_actions(SectionReader& r, const YAML::Node& e, const char* field, ActionKind kind, Event& ev) {
  const auto m = e[field];
  if (!m || !r.expect_map(m, std::string(field) + " of an event")) return;
  for (auto it = m.begin(); it != m.end(); ++it) {
    const auto v = r.variable(it->first, std::string("a name to ") + field);
    const auto value = r.number(it->second, std::string(field) + " value");
    if (v && value) ev.actions.push_back({kind, *v, -1, SensorFault::none, *value});
  }
}

// `fault: {register: N, kind: bias | gain | frozen | noise | none, value: x}`.
void fault(SectionReader& r, const YAML::Node& f, Event& ev) {
  if (!r.expect_map(f, "fault")) return;
  r.check_keys(f, "fault", "fault");
  Action a;
  a.kind = ActionKind::sensor_fault;
  if (const auto n = f["register"]) a.register_id = static_cast<int>(r.integer(n, "fault register").value_or(-1));
  else r.error(f, "a fault needs 'register', the sensor register it falsifies");
  if (const auto k = f["kind"]) {
    r.choose<SensorFault>(k, "fault kind",
                          {{"bias", SensorFault::bias}, {"gain", SensorFault::gain},
                           {"frozen", SensorFault::frozen}, {"noise", SensorFault::noise},
                           {"none", SensorFault::none}},
                          a.fault);
    if (a.fault == SensorFault::none) a.kind = ActionKind::clear_fault;
  } else {
    r.error(f, "a fault needs 'kind': bias, gain, frozen, noise or none");
  }
  if (const auto v = f["value"]) a.value = r.number(v, "fault value").value_or(0.0);
  ev.actions.push_back(a);
}

void actions(SectionReader& r, const YAML::Node& e, Event& ev) {
  value_actions(r, e, "set", ActionKind::set, ev);
  value_actions(r, e, "offset", ActionKind::offset, ev);
  value_actions(r, e, "scale", ActionKind::scale_disturbance, ev);
  if (const auto f = e["fault"]) fault(r, f, ev);
  if (ev.actions.empty()) r.error(e, "an event needs something to do: set, offset, scale or fault");
}

// The text the log and the recording's event column show: the note, or the event as written.
std::string event_text(const YAML::Node& e) {
  std::string text = e["note"] ? e["note"].Scalar() : YAML::Dump(e);
  for (auto& c : text) {
    if (c == '\n' || c == '"') c = ' ';
  }
  return text;
}

void event(SectionReader& r, const YAML::Node& e, std::vector<Event>& out) {
  Event ev;
  ev.where = SectionReader::at(e);
  if (!r.expect_map(e, "an event")) return;
  r.check_keys(e, "event", "an event");
  if (const auto a = e["at"]) ev.at_s = r.number(a, "event time");
  if (const auto w = e["when"]) ev.when = read_condition(r, w, "event condition");
  if (!e["at"] && !e["when"]) r.error(e, "an event needs 'at' (a time in s) or 'when' (a condition)");
  actions(r, e, ev);
  ev.text = event_text(e);
  out.push_back(ev);
}

}  // namespace

void read_events(SectionReader& r, const YAML::Node& n, std::vector<Event>& out) {
  if (n.IsNull()) return;
  if (!n.IsSequence()) {
    return r.error(n, "events must be a list of {at: time or when: condition, and set/offset/scale/fault}");
  }
  for (const auto& e : n) event(r, e, out);
}

}  // namespace cadmus::scenario
