// What every section reader of scenario.yaml shares: the plant parser's YAML
// helpers (each problem at its line and column), plus variable names, whole
// numbers, choices, times in seconds and the key check against the format
// table (format_table.hpp).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "plantdef/yaml_reader.hpp"
#include "scenario_spec.hpp"

namespace cadmus::scenario {

// "name" or "name[3]"; nullopt for anything else ("name[", "name[x]").
std::optional<VariableRef> variable_ref(const std::string& text, Location where);

class SectionReader : public plantdef::YamlReader {
 public:
  using YamlReader::YamlReader;
  using YamlReader::diagnostics;

  // Unknown keys (with the nearest one of the section's) and duplicates.
  void check_keys(const YAML::Node& map, std::string_view section, const std::string& context,
                  std::string_view variant = {});
  std::optional<VariableRef> variable(const YAML::Node& n, const std::string& what);
  std::optional<std::int64_t> integer(const YAML::Node& n, const std::string& what);
  // A whole number 0 or more: a seed or a random stream (never wrapped to 2^64 - 1).
  std::optional<std::uint64_t> count(const YAML::Node& n, const std::string& what);
  // After a time's own check has passed: finite, not negative and at most
  // format::max_seconds, or an error naming `key`. False on an error.
  bool seconds_in_range(const YAML::Node& n, const std::string& key, double value);

  template <class T>
  void choose(const YAML::Node& n, const std::string& what,
              const std::vector<std::pair<std::string, T>>& options, T& out) {
    const auto text = scalar(n, what);
    if (!text) return;
    std::string names;
    for (const auto& [name, value] : options) {
      if (name == *text) {
        out = value;
        return;
      }
      names += (names.empty() ? "" : ", ") + name;
    }
    error(n, "unknown " + what + " '" + *text + "'; one of " + names);
  }
};

}  // namespace cadmus::scenario
