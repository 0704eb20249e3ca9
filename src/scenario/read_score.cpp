// `score:` figures over the run, `name: {KIND: variable, from, until, threshold, unit}`.
#include "section_readers.hpp"

namespace cadmus::scenario {
namespace {

const std::vector<std::pair<std::string, ScoreKind>> kinds = {
    {"mean", ScoreKind::mean},       {"rms", ScoreKind::rms},
    {"max_abs", ScoreKind::max_abs}, {"max", ScoreKind::max},
    {"min", ScoreKind::min},         {"fraction_above", ScoreKind::fraction_above},
    {"fraction_below", ScoreKind::fraction_below}};

// Exactly one KIND: the variable it measures.
bool kind(SectionReader& r, const YAML::Node& value, ScoreSpec& sc) {
  int found = 0;
  for (const auto& [word, k] : kinds) {
    if (const auto v = value[word]) {
      ++found;
      sc.kind = k;
      if (auto ref = r.variable(v, "a scored variable")) sc.variable = *ref;
    }
  }
  if (found == 1) return true;
  r.error(value, "score '" + sc.name + "' needs exactly one of mean, rms, max_abs, max, min, "
                 "fraction_above, fraction_below: the variable it measures");
  return false;
}

void window(SectionReader& r, const YAML::Node& value, ScoreSpec& sc) {
  const bool fraction = sc.kind == ScoreKind::fraction_above || sc.kind == ScoreKind::fraction_below;
  if (const auto t = value["threshold"]) {
    sc.threshold = r.number(t, "score threshold").value_or(0.0);
    if (!fraction) r.error(t, "a threshold belongs to fraction_above or fraction_below only");
  } else if (fraction) {
    r.error(value, "score '" + sc.name + "' needs 'threshold', the level it counts against");
  }
  if (const auto f = value["from"]) sc.from_s = r.number(f, "score from").value_or(0.0);
  if (const auto u = value["until"]) {
    sc.until_s = r.number(u, "score until").value_or(sc.until_s);
    if (!(sc.until_s > sc.from_s)) r.error(u, "score until must be after from");
  }
  if (const auto u = value["unit"]) sc.unit = r.scalar(u, "score unit").value_or("");
}

std::optional<ScoreSpec> item(SectionReader& r, const YAML::Node& key, const YAML::Node& value) {
  ScoreSpec sc;
  sc.where = SectionReader::at(key);
  sc.name = r.scalar(key, "a score name").value_or("");
  if (!r.expect_map(value, "score '" + sc.name + "'")) return std::nullopt;
  r.check_keys(value, "score", "score '" + sc.name + "'");
  if (!kind(r, value, sc)) return std::nullopt;
  window(r, value, sc);
  return sc;
}

}  // namespace

void read_score(SectionReader& r, const YAML::Node& n, std::vector<ScoreSpec>& out) {
  if (!r.expect_map(n, "score")) return;
  for (const auto& i : n) {
    if (auto sc = item(r, i.first, i.second)) out.push_back(*sc);
  }
}

}  // namespace cadmus::scenario
