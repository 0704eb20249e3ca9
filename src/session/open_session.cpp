// Opening a session: the scenario read and checked, its plant checked, built
// (or found in the cache) and loaded, the caller's overrides applied, every
// name bound. Nothing is opened or started here, so a check has no effect.
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "assignment.hpp"
#include "cadmus/fmi/fmu_plant.hpp"
#include "plantdef/build_plant.hpp"
#include "plantdef/parse_plant.hpp"
#include "scenario/parse_scenario.hpp"
#include "scenario/solver_override.hpp"
#include "session_impl.hpp"
#include "start_checks.hpp"

namespace cadmus {
namespace {

namespace fs = std::filesystem;

// Every problem of a file, as one error: parse when the text is not YAML,
// validation otherwise.
[[noreturn]] void refuse(const plantdef::Diagnostics& d) {
  const bool syntax = std::any_of(d.list().begin(), d.list().end(),
                                  [](const auto& p) { return p.message.rfind("not valid YAML", 0) == 0; });
  throw Error(syntax ? ErrorCode::parse : ErrorCode::validation, d.data());
}

void require_file(const fs::path& file, const std::string& what) {
  std::error_code ec;
  if (fs::is_directory(file, ec)) {
    throw Error(ErrorCode::file_not_found, file.string() + ": is a folder, not a " + what);
  }
  if (!fs::exists(file, ec)) throw Error(ErrorCode::file_not_found, file.string() + ": no such file");
}

// An FMU plant: the scenario's `fmu:` section as the loader's options
// (docs/fmi.md); `solver:` is a plant file's and is refused here.
plant::Plant load_fmu_plant(const scenario::ScenarioSpec& s, const fs::path& file) {
  if (s.solver.step_s || s.solver.substeps) {
    plantdef::Diagnostics d(s.file);
    d.error(s.solver.where, "solver: applies to a plant file; an FMU plant takes fmu: {step, substeps}");
    refuse(d);
  }
  const auto& f = s.fmu;
  fmi::FmuOptions o;
  o.interface = f.interface;
  o.solver = f.solver;
  o.step_s = f.step_s;
  o.substeps = f.substeps;
  o.event_tolerance_s = f.event_tolerance_s;
  o.instance = f.instance;
  o.logging = f.logging;
  return fmi::load_fmu(file, o);
}

// The plant the scenario names, checked, the scenario's solver applied, built.
plant::Plant load_plant(const scenario::ScenarioSpec& s) {
  const fs::path file = fs::path(s.folder) / s.plant_file;
  require_file(file, "plant file");
  if (fmi::is_fmu_path(file)) return load_fmu_plant(s, file);
  if (s.fmu.given) {
    plantdef::Diagnostics d(s.file);
    d.error(s.fmu.where, "fmu: applies to an FMU plant (plant: model.fmu); " + s.plant_file + " is a plant file");
    refuse(d);
  }
  plantdef::Diagnostics d(file.string());
  plantdef::PlantSpec plant_spec;
  if (!plantdef::check_plant(file, d, plant_spec)) refuse(d);
  plantdef::Diagnostics sd(s.file);
  if (!scenario::apply_solver_override(s.solver, plant_spec.solver, sd)) refuse(sd);
  const auto built = plantdef::build_plant(plant_spec, plantdef::default_build_options());
  return plant::Plant::load(built.shared_object);
}

// --clock: another clock than the scenario's, checked as the scenario's own is.
void apply_clock(scenario::ScenarioSpec& s, const std::string& text) {
  auto& c = s.clock;
  if (text == "offline") {
    c.mode = scenario::ClockMode::offline;
  } else if (text == "realtime") {
    c.mode = scenario::ClockMode::realtime;
  } else if (text == "lockstep") {
    if (s.link.transport == scenario::Transport::none) {
      throw Error(ErrorCode::invalid_argument, "--clock lockstep: " + s.file +
                                                   " has no link, and a lockstep clock needs one: the controller is "
                                                   "the timing master");
    }
    c.mode = scenario::ClockMode::lockstep;
  } else if (text.rfind("scaled:", 0) == 0) {
    char* end = nullptr;
    const double factor = std::strtod(text.c_str() + 7, &end);
    if (text.size() == 7 || *end != '\0' || !(factor > 0.0) || !std::isfinite(factor)) {
      throw Error(ErrorCode::invalid_argument,
                  "--clock '" + text + "': the factor after scaled: must be a positive number");
    }
    c.mode = scenario::ClockMode::scaled;
    c.factor = factor;
  } else {
    throw Error(ErrorCode::invalid_argument,
                "--clock '" + text + "' must be offline, realtime, lockstep or scaled:FACTOR");
  }
  if (c.mode != scenario::ClockMode::lockstep && s.duration_s <= 0.0 && s.stop_when.empty() &&
      s.finish_when.empty()) {
    throw Error(ErrorCode::invalid_argument, "--clock " + text + ": " + s.file +
                                                 " ends only on its controller (no duration, stop_when or "
                                                 "finish_when): give --duration");
  }
}

void apply_overrides(scenario::ScenarioSpec& s, const SessionOptions& o) {
  if (o.duration_s) {
    if (!(*o.duration_s > 0.0) || !std::isfinite(*o.duration_s)) {
      throw Error(ErrorCode::invalid_argument, "the duration must be a positive number of seconds");
    }
    s.duration_s = *o.duration_s;
  }
  if (o.clock) apply_clock(s, *o.clock);
  if (o.record) s.record.file = *o.record;
  if (o.seed) s.seed = *o.seed;
  if (o.monitor) s.monitor.enabled = *o.monitor;
  if (o.monitor_port) s.monitor.port = *o.monitor_port;
  if (o.pace) {
    if (s.clock.mode != scenario::ClockMode::lockstep) {
      throw Error(ErrorCode::invalid_argument,
                  "--pace applies to a lockstep clock only; " + s.file + " has another (use scaled)");
    }
    s.clock.pace = *o.pace;
  }
  if (!o.controller.empty()) {
    if (!s.controller) s.controller = scenario::ControllerSpec{};
    s.controller->command = o.controller;
    s.controller->program_at = {};  // not the scenario's: a problem with it has no line there
    s.controller->where = {};
    s.controller->working_dir = (o.controller_folder.empty() ? fs::current_path() : o.controller_folder).string();
  }
}

// The monitor's first plots, each name checked against what the records carry;
// none when nothing is recorded.
std::vector<std::vector<std::string>> first_plots(const scenario::ScenarioSpec& s, const run::RecordLayout& layout) {
  std::vector<std::vector<std::string>> plots;
  if (layout.columns.empty()) return plots;
  plantdef::Diagnostics d(s.file);
  for (const auto& plot : s.monitor.plots) {
    plots.emplace_back();
    for (const auto& v : plot) {
      const auto name = v.text();
      const bool recorded = std::any_of(layout.columns.begin(), layout.columns.end(),
                                        [&](const auto& c) { return c.name == name; });
      if (!recorded) d.error(v.where, "monitor plots: '" + name + "' is not among the recorded variables");
      plots.back().push_back(name);
    }
  }
  if (!d.empty()) refuse(d);
  return plots;
}

// Parameters join the scenario's, which are applied before the plant's models
// are built; every other assignment is applied after them.
std::vector<Assignment> split_assignments(Session::Impl& s) {
  std::vector<Assignment> late;
  for (const auto& text : s.options.sets) {
    const auto a = parse_assignment(*s.plant, text, "--set");
    if (a.kind == plant::Kind::parameter) {
      scenario::VariableRef ref{a.name, a.element, {}, a.element > 0};
      s.spec.parameters.push_back({ref, a.value});
    } else {
      late.push_back(a);
    }
  }
  return late;
}

std::unique_ptr<Session::Impl> bind(scenario::ScenarioSpec spec, SessionOptions options) {
  auto s = std::make_unique<Session::Impl>();
  s->options = std::move(options);
  s->spec = std::move(spec);
  s->file = s->spec.file;
  apply_overrides(s->spec, s->options);
  s->plant.emplace(load_plant(s->spec));
  const auto late = split_assignments(*s);
  plantdef::Diagnostics d(s->spec.file);
  s->resolved = run::resolve_scenario(s->spec, *s->plant, d);
  check_startable(s->spec, d);
  if (!s->resolved || !d.empty()) refuse(d);
  for (const auto& a : late) s->plant->handle(a.variable, a.element).set(a.value);
  s->plant->refresh_outputs();  // the first record agrees with what was set
  s->layout = run::record_layout(s->spec, *s->plant, *s->resolved);
  s->first_plots = first_plots(s->spec, s->layout);
  if (s->spec.clock.start_timeout_s < 0.0) {
    s->spec.clock.start_timeout_s = s->spec.controller ? s->spec.clock.stall_timeout_s : 0.0;
  }
  return s;
}

}  // namespace

std::unique_ptr<Session::Impl> open_scenario_file(const fs::path& file, SessionOptions options) {
  require_file(file, "scenario file");
  plantdef::Diagnostics d(file.string());
  auto spec = scenario::parse_scenario(file, d);
  if (!spec || !d.empty()) refuse(d);
  return bind(std::move(*spec), std::move(options));
}

std::unique_ptr<Session::Impl> open_scenario_text(const std::string& yaml, const fs::path& as_file,
                                                  SessionOptions options) {
  plantdef::Diagnostics d(as_file.string());
  auto spec = scenario::parse_scenario_text(yaml, as_file, d);
  if (!spec || !d.empty()) refuse(d);
  return bind(std::move(*spec), std::move(options));
}

// A plant alone: offline, inputs as set, every variable recorded.
std::unique_ptr<Session::Impl> open_plant_offline(const fs::path& file, SessionOptions options) {
  require_file(file, "plant file");
  if (!options.duration_s) throw Error(ErrorCode::invalid_argument, "a plant runs offline for --duration S");
  scenario::ScenarioSpec spec;
  spec.file = file.string();
  spec.folder = ".";
  spec.plant_file = fs::absolute(file).string();
  spec.clock.mode = scenario::ClockMode::offline;
  return bind(std::move(spec), std::move(options));
}

}  // namespace cadmus
