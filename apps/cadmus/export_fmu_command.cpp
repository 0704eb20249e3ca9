#include "export_fmu_command.hpp"

#include <CLI/CLI.hpp>
#include <fmt/core.h>

#include "cadmus/fmi/export_fmu.hpp"

namespace cadmus::app {

CLI::App* add_export_fmu_subcommand(CLI::App& app, ExportFmuOptions& o) {
  auto* cmd = app.add_subcommand("export-fmu", "write a plant file as an FMU (Co-Simulation, and Model Exchange where the equations allow)");
  cmd->add_option("PLANT", o.plant, "plant.yaml")->required();
  cmd->add_option("-o,--out", o.out, "the .fmu to write")->required();
  cmd->add_option("--fmi", o.fmi, "FMI version: 2 or 3")->check(CLI::IsMember({2, 3}))->capture_default_str();
  return cmd;
}

int export_fmu_command(const ExportFmuOptions& o) {
  const std::string co_simulation_only = fmi::export_fmu(o.plant, o.out, o.fmi);
  if (!co_simulation_only.empty()) fmt::print(stderr, "{}\n", co_simulation_only);
  fmt::print("wrote {} (FMI {}.0, {}) from {}\n", o.out, o.fmi,
             co_simulation_only.empty() ? "Model Exchange and Co-Simulation" : "Co-Simulation", o.plant);
  return 0;
}

}  // namespace cadmus::app
