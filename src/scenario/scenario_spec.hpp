// A scenario as read from scenario.yaml: one test setup for a plant (thesis
// sections 1.3 and 4.3.3): overrides, clock, link and register map, disturbance
// sources, events, stop condition, recording. Names are checked against the
// plant later (resolve_scenario), so every item keeps where it was written.
#pragma once

#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "cadmus/link/register_map.hpp"
#include "plantdef/diagnostics.hpp"

namespace cadmus::scenario {

using plantdef::Location;

enum class ClockMode { offline, realtime, scaled, lockstep };
enum class OverrunPolicy { skip, catch_up };

struct ClockSpec {
  ClockMode mode = ClockMode::offline;
  Location where;
  double factor = 1.0;           // scaled: simulated seconds per wall second
  Location factor_at;            // where `factor` was written, for the wall period's check
  double stall_timeout_s = 2.0;  // lockstep: wall seconds without a complete command set
  double pace = 0.0;  // lockstep: at most this many simulated s per wall s; 0 = no limit
  // lockstep: wall seconds to wait for the first complete command set; 0 = no
  // limit; unset (< 0): stall_timeout with a controller Cadmus starts, else no limit
  double start_timeout_s = -1.0;
  // realtime/scaled: the clock starts once every command register has been
  // written (`start: commands`), or at once (`start: now`)
  bool start_on_commands = true;
  int priority = 0;              // realtime/scaled: SCHED_FIFO priority, 0 = do not ask
  int cpu = -1;                  // pin the executive thread to this CPU, -1 = do not
  OverrunPolicy overrun = OverrunPolicy::skip;
};

// A plant variable and element, by name as written.
struct VariableRef {
  std::string name;
  std::size_t element = 0;
  Location where;
  bool indexed = false;  // written as name[i]
  [[nodiscard]] std::string text() const;
};

// A register and what it carries: a plant variable, or for a counter the
// counts of an encoder emulator on a plant variable (an angle).
struct RegisterBinding {
  link::RegisterSpec spec;
  VariableRef variable;
  double encoder_pulses_per_rev = 0.0;  // > 0: counts of an encoder on `variable`
  Location where;
};

enum class Transport { none, serial, udp, modbus_tcp, modbus_rtu };

struct LinkSpec {
  Transport transport = Transport::none;
  Location where;
  std::string device;  // serial: a path, or "pty" for a pty pair Cadmus creates
  Location device_at, bind_at;  // where `device` and `bind` were written
  int baud = 115200;
  char parity = 'N';
  int data_bits = 8;
  int stop_bits = 1;
  std::string bind_address = "127.0.0.1";  // udp
  int port = 5600;                         // udp; 0: any free port
  double inter_byte_timeout_s = 0.05;      // serial; in simulated time when scaled
  int unit = 1;                            // modbus_rtu: the slave address
  bool low_word_first = false;             // modbus: word_order low_first
  int max_masters = 4;                     // modbus_tcp: connections at once
  std::vector<RegisterBinding> registers;
};

enum class SourceKind { constant, pulse, random, float32_file, csv_column, gcode };

struct DisturbanceBinding {
  VariableRef variable;
  SourceKind kind = SourceKind::constant;
  double value = 0.0;  // constant
  double amplitude = 0.0, period_s = 1.0, duty = 0.5, start_s = 0.0;  // pulse
  std::string distribution = "uniform";                                // random
  double mean = std::numeric_limits<double>::quiet_NaN();
  double minimum = -std::numeric_limits<double>::infinity();
  double maximum = std::numeric_limits<double>::infinity();
  double standard_deviation = 0.0;
  std::uint64_t stream = 0;
  std::string file;  // float32 or csv, relative to the scenario's folder
  std::string column;  // csv: a header name, or an index when numeric
  bool header = true;
  char delimiter = ',';
  char decimal = '.';
  std::int64_t start_sample = 0;
  std::int64_t count = 0;  // 0: all
  bool hold_last = false;  // else repeat
  double scale = 1.0;      // every source's value is multiplied by this
  std::string made_by;     // float32, csv: the command that makes a missing file, for the error
  std::string axis = "x";              // gcode: x, y or z
  std::string quantity = "position";   // gcode: position (m) or velocity (m/s)
  double travel_min = -std::numeric_limits<double>::infinity();  // gcode: the axis's travel [m]
  double travel_max = std::numeric_limits<double>::infinity();
  double acceleration = 0.5;  // gcode: along the path [m/s^2]
  double rapid = 0.1;         // gcode: G0 speed [m/s]
};

enum class Comparison { less, less_equal, greater, greater_equal, equal, not_equal };

struct Condition {
  VariableRef variable;
  Comparison comparison = Comparison::greater;
  double value = 0.0;
  std::string text;  // as written, for the log
};

enum class SensorFault { none, bias, gain, frozen, noise };

enum class ActionKind { set, offset, scale_disturbance, sensor_fault, clear_fault };

struct Action {
  ActionKind kind = ActionKind::set;
  VariableRef variable;  // set, offset, scale_disturbance
  int register_id = -1;  // sensor_fault, clear_fault
  SensorFault fault = SensorFault::none;
  double value = 0.0;
};

struct Event {
  Location where;
  std::optional<double> at_s;
  std::optional<Condition> when;
  std::vector<Action> actions;
  std::string text;  // for the log and the recording
};

struct Override {
  VariableRef variable;
  double value = 0.0;
};

struct RecordSpec {
  std::string file;  // empty: no recording
  int every = 1;
  std::vector<VariableRef> variables;  // empty: all but constants
};

struct ControllerSpec {
  std::vector<std::string> command;  // {device} and {port} are replaced
  Location program_at;               // where command[0] was written
  Location where;
  double exit_timeout_s = 5.0;
  // Where it runs: empty for the scenario's folder (a command written in the
  // scenario); a command given on the command line runs where it was typed.
  std::string working_dir;
  // The folder it runs in: working_dir, else the scenario's (`folder`), else ".".
  [[nodiscard]] std::string run_folder(const std::string& scenario_folder) const {
    if (!working_dir.empty()) return working_dir;
    return scenario_folder.empty() ? std::string(".") : scenario_folder;
  }
};

struct MonitorSpec {
  bool enabled = false;
  std::string bind_address = "127.0.0.1";
  Location bind_at;
  int port = 0;  // 0: any free port, printed at the start
  std::string token;
  double rate_hz = 30.0;
  bool start_paused = false;
  double linger_s = 0.0;  // keep serving this long after the run ends, for a last look
  // What the page plots when it opens (until the user chooses): one list of
  // variables per plot.
  std::vector<std::vector<VariableRef>> plots;
  std::string view = "none";  // the page's 3D view: antenna, cnc or none, never guessed
};

// The plant's solver as the scenario runs it: another sampling period (and
// with it the solver's substeps) than the plant file's.
struct SolverOverride {
  std::optional<double> step_s;
  std::optional<int> substeps;  // unset with a step: keep the plant's internal step
  Location where;
};

// A scenario's `fmu:` section: how an FMU plant (`plant: model.fmu`) is run
// (docs/fmi.md). Empty fields take the FMU's own or the default.
struct FmuSpec {
  std::string interface;  // "model_exchange", "co_simulation"; "": Model Exchange when offered
  std::string solver = "rk4";
  std::optional<double> step_s;
  int substeps = 1;
  double event_tolerance_s = 1e-10;
  std::string instance;
  bool logging = false;
  bool given = false;  // the scenario has the section
  Location where;
};

enum class ScoreKind { mean, rms, max_abs, max, min, fraction_above, fraction_below };

// One figure of the end-of-run score, over the steps whose end time is in
// [from_s, until_s].
struct ScoreSpec {
  std::string name;
  ScoreKind kind = ScoreKind::mean;
  VariableRef variable;
  double threshold = 0.0;  // fraction_above, fraction_below
  double from_s = 0.0;
  double until_s = std::numeric_limits<double>::infinity();
  std::string unit;  // printed after the value
  Location where;
};

struct ScenarioSpec {
  std::string file;
  std::string folder;  // relative paths are taken from here
  std::string description;
  std::string plant_file;
  Location plant_at;
  std::vector<Override> parameters, initial, inputs;
  ClockSpec clock;
  LinkSpec link;
  std::vector<DisturbanceBinding> disturbances;
  double duration_s = 0.0;
  Location duration_at;
  std::vector<Condition> stop_when;
  std::vector<Condition> finish_when;  // the run's natural end: ends it as finished
  RecordSpec record;
  std::uint64_t seed = 1;
  std::vector<Event> events;
  std::optional<ControllerSpec> controller;
  MonitorSpec monitor;
  SolverOverride solver;
  std::vector<ScoreSpec> score;
  FmuSpec fmu;
};

}  // namespace cadmus::scenario
