#include "section_reader.hpp"

#include <cmath>

#include <fmt/core.h>

#include "format_table.hpp"

namespace cadmus::scenario {

std::optional<VariableRef> variable_ref(const std::string& text, Location where) {
  VariableRef v{text, 0, where};
  const auto open = text.find('[');
  if (open == std::string::npos) return text.empty() ? std::nullopt : std::optional(v);
  const auto close = text.find(']', open);
  const std::string index = text.substr(open + 1, close == std::string::npos ? 0 : close - open - 1);
  if (open == 0 || close != text.size() - 1 || index.empty() ||
      index.find_first_not_of("0123456789") != std::string::npos) {
    return std::nullopt;
  }
  v.name = text.substr(0, open);
  v.element = std::stoul(index);
  v.indexed = true;
  return v;
}

void SectionReader::check_keys(const YAML::Node& map, std::string_view section,
                               const std::string& context, std::string_view variant) {
  check_fields(map, format::key_names(section, variant), context);
}

std::optional<VariableRef> SectionReader::variable(const YAML::Node& n, const std::string& what) {
  const auto text = scalar(n, what);
  if (!text) return std::nullopt;
  auto v = variable_ref(*text, at(n));
  if (!v) error(n, what + " '" + *text + "' must be a name or name[index]");
  return v;
}

std::optional<std::int64_t> SectionReader::integer(const YAML::Node& n, const std::string& what) {
  const auto v = number(n, what);
  if (!v) return std::nullopt;
  if (*v != std::floor(*v) || std::abs(*v) > 9007199254740992.0) {
    error(n, what + " must be a whole number, got " + n.Scalar());
    return std::nullopt;
  }
  return static_cast<std::int64_t>(*v);
}

std::optional<std::uint64_t> SectionReader::count(const YAML::Node& n, const std::string& what) {
  const auto v = integer(n, what);
  if (!v) return std::nullopt;
  if (*v < 0) {
    error(n, what + " must be a whole number from 0 to 2^53, got " + n.Scalar());
    return std::nullopt;
  }
  return static_cast<std::uint64_t>(*v);
}

bool SectionReader::seconds_in_range(const YAML::Node& n, const std::string& key, double value) {
  if (std::isfinite(value) && value >= 0.0 && value <= format::max_seconds) return true;
  error(n, fmt::format("{} must be a time from 0 to {}, got {}", key, format::max_seconds_text,
                       n.Scalar()));
  return false;
}

}  // namespace cadmus::scenario
