// One column of a delimited text file as a disturbance record (csv_column.hpp).
#include <charconv>
#include <cmath>
#include <fstream>
#include <iterator>
#include <optional>
#include <string>
#include <string_view>
#include <system_error>
#include <variant>
#include <vector>

#include "cadmus/error.hpp"
#include "cadmus/model/disturbance/csv_column.hpp"

namespace cadmus::model {
namespace {

struct Line {
  std::size_t number;  // 1-based, as an editor shows it
  std::string_view text;
};

std::string describe(const std::filesystem::path& path) {
  return "csv file '" + path.string() + "'";
}

[[noreturn]] void refuse(const std::filesystem::path& path, const std::string& what) {
  throw Error(ErrorCode::invalid_argument, describe(path) + ": " + what);
}

std::string read_text(const std::filesystem::path& path) {
  std::error_code error;
  if (!std::filesystem::is_regular_file(path, error)) {
    refuse(path, "cannot read (" + (error ? error.message() : std::string("no such regular file")) +
                     "), found 0 samples");
  }
  std::ifstream in(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

std::string_view trim(std::string_view s) {
  const auto first = s.find_first_not_of(" \t");
  if (first == std::string_view::npos) return {};
  const auto last = s.find_last_not_of(" \t");
  return s.substr(first, last - first + 1);
}

std::string_view unquote(std::string_view s) {
  s = trim(s);
  if (s.size() >= 2 && s.front() == '"' && s.back() == '"') s = trim(s.substr(1, s.size() - 2));
  return s;
}

// Non-blank lines with their numbers; a trailing \r (Windows line end) is dropped.
std::vector<Line> split_lines(std::string_view text) {
  std::vector<Line> lines;
  std::size_t number = 0;
  while (!text.empty()) {
    const auto end = text.find('\n');
    std::string_view line = text.substr(0, end);
    text = end == std::string_view::npos ? std::string_view{} : text.substr(end + 1);
    ++number;
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    if (!trim(line).empty()) lines.push_back({number, line});
  }
  return lines;
}

std::vector<std::string_view> split_cells(std::string_view line, char delimiter) {
  std::vector<std::string_view> cells;
  while (true) {
    const auto end = line.find(delimiter);
    cells.push_back(line.substr(0, end));
    if (end == std::string_view::npos) return cells;
    line = line.substr(end + 1);
  }
}

// The zero-based index the request names; `label` is how messages refer to it.
std::size_t resolve_column(const std::filesystem::path& path, const CsvColumn& column,
                           const CsvFormat& format, const std::vector<Line>& lines,
                           std::string& label) {
  if (const auto* index = std::get_if<std::size_t>(&column)) {
    label = "index " + std::to_string(*index);
    if (format.has_header && !lines.empty()) {
      const auto header = split_cells(lines.front().text, format.delimiter);
      if (*index >= header.size()) {
        refuse(path, "no column " + label + ", the header on line " +
                         std::to_string(lines.front().number) + " has " +
                         std::to_string(header.size()) + " columns");
      }
      label = "'" + std::string(unquote(header[*index])) + "' (" + label + ")";
    }
    return *index;
  }
  const auto& name = std::get<std::string>(column);
  if (!format.has_header) refuse(path, "column '" + name + "' asked by name, but no header row");
  if (lines.empty()) refuse(path, "no header row, found 0 samples");
  const auto header = split_cells(lines.front().text, format.delimiter);
  std::optional<std::size_t> found;
  std::string names;
  for (std::size_t i = 0; i < header.size(); ++i) {
    const auto cell = unquote(header[i]);
    names += (i ? ", '" : "'") + std::string(cell) + "'";
    if (cell != name) continue;
    if (found) {
      refuse(path, "column '" + name + "' appears twice in the header (indices " +
                       std::to_string(*found) + " and " + std::to_string(i) + ")");
    }
    found = i;
  }
  if (!found) refuse(path, "no column named '" + name + "'; the header has " + names);
  label = "'" + name + "' (index " + std::to_string(*found) + ")";
  return *found;
}

double parse_cell(const std::filesystem::path& path, std::string_view raw, const CsvFormat& format,
                  std::size_t line, const std::string& label) {
  std::string cell(unquote(raw));
  if (format.decimal_separator != '.') {
    for (char& c : cell) {
      if (c == format.decimal_separator) c = '.';
    }
  }
  // from_chars takes no leading '+', which spreadsheets sometimes write.
  std::string_view digits = cell;
  if (digits.size() > 1 && digits.front() == '+') digits.remove_prefix(1);
  double value = 0.0;
  const auto [end, error] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
  const bool whole = error == std::errc{} && end == digits.data() + digits.size();
  if (!whole || !std::isfinite(value) || digits.empty()) {
    refuse(path, "line " + std::to_string(line) + ", column " + label + ": '" +
                     std::string(trim(raw)) + "' is not a finite number");
  }
  return value;
}

}  // namespace

std::vector<double> read_csv_column(const std::filesystem::path& path, const CsvColumn& column,
                                    const CsvFormat& format) {
  if (format.delimiter == format.decimal_separator) {
    refuse(path,
           std::string("delimiter and decimal separator are both '") + format.delimiter + "'");
  }
  const std::string text = read_text(path);
  const std::vector<Line> lines = split_lines(text);
  std::string label;
  const std::size_t index = resolve_column(path, column, format, lines, label);

  std::vector<double> values;
  const std::size_t first_data = format.has_header ? 1 : 0;
  for (std::size_t i = first_data; i < lines.size(); ++i) {
    const auto cells = split_cells(lines[i].text, format.delimiter);
    if (index >= cells.size()) {
      refuse(path, "line " + std::to_string(lines[i].number) + " has " +
                       std::to_string(cells.size()) + " cells, too few for column " + label);
    }
    values.push_back(parse_cell(path, cells[index], format, lines[i].number, label));
  }
  if (values.empty()) refuse(path, "no data rows, found 0 samples");
  return values;
}

RecordedSource load_csv_source(const std::filesystem::path& path, const CsvColumn& column,
                               const CsvFormat& format, const RecordWindow& window, double step_s) {
  return RecordedSource(read_csv_column(path, column, format), window, step_s,
                        describe(path) + " column " +
                            (std::holds_alternative<std::string>(column)
                                 ? "'" + std::get<std::string>(column) + "'"
                                 : "index " + std::to_string(std::get<std::size_t>(column))));
}

}  // namespace cadmus::model
