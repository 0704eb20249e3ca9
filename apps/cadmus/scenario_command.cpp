#include "scenario_command.hpp"

#include <fcntl.h>
#include <fmt/core.h>
#include <signal.h>
#include <stdlib.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <optional>
#include <thread>

#include "cadmus/error.hpp"
#include "cadmus/link/link.hpp"
#include "cadmus/link/modbus_link.hpp"
#include "cadmus/link/register_map.hpp"
#include "cadmus/link/serial_link.hpp"
#include "cadmus/link/udp_link.hpp"
#include "cadmus/monitor/monitor_server.hpp"
#include "cadmus/run/command_queue.hpp"
#include "cadmus/run/live_status.hpp"
#include "cadmus/plant/plant.hpp"
#include "cadmus/record/log_recorder.hpp"
#include "export_command.hpp"
#include "modbus_settings.hpp"
#include "plant_commands.hpp"
#include "plantdef/build_plant.hpp"
#include "plantdef/parse_plant.hpp"
#include "run/controller_process.hpp"
#include "run/csv_recorder.hpp"
#include "run/executive.hpp"
#include "run/realtime_setup.hpp"
#include "run/resolved_scenario.hpp"
#include "scenario/parse_scenario.hpp"
#include "scenario/solver_override.hpp"

namespace cadmus::app {
namespace {

namespace fs = std::filesystem;
using scenario::ScenarioSpec;

std::atomic<bool> interrupted{false};
extern "C" void on_signal(int) { interrupted.store(true); }

void install_signal_handlers() {
  struct sigaction sa {};
  sa.sa_handler = on_signal;
  sigemptyset(&sa.sa_mask);
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
  signal(SIGPIPE, SIG_IGN);
}

std::optional<ScenarioSpec> checked_scenario(const std::string& file) {
  plantdef::Diagnostics d(file);
  auto spec = scenario::parse_scenario(file, d);
  if (!spec || !d.empty()) {
    fmt::print(stderr, "{}", d.format());
    return std::nullopt;
  }
  return spec;
}

// The plant named by the scenario, checked, built (or cached) and loaded.
std::optional<plant::Plant> load_plant(const ScenarioSpec& s) {
  const fs::path file = fs::path(s.folder) / s.plant_file;
  plantdef::Diagnostics d(file.string());
  plantdef::PlantSpec plant_spec;
  if (!plantdef::check_plant(file, d, plant_spec)) {
    fmt::print(stderr, "{}", d.format());
    return std::nullopt;
  }
  plantdef::Diagnostics sd(s.file);
  if (!scenario::apply_solver_override(s.solver, plant_spec.solver, sd)) {
    fmt::print(stderr, "{}", sd.format());
    return std::nullopt;
  }
  const auto built = plantdef::build_plant(plant_spec, plantdef::default_build_options());
  return plant::Plant::load(built.shared_object);
}

std::vector<link::RegisterSpec> register_specs(const ScenarioSpec& s) {
  std::vector<link::RegisterSpec> specs;
  for (const auto& r : s.link.registers) specs.push_back(r.spec);
  return specs;
}

// A pty pair when the scenario asks for `device: pty`: Cadmus keeps the
// master, the controller gets the slave's path.
struct PtyPair {
  int master = -1;
  std::string slave_path;
  ~PtyPair() {
    if (master >= 0) close(master);
  }
};

std::unique_ptr<PtyPair> open_pty() {
  auto p = std::make_unique<PtyPair>();
  p->master = posix_openpt(O_RDWR | O_NOCTTY);
  if (p->master < 0 || grantpt(p->master) != 0 || unlockpt(p->master) != 0) {
    throw Error(ErrorCode::invalid_argument, "cannot create a pty pair for the controller link");
  }
  fcntl(p->master, F_SETFD, FD_CLOEXEC);  // the controller must not hold the master open
  p->slave_path = ptsname(p->master);
  return p;
}

struct OpenLink {
  std::unique_ptr<link::Link> link;
  std::unique_ptr<PtyPair> pty;
  std::string device;  // what the controller is given
  int port = 0;
};

OpenLink open_link(const ScenarioSpec& s, link::RegisterMap& map) {
  OpenLink out;
  const bool lockstep = s.clock.mode == scenario::ClockMode::lockstep;
  const double time_scale = s.clock.mode == scenario::ClockMode::scaled ? 1.0 / s.clock.factor : 1.0;
  if (s.link.transport == scenario::Transport::serial) {
    link::SerialSettings serial;
    serial.device = s.link.device;
    serial.baud = s.link.baud;
    serial.parity = s.link.parity;
    serial.data_bits = s.link.data_bits;
    serial.stop_bits = s.link.stop_bits;
    serial.inter_byte_timeout = std::chrono::duration_cast<std::chrono::nanoseconds>(
        std::chrono::duration<double>(s.link.inter_byte_timeout_s * time_scale));
    if (s.link.device == "pty") {
      out.pty = open_pty();
      out.device = out.pty->slave_path;
      out.link = link::open_serial_protoc16_fd(out.pty->master, serial, map, lockstep);
    } else {
      out.device = s.link.device;
      out.link = link::open_serial_protoc16(serial, map, lockstep);
    }
  } else if (s.link.transport == scenario::Transport::udp) {
    link::UdpSettings udp;
    udp.bind_address = s.link.bind_address;
    udp.port = s.link.port;
    out.link = link::open_udp(udp, map, lockstep);
    out.port = out.link->port();
    out.device = s.link.bind_address;
  } else if (s.link.transport == scenario::Transport::modbus_tcp) {
    out.link = link::open_modbus_tcp(modbus_tcp_settings(s.link, time_scale), map, lockstep);
    out.port = out.link->port();
    out.device = s.link.bind_address;
  } else if (s.link.transport == scenario::Transport::modbus_rtu) {
    const auto rtu = modbus_rtu_settings(s.link, time_scale);
    if (s.link.device == "pty") {
      out.pty = open_pty();
      out.device = out.pty->slave_path;
      out.link = link::open_modbus_rtu_fd(out.pty->master, rtu, map, lockstep);
    } else {
      out.device = s.link.device;
      out.link = link::open_modbus_rtu(rtu, map, lockstep);
    }
  }
  return out;
}

void print_summary(const ScenarioSpec& s, const plant::Plant& p, const run::ResolvedScenario& r,
                   const run::RunResult& result, const std::string& link_name,
                   const std::optional<link::Link::Counters>& link_counters,
                   const std::string& link_detail, const link::RegisterMap* map) {
  fmt::print("run {}{}{}\n", to_string(result.status), result.reason.empty() ? "" : ": ",
             result.reason);
  fmt::print("  {} steps of {} s = {:.6g} s simulated in {:.3f} s wall (real-time factor {:.3g})\n",
             result.steps, p.sample_time_s(), result.simulated_s, result.wall_s,
             result.wall_s > 0 ? result.simulated_s / result.wall_s : 0.0);
  const auto& c = result.compute;
  fmt::print("  compute per step: mean {:.2f} us, p50 {:.1f} us, p99 {:.1f} us, p99.9 {:.1f} us, max {:.1f} us\n",
             c.mean_ns() / 1e3, c.quantile_ns(0.5) / 1e3, c.quantile_ns(0.99) / 1e3,
             c.quantile_ns(0.999) / 1e3, c.max_ns() / 1e3);
  if (result.latency.count() > 0) {
    const auto& w = result.latency;
    fmt::print("  wake-up latency: p50 {:.1f} us, p99 {:.1f} us, p99.9 {:.1f} us, max {:.1f} us; "
               "{} overruns (policy {}), {} periods skipped\n",
               w.quantile_ns(0.5) / 1e3, w.quantile_ns(0.99) / 1e3, w.quantile_ns(0.999) / 1e3,
               w.max_ns() / 1e3, result.overruns,
               s.clock.overrun == scenario::OverrunPolicy::skip ? "skip" : "catch_up",
               result.missed_periods);
  }
  for (const auto& e : result.events) {
    fmt::print("  event at t = {:.6g} s (step {}): {}\n", e.time_s, e.step, r.events[e.event].text);
  }
  if (link_counters) {
    const auto& k = *link_counters;
    fmt::print("  link {}: {} bytes in, {} out, {} garbage bytes, {} truncated writes, "
               "{} malformed datagrams, {} retries answered\n",
               link_name, k.bytes_in, k.bytes_out, k.garbage_bytes, k.truncated_writes,
               k.malformed_datagrams, k.retries_answered);
    if (!link_detail.empty()) fmt::print("  link {}: {}\n", link_name, link_detail);
  }
  if (map) {
    const auto& k = map->counters();
    fmt::print("  registers: {} unmapped reads, {} refused writes, {} saturated sensor values\n",
               k.unmapped_reads, k.refused_writes, k.saturated_sensors);
  }
  for (const auto& w : result.warnings) fmt::print("  warning: {}\n", w);
  if (!r.score.empty()) fmt::print("score:\n{}", run::score_table(r.score));
}

// The monitor's first plots, each name checked against what the records carry;
// none when nothing is recorded (the monitor is then not served either).
std::vector<std::vector<std::string>> default_plots(const ScenarioSpec& s, const run::RecordLayout& layout) {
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
  if (!d.empty()) throw Error(ErrorCode::invalid_argument, d.format());
  return plots;
}

void write_timing_json(const std::string& path, const run::RunResult& r) {
  std::ofstream out(path);
  if (!out) throw Error(ErrorCode::invalid_argument, "cannot write timing statistics '" + path + "'");
  out << "{\"status\": \"" << to_string(r.status) << "\", \"steps\": " << r.steps
      << ", \"simulated_s\": " << r.simulated_s << ", \"wall_s\": " << r.wall_s
      << ", \"overruns\": " << r.overruns << ", \"missed_periods\": " << r.missed_periods
      << ", \"lost_records\": " << r.lost_records << ",\n \"compute\": " << r.compute.json()
      << ",\n \"latency\": " << r.latency.json() << "}\n";
}

}  // namespace

int run_scenario_command(const ScenarioRunOptions& options) {
  auto spec = checked_scenario(options.file);
  if (!spec) return 1;
  if (options.duration_s > 0) spec->duration_s = options.duration_s;
  if (!options.record_csv.empty()) spec->record.file = options.record_csv;
  if (options.seed) spec->seed = *options.seed;
  if (options.monitor) spec->monitor.enabled = true;
  if (options.no_monitor) spec->monitor.enabled = false;
  if (options.pace >= 0.0) {
    if (spec->clock.mode != scenario::ClockMode::lockstep) {
      throw Error(ErrorCode::invalid_argument, "--pace applies to a lockstep clock only; " +
                                                   options.file + " has another (use scaled)");
    }
    spec->clock.pace = options.pace;
  }
  if (!options.controller.empty()) {
    if (!spec->controller) spec->controller = scenario::ControllerSpec{};
    spec->controller->command = options.controller;
    spec->controller->working_dir = fs::current_path().string();
  }
  auto plant = load_plant(*spec);
  if (!plant) return 1;

  // A --set parameter joins the scenario's parameters, which are applied
  // before the plant's models are built; any other --set wins after them.
  std::vector<std::string> late_sets;
  for (const auto& s : options.sets) {
    const auto set = parse_set(*plant, s);
    if (set.kind == plant::Kind::parameter) {
      scenario::VariableRef ref{set.name, set.element, {}, set.element > 0};
      spec->parameters.push_back({ref, set.value});
    } else {
      late_sets.push_back(s);
    }
  }
  plantdef::Diagnostics d(options.file);
  auto resolved = run::resolve_scenario(*spec, *plant, d);
  if (!resolved) {
    fmt::print(stderr, "{}", d.format());
    return 1;
  }
  for (const auto& s : late_sets) apply_set(*plant, s);
  plant->refresh_outputs();  // the first record agrees with what was set
  const auto layout = run::record_layout(*spec, *plant, *resolved);
  const auto first_plots = default_plots(*spec, layout);
  if (options.check_only) {
    fmt::print("{}: ok (plant '{}')\n", options.file, plant->name());
    return 0;
  }

  std::unique_ptr<link::RegisterMap> map;
  OpenLink link;
  if (spec->link.transport != scenario::Transport::none) {
    map = std::make_unique<link::RegisterMap>(register_specs(*spec));
    link = open_link(*spec, *map);
  }
  // Every recording is the binary log (readable after a crash, docs/recording.md);
  // a .csv is also written as the run goes, a .mat or .dat exported from the
  // log at the end.
  std::unique_ptr<run::CsvRecorder> recorder;
  std::unique_ptr<record::LogRecorder> log;
  std::vector<run::RecordSink*> sinks;
  const fs::path record_path = spec->record.file;
  const std::string record_format = record_path.extension().string();
  fs::path log_path;
  if (!spec->record.file.empty()) {
    if (record_format != ".csv" && record_format != ".mat" && record_format != ".dat" &&
        record_format != ".cadlog") {
      throw Error(ErrorCode::invalid_argument, "recording '" + spec->record.file +
                                                   "': the name must end in .csv, .mat, .dat or .cadlog");
    }
    log_path = record_format == ".cadlog" ? record_path : fs::path(spec->record.file + ".cadlog");
    log = std::make_unique<record::LogRecorder>(log_path, layout, plant->variables());
    sinks.push_back(log.get());
    if (record_format == ".csv") {
      recorder = std::make_unique<run::CsvRecorder>(spec->record.file, layout, plant->variables());
      sinks.push_back(recorder.get());
    }
  }
  // The monitor, when asked for: one more sink, the source of commands.
  run::LiveStatus live;
  run::CommandQueue commands;
  std::unique_ptr<monitor::MonitorServer> monitor;
  if (options.monitor_port >= 0) spec->monitor.port = options.monitor_port;
  if (spec->monitor.enabled) {
    monitor::MonitorOptions mo;
    mo.bind_address = spec->monitor.bind_address;
    mo.port = spec->monitor.port;
    mo.token = spec->monitor.token;
    mo.stream_rate_hz = spec->monitor.rate_hz;
    mo.web_root = CADMUS_WEB_ROOT;
    mo.default_plots = first_plots;
    for (const auto& b : spec->link.registers) {
      if (b.spec.direction == link::Direction::sensor) {
        mo.sensors.push_back({b.spec.id, b.spec.name, b.variable.text()});
      }
    }
    monitor = std::make_unique<monitor::MonitorServer>(mo, layout, plant->variables(), commands, live);
    sinks.push_back(&monitor->sink());
    fmt::print("monitor: {}\n", monitor->url());
  }
  std::unique_ptr<run::ControllerProcess> controller;
  if (spec->controller) {
    controller = std::make_unique<run::ControllerProcess>(
        spec->controller->command, link.device, link.port,
        !spec->controller->working_dir.empty() ? spec->controller->working_dir
        : spec->folder.empty()                 ? std::string(".")
                                               : spec->folder);
  }
  if (spec->clock.start_timeout_s < 0.0) {
    spec->clock.start_timeout_s = spec->controller ? spec->clock.stall_timeout_s : 0.0;
  }
  install_signal_handlers();
  const auto realtime = run::prepare_realtime(spec->clock);  // held until the run ends
  const auto& warnings = realtime.warnings;
  for (const auto& w : warnings) fmt::print(stderr, "cadmus: warning: {}\n", w);
  fmt::print("running {} ({} clock, seed {}){}\n", options.file,
             spec->clock.mode == scenario::ClockMode::lockstep   ? "lockstep"
             : spec->clock.mode == scenario::ClockMode::realtime ? "realtime"
             : spec->clock.mode == scenario::ClockMode::scaled   ? "scaled"
                                                                 : "offline",
             spec->seed, link.link ? ", link " + link.link->describe() : "");
  if (link.link && spec->clock.mode == scenario::ClockMode::lockstep && !controller) {
    fmt::print("waiting for the controller's first commands on {}{}\n",
               spec->link.transport == scenario::Transport::udp          ? fmt::format("UDP port {}", link.port)
               : spec->link.transport == scenario::Transport::modbus_tcp ? fmt::format("Modbus TCP port {}", link.port)
                                                                         : link.device,
               spec->clock.start_timeout_s > 0.0 ? fmt::format(" (for {:g} s)", spec->clock.start_timeout_s)
                                                 : " (Ctrl-C ends the run)");
  }
  std::fflush(stdout);

  run::ExecutiveOptions eo;
  eo.clock = spec->clock;
  eo.interrupt = &interrupted;
  eo.record_every = static_cast<std::uint64_t>(spec->record.every);
  eo.commands = monitor ? &commands : nullptr;
  eo.live = &live;
  eo.start_paused = spec->monitor.enabled && spec->monitor.start_paused;
  run::Executive executive(*plant, *resolved, link.link.get(), map.get(), sinks, eo);
  auto result = executive.run();
  result.warnings = warnings;
  const auto link_counters = link.link ? std::optional(link.link->counters()) : std::nullopt;
  const std::string link_name = link.link ? link.link->describe() : "";
  const std::string link_detail = link.link ? link.link->counters_text() : "";
  // A UDP controller learns the run's end from the status of its next reply,
  // a Modbus master from the exception 04 its next write gets: keep answering
  // (no more steps) until it exits. A
  // serial one learns it when the line hangs up: close the link at once.
  const bool answers_after_end = spec->link.transport == scenario::Transport::udp ||
                                 spec->link.transport == scenario::Transport::modbus_tcp ||
                                 spec->link.transport == scenario::Transport::modbus_rtu;
  if (controller && link.link && answers_after_end) {
    const auto end = std::chrono::steady_clock::now() +
                     std::chrono::duration<double>(spec->controller->exit_timeout_s);
    while (controller->running() && std::chrono::steady_clock::now() < end) {
      link.link->poll(std::chrono::milliseconds(20));
    }
  }
  link.link.reset();
  link.pty.reset();
  if (controller) {
    fmt::print("controller {}: {}\n", controller->program(),
               controller->finish(spec->controller->exit_timeout_s));
  }
  print_summary(*spec, *plant, *resolved, result, link_name, link_counters, link_detail, map.get());
  if (log) {
    fmt::print("  recorded {} steps to {} ({} lost)\n", log->written(), log_path.string(), log->lost());
    if (log->failed()) fmt::print("  recording failed: {}\n", log->failure());
  }
  if (recorder) {
    fmt::print("  and as CSV to {} ({} rows, {} lost)\n", recorder->file().string(), recorder->written(),
               recorder->lost());
  }
  if (log && (record_format == ".mat" || record_format == ".dat")) {
    app::ExportOptions eo;
    eo.log = log_path.string();
    eo.format = record_format.substr(1);
    eo.out = record_format == ".dat" ? (record_path.parent_path() / record_path.stem()).string()
                                     : record_path.string();
    export_command(eo);
  }
  if (!options.timing_json.empty()) write_timing_json(options.timing_json, result);
  if (!options.score_json.empty()) {
    std::ofstream out(options.score_json);
    out << run::score_json(resolved->score);
    if (!out) throw Error(ErrorCode::invalid_argument, "cannot write the score to '" + options.score_json + "'");
  }
  if (options.outcome) {
    options.outcome->status = std::string(to_string(result.status));
    options.outcome->reason = result.reason;
    options.outcome->steps = result.steps;
    for (const auto& f : resolved->score) options.outcome->score.push_back({f.name(), f.unit(), f.value()});
  }
  if (monitor) {
    std::vector<monitor::MonitorServer::ScoreLine> lines;
    for (const auto& f : resolved->score) lines.push_back({f.name(), f.unit(), f.describe(), f.value()});
    monitor->set_score(lines);
  }
  if (monitor && spec->monitor.linger_s > 0) {
    fmt::print("monitor: serving the ended run for {} s more at {}\n", spec->monitor.linger_s, monitor->url());
    std::fflush(stdout);
    const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(spec->monitor.linger_s);
    while (std::chrono::steady_clock::now() < end && !interrupted.load()) {
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
  }
  switch (result.status) {
    case run::RunStatus::failed: return 1;
    case run::RunStatus::stalled: return 2;
    case run::RunStatus::interrupted: return 130;
    default: return 0;
  }
}

}  // namespace cadmus::app
