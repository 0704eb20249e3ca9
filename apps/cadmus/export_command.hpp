// `cadmus export LOG --format csv|mat|dat --out PATH`: a binary log turned
// into files for other tools (thesis sections 4.3.3 and 6.3.1; docs/recording.md "Exports").
#pragma once

#include <cstdint>
#include <string>

namespace CLI {
class App;
}

namespace cadmus::app {

struct ExportOptions {
  std::string log;
  std::string format;             // csv, mat, dat
  std::string out;                // the file; for dat, the prefix of <prefix>_<variable>.dat
  std::string variables;          // "a,b,taps": names or arrays' base names; empty: all
  std::string delimiter = ",";    // csv: one character, or "tab"
  std::string decimal = ".";      // csv: "." or ","
  std::uint64_t every = 1;        // every N-th record of the log
  std::string mat_version = "5";  // mat: "5" or "7.3"
};

// Adds the `export` subcommand and its options to `app`, filling `options`.
CLI::App* add_export_subcommand(CLI::App& app, ExportOptions& options);

// The exit status of an export of a log in which damaged chunks were skipped
// (the export holds every intact chunk; each gap is named on stderr).
inline constexpr int export_damaged_status = 5;

// Reads the log (a tail cut short is a warning on stderr, not an error; each
// damaged stretch skipped is a warning naming its offset and the steps lost),
// writes the export and prints what it wrote. Returns 0, or
// export_damaged_status when damaged chunks were skipped; throws
// cadmus::Error naming the option or file for anything wrong.
int export_command(const ExportOptions& options);

}  // namespace cadmus::app
