// The value types a plant file may declare (float, double, 8- to 64-bit
// signed and unsigned integers) and the check that a literal fits its type.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "cadmus/plant/plant.hpp"

namespace cadmus::plantdef {

std::optional<plant::Type> parse_type(std::string_view name);
std::vector<std::string> type_names();
// The plant-file name of a type spelt as other languages spell it (float64 ->
// double, int -> int32, bool -> uint8, ...); empty when `name` is none of them.
std::string type_alias(std::string_view name);
// The C++ spelling used in generated code (double, std::int16_t, ...).
std::string_view cpp_type(plant::Type type);
bool is_integer(plant::Type type);

// Parses a YAML scalar as a value of `type`. On failure returns nullopt and
// sets `problem` to a message such as "300 is out of range for int8 (-128 to 127)".
std::optional<double> parse_value(std::string_view text, plant::Type type, std::string& problem);

// A C++ literal of `type` that reproduces `value` exactly (hex floats for
// floating types, so no digit is lost between the file and the plant).
std::string cpp_literal(double value, plant::Type type);

}  // namespace cadmus::plantdef
