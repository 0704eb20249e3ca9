// The browser monitor on a finished recording (docs/monitor.md "Replay"): the same page
// and the same access rules as a live run's monitor, serving a binary log read once: the
// whole run, any time range within a point budget, the record at any time, the events,
// and how the recording ends (closed cleanly, cut short, or with damaged chunks skipped).
#pragma once

#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace cadmus::monitor {

// The monitor section of a scenario file: its `plots` and `view`.
struct ScenarioMonitorLayout {
  std::vector<std::vector<std::string>> plots;
  std::string view = "none";
};

struct ReplayOptions {
  std::string bind_address = "127.0.0.1";  // numeric IPv4 or IPv6, or "localhost"
  int port = 0;                            // 0: any free port
  std::string token;                       // as MonitorOptions::token
  bool require_token = false;
  std::filesystem::path web_root;          // the built UI (index.html)
  // The page's first plots (record column names, one list per plot) and its 3D view
  // ("antenna", "cnc" or "none"), from the recorded scenario's monitor section.
  std::vector<std::vector<std::string>> default_plots;
  std::string view = "none";
  // When set, called once the log is read, with the scenario file it names ("" when
  // none), for the plots and view above; what it returns replaces them.
  std::function<ScenarioMonitorLayout(const std::string& scenario_file)> layout_for;
};

class ReplayServer {
 public:
  // Reads the log (a tail cut short or a damaged chunk is served up to what is intact)
  // and starts serving. Throws cadmus::Error naming the file when the log cannot be read
  // at all, or the address, port or token when the socket cannot be bound.
  ReplayServer(const std::filesystem::path& log, ReplayOptions options);
  ~ReplayServer();  // stop()
  ReplayServer(const ReplayServer&) = delete;
  ReplayServer& operator=(const ReplayServer&) = delete;

  [[nodiscard]] int port() const noexcept;
  [[nodiscard]] std::string url() const;  // "http://127.0.0.1:PORT/", "?token=..." when required
  [[nodiscard]] const std::string& token() const noexcept;
  // How the recording ends: "closed cleanly at step K, t = T s (...)", or "ends at step K,
  // t = T s: the file stops after ... / has a damaged chunk after ...".
  [[nodiscard]] std::string end_message() const;
  [[nodiscard]] bool complete() const noexcept;  // closed cleanly, nothing skipped
  [[nodiscard]] std::size_t records() const noexcept;
  [[nodiscard]] std::string scenario_file() const;  // as the log names it ("" when none)
  // Names of default_plots that the log does not record (dropped from the page's plots).
  [[nodiscard]] const std::vector<std::string>& unknown_plot_names() const noexcept;
  void stop();  // closes every connection and joins the thread; idempotent

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// A scenario file's monitor section. Throws cadmus::Error with the file's diagnostics
// when it is not a readable scenario.
ScenarioMonitorLayout scenario_monitor_layout(const std::filesystem::path& scenario);

// Where the scenario a log names may still be read: the name itself (absolute, or from
// the current folder), else beside the log; empty when neither is a file.
std::filesystem::path find_recorded_scenario(const std::string& named, const std::filesystem::path& log);

}  // namespace cadmus::monitor
