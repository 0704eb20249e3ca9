// A plant file exported as an FMU (FMI 2.0 or 3.0) for any FMI host
// (docs/fmi.md "Export"): Co-Simulation, and Model Exchange with the plant's
// states as continuous states when its equations allow it.
#pragma once

#include <filesystem>
#include <string>

namespace cadmus::fmi {

// Builds the plant (or finds it in the cache) and writes `out`: the model
// description with the plant's names, units, start values, ranges and
// descriptions, the FMU binary for this platform, and the compiled plant in
// resources/. Throws cadmus::Error: the plant file's problems, a version other
// than 2 or 3, a write failure (io). Returns "" when the FMU offers both
// interfaces; otherwise the message saying why it offers Co-Simulation only
// (continuous_form_obstacle: a model called by the derivatives, ...).
std::string export_fmu(const std::filesystem::path& plant_file, const std::filesystem::path& out, int fmi_version);

}  // namespace cadmus::fmi
