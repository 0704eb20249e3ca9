#include "cadmus/record/column_selection.hpp"

#include <algorithm>

#include "cadmus/error.hpp"

namespace cadmus::record {

namespace {

bool is_element_of(std::string_view column, std::string_view base) {
  return column.size() > base.size() + 2 && column.starts_with(base) &&
         column[base.size()] == '[' && column.back() == ']';
}

std::string recorded_names(std::span<const run::RecordColumnInfo> columns) {
  std::string list;
  for (const auto& c : columns) list += (list.empty() ? "" : ", ") + c.name;
  return list.empty() ? "none" : list;
}

}  // namespace

std::vector<std::size_t> select_columns(std::span<const run::RecordColumnInfo> columns,
                                        std::span<const std::string> names,
                                        std::string_view context) {
  std::vector<std::size_t> chosen;
  if (names.empty()) {
    for (std::size_t i = 0; i < columns.size(); ++i) chosen.push_back(i);
    return chosen;
  }
  for (const std::string& name : names) {
    std::vector<std::size_t> matches;
    for (std::size_t i = 0; i < columns.size(); ++i) {
      if (columns[i].name == name) matches.assign(1, i);
    }
    if (matches.empty()) {
      for (std::size_t i = 0; i < columns.size(); ++i)
        if (is_element_of(columns[i].name, name)) matches.push_back(i);
    }
    if (matches.empty()) {
      throw Error(ErrorCode::invalid_argument, std::string(context) + ": unknown variable '" +
                                                   name +
                                                   "' (recorded: " + recorded_names(columns) + ")");
    }
    for (const std::size_t m : matches) {
      if (std::find(chosen.begin(), chosen.end(), m) != chosen.end()) {
        throw Error(ErrorCode::invalid_argument, std::string(context) + ": variable '" +
                                                     columns[m].name + "' is asked for twice");
      }
      chosen.push_back(m);
    }
  }
  return chosen;
}

std::vector<std::string> split_names(std::string_view list) {
  std::vector<std::string> names;
  std::size_t start = 0;
  while (start <= list.size()) {
    const std::size_t comma = std::min(list.find(',', start), list.size());
    std::string_view piece = list.substr(start, comma - start);
    while (!piece.empty() && piece.front() == ' ') piece.remove_prefix(1);
    while (!piece.empty() && piece.back() == ' ') piece.remove_suffix(1);
    if (!piece.empty()) names.emplace_back(piece);
    start = comma + 1;
  }
  return names;
}

}  // namespace cadmus::record
