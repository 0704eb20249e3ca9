// A log exported as the thesis's raw float32 files, one per variable (thesis
// section 6.2.2, listing B.24: little-endian, no header, 4 bytes a sample; docs/recording.md).
#pragma once

#include <filesystem>
#include <vector>

#include "cadmus/record/export_selection.hpp"
#include "cadmus/record/log_reader.hpp"

namespace cadmus::record {

// Writes <prefix>_<name>.dat for time_s and each selected column, <name>
// being matlab_names() of the column's name. Values are rounded to the
// nearest float32 (ties to even); beyond float32's range they become
// +-infinity, NaN stays NaN. Returns the files written, time_s's first.
// Throws cadmus::Error naming the file that cannot be written.
std::vector<std::filesystem::path> export_dat(const LogReader& log,
                                              const std::filesystem::path& prefix,
                                              const ExportSelection& selection);

// IEEE round-to-nearest-even of a double to float32, defined for every double
// (a plain cast of an out-of-range value is undefined behaviour in C++).
[[nodiscard]] float to_float32(double v) noexcept;

}  // namespace cadmus::record
