// `grid:` (name: [values...], every combination) and `random:` (name:
// {uniform: [low, high]} or {normal: [mean, sd]}, drawn per run).
#include <cmath>

#include "campaign_reader.hpp"

namespace cadmus::campaign {
namespace {

bool taken(const Campaign& c, const std::string& name) {
  for (const auto& a : c.grid) if (a.name == name) return true;
  for (const auto& d : c.random) if (d.name == name) return true;
  return false;
}

// A name as `--set` takes it ("kp", "taps[2]") or `seed`.
std::optional<std::string> parameter_name(scenario::SectionReader& r, const YAML::Node& key, const Campaign& c,
                                          const std::string& section) {
  const auto name = r.scalar(key, "a " + section + " parameter");
  if (!name) return std::nullopt;
  if (*name != "seed" && !scenario::variable_ref(*name, {}).has_value()) {
    r.error(key, section + " parameter '" + *name + "' is not a variable name (name or name[i])");
    return std::nullopt;
  }
  if (taken(c, *name)) {
    r.error(key, section + " parameter '" + *name + "' is given twice (grid and random together)");
    return std::nullopt;
  }
  return name;
}

}  // namespace

void read_grid(scenario::SectionReader& r, const YAML::Node& n, Campaign& c) {
  if (!n.IsMap() || n.size() == 0) {
    r.error(n, "grid is empty: give each parameter its list of values (name: [v1, v2]), or leave grid out");
    return;
  }
  for (const auto& item : n) {
    const auto name = parameter_name(r, item.first, c, "grid");
    if (!name) continue;
    Axis a{*name, {}, place(item.first)};
    const YAML::Node& values = item.second;
    if (values.IsScalar()) {
      a.values.push_back(values.Scalar());
    } else if (values.IsSequence()) {
      for (const auto& v : values) {
        if (auto s = r.scalar(v, "a value of grid parameter '" + *name + "'")) a.values.push_back(*s);
      }
    }
    if (a.values.empty()) {
      r.error(values.IsNull() ? item.first : values, "grid parameter '" + *name + "' has no values");
      continue;
    }
    c.grid.push_back(std::move(a));
  }
}

void read_random(scenario::SectionReader& r, const YAML::Node& n, Campaign& c) {
  if (!n.IsMap() || n.size() == 0) {
    r.error(n, "random is empty: give each parameter its distribution ({uniform: [low, high]}), or leave it out");
    return;
  }
  if (!c.seed) r.error(n, "random draws need a campaign 'seed' to draw from");
  for (const auto& item : n) {
    const auto name = parameter_name(r, item.first, c, "random");
    if (!name) continue;
    if (*name == "seed") {
      r.error(item.first, "the seed is not drawn: each run's seed follows from the campaign seed");
      continue;
    }
    const std::string what = "random parameter '" + *name + "'";
    const YAML::Node& spec = item.second;
    if (!r.expect_map(spec, what)) {
      if (spec.IsNull()) r.error(item.first, what + " needs a distribution: {uniform: [low, high]} or {normal: [mean, sd]}");
      continue;
    }
    r.check_fields(spec, {"uniform", "normal"}, what);
    Draw d{*name, Draw::Kind::uniform, 0.0, 0.0, place(item.first)};
    YAML::Node pair;
    if (spec["uniform"]) {
      pair = spec["uniform"];
    } else if (spec["normal"]) {
      pair = spec["normal"];
      d.kind = Draw::Kind::normal;
    }
    if (spec.size() != 1 || !pair || !pair.IsSequence() || pair.size() != 2) {
      r.error(pair ? pair : spec, what + " needs exactly one of {uniform: [low, high]}, {normal: [mean, sd]}");
      continue;
    }
    const auto a = r.number(pair[0], what), b = r.number(pair[1], what);
    if (!a || !b) continue;
    if (!std::isfinite(*a) || !std::isfinite(*b)) {
      r.error(pair, what + ": the bounds must be finite");
    } else if (d.kind == Draw::Kind::uniform && !(*b > *a)) {
      r.error(pair, what + ": uniform [low, high] needs high > low");
    } else if (d.kind == Draw::Kind::normal && !(*b >= 0.0)) {
      r.error(pair, what + ": normal [mean, sd] needs sd >= 0");
    }
    d.a = *a;
    d.b = *b;
    c.random.push_back(d);
  }
}

}  // namespace cadmus::campaign
