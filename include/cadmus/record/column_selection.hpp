// Which recorded columns a recording or an export keeps (thesis sections 4.3.3 and 6.3.1:
// recording with a choice of variables), chosen by name.
#pragma once

#include <cstddef>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "cadmus/run/record_sink.hpp"

namespace cadmus::record {

// Indices into `columns` of the named ones, in the order named. A name is a
// column's name ("taps[2]") or an array's base name ("taps": every element,
// in order). No names: every column. Throws cadmus::Error
// "<context>: unknown variable 'x' (recorded: a, b, ...)", or naming a
// variable asked for twice.
[[nodiscard]] std::vector<std::size_t> select_columns(
    std::span<const run::RecordColumnInfo> columns, std::span<const std::string> names,
    std::string_view context);

// "a,b , c" -> {"a", "b", "c"}; empty pieces are dropped.
[[nodiscard]] std::vector<std::string> split_names(std::string_view list);

}  // namespace cadmus::record
