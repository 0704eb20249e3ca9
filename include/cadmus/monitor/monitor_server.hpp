// The browser monitor's server inside the cadmus process: UI files, layout, live status,
// a stream of decimated records and events, and commands to the run (thesis section 6.3.1).
#pragma once

#include <array>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "cadmus/plant/plant.hpp"
#include "cadmus/run/command_queue.hpp"
#include "cadmus/run/live_status.hpp"
#include "cadmus/run/record_sink.hpp"

namespace cadmus::monitor {

// A sensor register a fault may be injected on, as the scenario's link maps it.
struct SensorRegister {
  int register_id = 0;   // 0 .. link::register_count - 1
  std::string name;      // the register's name in the scenario ("speed")
  std::string variable;  // what it carries ("omega")
};

// The tool path a G-code program commands (a scenario's `source: gcode` position
// references), for the page's CNC view to draw beside the path the axes trace.
struct ProgrammedPath {
  std::string file;                           // the program, as the scenario names it
  std::array<std::string, 3> variables;       // the x, y and z references it feeds ("": none)
  double chord_error_m = 0.0;                 // how far an arc's chords may leave the circle
  std::vector<std::array<double, 3>> points;  // metres, in program order; empty: no program
};

struct MonitorOptions {
  std::string bind_address = "127.0.0.1";  // numeric IPv4 or IPv6, or "localhost"
  int port = 0;                            // 0: any free port (see port())
  // Required from every request when set. Empty: none on a loopback address; on any
  // other address one is generated (see token()).
  std::string token;
  bool require_token = false;           // demand a token on loopback too (generated when empty)
  std::filesystem::path web_root;       // the built UI (index.html); without it, a plain page
  double stream_rate_hz = 30.0;         // frames per second on the stream, 1 to 60
  std::vector<SensorRegister> sensors;  // fault targets; empty: any register id is passed on
  // The page's first plots (record column names, one list per plot); empty: its own choice.
  std::vector<std::vector<std::string>> default_plots;
  // The page's 3D view, as the scenario names it: "antenna", "cnc" or "none" (no panel).
  std::string view = "none";
  ProgrammedPath programmed_path;  // the CNC view's programmed path; none when empty
};

// Runs its own thread from construction to stop(). The layout and variables are copied;
// `commands` and `status` must outlive the server. The server is the command queue's
// only producer.
class MonitorServer {
 public:
  // Throws cadmus::Error (invalid_argument) naming the address, port or rate when the
  // socket cannot be bound or an option is out of range.
  MonitorServer(MonitorOptions options, const run::RecordLayout& layout,
                const std::vector<plant::VariableInfo>& variables, run::CommandQueue& commands,
                const run::LiveStatus& status);
  ~MonitorServer();  // stop()
  MonitorServer(const MonitorServer&) = delete;
  MonitorServer& operator=(const MonitorServer&) = delete;

  // Give it to the executive with the other sinks: it takes every recorded step.
  run::RecordSink& sink() noexcept;
  [[nodiscard]] int port() const noexcept;
  // "http://127.0.0.1:8080/", with "?token=..." when a token is required: the address
  // to print for the user.
  [[nodiscard]] std::string url() const;
  [[nodiscard]] const std::string& token() const noexcept;  // empty when none is required
  // The run's score once it has ended ([{name, unit, value, what}], value NaN for
  // none), shown by the page; may be called from any thread.
  struct ScoreLine {
    std::string name, unit, what;
    double value;
  };
  void set_score(const std::vector<ScoreLine>& score);
  // Sends the streams what is left and the final status, closes every connection and
  // joins the thread; idempotent.
  void stop();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace cadmus::monitor
