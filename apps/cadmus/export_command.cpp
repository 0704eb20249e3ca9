#include "export_command.hpp"

#include <fmt/core.h>

#include <CLI/CLI.hpp>

#include "cadmus/error.hpp"
#include "cadmus/record/column_selection.hpp"
#include "cadmus/record/csv_export.hpp"
#include "cadmus/record/dat_export.hpp"
#include "cadmus/record/log_reader.hpp"
#include "cadmus/record/mat_export.hpp"

namespace cadmus::app {

namespace {

[[noreturn]] void refuse(const std::string& what) {
  throw Error(ErrorCode::invalid_argument, "export: " + what);
}

char one_character(const std::string& option, const std::string& text) {
  // Names for the two a shell or a CMake list would take for themselves.
  if (text == "tab" || text == "\\t") return '\t';
  if (text == "semicolon") return ';';
  if (text.size() != 1) {
    refuse(option + " '" + text + "' must be one character, \"tab\" or \"semicolon\"");
  }
  return text[0];
}

void warn_about_the_tail(const record::LogReader& log) {
  for (const auto& gap : log.gaps())
    fmt::print(stderr, "cadmus: warning: {}: damaged: {}\n", log.file().string(), gap.describe());
  if (!log.tail_problem().empty() && (log.gaps().empty() || !log.gaps().back().to_end)) {
    fmt::print(stderr, "cadmus: warning: {}: the tail is cut short or has extra bytes ({})\n",
               log.file().string(), log.tail_problem());
  }
  if (!log.end()) {
    fmt::print(stderr, "cadmus: warning: {}: no end marker (the run did not close its recording)\n",
               log.file().string());
  } else if (log.end()->records_lost > 0) {
    fmt::print(stderr, "cadmus: warning: {}: the recorder lost {} records during the run\n",
               log.file().string(), log.end()->records_lost);
  }
}

}  // namespace

CLI::App* add_export_subcommand(CLI::App& app, ExportOptions& o) {
  auto* cmd =
      app.add_subcommand("export", "turn a recording (binary log) into CSV, MAT or .dat files");
  cmd->add_option("LOG", o.log, "the binary log a run recorded")->required();
  cmd->add_option("--format", o.format, "csv, mat (MATLAB/Octave) or dat (float32 per variable)")
      ->check(CLI::IsMember({"csv", "mat", "dat"}))
      ->required();
  cmd->add_option("--out", o.out, "output file; for dat the prefix: PREFIX_<variable>.dat")
      ->required();
  cmd->add_option("--variables", o.variables, "comma-separated names (an array by its base name)");
  cmd->add_option("--delimiter", o.delimiter,
                  "csv: field delimiter: one character, tab or semicolon")
      ->capture_default_str();
  cmd->add_option("--decimal", o.decimal, "csv: decimal separator, . or ,")->capture_default_str();
  cmd->add_option("--every", o.every, "keep every N-th record")->capture_default_str();
  cmd->add_option("--mat-version", o.mat_version, "mat: 5 (scipy, Octave, MATLAB) or 7.3 (HDF5)")
      ->check(CLI::IsMember({"5", "7.3"}))
      ->capture_default_str();
  return cmd;
}

int export_command(const ExportOptions& o) {
  record::ExportSelection selection;
  selection.variables = record::split_names(o.variables);
  selection.every = o.every;
  record::CsvFormat csv;
  if (o.format == "csv") {
    csv.delimiter = one_character("--delimiter", o.delimiter);
    csv.decimal = one_character("--decimal", o.decimal);
  } else if (o.format != "mat" && o.format != "dat") {
    refuse("--format '" + o.format + "' must be csv, mat or dat");
  }
  const record::LogReader log(o.log);
  warn_about_the_tail(log);
  if (o.format == "csv") {
    const std::size_t rows = record::export_csv(log, o.out, selection, csv);
    fmt::print("exported {} rows of {} to {}\n", rows, o.log, o.out);
  } else if (o.format == "mat") {
    const auto version = o.mat_version == "7.3" ? record::MatVersion::v7_3 : record::MatVersion::v5;
    const auto names = record::export_mat(log, o.out, selection, version);
    fmt::print("exported {} variables of {} to {} (MAT {})\n", names.size(), o.log, o.out,
               o.mat_version);
  } else {
    const auto files = record::export_dat(log, o.out, selection);
    fmt::print("exported {} float32 files of {}: {}_*.dat\n", files.size(), o.log, o.out);
  }
  // What was intact is exported either way; a distinct status tells a script
  // that damaged chunks inside the log were skipped (docs/cli.md).
  return log.damaged() ? export_damaged_status : 0;
}

}  // namespace cadmus::app
