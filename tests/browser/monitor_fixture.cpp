// A real plant running in real time with a MonitorServer, for the browser test
// (tests/browser/monitor.test.mjs): builds a plant.yaml, steps it every sampling period,
// pushes every step's record into the monitor's sink, and applies the commands the
// monitor queues (set, offset, pause, resume, single step, stop, scale), logging each as
// an event. Prints the monitor's URL, then runs for a bounded time.
//
// usage: monitor_fixture <plant.yaml> <plant cache folder> <web root> <seconds>
#include <time.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

#include "cadmus/error.hpp"
#include "cadmus/monitor/monitor_server.hpp"
#include "cadmus/plant/plant.hpp"
#include "cadmus/run/command_queue.hpp"
#include "cadmus/run/live_status.hpp"
#include "cadmus/run/record_sink.hpp"
#include "plantdef/build_plant.hpp"
#include "plantdef/parse_plant.hpp"

namespace fs = std::filesystem;
using cadmus::plant::Kind;
using cadmus::plant::Plant;
using cadmus::run::Command;
using cadmus::run::CommandKind;
using cadmus::run::EventKind;
using cadmus::run::EventRecord;

namespace {

std::int64_t monotonic_ns() {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<std::int64_t>(ts.tv_sec) * 1'000'000'000 + ts.tv_nsec;
}

Plant build(const fs::path& yaml, const fs::path& cache) {
  cadmus::plantdef::Diagnostics d(yaml.string());
  cadmus::plantdef::PlantSpec spec;
  if (!cadmus::plantdef::check_plant(yaml, d, spec)) throw std::runtime_error(d.format());
  auto options = cadmus::plantdef::default_build_options();
  options.cache_dir = cache;
  return Plant::load(cadmus::plantdef::build_plant(spec, options).shared_object);
}

// Every element of every variable but the constants, as the recorder's default does.
struct Columns {
  cadmus::run::RecordLayout layout;
  std::vector<cadmus::plant::Handle> handles;
};

Columns columns_of(const Plant& plant, const fs::path& yaml) {
  Columns out;
  out.layout.plant_name = std::string(plant.name());
  out.layout.scenario_file = yaml.filename().string();
  out.layout.step_s = plant.sample_time_s();
  out.layout.scenario_events = {"fixture start"};
  const auto& variables = plant.variables();
  for (std::size_t v = 0; v < variables.size(); ++v) {
    const auto& info = variables[v];
    if (info.kind == Kind::constant) continue;
    for (std::size_t e = 0; e < info.length; ++e) {
      const auto name = info.length > 1 ? info.name + "[" + std::to_string(e) + "]" : info.name;
      out.layout.columns.push_back({name, info.unit, info.kind, info.type});
      out.handles.push_back(plant.handle(v, e));
    }
  }
  return out;
}

class Loop {
 public:
  Loop(Plant& plant, Columns& columns, cadmus::run::RecordSink& sink, cadmus::run::LiveStatus& live)
      : plant_(plant),
        columns_(columns),
        sink_(sink),
        live_(live),
        record_(columns.layout.columns.size() + 1) {}

  // Applies what the monitor queued; false once a stop came.
  bool apply(cadmus::run::CommandQueue& commands) {
    for (Command c; commands.pop(c);) {
      EventRecord e;
      e.step = plant_.step_index();
      e.time_s = plant_.time_s();
      e.index = c.variable;
      e.element = c.element;
      e.value = c.value;
      switch (c.kind) {
        case CommandKind::pause:
          paused_ = true;
          e.kind = EventKind::pause;
          break;
        case CommandKind::resume:
          paused_ = false;
          e.kind = EventKind::resume;
          break;
        case CommandKind::single_step:
          single_ = true;
          continue;
        case CommandKind::stop:
          stopped_ = true;
          e.kind = EventKind::stop;
          break;
        case CommandKind::set_variable:
          plant_.handle(c.variable, c.element).set(c.value);
          e.kind = EventKind::set_variable;
          break;
        case CommandKind::offset_variable: {
          auto h = plant_.handle(c.variable, c.element);
          h.set(h.get() + c.value);
          e.kind = EventKind::offset_variable;
          break;
        }
        case CommandKind::scale_disturbance:  // the fixture's disturbances stay at 0: logged only
          e.kind = EventKind::scale_disturbance;
          break;
        case CommandKind::sensor_fault:
          std::printf("fixture: no sensor registers here; fault on register %d ignored\n",
                      c.register_id);
          continue;
      }
      sink_.push_event(e);
    }
    return !stopped_;
  }

  // One sampling period, unless paused (a single step still steps once).
  void step(std::int64_t deadline_ns) {
    if (paused_ && !single_) return publish();
    single_ = false;
    const auto start = monotonic_ns();
    live_.latency.add(start - deadline_ns);
    if (plant_.step() >= 0) {
      std::printf("fixture: a state is not finite at t = %g s\n", plant_.time_s());
      stopped_ = true;
    }
    record_[0] = plant_.time_s();
    for (std::size_t i = 0; i < columns_.handles.size(); ++i)
      record_[i + 1] = columns_.handles[i].get();
    sink_.push(record_);
    live_.compute.add(monotonic_ns() - start);
    publish();
  }

  void publish() {
    live_.steps.store(plant_.step_index());
    live_.simulated_s.store(plant_.time_s());
    live_.paused.store(paused_);
  }

  [[nodiscard]] bool stopped() const { return stopped_; }

 private:
  Plant& plant_;
  Columns& columns_;
  cadmus::run::RecordSink& sink_;
  cadmus::run::LiveStatus& live_;
  std::vector<double> record_;
  bool paused_ = false, single_ = false, stopped_ = false;
};

}  // namespace

int main(int argc, char** argv) {
  if (argc != 5) {
    std::fprintf(stderr, "usage: %s <plant.yaml> <plant cache folder> <web root> <seconds>\n",
                 argv[0]);
    return 2;
  }
  try {
    Plant plant = build(argv[1], argv[2]);
    Columns columns = columns_of(plant, argv[1]);
    cadmus::run::LiveStatus live;
    cadmus::run::CommandQueue commands;
    cadmus::monitor::MonitorOptions options;
    options.web_root = argv[3];
    options.view = "antenna";  // a view named, so the page's 3D code runs beside this spindle
    cadmus::monitor::MonitorServer monitor(options, columns.layout, plant.variables(), commands,
                                           live);
    std::printf("monitor: %s\n", monitor.url().c_str());
    std::fflush(stdout);

    Loop loop(plant, columns, monitor.sink(), live);
    const double seconds = std::stod(argv[4]);
    const auto period_ns = static_cast<std::int64_t>(plant.sample_time_s() * 1e9);
    const auto start = monotonic_ns();
    auto deadline = start;
    live.running.store(true);
    monitor.sink().push_event(EventRecord{});  // "fixture start"
    while (loop.apply(commands) &&
           monotonic_ns() - start < static_cast<std::int64_t>(seconds * 1e9)) {
      loop.step(deadline);
      live.wall_s.store(static_cast<double>(monotonic_ns() - start) * 1e-9);
      deadline += period_ns;
      const auto now = monotonic_ns();
      if (now > deadline + period_ns) {  // behind (a loaded machine): skip, do not race
        live.overruns.fetch_add(1);
        deadline = now;
      }
      std::this_thread::sleep_for(
          std::chrono::nanoseconds(std::max<std::int64_t>(0, deadline - now)));
    }
    live.running.store(false);
    // In the executive's words, so that the page's end reason is checked against them.
    if (loop.stopped()) live.end(cadmus::run::RunStatus::stopped, "stopped from the monitor");
    else live.end(cadmus::run::RunStatus::finished, "duration of " + std::string(argv[4]) + " s reached");
    monitor.sink().close();
    std::printf("fixture: %s after %lld steps, t = %g s\n", loop.stopped() ? "stopped" : "finished",
                static_cast<long long>(plant.step_index()), plant.time_s());
    std::fflush(stdout);
    // The last frames and a status or two (every 250 ms) reach the page.
    std::this_thread::sleep_for(std::chrono::milliseconds(1500));
    monitor.stop();
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "monitor_fixture: %s\n", e.what());
    return 1;
  }
}
