// `metrics:` (name: score, name: {score: NAME}, or name: {KIND: variable,
// from, until, threshold} with the kinds of the scenario's `score:` section
// plus `final`) and `pass:` (rules in the scenario's condition form).
#include "campaign_reader.hpp"
#include "scenario/section_readers.hpp"

namespace cadmus::campaign {
namespace {

using K = Metric::Kind;
const std::vector<std::pair<std::string, K>> kinds = {
    {"score", K::score},     {"mean", K::mean},         {"rms", K::rms},
    {"max_abs", K::max_abs}, {"max", K::max},           {"min", K::min},
    {"fraction_above", K::fraction_above}, {"fraction_below", K::fraction_below}, {"final", K::final_value}};

bool read_kind(scenario::SectionReader& r, const YAML::Node& spec, Metric& m) {
  int found = 0;
  for (const auto& [word, k] : kinds) {
    if (const auto v = spec[word]) {
      ++found;
      m.kind = k;
      m.source = r.scalar(v, "metric '" + m.name + "' " + word).value_or("");
    }
  }
  if (found == 1) return true;
  r.error(spec, "metric '" + m.name + "' needs exactly one of score, mean, rms, max_abs, max, min, "
                "fraction_above, fraction_below, final: the score or the recorded variable it takes");
  return false;
}

void read_window(scenario::SectionReader& r, const YAML::Node& spec, Metric& m) {
  const bool fraction = m.kind == K::fraction_above || m.kind == K::fraction_below;
  if (const auto t = spec["threshold"]) {
    m.threshold = r.number(t, "metric threshold").value_or(0.0);
    if (!fraction) r.error(t, "a threshold belongs to fraction_above or fraction_below only");
  } else if (fraction) {
    r.error(spec, "metric '" + m.name + "' needs 'threshold', the level it counts against");
  }
  if (m.kind == K::score && (spec["from"] || spec["until"])) {
    r.error(spec, "metric '" + m.name + "': a score's window is the scenario's (from and until belong there)");
  }
  if (const auto f = spec["from"]) m.from_s = r.number(f, "metric from").value_or(0.0);
  if (const auto u = spec["until"]) {
    m.until_s = r.number(u, "metric until").value_or(m.until_s);
    if (!(m.until_s > m.from_s)) r.error(u, "metric until must be after from");
  }
}

}  // namespace

void read_metrics(scenario::SectionReader& r, const YAML::Node& n, Campaign& c) {
  if (!n.IsMap() || n.size() == 0) {
    r.error(n, "metrics is empty: name each figure to collect, or leave metrics out for the scenario's score");
    return;
  }
  for (const auto& item : n) {
    Metric m;
    m.name = r.scalar(item.first, "a metric name").value_or("");
    m.where = place(item.first);
    if (m.name.empty()) continue;
    if (!scenario::variable_ref(m.name, {}) || m.name.find('[') != std::string::npos) {
      r.error(item.first, "metric name '" + m.name + "' must be a plain name (letters, digits, _), as rules name it");
      continue;
    }
    const YAML::Node& spec = item.second;
    if (spec.IsScalar() && spec.Scalar() == "score") {
      m.kind = K::score;
      m.source = m.name;
    } else {
      if (!spec.IsMap()) {
        r.error(item.first.IsNull() ? item.first : spec, "metric '" + m.name + "' must be 'score' or a map such as {max_abs: error, from: 0.5}");
        continue;
      }
      std::vector<std::string> allowed = {"from", "until", "threshold"};
      for (const auto& k : kinds) allowed.push_back(k.first);
      r.check_fields(spec, allowed, "metric '" + m.name + "'");
      if (!read_kind(r, spec, m)) continue;
      read_window(r, spec, m);
    }
    c.metrics.push_back(m);
  }
}

void read_rules(scenario::SectionReader& r, const YAML::Node& n, Campaign& c) {
  std::vector<YAML::Node> items;
  if (n.IsSequence()) {
    for (const auto& i : n) items.push_back(i);
  } else {
    items.push_back(n);
  }
  for (const auto& item : items) {
    const auto cond = scenario::read_condition(r, item, "pass rule");
    if (!cond) continue;
    Rule rule;
    rule.metric = cond->variable.text();
    rule.value = cond->value;
    rule.text = cond->text;
    rule.where = place(item);
    using C = scenario::Comparison;
    switch (cond->comparison) {
      case C::less: rule.op = Rule::Op::less; break;
      case C::less_equal: rule.op = Rule::Op::less_equal; break;
      case C::greater: rule.op = Rule::Op::greater; break;
      case C::greater_equal: rule.op = Rule::Op::greater_equal; break;
      case C::equal: rule.op = Rule::Op::equal; break;
      case C::not_equal: rule.op = Rule::Op::not_equal; break;
    }
    c.rules.push_back(rule);
  }
}

}  // namespace cadmus::campaign
