// What "record to PATH" makes, chosen by PATH's extension (docs/recording.md
// "Recording to a file"). Every recording is the binary log, which survives a
// crash; a .csv is also written live from the same records, a .mat or .dat
// exported from the log when the recording is finished.
#pragma once

#include <filesystem>

namespace cadmus::record {

enum class RecordFormat {
  log,  // PATH.cadlog, or any name given to RecordTarget::log_only
  csv,  // PATH written as the run goes; the log at PATH.cadlog
  mat,  // PATH exported at the end (MAT v5); the log at PATH.cadlog
  dat,  // PREFIX_<column>.dat exported at the end, PREFIX being PATH without .dat
};

struct RecordTarget {
  std::filesystem::path path;  // as asked for
  RecordFormat format = RecordFormat::log;
  std::filesystem::path log;   // the binary log: PATH itself for .cadlog, else PATH.cadlog
  std::filesystem::path csv;   // the live CSV (format csv), else empty
  std::filesystem::path out;   // the end-of-run export: the .mat, or the .dat prefix; else empty

  // By extension: .cadlog, .csv, .mat or .dat. Throws cadmus::Error naming
  // the path for any other: "recording 'run.txt': the name must end in .csv,
  // .mat, .dat or .cadlog".
  [[nodiscard]] static RecordTarget for_path(const std::filesystem::path& path);
  // The binary log alone, at `file` whatever its name.
  [[nodiscard]] static RecordTarget log_only(const std::filesystem::path& file);
};

}  // namespace cadmus::record
