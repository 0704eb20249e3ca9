// What an export takes from a log (thesis sections 4.3.3 and 6.3.1: a choice of variables,
// for other tools): some or all recorded columns, every N-th record.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "cadmus/record/log_reader.hpp"

namespace cadmus::record {

struct ExportSelection {
  std::vector<std::string> variables;  // as select_columns takes them; empty: all
  std::uint64_t every = 1;             // the log's 1st, (every+1)-th, ... record
};

// The columns and rows an export writes, resolved against one log.
struct ExportPlan {
  std::vector<std::size_t> positions;  // in a record: 0 (time_s) first, then column c at c + 1
  std::vector<std::string> names;      // "time_s", then the recorded names, same order
  std::vector<std::string> units;      // "s", then the recorded units
  std::vector<std::size_t> rows;       // record indices
};

// Throws cadmus::Error naming the log for an unknown variable or every == 0.
[[nodiscard]] ExportPlan plan_export(const LogReader& log, const ExportSelection& selection);

// The text of each of the log's events (run::describe: "set b = 0.012", or
// the scenario event's own text), in the log's order.
[[nodiscard]] std::vector<std::string> event_texts(const LogReader& log);

// For each planned row, the texts of the events applied before the step that
// row ends and after the previous planned row's, joined by "; ". An event
// after the last planned row is in no row.
[[nodiscard]] std::vector<std::string> events_by_row(const LogReader& log, const ExportPlan& plan);

// One output column: the values at `position` of the planned rows.
[[nodiscard]] std::vector<double> planned_column(const LogReader& log, const ExportPlan& plan,
                                                 std::size_t position);

}  // namespace cadmus::record
