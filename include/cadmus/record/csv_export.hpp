// A log exported as CSV for spreadsheets and scripts (thesis sections 4.3.3 and 6.3.1: choice
// of variables, delimiter and decimal separator; docs/recording.md).
#pragma once

#include <filesystem>

#include "cadmus/record/export_selection.hpp"
#include "cadmus/record/log_reader.hpp"

namespace cadmus::record {

struct CsvFormat {
  char delimiter = ',';  // not the decimal separator, a letter, a digit, + - . " or a newline
  char decimal = '.';    // '.' or ','
};

// Header row "time_s<d>name<d>...", then one row a selected record; when the
// log has events, a last column "event" with events_by_row(). time_s is
// written with 15 significant digits (k h shows as the decimal it stands for),
// every other value as the shortest text that reads back to the same double;
// NaN and infinities as nan, inf, -inf. Returns the rows written. Throws
// cadmus::Error naming the option for a bad format, naming the file when it
// cannot be written.
std::size_t export_csv(const LogReader& log, const std::filesystem::path& out,
                       const ExportSelection& selection, const CsvFormat& format = {});

}  // namespace cadmus::record
