#include "cadmus/record/csv_rows.hpp"

#include <algorithm>
#include <charconv>
#include <cstdint>
#include <cmath>
#include <string_view>

#include "cadmus/error.hpp"

namespace cadmus::record {

namespace {

std::string shown(char c) {
  if (c == '\t') return "'\\t'";
  if (c == '\n') return "'\\n'";
  return std::string("'") + c + "'";
}

void append_number(std::string& line, double v, bool is_time, char decimal) {
  char text[64];
  const auto result =
      is_time ? std::to_chars(text, text + sizeof text, v, std::chars_format::general, 15)
              : std::to_chars(text, text + sizeof text, v);
  if (decimal == '.') {
    line.append(text, result.ptr);
    return;
  }
  for (char* p = text; p != result.ptr; ++p) line += *p == '.' ? decimal : *p;
}

}  // namespace

void check_csv_format(const CsvFormat& f) {
  if (f.decimal != '.' && f.decimal != ',') {
    throw Error(ErrorCode::invalid_argument,
                "CSV decimal separator " + shown(f.decimal) + ": must be '.' or ','");
  }
  if (f.delimiter == f.decimal) {
    throw Error(ErrorCode::invalid_argument,
                "CSV delimiter " + shown(f.delimiter) +
                    " is also the decimal separator: choose another (';' goes with ',')");
  }
  // Letters and digits would run into numbers, "nan" and "inf"; quotes and
  // newlines have their own meaning in CSV.
  const char d = f.delimiter;
  const bool alphanumeric =
      (d >= '0' && d <= '9') || (d >= 'a' && d <= 'z') || (d >= 'A' && d <= 'Z');
  if (d == '\0' || alphanumeric ||
      std::string_view("+-.\"\r\n").find(d) != std::string_view::npos) {
    throw Error(ErrorCode::invalid_argument,
                "CSV delimiter " + shown(f.delimiter) +
                    ": it would be read as part of a number or of CSV quoting");
  }
}

void append_csv_field(std::string& line, std::string_view text, char delimiter) {
  const bool plain = text.find(delimiter) == std::string_view::npos &&
                     text.find_first_of("\"\r\n") == std::string_view::npos;
  if (plain) {
    line += text;
    return;
  }
  line += '"';
  for (const char c : text) {
    if (c == '"') line += '"';
    line += c;
  }
  line += '"';
}

void append_csv_header(std::string& line, std::span<const std::string> names,
                       const CsvFormat& format) {
  for (const auto& name : names) {
    append_csv_field(line, name, format.delimiter);
    line += format.delimiter;
  }
  line += "event\n";
}

void append_csv_row(std::string& line, std::span<const double> record,
                    std::span<const std::size_t> positions, std::string_view event,
                    const CsvFormat& format) {
  for (const std::size_t p : positions) {
    append_number(line, record[p], p == 0, format.decimal);
    line += format.delimiter;
  }
  append_csv_field(line, event, format.delimiter);
  line += '\n';
}

CsvEventColumn::CsvEventColumn(run::RecordLayout layout, std::vector<plant::VariableInfo> variables)
    : layout_(std::move(layout)), variables_(std::move(variables)) {}

void CsvEventColumn::add(const run::EventRecord& event) { pending_.push_back(event); }

std::string CsvEventColumn::take(double time_s) {
  std::string cell;
  if (pending_.empty()) return cell;
  // A damaged or crafted log may hold a time beyond any step (or NaN): such a
  // row is clamped into int64's range, so that no conversion overflows.
  const double steps = time_s / layout_.step_s;
  const auto row_step = std::isnan(steps) ? std::int64_t{-1} : std::llround(std::clamp(steps, -9.0e18, 9.0e18));
  // Events come in the order applied, so their steps never decrease: the
  // first one not yet due ends the cell. (step < row_step, not step + 1 <=
  // row_step: an event step of INT64_MAX must not overflow.)
  while (!pending_.empty() && pending_.front().step < row_step) {
    if (!cell.empty()) cell += "; ";
    cell += run::describe(pending_.front(), layout_, variables_);
    pending_.pop_front();
  }
  return cell;
}

}  // namespace cadmus::record
