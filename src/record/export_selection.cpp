#include "cadmus/record/export_selection.hpp"

#include "cadmus/error.hpp"
#include "cadmus/record/column_selection.hpp"
#include "cadmus/record/csv_rows.hpp"

namespace cadmus::record {

ExportPlan plan_export(const LogReader& log, const ExportSelection& selection) {
  const std::string context = "export of '" + log.file().string() + "'";
  if (selection.every == 0) {
    throw Error(ErrorCode::invalid_argument,
                context + ": every = 0: must keep every N-th record with N >= 1");
  }
  const auto& columns = log.header().layout.columns;
  ExportPlan plan;
  plan.positions.push_back(0);
  plan.names.emplace_back("time_s");
  plan.units.emplace_back("s");
  for (const std::size_t c : select_columns(columns, selection.variables, context)) {
    plan.positions.push_back(c + 1);
    plan.names.push_back(columns[c].name);
    plan.units.push_back(columns[c].unit);
  }
  for (std::size_t r = 0; r < log.record_count(); r += selection.every) plan.rows.push_back(r);
  return plan;
}

std::vector<std::string> event_texts(const LogReader& log) {
  std::vector<std::string> texts;
  for (const auto& e : log.events())
    texts.push_back(run::describe(e, log.header().layout, log.header().variables));
  return texts;
}

std::vector<std::string> events_by_row(const LogReader& log, const ExportPlan& plan) {
  CsvEventColumn column(log.header().layout, log.header().variables);
  for (const auto& e : log.events()) column.add(e);
  std::vector<std::string> rows(plan.rows.size());
  for (std::size_t i = 0; i < plan.rows.size(); ++i) rows[i] = column.take(log.record(plan.rows[i])[0]);
  return rows;
}

std::vector<double> planned_column(const LogReader& log, const ExportPlan& plan,
                                   std::size_t position) {
  std::vector<double> values;
  values.reserve(plan.rows.size());
  for (const std::size_t r : plan.rows) values.push_back(log.record(r)[position]);
  return values;
}

}  // namespace cadmus::record
