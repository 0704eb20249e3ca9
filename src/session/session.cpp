// A Session's life after opening: start (link, recordings, monitor,
// controller program, real-time setup), stepping through the executive,
// changes between steps, and the end (docs/api.md).
#include "cadmus/session.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <chrono>
#include <thread>

#include "assignment.hpp"
#include "programmed_path.hpp"
#include "scenario/parse_scenario.hpp"
#include "session_impl.hpp"

namespace cadmus {
namespace {

namespace fs = std::filesystem;

[[noreturn]] void out_of_order(const std::string& what) { throw Error(ErrorCode::state_machine, what); }

run::ExecutiveOptions executive_options(Session::Impl& s) {
  run::ExecutiveOptions eo;
  eo.clock = s.spec.clock;
  eo.interrupt = s.options.interrupt;
  eo.stop = &s.stop_request;
  eo.record_every = static_cast<std::uint64_t>(s.spec.record.every);
  eo.commands = s.monitor ? &s.commands : nullptr;
  eo.live = &s.live;
  eo.start_paused = s.spec.monitor.enabled && s.spec.monitor.start_paused;
  eo.controller = s.controller.get();
  return eo;
}

}  // namespace

bool is_scenario_file(const fs::path& file) {
  return scenario::run_file_kind(file) != scenario::RunFileKind::plant;  // an unreadable one says why when opened
}

bool scenario_named_plant(const fs::path& file) { return scenario::looks_like_scenario(file); }

bool CallbackSink::push(std::span<const double> record) noexcept {
  try {
    f_(record);
  } catch (...) {
    return false;  // a callback that throws must not end the step: its record is refused instead
  }
  ++written_;
  return true;
}

// Every recording is the binary log (readable after a crash, docs/recording.md);
// a .csv is also written as the run goes, a .mat or .dat exported at the end.
void Session::Impl::open_recordings() {
  if (spec.record.file.empty()) return;
  recording = std::make_unique<record::Recording>(fs::path(spec.record.file), layout, plant->variables());
}

void Session::Impl::open_monitor() {
  if (!spec.monitor.enabled) return;
  monitor::MonitorOptions mo;
  mo.bind_address = spec.monitor.bind_address;
  mo.port = spec.monitor.port;
  mo.token = spec.monitor.token;
  mo.stream_rate_hz = spec.monitor.rate_hz;
  mo.web_root = CADMUS_WEB_ROOT;
  mo.default_plots = first_plots;
  mo.view = spec.monitor.view;
  mo.programmed_path = programmed_path(spec);
  for (const auto& b : spec.link.registers) {
    if (b.spec.direction == link::Direction::sensor) {
      mo.sensors.push_back({b.spec.id, b.spec.name, b.variable.text()});
    }
  }
  monitor = std::make_unique<monitor::MonitorServer>(mo, layout, plant->variables(), commands, live);
}

void Session::Impl::start_controller() {
  if (!spec.controller) return;
  const std::string folder = spec.controller->run_folder(spec.folder);
  controller = std::make_unique<run::ControllerProcess>(spec.controller->command, link.device, link.port, folder,
                                                         options.controller_output);
  report.controller = controller->program();
}

run::RunStatus Session::Impl::advance(const run::Hold& hold) {
  executive->advance(hold);
  return executive->result().status;
}

void Session::Impl::finish() {
  if (finished) return;
  finished = true;
  if (!started) {
    report.status = run::RunStatus::stopped;
    report.reason = "never started";
    return;
  }
  auto result = executive->finish();
  result.warnings = report.warnings;
  if (link.link) {  // as the run ended: what a controller sends after it is answered, not counted
    report.link = link.link->counters();
    report.link_name = link.link->describe();
    report.link_detail = link.link->counters_text();
  }
  // A UDP controller learns the run's end from the status of its next reply, a
  // Modbus master from the exception 04 its next write gets: keep answering (no
  // more steps) until it exits. A serial one learns it when the line hangs up:
  // close the link at once.
  const auto t = spec.link.transport;
  const bool answers_after_end =
      t == scenario::Transport::udp || t == scenario::Transport::modbus_tcp || t == scenario::Transport::modbus_rtu;
  if (controller && link.link && answers_after_end) {
    const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(spec.controller->exit_timeout_s);
    while (controller->running() && std::chrono::steady_clock::now() < end) {
      link.link->poll(std::chrono::milliseconds(20));
    }
  }
  if (map) report.registers = map->counters();
  link.close();
  if (controller) report.controller_ending = controller->finish(spec.controller->exit_timeout_s);
  fill_report(*this, result);
  realtime.reset();
  finish_recording();
  if (monitor) linger();
}

// The recording's files, closed with the run (a .mat or .dat exported), in the report.
void Session::Impl::finish_recording() {
  if (!recording) return;
  const auto summary = recording->finish();
  const auto& t = summary.target;
  run::RecordingReport log{t.log.string(), "cadlog", summary.records_written, summary.records_lost, summary.failure};
  report.recordings.push_back(log);
  if (t.format == record::RecordFormat::csv) {
    report.recordings.push_back({t.csv.string(), "csv", summary.csv_rows, summary.records_lost, {}});
  }
  for (const auto& f : summary.exported) {
    report.recordings.push_back({f.string(), t.format == record::RecordFormat::mat ? "mat" : "dat",
                                 summary.records_written, 0, {}});
  }
}

// The page shows the score once the run has ended, for `linger` seconds more.
void Session::Impl::linger() {
  std::vector<monitor::MonitorServer::ScoreLine> lines;
  for (const auto& f : report.score) lines.push_back({f.name, f.unit, f.what, f.value});
  monitor->set_score(lines);
  if (!(spec.monitor.linger_s > 0)) return;
  if (options.on_linger) options.on_linger(spec.monitor.linger_s, monitor->url());
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(spec.monitor.linger_s);
  while (std::chrono::steady_clock::now() < end && !(options.interrupt && options.interrupt->load())) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
}

Session::Session(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {
  auto& r = impl_->report;
  r.step_s = impl_->plant->sample_time_s();
  r.seed = impl_->spec.seed;
  r.overrun_policy = impl_->spec.clock.overrun == scenario::OverrunPolicy::skip ? "skip" : "catch_up";
  switch (impl_->spec.clock.mode) {
    case scenario::ClockMode::offline: r.clock = "offline"; break;
    case scenario::ClockMode::realtime: r.clock = "realtime"; break;
    case scenario::ClockMode::scaled: r.clock = "scaled"; break;
    case scenario::ClockMode::lockstep: r.clock = "lockstep"; break;
  }
}

Session::Session(Session&&) noexcept = default;
Session& Session::operator=(Session&&) noexcept = default;

Session::~Session() {
  if (!impl_ || !impl_->started || impl_->finished) return;
  try {
    impl_->finish();
  } catch (...) {  // a destructor must not throw; finish() itself reports what it can
  }
}

Session Session::open(const fs::path& file, SessionOptions options) {
  if (options.plant_offline) return Session(open_plant_offline(file, std::move(options)));
  return Session(open_scenario_file(file, std::move(options)));
}

Session Session::open_text(std::string_view yaml, const fs::path& folder, SessionOptions options) {
  const fs::path as_file = options.as_file.empty() ? folder / "scenario.yaml" : folder / options.as_file;
  return Session(open_scenario_text(std::string(yaml), as_file, std::move(options)));
}

const fs::path& Session::file() const noexcept { return impl_->file; }

const plant::Plant& Session::plant() const noexcept { return *impl_->plant; }
const std::vector<plant::VariableInfo>& Session::variables() const noexcept { return impl_->plant->variables(); }

const plant::VariableInfo& Session::variable(std::string_view name) const {
  return variables()[resolve_name(*impl_->plant, name, "variable").variable];
}

double Session::get(std::string_view name) const {
  const auto a = resolve_name(*impl_->plant, name, "get");
  return impl_->plant->handle(a.variable, a.element).get();
}

void Session::set(std::string_view name, double value) {
  auto& s = *impl_;
  if (s.finished || (s.executive && s.executive->ended())) out_of_order("set " + std::string(name) + ": the run has ended");
  auto a = resolve_name(*s.plant, name, "set " + std::string(name));
  a.value = value;
  check_assignment(*s.plant, a, "set " + std::string(name));
  if (!s.executive) {  // before the start: as the scenario's own values
    s.plant->handle(a.variable, a.element).set(value);
    s.plant->refresh_outputs();
    return;
  }
  s.executive->apply(variable_command(run::CommandKind::set_variable, a, value), run::EventSource::api);
}

const run::RecordLayout& Session::layout() const noexcept { return impl_->layout; }

void Session::add_sink(run::RecordSink& sink) {
  if (impl_->started) out_of_order("add_sink: the run has started");
  impl_->extra_sinks.push_back(&sink);
}

void Session::on_record(std::function<void(std::span<const double>)> callback) {
  if (impl_->started) out_of_order("on_record: the run has started");
  impl_->callbacks.push_back(std::make_unique<CallbackSink>(std::move(callback)));
}

void Session::start() {
  auto& s = *impl_;
  if (s.started) return;
  if (s.finished) out_of_order("start: the session has finished");
  if (s.spec.link.transport != scenario::Transport::none) {
    std::vector<link::RegisterSpec> specs;
    for (const auto& r : s.spec.link.registers) specs.push_back(r.spec);
    s.map = std::make_unique<link::RegisterMap>(specs);
    s.link = open_controller_link(s.spec, *s.map);
  }
  s.open_recordings();
  s.open_monitor();
  s.start_controller();
  s.realtime.emplace(run::prepare_realtime(s.spec.clock));  // held until the run ends
  s.report.warnings = s.realtime->warnings;
  std::vector<run::RecordSink*> sinks;
  if (s.recording) sinks.push_back(s.recording.get());
  if (s.monitor) sinks.push_back(&s.monitor->sink());
  for (auto* sink : s.extra_sinks) sinks.push_back(sink);
  for (auto& c : s.callbacks) sinks.push_back(c.get());
  s.executive = std::make_unique<run::Executive>(*s.plant, *s.resolved, s.link.link.get(), s.map.get(), sinks,
                                                 executive_options(s));
  s.started = true;
  s.executive->begin();
}

std::string Session::monitor_url() const { return impl_->monitor ? impl_->monitor->url() : std::string(); }
std::string Session::controller_device() const { return impl_->link.device; }
int Session::link_port() const noexcept { return impl_->link.port; }
std::string Session::connect_to() const {
  switch (impl_->spec.link.transport) {
    case scenario::Transport::udp: return fmt::format("UDP port {}", impl_->link.port);
    case scenario::Transport::modbus_tcp: return fmt::format("Modbus TCP port {}", impl_->link.port);
    default: return impl_->link.device;
  }
}

std::string Session::link_description() const {
  return impl_->link.link ? impl_->link.link->describe() : std::string();
}
bool Session::starts_controller() const noexcept { return impl_->spec.controller.has_value(); }
double Session::start_timeout_s() const noexcept { return impl_->spec.clock.start_timeout_s; }
bool Session::waits_for_first_commands() const noexcept {
  const auto& c = impl_->spec.clock;
  if (c.mode == scenario::ClockMode::lockstep) return true;
  const bool clocked = c.mode == scenario::ClockMode::realtime || c.mode == scenario::ClockMode::scaled;
  return clocked && c.start_on_commands && impl_->spec.link.transport != scenario::Transport::none &&
         std::any_of(impl_->spec.link.registers.begin(), impl_->spec.link.registers.end(),
                     [](const auto& r) { return r.spec.direction == link::Direction::command; });
}
const std::vector<std::string>& Session::warnings() const noexcept { return impl_->report.warnings; }

run::RunStatus Session::step(std::int64_t periods) {
  start();
  if (periods < 1) throw Error(ErrorCode::invalid_argument, "step: the number of periods must be at least 1");
  impl_->pause_request.store(false);
  run::Hold hold;
  hold.at_step = impl_->plant->step_index() + periods;
  hold.request = &impl_->pause_request;
  return impl_->advance(hold);
}

run::RunStatus Session::run() {
  start();
  impl_->pause_request.store(false);
  run::Hold hold;
  hold.request = &impl_->pause_request;
  return impl_->advance(hold);
}

run::RunStatus Session::run_until(std::string_view condition) {
  auto& s = *impl_;
  plantdef::Diagnostics d("run_until");
  const auto parsed = scenario::parse_condition(std::string(condition), "condition", d);
  std::optional<run::ConditionCheck> check;
  if (parsed) check = run::resolve_condition(*parsed, *s.plant, d);
  if (!check || !d.empty()) {
    std::vector<Diagnostic> problems;
    for (const auto& p : d.list()) problems.push_back({"run_until", 0, 0, p.message});
    throw Error(ErrorCode::validation, problems);
  }
  start();
  s.until = *check;
  s.pause_request.store(false);
  run::Hold hold;
  hold.when = &*s.until;
  hold.request = &s.pause_request;
  return s.advance(hold);
}

void Session::pause() noexcept { impl_->pause_request.store(true); }
void Session::stop() noexcept { impl_->stop_request.store(true); }

run::RunStatus Session::status() const noexcept {
  if (impl_->finished) return impl_->report.status;
  return impl_->executive ? impl_->executive->result().status : run::RunStatus::running;
}

Session::Progress Session::progress() const noexcept {
  const auto& live = impl_->live;
  return {live.steps.load(std::memory_order_relaxed), live.simulated_s.load(std::memory_order_relaxed),
          live.wall_s.load(std::memory_order_relaxed), impl_->spec.duration_s};
}

std::int64_t Session::steps() const noexcept { return impl_->plant->step_index(); }
double Session::time_s() const noexcept { return impl_->plant->time_s(); }

const run::RunReport& Session::finish() {
  impl_->finish();
  return impl_->report;
}

const run::RunReport& Session::report() const noexcept { return impl_->report; }

}  // namespace cadmus
