// A log exported as CSV for spreadsheets and scripts (thesis sections 4.3.3 and 6.3.1: choice
// of variables, delimiter and decimal separator; docs/recording.md).
#pragma once

#include <filesystem>

#include "cadmus/record/csv_rows.hpp"
#include "cadmus/record/export_selection.hpp"
#include "cadmus/record/log_reader.hpp"

namespace cadmus::record {

// Header row "time_s<d>name<d>...<d>event", then one row a selected record,
// its last cell events_by_row()'s, all made by csv_rows.hpp: with the default
// format and selection, the same bytes as the live CSV the run wrote (a
// Recording to a .csv). Returns the rows written. Throws
// cadmus::Error naming the option for a bad format, naming the file when it
// cannot be written.
std::size_t export_csv(const LogReader& log, const std::filesystem::path& out,
                       const ExportSelection& selection, const CsvFormat& format = {});

}  // namespace cadmus::record
