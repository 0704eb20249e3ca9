#include "cadmus/record/csv_export.hpp"

#include <cerrno>
#include <charconv>
#include <cstdio>
#include <cstring>
#include <memory>
#include <string>
#include <string_view>

#include "cadmus/error.hpp"

namespace cadmus::record {

namespace {

std::string shown(char c) {
  if (c == '\t') return "'\\t'";
  if (c == '\n') return "'\\n'";
  return std::string("'") + c + "'";
}

void check_format(const CsvFormat& f) {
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

// RFC 4180 quoting, for a text that holds the delimiter, a quote or a newline.
std::string field(const std::string& text, char delimiter) {
  if (text.find(delimiter) == std::string::npos && text.find('"') == std::string::npos &&
      text.find('\n') == std::string::npos)
    return text;
  std::string quoted = "\"";
  for (const char c : text) quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
  return quoted + "\"";
}

void append_number(std::string& line, double v, bool is_time, char decimal) {
  char text[64];
  const auto result =
      is_time ? std::to_chars(text, text + sizeof text, v, std::chars_format::general, 15)
              : std::to_chars(text, text + sizeof text, v);
  for (char* p = text; p != result.ptr; ++p) line += *p == '.' ? decimal : *p;
}

struct FileCloser {
  void operator()(std::FILE* f) const { std::fclose(f); }
};

}  // namespace

std::size_t export_csv(const LogReader& log, const std::filesystem::path& out,
                       const ExportSelection& selection, const CsvFormat& format) {
  check_format(format);
  const ExportPlan plan = plan_export(log, selection);
  std::unique_ptr<std::FILE, FileCloser> file(std::fopen(out.c_str(), "w"));
  const auto refuse = [&out](int error) {
    throw Error(ErrorCode::invalid_argument,
                "cannot write CSV export '" + out.string() + "': " + std::strerror(error));
  };
  if (!file) refuse(errno);
  const bool with_events = !log.events().empty();
  const std::vector<std::string> events =
      with_events ? events_by_row(log, plan) : std::vector<std::string>{};
  std::string line;
  for (std::size_t i = 0; i < plan.names.size(); ++i) {
    if (i) line += format.delimiter;
    line += field(plan.names[i], format.delimiter);
  }
  if (with_events) line += format.delimiter + std::string("event");
  line += '\n';
  for (std::size_t row = 0; row < plan.rows.size(); ++row) {
    const auto record = log.record(plan.rows[row]);
    for (std::size_t i = 0; i < plan.positions.size(); ++i) {
      if (i) line += format.delimiter;
      append_number(line, record[plan.positions[i]], plan.positions[i] == 0, format.decimal);
    }
    if (with_events) line += format.delimiter + field(events[row], format.delimiter);
    line += '\n';
    if (line.size() > (1u << 20)) {
      if (std::fwrite(line.data(), 1, line.size(), file.get()) != line.size()) refuse(errno);
      line.clear();
    }
  }
  if (std::fwrite(line.data(), 1, line.size(), file.get()) != line.size()) refuse(errno);
  if (std::fclose(file.release()) != 0) refuse(errno);
  return plan.rows.size();
}

}  // namespace cadmus::record
