// The binary log alone, at any file name: a Recording with neither a live CSV
// nor an export (recording.hpp has the whole contract). For a run, say where
// to record with Recording(path, ...) instead and let the extension choose.
#pragma once

#include <filesystem>
#include <vector>

#include "cadmus/record/recording.hpp"

namespace cadmus::record {

using LogRecorderOptions = RecordingOptions;

class LogRecorder final : public Recording {
 public:
  LogRecorder(const std::filesystem::path& file, const run::RecordLayout& layout,
              std::vector<plant::VariableInfo> variables = {}, LogRecorderOptions options = {})
      : Recording(RecordTarget::log_only(file), layout, std::move(variables), std::move(options)) {}
};

}  // namespace cadmus::record
