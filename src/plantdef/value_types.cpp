#include "value_types.hpp"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <utility>

namespace cadmus::plantdef {
namespace {

using plant::Type;

struct TypeRow {
  Type type;
  std::string_view yaml;
  std::string_view cpp;
  double min;
  double max;
};

constexpr TypeRow rows[] = {
    {Type::f32, "float", "float", -std::numeric_limits<float>::max(),
     std::numeric_limits<float>::max()},
    {Type::f64, "double", "double", -std::numeric_limits<double>::max(),
     std::numeric_limits<double>::max()},
    {Type::i8, "int8", "std::int8_t", -128.0, 127.0},
    {Type::i16, "int16", "std::int16_t", -32768.0, 32767.0},
    {Type::i32, "int32", "std::int32_t", -2147483648.0, 2147483647.0},
    {Type::i64, "int64", "std::int64_t", -9223372036854775808.0, 9223372036854775807.0},
    {Type::u8, "uint8", "std::uint8_t", 0.0, 255.0},
    {Type::u16, "uint16", "std::uint16_t", 0.0, 65535.0},
    {Type::u32, "uint32", "std::uint32_t", 0.0, 4294967295.0},
    {Type::u64, "uint64", "std::uint64_t", 0.0, 18446744073709551615.0},
};

const TypeRow& row(Type t) {
  for (const auto& r : rows)
    if (r.type == t) return r;
  return rows[1];
}

std::string number_text(double v) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.17g", v);
  return buffer;
}

}  // namespace

std::optional<plant::Type> parse_type(std::string_view name) {
  for (const auto& r : rows)
    if (r.yaml == name) return r.type;
  return std::nullopt;
}

std::vector<std::string> type_names() {
  std::vector<std::string> names;
  for (const auto& r : rows) names.emplace_back(r.yaml);
  return names;
}

std::string type_alias(std::string_view name) {
  // Spellings of numpy, Modelica, FMI, Rust, C and Python that name a type of the table.
  static constexpr std::pair<std::string_view, std::string_view> aliases[] = {
      {"float64", "double"}, {"f64", "double"}, {"real", "double"}, {"Real", "double"}, {"Float64", "double"},
      {"float32", "float"},  {"f32", "float"},  {"Float32", "float"}, {"single", "float"},
      {"int", "int32"},      {"Integer", "int32"}, {"long", "int64"}, {"short", "int16"}, {"char", "int8"},
      {"i8", "int8"},        {"i16", "int16"}, {"i32", "int32"},   {"i64", "int64"},
      {"u8", "uint8"},       {"u16", "uint16"}, {"u32", "uint32"}, {"u64", "uint64"},
      {"unsigned", "uint32"}, {"bool", "uint8"}, {"boolean", "uint8"}, {"Boolean", "uint8"}};
  for (const auto& [alias, type] : aliases)
    if (alias == name) return std::string(type);
  return {};
}

std::string_view cpp_type(plant::Type type) { return row(type).cpp; }

bool is_integer(plant::Type type) { return type != Type::f32 && type != Type::f64; }

std::optional<double> parse_value(std::string_view text, plant::Type type, std::string& problem) {
  const std::string s(text);
  const TypeRow& r = row(type);
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(s.c_str(), &end);
  if (s.empty() || end != s.c_str() + s.size()) {
    problem = "'" + s + "' is not a number";
    return std::nullopt;
  }
  if (!std::isfinite(v) || errno == ERANGE) {
    problem = "'" + s + "' is not a finite " + std::string(r.yaml);
    return std::nullopt;
  }
  if (is_integer(type) && v != std::floor(v)) {
    problem = s + " is not an integer, as " + std::string(r.yaml) + " requires";
    return std::nullopt;
  }
  if (is_integer(type) && std::abs(v) > 9007199254740992.0) {
    problem = s + " is beyond 2^53, where a plant file's integers stop being exact";
    return std::nullopt;
  }
  if (v < r.min || v > r.max) {
    problem = s + " is out of range for " + std::string(r.yaml) + " (" + number_text(r.min) +
              " to " + number_text(r.max) + ")";
    return std::nullopt;
  }
  return v;
}

std::string cpp_literal(double value, plant::Type type) {
  char buffer[64];
  switch (type) {
    case Type::f32:
      std::snprintf(buffer, sizeof buffer, "%af", static_cast<double>(static_cast<float>(value)));
      return buffer;
    case Type::f64:
      std::snprintf(buffer, sizeof buffer, "%a", value);
      return buffer;
    default:
      break;
  }
  if (value < 0) {
    std::snprintf(buffer, sizeof buffer, "(%lldLL)", static_cast<long long>(value));
  } else {
    std::snprintf(buffer, sizeof buffer, "%lluULL", static_cast<unsigned long long>(value));
  }
  return std::string("static_cast<") + std::string(cpp_type(type)) + ">(" + buffer + ")";
}

}  // namespace cadmus::plantdef
