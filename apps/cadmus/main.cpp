// The cadmus command line: one subcommand per task.
#include <fmt/core.h>

#include <CLI/CLI.hpp>
#include <exception>

#include "cadmus/error.hpp"
#include "demo_spindle.hpp"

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

  CLI11_PARSE(app, argc, argv);
  try {
    if (spindle_cmd->parsed()) return cadmus::app::run_spindle_demo(spindle);
  } catch (const std::exception& e) {
    fmt::print(stderr, "cadmus: error: {}\n", e.what());
    return 1;
  }
  return 0;
}
