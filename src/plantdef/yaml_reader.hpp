// Reading YAML with every problem reported where it was written: the helpers
// both the plant and the scenario parsers use (node kinds, known fields with
// suggestions, numbers, the place a piece of C++ text starts).
#pragma once

#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "diagnostics.hpp"
#include "plant_spec.hpp"

namespace cadmus::plantdef {

struct YamlDocument {
  YAML::Node root;
  std::vector<std::string> lines;  // the raw text, for block scalars' columns
};

// nullopt (with the problem in `diagnostics`) when the file cannot be read or
// is not YAML; `what` names the kind of file in the message.
std::optional<YamlDocument> load_yaml(const std::filesystem::path& file, const std::string& what,
                                      Diagnostics& diagnostics);

// The same for text in memory (the diagnostics' file names where it stands for).
std::optional<YamlDocument> load_yaml_text(const std::string& text, Diagnostics& diagnostics);

class YamlReader {
 public:
  YamlReader(std::vector<std::string> lines, Diagnostics& d) : lines_(std::move(lines)), d_(d) {}

  static Location at(const YAML::Node& n) { return {n.Mark().line + 1, n.Mark().column + 1}; }
  void error(const YAML::Node& n, std::string message) { d_.error(at(n), std::move(message)); }

  // False for an empty node (an empty section) and, with an error, for a non-map.
  bool expect_map(const YAML::Node& n, const std::string& what);
  // Unknown fields (with the closest known one) and duplicate fields.
  void check_fields(const YAML::Node& map, const std::vector<std::string>& allowed,
                    const std::string& context);
  std::optional<std::string> scalar(const YAML::Node& n, const std::string& what);
  // User C++ text and where its first character is in the file.
  Code code(const YAML::Node& n, const std::string& what);
  // A finite double, or +-infinity written as YAML's .inf.
  std::optional<double> number(const YAML::Node& n, const std::string& what);
  std::optional<int> positive_integer(const YAML::Node& n, const std::string& what);

 protected:
  Diagnostics& diagnostics() { return d_; }

 private:
  std::vector<std::string> lines_;
  Diagnostics& d_;
};

}  // namespace cadmus::plantdef
