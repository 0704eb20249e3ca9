// The one CSV text a recording has (docs/recording.md "CSV"): the live CSV a
// run writes as it goes and `cadmus export --format csv` of that run's log are
// made by these same functions, so that the two are the same bytes.
#pragma once

#include <cstddef>
#include <deque>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "cadmus/plant/plant.hpp"
#include "cadmus/run/record_sink.hpp"

namespace cadmus::record {

struct CsvFormat {
  char delimiter = ',';  // not the decimal separator, a letter, a digit, + - . " or a newline
  char decimal = '.';    // '.' or ','
};

// Throws cadmus::Error naming the separator that cannot be read back.
void check_csv_format(const CsvFormat& format);

// RFC 4180: a text holding the delimiter, a quote or a line break is quoted,
// its quotes doubled; any other text is written as it is.
void append_csv_field(std::string& line, std::string_view text, char delimiter);

// `names` (time_s first) and a last column "event", then "\n".
void append_csv_header(std::string& line, std::span<const std::string> names,
                       const CsvFormat& format);

// One row: record[positions[i]] for each i, then the event cell, then "\n".
// Position 0 is time_s, written with 15 significant digits (k h shows as the
// decimal it stands for); every other value is the shortest text that reads
// back to the same double; NaN and infinities are nan, inf, -inf.
void append_csv_row(std::string& line, std::span<const double> record,
                    std::span<const std::size_t> positions, std::string_view event,
                    const CsvFormat& format);

// Which row's event cell shows which event: an event applied before step s is
// on the first row whose time is at least (s + 1) h (a row at time t ends step
// t / h - 1), after the previous row's; several are joined by "; ". Events are
// added in the order they were applied.
class CsvEventColumn {
 public:
  CsvEventColumn(run::RecordLayout layout, std::vector<plant::VariableInfo> variables);
  void add(const run::EventRecord& event);
  // The cell of the row at `time_s`: the texts (run::describe) of the events
  // added and due by then, which are then taken out. Empty when there are none.
  [[nodiscard]] std::string take(double time_s);

 private:
  run::RecordLayout layout_;
  std::vector<plant::VariableInfo> variables_;
  std::deque<run::EventRecord> pending_;
};

}  // namespace cadmus::record
