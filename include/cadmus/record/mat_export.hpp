// A log exported as a MATLAB/Octave MAT file through libmatio (thesis
// section 4.3.3, recording for other tools; docs/recording.md "MAT").
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "cadmus/record/export_selection.hpp"
#include "cadmus/record/log_reader.hpp"

namespace cadmus::record {

enum class MatVersion { v5, v7_3 };  // v5: MATLAB, Octave, scipy.io.loadmat; 7.3: HDF5

// One double column vector per exported column: time_s, then each recorded
// column under matlab_names() of its name; and a struct cadmus_info with
// plant, scenario, seed, step_s, record_every, export_every, start_utc,
// units (a struct: variable name -> unit), and every event of the log:
// event_step, event_time_s (column vectors) and event_text (a cell column
// of event_texts()). Returns the MATLAB names used, in
// column order (time_s first). Throws cadmus::Error naming the file when it
// cannot be written.
std::vector<std::string> export_mat(const LogReader& log, const std::filesystem::path& out,
                                    const ExportSelection& selection,
                                    MatVersion version = MatVersion::v5);

}  // namespace cadmus::record
