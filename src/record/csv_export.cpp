#include "cadmus/record/csv_export.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <memory>
#include <string>

#include "cadmus/error.hpp"
#include "cadmus/record/csv_rows.hpp"

namespace cadmus::record {

namespace {

struct FileCloser {
  void operator()(std::FILE* f) const { std::fclose(f); }
};

}  // namespace

std::size_t export_csv(const LogReader& log, const std::filesystem::path& out,
                       const ExportSelection& selection, const CsvFormat& format) {
  check_csv_format(format);
  const ExportPlan plan = plan_export(log, selection);
  std::unique_ptr<std::FILE, FileCloser> file(std::fopen(out.c_str(), "w"));
  const auto refuse = [&out](int error) {
    throw Error(ErrorCode::io,
                "cannot write CSV export '" + out.string() + "': " + std::strerror(error));
  };
  if (!file) refuse(errno);
  const std::vector<std::string> events = events_by_row(log, plan);
  std::string line;
  append_csv_header(line, plan.names, format);
  for (std::size_t row = 0; row < plan.rows.size(); ++row) {
    append_csv_row(line, log.record(plan.rows[row]), plan.positions, events[row], format);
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
