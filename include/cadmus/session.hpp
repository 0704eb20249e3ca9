// One run of Cadmus as a library: a scenario (or a plant alone) opened,
// checked, built and bound, then stepped, run to its end or to a condition,
// observed and changed between steps, and reported as data. The command
// line, `cadmus grade`, the offline plant runner and the tests all run
// through it (docs/api.md).
//
// Lifecycle: open() checks everything it can without side effects (every
// problem comes back as a cadmus::Error carrying file:line:column
// diagnostics); the first step(), run() or run_until() starts the run (opens
// the link, the recording, the monitor, the controller program); finish()
// ends it and closes everything, and report() says what happened.
#pragma once

#include <atomic>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "cadmus/error.hpp"
#include "cadmus/plant/plant.hpp"
#include "cadmus/run/record_sink.hpp"
#include "cadmus/run/run_report.hpp"
#include "cadmus/run/run_status.hpp"

namespace cadmus {

// What a caller may change about a scenario without editing it; each field
// left empty keeps the scenario's own. The command line's options map here.
struct SessionOptions {
  std::optional<double> duration_s;          // simulated time; > 0
  std::optional<std::string> record;         // recording path (.csv, .mat, .dat, .cadlog); "" none
  std::optional<std::uint64_t> seed;         // every random source's seed
  std::vector<std::string> sets;             // "name=value" or "name[i]=value", before the first step
  std::optional<bool> monitor;               // serve the browser monitor, or not
  std::optional<int> monitor_port;           // 0: any free port
  std::optional<double> pace;                // lockstep only: at most this many simulated s per wall s
  // Replaces the scenario's clock: "offline", "realtime", "lockstep" or
  // "scaled:F" (F simulated seconds per wall second).
  std::optional<std::string> clock;
  std::vector<std::string> controller;       // replaces the scenario's controller command
  std::filesystem::path controller_folder;   // where it runs (default: the current folder)
  std::string controller_output;             // its stdout and stderr go to this file ("" inherit)
  // Set (e.g. by a signal handler) to end the run cleanly, status interrupted.
  std::atomic<bool>* interrupt = nullptr;
  // A plant file alone runs offline for duration_s with every variable recorded.
  bool plant_offline = false;
  // The scenario reads as if it were at this path (in-memory text given to open_text).
  std::filesystem::path as_file;
  // Called when the run has ended and the monitor stays up for the scenario's
  // linger time (seconds, the page's address), before the wait.
  std::function<void(double, const std::string&)> on_linger;
};

// True when the file reads as a scenario (its top level names a `plant:`),
// or is no readable YAML at all, so that opening it as one says why; false
// for a plant file.
bool is_scenario_file(const std::filesystem::path& file);
// True only when the file's top level names a `plant:`.
bool scenario_named_plant(const std::filesystem::path& file);

class Session {
 public:
  // A scenario file, or a plant file with options.plant_offline. Throws
  // cadmus::Error (file_not_found, parse, validation, compile, load, ...).
  static Session open(const std::filesystem::path& file, SessionOptions options = {});
  // A scenario written in memory; relative paths in it are taken from `folder`.
  static Session open_text(std::string_view yaml, const std::filesystem::path& folder,
                           SessionOptions options = {});

  Session(Session&&) noexcept;
  Session& operator=(Session&&) noexcept;
  ~Session();  // finish() if the run was started and not finished

  // The scenario (or plant) file, and the plant it runs.
  [[nodiscard]] const std::filesystem::path& file() const noexcept;
  [[nodiscard]] const plant::Plant& plant() const noexcept;
  [[nodiscard]] const std::vector<plant::VariableInfo>& variables() const noexcept;
  // A variable by name ("omega", "taps[2]"): its unit, kind and range.
  [[nodiscard]] const plant::VariableInfo& variable(std::string_view name) const;
  [[nodiscard]] double get(std::string_view name) const;
  // Between steps. A constant or an output is refused, and so is a value
  // outside the variable's range (the error says the range); once the run
  // has started, each set is applied as an API event and reported.
  void set(std::string_view name, double value);

  // The monitor's other changes, between steps, each checked as the monitor
  // checks it (a cadmus::Error, validation, saying why) and, once the run has
  // started, an API event of the run. offset() adds to what set() may set;
  // scale_disturbance() multiplies the scale of the source that feeds a
  // disturbance; sensor_fault() falsifies what a sensor register sends the
  // controller: kind "bias" (adds value), "gain" (multiplies), "frozen"
  // (holds the last value), "noise" (adds normal noise of standard deviation
  // value) or "none" (clears). The last two need the run's bindings, so
  // before the run they start it.
  void offset(std::string_view name, double delta);
  void scale_disturbance(std::string_view name, double factor);
  void sensor_fault(int register_id, std::string_view kind, double value = 0.0);

  // The scenario's sensor registers, which sensor_fault() may falsify.
  struct SensorRegister {
    int id = 0;
    std::string name;      // the register's name in the scenario, or ""
    std::string variable;  // what it reads: "omega", "taps[2]"
  };
  [[nodiscard]] std::vector<SensorRegister> sensor_registers() const;
  // A sensor register by its id ("1"), its name or the variable it reads;
  // throws cadmus::Error (validation) listing the scenario's sensor registers.
  [[nodiscard]] int sensor_register(std::string_view name) const;
  // The clock the run steps by: "offline", "realtime", "scaled" or "lockstep".
  [[nodiscard]] std::string clock() const;

  // What each record carries: [time_s, columns...].
  [[nodiscard]] const run::RecordLayout& layout() const noexcept;
  // Before the run starts: another sink for every record and event, and a
  // callback called with every record (in the stepping thread, so it must
  // be quick in a timed run).
  void add_sink(run::RecordSink& sink);
  void on_record(std::function<void(std::span<const double>)> callback);

  // Opens the link, the recording, the monitor and the controller program.
  // step(), run() and run_until() call it; call it first to learn where the
  // controller must connect or the monitor's address before the first step.
  void start();
  [[nodiscard]] std::string monitor_url() const;        // "" without a monitor
  [[nodiscard]] std::string controller_device() const;  // the pty slave, the serial device, the UDP address
  [[nodiscard]] int link_port() const noexcept;         // UDP: the bound port; 0 otherwise
  [[nodiscard]] std::string link_description() const;   // "serial /dev/pts/3 ...", "" without a link
  // Where a controller started by hand connects: "UDP port 5600", "Modbus TCP port 1502", a device.
  [[nodiscard]] std::string connect_to() const;
  [[nodiscard]] bool starts_controller() const noexcept;  // the scenario names a controller program
  // How long the first commands are waited for (0: no limit).
  [[nodiscard]] double start_timeout_s() const noexcept;
  // The first step waits for the controller's first complete set of commands
  // (lockstep; realtime and scaled unless `start: now`).
  [[nodiscard]] bool waits_for_first_commands() const noexcept;
  [[nodiscard]] const std::vector<std::string>& warnings() const noexcept;

  // Each returns running while the run goes on, or how it ended. A lockstep
  // step waits for the controller's commands as a run does.
  run::RunStatus step(std::int64_t periods = 1);
  run::RunStatus run();
  // Until the condition holds after a step ("omega > 100", the scenario's
  // condition syntax), or the run ends.
  run::RunStatus run_until(std::string_view condition);
  // From any thread: the step(), run() or run_until() in progress returns
  // after its current step (pause), or the run ends, status stopped (stop).
  void pause() noexcept;
  void stop() noexcept;
  [[nodiscard]] run::RunStatus status() const noexcept;
  // From any thread, while the run goes on (for a progress line).
  struct Progress {
    std::int64_t steps = 0;
    double simulated_s = 0.0;
    double wall_s = 0.0;
    double duration_s = 0.0;  // 0: until a condition or the controller ends it
  };
  [[nodiscard]] Progress progress() const noexcept;
  [[nodiscard]] std::int64_t steps() const noexcept;
  [[nodiscard]] double time_s() const noexcept;

  // Ends the run (status stopped if it had not ended), waits for the
  // controller program, closes the link and the recordings, exports a
  // .mat or .dat, and keeps a monitor up for its linger time. Idempotent.
  const run::RunReport& finish();
  // The report so far; complete after finish().
  [[nodiscard]] const run::RunReport& report() const noexcept;

  struct Impl;

 private:
  explicit Session(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace cadmus
