// The cadmus command line: one subcommand per task.
#include <fmt/core.h>

#include <CLI/CLI.hpp>
#include <exception>

#include "cadmus/error.hpp"
#include "demo_spindle.hpp"
#include "export_command.hpp"
#include "generate_cutting_forces.hpp"
#include "plant_commands.hpp"
#include "scenario/parse_scenario.hpp"
#include "scenario_command.hpp"

int main(int argc, char** argv) {
  CLI::App app{"Cadmus: hardware-in-the-loop simulation of the machine a controller drives"};
  app.require_subcommand(1);

  auto* demo = app.add_subcommand("demo", "built-in demonstrations");
  demo->require_subcommand(1);
  cadmus::app::SpindleDemoOptions spindle;
  auto* spindle_cmd =
      demo->add_subcommand("spindle", "spindle drive (SPEC section 5) under a constant command");
  spindle_cmd->add_option("--duration", spindle.duration_s, "simulated time [s]")
      ->capture_default_str();
  spindle_cmd->add_option("--command", spindle.command_nm, "torque command [N m]")
      ->capture_default_str();
  spindle_cmd->add_option("--print-every", spindle.print_every_s, "table row interval [s]")
      ->capture_default_str();

  cadmus::app::CuttingForcesOptions cutting;
  auto* cutting_cmd = app.add_subcommand(
      "cutting-forces", "write the milling cutting-force files of SPEC section 6 (float32)");
  cutting_cmd->add_option("--load", cutting.load, "light (1 kN), medium (2.5 kN), heavy (4 kN)")
      ->check(CLI::IsMember({"light", "medium", "heavy"}))
      ->capture_default_str();
  cutting_cmd->add_option("--duration", cutting.duration_s, "record length [s]")
      ->capture_default_str();
  cutting_cmd->add_option("--step", cutting.step_s, "sample period [s]")->capture_default_str();
  cutting_cmd->add_option("--out-dir", cutting.out_dir, "folder for the .dat files (created)")
      ->required();
  cutting_cmd->add_option("--name", cutting.name, "file prefix (default: the load's name)");

  std::string plant_file;
  auto* check_cmd = app.add_subcommand("check", "check a plant file; list every problem");
  check_cmd->add_option("FILE", plant_file, "plant.yaml")->required();
  auto* build_cmd = app.add_subcommand("build", "compile a plant file (cached by content)");
  build_cmd->add_option("FILE", plant_file, "plant.yaml")->required();
  cadmus::app::OfflineRunOptions run;
  bool offline = false;
  std::string timing_json;
  bool check_only = false;
  auto* run_cmd = app.add_subcommand("run", "run a scenario, or a plant offline");
  run_cmd->add_option("FILE", run.file, "scenario.yaml, or plant.yaml with --offline")->required();
  run_cmd->add_flag("--offline", offline, "a plant: as fast as possible, inputs held as set");
  run_cmd->add_option("--duration", run.duration_s, "simulated time [s]");
  run_cmd->add_option("--set", run.sets, "name=value or name[i]=value, before the first step");
  run_cmd->add_option("--record", run.record_csv, "write every step to this CSV file");
  run_cmd->add_option("--timing-json", timing_json, "a scenario: write timing statistics here");
  run_cmd->add_flag("--check", check_only, "a scenario: check it and its plant, do not run");
  bool monitor = false;
  int monitor_port = -1;
  run_cmd->add_flag("--monitor", monitor, "a scenario: serve the browser monitor on 127.0.0.1");
  run_cmd->add_option("--monitor-port", monitor_port, "a scenario: the monitor's port (0: any free)");
  run_cmd->add_flag("--quiet", run.quiet, "no progress line");

  cadmus::app::ExportOptions export_options;
  auto* export_cmd = cadmus::app::add_export_subcommand(app, export_options);

  CLI11_PARSE(app, argc, argv);
  try {
    if (spindle_cmd->parsed()) return cadmus::app::run_spindle_demo(spindle);
    if (cutting_cmd->parsed()) return cadmus::app::run_cutting_forces(cutting);
    if (check_cmd->parsed()) return cadmus::app::check_command(plant_file);
    if (export_cmd->parsed()) return cadmus::app::export_command(export_options);
    if (build_cmd->parsed()) return cadmus::app::build_command(plant_file);
    if (run_cmd->parsed()) {
      if (cadmus::scenario::looks_like_scenario(run.file)) {
        return cadmus::app::run_scenario_command({run.file, run.duration_s, run.record_csv, timing_json,
                                                  run.sets, check_only, monitor, monitor_port});
      }
      if (!offline) {
        fmt::print(stderr, "cadmus: error: {} is a plant, which runs with --offline --duration S; "
                           "a run with a clock or a controller needs a scenario file\n",
                   run.file);
        return 1;
      }
      return cadmus::app::run_offline_command(run);
    }
  } catch (const std::exception& e) {
    fmt::print(stderr, "cadmus: error: {}\n", e.what());
    return 1;
  }
  return 0;
}
