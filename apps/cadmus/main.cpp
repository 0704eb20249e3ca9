// The cadmus command line: one subcommand per task.
#include <fmt/core.h>

#include <CLI/CLI.hpp>
#include <exception>

#include "cadmus/error.hpp"
#include "campaign_command.hpp"
#include "demo_spindle.hpp"
#include "export_command.hpp"
#include "export_fmu_command.hpp"
#include "generate_cutting_forces.hpp"
#include "grade_command.hpp"
#include "plant_commands.hpp"
#include "cadmus/session.hpp"
#include "run_summary.hpp"
#include "scenario_command.hpp"
#include "version.hpp"
#include "view_command.hpp"

int main(int argc, char** argv) {
  CLI::App app{"Cadmus: hardware-in-the-loop simulation of the machine a controller drives"};
  app.set_version_flag("--version", cadmus::app::version_text(),
                       "print the version and the plant ABI");
  app.footer("Chapter and section numbers are those of the thesis cited in docs/sources.md.");
  app.require_subcommand(1);

  auto* demo = app.add_subcommand("demo", "built-in demonstrations");
  demo->require_subcommand(1);
  cadmus::app::SpindleDemoOptions spindle;
  auto* spindle_cmd =
      demo->add_subcommand("spindle", "spindle drive (thesis chapter 5) under a constant command");
  spindle_cmd->add_option("--duration", spindle.duration_s, "simulated time [s]")
      ->capture_default_str();
  spindle_cmd->add_option("--command", spindle.command_nm, "torque command [N m]")
      ->capture_default_str();
  spindle_cmd->add_option("--print-every", spindle.print_every_s, "table row interval [s]")
      ->capture_default_str();

  cadmus::app::CuttingForcesOptions cutting;
  auto* cutting_cmd = app.add_subcommand(
      "cutting-forces", "write the milling cutting-force files of thesis chapter 6 (float32)");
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
  auto* check_cmd = app.add_subcommand("check", "check a plant file (or a scenario with its plant); list every problem");
  check_cmd->add_option("FILE", plant_file, "plant.yaml or scenario.yaml")->required();
  bool read_only = false;
  check_cmd->add_flag("--no-compile", read_only,
                      "a plant: only read and validate it, do not compile its equations");
  auto* build_cmd = app.add_subcommand("build", "compile a plant file (cached by content)");
  build_cmd->add_option("FILE", plant_file, "plant.yaml")->required();
  cadmus::app::OfflineRunOptions run;
  bool offline = false;
  std::string timing_json;
  bool check_only = false;
  auto* run_cmd = app.add_subcommand("run", "run a scenario, or a plant offline");
  run_cmd->add_option("FILE", run.file, "scenario.yaml, or plant.yaml with --offline")->required();
  run_cmd->add_flag("--offline", offline,
                    "a plant: as fast as possible, inputs held as set; a scenario: as --clock offline");
  std::string clock;
  run_cmd->add_option("--clock", clock, "a scenario: offline, realtime, lockstep or scaled:FACTOR, "
                                        "in place of the scenario's clock");
  run_cmd->add_option("--duration", run.duration_s, "simulated time [s]");
  run_cmd->add_option("--set", run.sets, "name=value or name[i]=value, before the first step");
  run_cmd->add_option("--record", run.record_csv, "record every step: PATH.csv (live CSV), .mat or .dat (exported at the end) or .cadlog; a binary log PATH.cadlog is always written");
  run_cmd->add_option("--timing-json", timing_json, "a scenario: write timing statistics here");
  run_cmd->add_flag("--check", check_only, "a scenario: check it and its plant, do not run");
  bool monitor = false;
  int monitor_port = -1;
  run_cmd->add_flag("--monitor", monitor,
                    "a scenario: serve the browser monitor, on 127.0.0.1 unless the scenario's monitor.bind names another address");
  run_cmd->add_option("--monitor-port", monitor_port, "a scenario: the monitor's port (0: any free)");
  run_cmd->add_flag("--quiet", run.quiet, "no progress line");
  std::string score_json;
  double pace = -1.0;
  run_cmd->add_option("--pace", pace, "a lockstep scenario: at most this many simulated s per wall s")
      ->check(CLI::NonNegativeNumber);
  run_cmd->add_option("--score-json", score_json, "a scenario: write its score here as JSON");

  cadmus::app::GradeOptions grade;
  auto* grade_cmd = app.add_subcommand(
      "grade", "run a controller on a scenario over several seeds and settings; print a scorecard");
  grade_cmd->add_option("SCENARIO", grade.scenario, "scenario.yaml with a score: section")->required();
  grade_cmd->add_option("CONTROLLER", grade.controller,
                        "after --: the controller's command ({device}, {port} as in scenarios); "
                        "default: the scenario's own");
  grade_cmd->add_option("--vary", grade.vary,
                        "name=v1,v2,...: a parameter (or seed) to vary; several give every combination");
  grade_cmd->add_option("--out-dir", grade.out_dir, "logs, recordings and the scorecard (default grade-NAME)");
  grade_cmd->add_option("--title", grade.title, "a heading for the scorecard, e.g. the student's name");
  grade_cmd->add_option("--jobs", grade.jobs, "runs at a time (default 1: a timed run has the machine to itself)")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();

  cadmus::app::CampaignOptions campaign;
  auto* campaign_cmd = app.add_subcommand(
      "campaign", "run a campaign (many runs of a scenario) here or on Slurm; write runs.csv and summary.md");
  campaign_cmd->add_option("FILE", campaign.file, "campaign.yaml (docs/campaigns.md)")->required();
  campaign_cmd->add_option("--backend", campaign.backend, "local (worker processes here) or slurm (a job array)")
      ->check(CLI::IsMember({"local", "slurm"}))
      ->capture_default_str();
  campaign_cmd->add_option("--jobs", campaign.jobs, "local: runs at a time (default: the cores)")
      ->check(CLI::PositiveNumber);
  campaign_cmd->add_flag("--wait", campaign.wait, "slurm: follow the job array until it is done, then write the tables");
  campaign_cmd->add_option("--chunk", campaign.chunk, "slurm: runs per array task")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  campaign_cmd->add_option("--sbatch-arg", campaign.sbatch_args, "slurm: one more sbatch option (--partition=P, ...)")
      ->allow_extra_args(false);
  campaign_cmd->add_option("--poll", campaign.poll_s, "slurm: seconds between squeue calls")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  campaign_cmd->add_flag("--check", campaign.check_only, "check the campaign and its scenario, run nothing");
  campaign_cmd->add_flag("--quiet", campaign.quiet, "no line per run, no summary printed");

  cadmus::app::CampaignRunOptions campaign_run;
  auto* campaign_run_cmd =
      app.add_subcommand("campaign-run", "a campaign's worker: one run, or an array task's chunk");
  campaign_run_cmd->group("");  // started by `cadmus campaign`, not typed
  campaign_run_cmd->add_option("FILE", campaign_run.file, "campaign.yaml")->required();
  campaign_run_cmd->add_option("--run", campaign_run.run, "the run's index (1-based)");
  campaign_run_cmd->add_option("--batch", campaign_run.batch, "a batch file of run indices");
  campaign_run_cmd->add_option("--task", campaign_run.task, "the array task (0-based)");
  campaign_run_cmd->add_option("--chunk", campaign_run.chunk, "runs per task")->check(CLI::PositiveNumber);

  cadmus::app::ExportOptions export_options;
  auto* export_cmd = cadmus::app::add_export_subcommand(app, export_options);
  cadmus::app::ExportFmuOptions export_fmu_options;
  auto* export_fmu_cmd = cadmus::app::add_export_fmu_subcommand(app, export_fmu_options);

  cadmus::app::ViewOptions view_options;
  auto* view_cmd = cadmus::app::add_view_subcommand(app, view_options);

  CLI11_PARSE(app, argc, argv);
  try {
    if (spindle_cmd->parsed()) return cadmus::app::run_spindle_demo(spindle);
    if (cutting_cmd->parsed()) return cadmus::app::run_cutting_forces(cutting);
    if (check_cmd->parsed()) {
      if (cadmus::scenario_named_plant(plant_file)) {  // a scenario: checked with its plant, as run --check
        cadmus::app::ScenarioRunOptions o;
        o.file = plant_file;
        o.check_only = true;
        return cadmus::app::run_scenario_command(o);
      }
      return cadmus::app::check_command(plant_file, !read_only);
    }
    if (grade_cmd->parsed()) return cadmus::app::grade_command(grade);
    if (campaign_cmd->parsed()) return cadmus::app::campaign_command(campaign);
    if (campaign_run_cmd->parsed()) return cadmus::app::campaign_run_command(campaign_run);
    if (export_cmd->parsed()) return cadmus::app::export_command(export_options);
    if (export_fmu_cmd->parsed()) return cadmus::app::export_fmu_command(export_fmu_options);
    if (build_cmd->parsed()) return cadmus::app::build_command(plant_file);
    if (view_cmd->parsed()) return cadmus::app::view_command(view_options);
    if (run_cmd->parsed()) {
      // A file that is missing or not YAML is read as the scenario it was meant to be
      // (its error at its line), unless --offline says it is a plant.
      if (cadmus::scenario_named_plant(run.file) || (!offline && cadmus::is_scenario_file(run.file))) {
        cadmus::app::ScenarioRunOptions o;
        o.file = run.file;
        o.duration_s = run.duration_s;
        o.record_csv = run.record_csv;
        o.timing_json = timing_json;
        o.sets = run.sets;
        o.check_only = check_only;
        o.monitor = monitor;
        o.monitor_port = monitor_port;
        o.score_json = score_json;
        o.pace = pace;
        o.quiet = run.quiet;
        if (offline && !clock.empty() && clock != "offline") {
          throw cadmus::Error(cadmus::ErrorCode::invalid_argument,
                              "--offline and --clock " + clock + " ask for two different clocks");
        }
        o.clock = offline ? std::string("offline") : clock;
        return cadmus::app::run_scenario_command(o);
      }
      if (!offline) {
        fmt::print(stderr, "cadmus: error: {} is a plant, which runs with --offline --duration S; "
                           "a run with a clock or a controller needs a scenario file\n",
                   run.file);
        return 1;
      }
      return cadmus::app::run_offline_command(run);
    }
  } catch (const cadmus::Error& e) {
    // Problems in a file come as file:line:column lines, as a compiler's do.
    if (e.diagnostics().empty()) {
      fmt::print(stderr, "cadmus: error: {}\n", e.what());
    } else {
      for (const auto& d : e.diagnostics()) fmt::print(stderr, "{}\n", d.text());
    }
    return cadmus::app::exit_status(e.code());
  } catch (const std::exception& e) {
    fmt::print(stderr, "cadmus: error: {}\n", e.what());
    return 1;
  }
  return 0;
}
