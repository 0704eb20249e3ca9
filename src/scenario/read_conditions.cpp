// Conditions, "omega > 800" or "theta[1] <= -0.5": stop_when, finish_when and events' when.
#include <cmath>
#include <cstdlib>

#include "section_readers.hpp"

namespace cadmus::scenario {
namespace {

std::string trim(std::string s) {
  s.erase(0, s.find_first_not_of(' '));
  s.erase(s.find_last_not_of(' ') + 1);
  return s;
}

// The text split at `op` into a variable and a finite number; nullopt when it does not read so.
std::optional<Condition> split(const std::string& text, const std::string& op, std::size_t pos, Location where) {
  const auto name = variable_ref(trim(text.substr(0, pos)), where);
  const std::string value_text = trim(text.substr(pos + op.size()));
  char* end = nullptr;
  const double value = std::strtod(value_text.c_str(), &end);
  if (!name || value_text.empty() || *end != '\0' || !std::isfinite(value)) return std::nullopt;
  Condition c;
  c.variable = *name;
  c.value = value;
  c.text = text;
  return c;
}

}  // namespace

std::optional<Condition> read_condition(SectionReader& r, const YAML::Node& n, const std::string& what) {
  const auto text = r.scalar(n, what);
  if (!text) return std::nullopt;
  static const std::vector<std::pair<std::string, Comparison>> ops = {
      {"<=", Comparison::less_equal}, {">=", Comparison::greater_equal}, {"==", Comparison::equal},
      {"!=", Comparison::not_equal},  {"<", Comparison::less},           {">", Comparison::greater}};
  for (const auto& [op, comparison] : ops) {
    const auto pos = text->find(op);
    if (pos == std::string::npos) continue;
    auto c = split(*text, op, pos, SectionReader::at(n));
    if (!c) break;  // the first operator found decides how the text reads
    c->comparison = comparison;
    return c;
  }
  r.error(n, what + " '" + *text + "' must read 'name OP number' with OP one of < <= > >= == !=");
  return std::nullopt;
}

// One condition or a list of them.
void read_conditions(SectionReader& r, const YAML::Node& n, const std::string& what,
                     std::vector<Condition>& out) {
  if (n.IsSequence()) {
    for (const auto& c : n) {
      if (auto cond = read_condition(r, c, what)) out.push_back(*cond);
    }
  } else if (auto cond = read_condition(r, n, what)) {
    out.push_back(*cond);
  }
}

}  // namespace cadmus::scenario
