// `clock:` a mode name, or a mapping with the mode and its settings.
#include <cmath>

#include "section_readers.hpp"

namespace cadmus::scenario {
namespace {

void mode(SectionReader& r, const YAML::Node& n, ClockSpec& c) {
  r.choose<ClockMode>(n, "clock mode",
                      {{"offline", ClockMode::offline}, {"realtime", ClockMode::realtime},
                       {"scaled", ClockMode::scaled}, {"lockstep", ClockMode::lockstep}},
                      c.mode);
}

void factor(SectionReader& r, const YAML::Node& f, ClockSpec& c) {
  c.factor_at = SectionReader::at(f);
  c.factor = r.number(f, "clock factor").value_or(1.0);
  if (!(c.factor > 0.0) || !std::isfinite(c.factor)) {
    r.error(f, "clock factor must be positive (simulated seconds per wall second)");
  }
}

void timeouts(SectionReader& r, const YAML::Node& n, ClockSpec& c) {
  if (const auto s = n["stall_timeout"]) {
    c.stall_timeout_s = r.number(s, "stall timeout").value_or(2.0);
    if (!(c.stall_timeout_s > 0.0)) r.error(s, "stall timeout must be a positive time in seconds");
    else r.seconds_in_range(s, "stall_timeout", c.stall_timeout_s);
  }
  if (const auto s = n["start_timeout"]) {
    c.start_timeout_s = r.number(s, "start timeout").value_or(0.0);
    if (!(c.start_timeout_s >= 0.0)) r.error(s, "start timeout must be 0 (no limit) or a time in seconds");
    else r.seconds_in_range(s, "start_timeout", c.start_timeout_s);
  }
  if (const auto s = n["start"]) {
    r.choose<bool>(s, "clock start", {{"commands", true}, {"now", false}}, c.start_on_commands);
  }
  if (const auto p = n["pace"]) {
    c.pace = r.number(p, "clock pace").value_or(0.0);
    if (!(c.pace >= 0.0)) r.error(p, "clock pace must be 0 (no limit) or simulated seconds per wall second");
  }
}

void scheduling(SectionReader& r, const YAML::Node& n, ClockSpec& c) {
  if (const auto p = n["priority"]) {
    c.priority = static_cast<int>(r.integer(p, "priority").value_or(0));
    if (c.priority < 0 || c.priority > 99) r.error(p, "priority must be 1 to 99 (SCHED_FIFO), or 0");
  }
  if (const auto cpu = n["cpu"]) c.cpu = static_cast<int>(r.integer(cpu, "cpu").value_or(-1));
  if (const auto o = n["overrun"]) {
    r.choose<OverrunPolicy>(o, "overrun policy",
                            {{"skip", OverrunPolicy::skip}, {"catch_up", OverrunPolicy::catch_up}},
                            c.overrun);
  }
}

}  // namespace

void read_clock(SectionReader& r, const YAML::Node& n, ClockSpec& c) {
  c.where = SectionReader::at(n);
  if (n.IsScalar()) return mode(r, n, c);  // `clock: lockstep`
  if (!r.expect_map(n, "clock")) return;
  r.check_keys(n, "clock", "clock");
  if (const auto m = n["mode"]) mode(r, m, c);
  else r.error(n, "clock needs 'mode': offline, realtime, scaled or lockstep");
  if (const auto f = n["factor"]) factor(r, f, c);
  timeouts(r, n, c);
  scheduling(r, n, c);
}

}  // namespace cadmus::scenario
