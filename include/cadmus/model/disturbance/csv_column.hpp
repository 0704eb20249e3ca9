// A disturbance read from one column of a delimited text file (thesis section 6.3.1,
// "a pre-recorded file"; section 9's recordings use a chosen delimiter and decimal sign).
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>
#include <variant>
#include <vector>

#include "cadmus/model/disturbance/recorded_source.hpp"

namespace cadmus::model {

// A column by its header name, or by its zero-based index.
using CsvColumn = std::variant<std::string, std::size_t>;

// Cells are plain numbers (surrounding spaces and one pair of double quotes
// are stripped); quoted cells containing the delimiter are not supported.
// Blank lines are skipped. Line ends may be \n or \r\n.
struct CsvFormat {
  bool has_header = true;        // the first non-blank line names the columns
  char delimiter = ',';          // ';' or '\t' are common alternatives
  char decimal_separator = '.';  // ',' for files written with a decimal comma
};

// Every data row's value in the column, in file order. Throws cadmus::Error
// naming the file for: a file that cannot be read, an unknown or duplicated
// column name, a name without a header row, an index beyond the header, a row
// too short for the column (line), a cell that is not a finite number (line,
// column and cell text), no data rows, or a delimiter equal to the decimal sign.
[[nodiscard]] std::vector<double> read_csv_column(const std::filesystem::path& path,
                                                  const CsvColumn& column,
                                                  const CsvFormat& format = {});

// A recorded source over a window of the column; the window's errors are
// those of RecordedSource.
[[nodiscard]] RecordedSource load_csv_source(const std::filesystem::path& path,
                                             const CsvColumn& column, const CsvFormat& format,
                                             const RecordWindow& window, double step_s);

}  // namespace cadmus::model
