// Every name a campaign uses, checked against its scenario before any run:
// the scenario opened once (checked, its plant built, nothing started), each
// parameter looked up in the plant, each grid value tried as `--set` would
// take it, each metric against the scenario's score and its recording.
#include <fmt/core.h>

#include <algorithm>
#include <cstdlib>

#include "cadmus/session.hpp"
#include "campaign_reader.hpp"

namespace cadmus::campaign {
namespace {

// The scenario's `score:` names in file order (the scenario itself is
// checked by Session::open), and each one's unit as the run reports it: its
// own `unit:`, else the scored variable's (none for a fraction).
std::vector<std::string> score_names(const std::filesystem::path& scenario, const Session& session,
                                     std::vector<std::string>& units) {
  std::vector<std::string> names;
  try {
    const YAML::Node root = YAML::LoadFile(scenario.string());
    const auto s = root["score"];
    if (!s || !s.IsMap()) return names;
    for (const auto& i : s) {
      names.push_back(i.first.as<std::string>());
      std::string unit;
      if (i.second.IsMap() && i.second["unit"]) {
        unit = i.second["unit"].as<std::string>();
      } else if (i.second.IsMap()) {
        for (const char* k : {"mean", "rms", "max_abs", "max", "min"}) {
          if (i.second[k]) {
            try {
              unit = session.variable(i.second[k].as<std::string>()).unit;
            } catch (const Error&) {
            }
          }
        }
      }
      units.push_back(unit);
    }
  } catch (const YAML::Exception&) {
  }
  return names;
}

SessionOptions base_options(const Campaign& c) {
  SessionOptions o;
  o.duration_s = c.duration_s;
  o.clock = c.clock;
  o.controller = c.controller;
  o.controller_folder = c.controller_folder;
  o.monitor = false;
  o.record = "";
  return o;
}

std::string first_line(const std::string& s) { return s.substr(0, s.find('\n')); }

void check_seed_values(scenario::SectionReader& r, const YAML::Node& key, const Axis& a) {
  for (const auto& v : a.values) {
    char* end = nullptr;
    (void)std::strtoull(v.c_str(), &end, 10);
    if (v.empty() || *end != '\0' || v[0] == '-') r.error(key, "grid seed: '" + v + "' is not a seed (a whole number 0 or more)");
  }
}

void check_axis(scenario::SectionReader& r, const YAML::Node& key, const Axis& a, const Session& s, const Campaign& c,
                bool check_values) {
  if (a.name == "seed") return check_seed_values(r, key, a);
  try {
    (void)s.variable(a.name);
  } catch (const Error& e) {
    r.error(key, "grid parameter '" + a.name + "': " + first_line(e.what()));
    return;
  }
  if (!check_values) return;
  for (const auto& v : a.values) {
    auto o = base_options(c);
    o.sets = {a.name + "=" + v};
    try {
      (void)Session::open(c.scenario, o);
    } catch (const Error& e) {
      r.error(key, "grid parameter '" + a.name + "' value '" + v + "': " + first_line(e.what()));
    }
  }
}

void check_draw(scenario::SectionReader& r, const YAML::Node& key, const Draw& d, const Session& s, const Campaign& c,
                bool check_values) {
  try {
    const auto& info = s.variable(d.name);
    if (d.kind == Draw::Kind::uniform && (d.a < info.min || d.b > info.max)) {
      r.error(key, "random parameter '" + d.name + "': [" + std::to_string(d.a) + ", " + std::to_string(d.b) +
                       "] reaches outside its range [" + std::to_string(info.min) + ", " + std::to_string(info.max) + "]");
    }
    if (!check_values) return;
    // A value it may take, tried as a run would set it (a constant is refused).
    auto o = base_options(c);
    o.sets = {d.name + "=" + fmt::format("{:.17g}", d.a)};
    (void)Session::open(c.scenario, o);
  } catch (const Error& e) {
    r.error(key, "random parameter '" + d.name + "': " + first_line(e.what()));
  }
}

std::string listed(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : ", ") + n;
  return out.empty() ? "none" : out;
}

void check_metric(scenario::SectionReader& r, const YAML::Node& key, const Metric& m,
                  const std::vector<std::string>& scores, const run::RecordLayout& layout) {
  if (m.kind == Metric::Kind::score) {
    if (std::find(scores.begin(), scores.end(), m.source) == scores.end()) {
      r.error(key, "metric '" + m.name + "': the scenario has no score '" + m.source + "' (its score: " + listed(scores) + ")");
    }
    return;
  }
  const bool recorded = m.source == "time_s" ||
      std::any_of(layout.columns.begin(), layout.columns.end(), [&](const auto& col) { return col.name == m.source; });
  if (!recorded) {
    std::vector<std::string> names;
    for (const auto& col : layout.columns) names.push_back(col.name);
    r.error(key, "metric '" + m.name + "': '" + m.source + "' is not among the run's recorded variables (" + listed(names) + ")");
  }
}

YAML::Node key_of(const YAML::Node& section, const std::string& name) {
  for (const auto& i : section) {
    if (i.first.IsScalar() && i.first.Scalar() == name) return i.first;
  }
  return section;
}

}  // namespace

void check_against_scenario(scenario::SectionReader& r, const YAML::Node& root, Campaign& c, bool check_values) {
  // The scenario's own problems come as its own file:line diagnostics.
  auto session = Session::open(c.scenario, base_options(c));
  std::vector<std::string> units;
  const auto scores = score_names(c.scenario, session, units);
  for (const auto& a : c.grid) check_axis(r, key_of(root["grid"], a.name), a, session, c, check_values);
  for (const auto& d : c.random) check_draw(r, key_of(root["random"], d.name), d, session, c, check_values);
  if (!root["metrics"]) {
    for (const auto& s : scores) c.metrics.push_back({s, Metric::Kind::score, s, 0.0, 0.0, 1e300, {}, {}});
  }
  for (auto& m : c.metrics) {
    if (root["metrics"]) check_metric(r, key_of(root["metrics"], m.name), m, scores, session.layout());
    const auto at = std::find(scores.begin(), scores.end(), m.source);
    if (m.kind == Metric::Kind::score && at != scores.end()) m.unit = units[static_cast<std::size_t>(at - scores.begin())];
  }
  const YAML::Node pass = root["pass"];
  std::size_t i = 0;
  for (const auto& rule : c.rules) {
    const YAML::Node at = pass.IsSequence() ? pass[i++] : pass;
    const bool known = std::any_of(c.metrics.begin(), c.metrics.end(), [&](const Metric& m) { return m.name == rule.metric; });
    if (!known) {
      std::vector<std::string> names;
      for (const auto& m : c.metrics) names.push_back(m.name);
      r.error(at, "pass rule '" + rule.text + "': no metric '" + rule.metric + "' (metrics: " + listed(names) + ")");
    }
  }
}

}  // namespace cadmus::campaign
