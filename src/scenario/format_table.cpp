// The table itself. Key order within a section is the order the reader has
// always offered "did you mean" candidates in (ties go to the first).
#include "format_table.hpp"

#include <stdexcept>

namespace cadmus::scenario::format {
namespace {

const std::vector<std::string_view> pulse{"pulse"}, random{"random"}, recorded{"float32", "csv"},
    csv{"csv"}, gcode{"gcode"}, with_file{"float32", "csv", "gcode"}, serial{"serial", "modbus_rtu"},
    udp{"udp", "modbus_tcp"}, modbus{"modbus_tcp", "modbus_rtu"}, rtu{"modbus_rtu"}, tcp{"modbus_tcp"},
    byte_streams{"serial", "modbus_rtu", "modbus_tcp"},
    lockstep{"lockstep"}, clocked{"realtime", "scaled"}, waits_first{"lockstep", "realtime", "scaled"};

std::vector<Section> make_sections() {
  return {
      {"scenario",
       {{"plant", "path", "", {}, "the plant file, relative to the scenario's folder; required", {}},
        {"description", "text", "", {}, "free text", {}},
        {"parameters", "name: number", "", {}, "parameter overrides, applied first (the plant is then reset)", {}},
        {"initial", "name: number", "", {}, "state or variable values before the first step", {}},
        {"inputs", "name: number", "", {}, "input values before the first command arrives", {}},
        {"clock", "mode or mapping", "offline", {}, "how time runs", {}},
        {"link", "mapping", "", {}, "how the controller is connected", {}},
        {"registers", "N: mapping", "", {}, "the register map: what each register carries", {}},
        {"disturbances", "name: mapping or number", "", {}, "the source feeding each disturbance", {}},
        {"duration", "seconds", "", {}, "simulated time, rounded to whole sampling periods", {}},
        {"stop_when", "condition or list", "", {}, "ends the run as stopped after the first step where one holds", {}},
        {"finish_when", "condition or list", "", {}, "the run's natural end: ends it as finished", {}},
        {"record", "path or mapping", "", {}, "what is recorded, and where", {}},
        {"seed", "whole number", "1", {}, "the run's seed, 0 to 2^53; every random source derives from it", {}},
        {"events", "list", "", {}, "scripted events, applied between steps", {}},
        {"controller", "mapping", "", {}, "a program Cadmus starts at the link's other end", {}},
        {"monitor", "boolean or mapping", "false", {}, "serve the browser monitor during the run", {}},
        {"solver", "mapping", "", {}, "another sampling period than the plant file's", {}},
        {"score", "name: mapping", "", {}, "figures computed from every step, printed at the end", {}},
        {"fmu", "mapping", "", {}, "how an FMU plant is run (docs/fmi.md)", {}}}},
      {"clock",
       {{"mode", "choice", "", {"offline", "realtime", "scaled", "lockstep"}, "what triggers a step; required", {}},
        {"factor", "number", "1", {}, "simulated seconds per wall second", {"scaled"}},
        {"stall_timeout", "seconds", "2", {}, "wall time without a complete command set that ends the run", lockstep},
        {"start_timeout", "seconds", "stall_timeout or 0", {}, "the same for the first commands; 0: no limit",
         waits_first},
        {"start", "choice", "commands", {"commands", "now"},
         "the clock starts at the first complete set of commands, or at once", clocked},
        {"pace", "number", "0", {}, "at most this many simulated s per wall s; 0: no limit", lockstep},
        {"priority", "whole number", "0", {}, "SCHED_FIFO priority 1 to 99; 0: do not ask", clocked},
        {"cpu", "whole number", "-1", {}, "pin the executive thread to this CPU; -1: do not", {}},
        {"overrun", "choice", "skip", {"skip", "catch_up"}, "what follows a step that ends after its deadline",
         clocked}}},
      {"link",
       {{"transport", "choice", "", {"serial", "udp", "modbus_tcp", "modbus_rtu", "none"},
         "Protoc16 on a serial line, UDP, a Modbus TCP server, a Modbus RTU slave, or none; required", {}},
        {"device", "text", "", {}, "the device path, or pty for a pty pair Cadmus makes; required", serial},
        {"baud", "whole number", "115200", {}, "line speed", serial},
        {"parity", "choice", "none", {"none", "even", "odd", "N", "E", "O"}, "line parity", serial},
        {"data_bits", "whole number", "8", {}, "bits per character", serial},
        {"stop_bits", "whole number", "1", {}, "stop bits", serial},
        {"bind", "text", "127.0.0.1", {}, "the address to listen on", udp},
        {"port", "whole number", "5600", {}, "the port to listen on (modbus_tcp: 1502); 0: any free port, printed",
         udp},
        {"inter_byte_timeout", "seconds", "0.05", {}, "a write or frame whose bytes stop arriving this long is dropped",
         byte_streams},
        {"unit", "whole number", "1", {}, "the Modbus slave address, 1 to 247", rtu},
        {"word_order", "choice", "high_first", {"high_first", "low_first"},
         "which Modbus register carries the high half of a float32", modbus},
        {"max_masters", "whole number", "4", {}, "Modbus TCP connections served at once, 1 to 32", tcp}}},
      {"register",
       {{"direction", "choice", "", {"command", "sensor"}, "who writes it: the controller, or the plant; required",
         {}},
        {"encoding", "choice", "", {"unsigned", "signed", "counter", "float32", "pwm"},
         "how a value becomes the raw word (docs/protocols.md); required", {}},
        {"offset", "number", "0", {}, "the raw value that means zero", {}},
        {"scale", "number", "1", {}, "engineering units per raw count", {}},
        {"variable", "name", "", {}, "the plant variable it carries; required", {}},
        {"encoder", "mapping", "", {}, "an encoder emulator on an angle: {pulses_per_rev}", {}},
        {"pwm", "mapping", "", {}, "the emulated PWM line of a pwm register; required there", {}},
        {"emulator", "choice or mapping", "cpp", {"cpp", "verilated"},
         "what runs the PWM line and encoder: the C++ classes or the Verilated FPGA cores", {}},
        {"name", "text", "the variable's name", {}, "how the run's counters call it", {}}}},
      {"emulator",
       {{"verilated", "core or list", "", {"encoder", "pwm_receiver"}, "the parts run through the Verilated cores; required", {}}}},
      {"encoder", {{"pulses_per_rev", "number", "", {}, "the encoder's lines per revolution; required", {}}}},
      {"pwm",
       {{"clock_hz", "number", "", {}, "the PWM generator's clock; required", {}},
        {"frequency_hz", "number", "", {}, "the PWM frequency; clock_hz / frequency_hz ticks must be whole", {}},
        {"phase", "number", "0", {}, "the receiver's periods start this fraction of a period later", {}}}},
      {"disturbance",
       {{"source", "choice", "", {"constant", "pulse", "random", "float32", "csv", "gcode"},
         "what produces the value; required", {}},
        {"scale", "number", "1", {}, "the value is multiplied by it; events can change it", {}},
        {"value", "number", "0", {}, "the constant", {"constant"}},
        {"amplitude", "number", "0", {}, "the pulse's height", pulse},
        {"period", "number", "1", {}, "the pulse's period in s", pulse},
        {"duty", "number", "0.5", {}, "the fraction of a period at amplitude", pulse},
        {"start", "number", "0", {}, "the first pulse's start in s; zero before", pulse},
        {"distribution", "choice", "uniform", {"uniform", "normal", "truncated_normal"}, "the distribution",
         random},
        {"mean", "number", "", {}, "the mean", random},
        {"min", "number", "-.inf", {}, "the smallest value", random},
        {"max", "number", ".inf", {}, "the largest value", random},
        {"std", "number", "0", {}, "the standard deviation", random},
        {"stream", "whole number", "0", {}, "an independent stream under the run's seed, 0 to 2^53", random},
        {"file", "path", "", {}, "the file, relative to the scenario's folder; required", with_file},
        {"column", "text", "", {}, "a header name, or an index; required", csv},
        {"header", "boolean", "true", {}, "the first line names the columns", csv},
        {"delimiter", "text", ",", {}, "the field separator", csv},
        {"decimal", "text", ".", {}, "the decimal separator", csv},
        {"start_sample", "whole number", "0", {}, "the first sample used", recorded},
        {"count", "whole number", "0", {}, "samples used; 0: all", recorded},
        {"end", "choice", "repeat", {"repeat", "hold"}, "after the last sample: start again, or hold it", recorded},
        {"made_by", "text", "", {}, "the command that makes a missing file, for the error", recorded},
        {"axis", "choice", "", {"x", "y", "z"}, "the trajectory's axis; required", gcode},
        {"quantity", "choice", "position", {"position", "velocity"}, "position in m, or velocity in m/s", gcode},
        {"travel_min", "number", "unlimited", {}, "the axis's travel, low end, in m", gcode},
        {"travel_max", "number", "unlimited", {}, "the axis's travel, high end, in m", gcode},
        {"acceleration", "number", "0.5", {}, "along the path, in m/s^2", gcode},
        {"rapid", "number", "0.1", {}, "the G0 speed in m/s", gcode}}},
      {"event",
       {{"at", "number", "", {}, "fire before the first step starting at or after this time (s)", {}},
        {"when", "condition", "", {}, "fire before the first step at whose start it holds", {}},
        {"set", "name: number", "", {}, "set a parameter, state, variable or input", {}},
        {"offset", "name: number", "", {}, "add to a state, variable or parameter", {}},
        {"scale", "name: number", "", {}, "multiply a disturbance source's output", {}},
        {"fault", "mapping", "", {}, "falsify what a sensor register reports", {}},
        {"note", "text", "the event as written", {}, "what the log, summary and recording show", {}}}},
      {"fault",
       {{"register", "whole number", "", {}, "the sensor register; required", {}},
        {"kind", "choice", "", {"bias", "gain", "frozen", "noise", "none"}, "what the fault does; required", {}},
        {"value", "number", "0", {}, "the bias, gain or noise level", {}}}},
      {"record",
       {{"file", "path", "", {}, "the recording, relative to the current directory; empty: none", {}},
        {"every", "whole number", "1", {}, "record every Nth step", {}},
        {"variables", "list of names", "all but constants", {}, "the recorded variables", {}}}},
      {"controller",
       {{"command", "list", "", {}, "[program, args...]; {device} and {port} are replaced; required", {}},
        {"exit_timeout", "seconds", "5", {}, "how long the program may take to exit after the run", {}}}},
      {"monitor",
       {{"enabled", "boolean", "true", {}, "false: keep the settings, serve only with --monitor", {}},
        {"bind", "text", "127.0.0.1", {}, "the address to serve on", {}},
        {"port", "whole number", "0", {}, "the port; 0: any free port, printed", {}},
        {"token", "text", "", {}, "a token the page must present", {}},
        {"rate", "number", "30", {}, "updates per second sent to the page", {}},
        {"start_paused", "boolean", "false", {}, "the run waits for the page's resume", {}},
        {"linger", "seconds", "0", {}, "keep serving this long after the run ends", {}},
        {"plots", "list of lists of names", "", {}, "what the page plots when it opens: 1 to 4 plots", {}},
        {"view", "choice", "none", {"antenna", "cnc", "none"}, "the page's 3D view; none: no 3D panel", {}}}},
      {"solver",
       {{"step", "seconds", "the plant's", {}, "the sampling period the scenario runs the plant at", {}},
        {"substeps", "whole number", "", {}, "solver substeps per period; unset: the plant's solver step is kept",
         {}}}},
      {"fmu",
       {{"interface", "choice", "model_exchange if offered", {"model_exchange", "co_simulation"},
         "which of the FMU's interfaces runs", {}},
        {"solver", "choice", "rk4", {"euler", "heun", "rk4"}, "Model Exchange: the fixed-step solver", {}},
        {"step", "seconds", "the FMU's stepSize", {}, "the sampling period", {}},
        {"substeps", "whole number", "1", {}, "solver steps or doStep calls per period", {}},
        {"event_tolerance", "seconds", "1e-10", {}, "Model Exchange: width a state event is located to", {}},
        {"instance", "text", "the model name", {}, "the instance name the FMU and the log use", {}},
        {"logging", "boolean", "false", {}, "ask the FMU for its debug log", {}}}},
      {"score",
       {{"mean", "name", "", {}, "mean of the variable", {}},
        {"rms", "name", "", {}, "root mean square", {}},
        {"max_abs", "name", "", {}, "largest absolute value", {}},
        {"max", "name", "", {}, "largest value", {}},
        {"min", "name", "", {}, "smallest value", {}},
        {"fraction_above", "name", "", {}, "fraction of the steps above threshold", {}},
        {"fraction_below", "name", "", {}, "fraction of the steps below threshold", {}},
        {"threshold", "number", "", {}, "the level a fraction counts against; required there", {}},
        {"from", "number", "0", {}, "the window's start (s)", {}},
        {"until", "number", "the end", {}, "the window's end (s)", {}},
        {"unit", "text", "the variable's", {}, "printed after the value", {}}}},
  };
}

}  // namespace

const std::vector<Section>& sections() {
  static const std::vector<Section> all = make_sections();
  return all;
}

const Section& section(std::string_view name) {
  for (const auto& s : sections()) {
    if (s.name == name) return s;
  }
  throw std::logic_error("the scenario format has no section '" + std::string(name) + "'");
}

std::vector<std::string> key_names(std::string_view section_name, std::string_view variant) {
  std::vector<std::string> names;
  for (const auto& k : section(section_name).keys) {
    bool applies = variant.empty() || k.only_for.empty();
    for (const auto v : k.only_for) applies = applies || v == variant;
    if (applies) names.emplace_back(k.name);
  }
  return names;
}

std::string type_text(const Key& key) {
  std::string text(key.type);
  for (std::size_t i = 0; i < key.allowed.size(); ++i) {
    text += (i == 0 ? ": " : ", ") + std::string(key.allowed[i]);
  }
  return text;
}

}  // namespace cadmus::scenario::format
