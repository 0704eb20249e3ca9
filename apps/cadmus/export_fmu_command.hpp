// `cadmus export-fmu PLANT.yaml -o PLANT.fmu --fmi 2|3`: a plant file as an FMU
// offering Model Exchange and Co-Simulation, for any FMI host (docs/fmi.md "Export").
#pragma once

#include <string>

namespace CLI {
class App;
}

namespace cadmus::app {

struct ExportFmuOptions {
  std::string plant;
  std::string out;
  int fmi = 2;
};

CLI::App* add_export_fmu_subcommand(CLI::App& app, ExportFmuOptions& options);
// Writes the FMU and says where; throws cadmus::Error for anything wrong.
int export_fmu_command(const ExportFmuOptions& options);

}  // namespace cadmus::app
