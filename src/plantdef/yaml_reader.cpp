#include "yaml_reader.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <set>
#include <sstream>

#include "names.hpp"
#include "value_types.hpp"

namespace cadmus::plantdef {
namespace {

std::vector<std::string> read_lines(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

}  // namespace

std::optional<YamlDocument> load_yaml(const std::filesystem::path& file, const std::string& what,
                                      Diagnostics& diagnostics) {
  std::ifstream probe(file);
  if (!probe) {
    diagnostics.error({0, 0}, "cannot open " + what);
    return std::nullopt;
  }
  YamlDocument document;
  try {
    document.root = YAML::LoadFile(file.string());
  } catch (const YAML::Exception& e) {
    diagnostics.error({e.mark.line + 1, e.mark.column + 1}, "not valid YAML: " + e.msg);
    return std::nullopt;
  }
  document.lines = read_lines(file);
  return document;
}

std::optional<YamlDocument> load_yaml_text(const std::string& text, Diagnostics& diagnostics) {
  YamlDocument document;
  try {
    document.root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    diagnostics.error({e.mark.line + 1, e.mark.column + 1}, "not valid YAML: " + e.msg);
    return std::nullopt;
  }
  std::stringstream lines(text);
  for (std::string line; std::getline(lines, line);) document.lines.push_back(line);
  return document;
}

bool YamlReader::expect_map(const YAML::Node& n, const std::string& what) {
  if (n.IsNull()) return false;  // an empty section
  if (!n.IsMap()) {
    error(n, what + " must be a mapping of name: value");
    return false;
  }
  return true;
}

void YamlReader::check_fields(const YAML::Node& map, const std::vector<std::string>& allowed,
                          const std::string& context) {
  std::set<std::string> seen;
  for (auto it = map.begin(); it != map.end(); ++it) {
    const auto key = it->first.Scalar();
    if (!seen.insert(key).second) {
      error(it->first, "duplicate field '" + key + "' in " + context);
      continue;
    }
    if (std::find(allowed.begin(), allowed.end(), key) != allowed.end()) continue;
    std::string message = "unknown field '" + key + "' in " + context;
    if (const auto hint = closest(key, allowed); !hint.empty()) {
      message += " (did you mean '" + hint + "'?)";
    }
    error(it->first, message);
  }
}

std::optional<std::string> YamlReader::scalar(const YAML::Node& n, const std::string& what) {
  if (!n.IsScalar()) {
    error(n, "type mismatch: " + what + " must be a single value, not a " +
                 (n.IsMap() ? "mapping" : n.IsSequence() ? "list" : "null"));
    return std::nullopt;
  }
  return n.Scalar();
}

// Where the user's C++ text starts: block scalars (| or >) start on the next
// line at the block's indentation; quoted ones one column after the quote.
Code YamlReader::code(const YAML::Node& n, const std::string& what) {
  Code c;
  c.where = at(n);
  if (n.IsNull()) {
    c.present = true;  // "key:" with nothing after it: an empty equation
    return c;
  }
  const auto text = scalar(n, what);
  if (!text) return c;
  c.text = *text;
  c.present = true;
  const std::size_t line0 = static_cast<std::size_t>(n.Mark().line);
  const std::size_t col0 = static_cast<std::size_t>(n.Mark().column);
  const char first = line0 < lines_.size() && col0 < lines_[line0].size() ? lines_[line0][col0] : 0;
  if (first == '|' || first == '>') {
    for (std::size_t l = line0 + 1; l < lines_.size(); ++l) {
      const auto indent = lines_[l].find_first_not_of(' ');
      if (indent == std::string::npos) continue;
      c.where = {static_cast<int>(l) + 1, static_cast<int>(indent) + 1};
      break;
    }
  } else if (first == '"' || first == '\'') {
    c.where.column += 1;
  }
  return c;
}

std::optional<double> YamlReader::number(const YAML::Node& n, const std::string& what) {
  const auto text = scalar(n, what);
  if (!text) return std::nullopt;
  if (*text == ".inf" || *text == ".Inf" || *text == "+.inf") {
    return std::numeric_limits<double>::infinity();
  }
  if (*text == "-.inf" || *text == "-.Inf") return -std::numeric_limits<double>::infinity();
  std::string problem;
  const auto v = parse_value(*text, plant::Type::f64, problem);
  if (!v) error(n, "bad value for " + what + ": " + problem);
  return v;
}

std::optional<int> YamlReader::positive_integer(const YAML::Node& n, const std::string& what) {
  const auto text = scalar(n, what);
  if (!text) return std::nullopt;
  std::string problem;
  const auto v = parse_value(*text, plant::Type::i32, problem);
  if (!v || *v < 1) {
    error(n, what + " must be a positive integer, got '" + *text + "'");
    return std::nullopt;
  }
  return static_cast<int>(*v);
}

}  // namespace cadmus::plantdef
