// What a Session holds: the checked scenario, the loaded plant bound to it,
// and, once started, the link, the recordings, the monitor, the controller
// program and the executive. Private to the session layer.
#pragma once

#include <atomic>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "cadmus/link/link.hpp"
#include "cadmus/link/register_map.hpp"
#include "cadmus/monitor/monitor_server.hpp"
#include "cadmus/plant/plant.hpp"
#include "cadmus/record/recording.hpp"
#include "cadmus/run/command_queue.hpp"
#include "cadmus/run/live_status.hpp"
#include "cadmus/run/run_report.hpp"
#include "cadmus/session.hpp"
#include "controller_link.hpp"
#include "run/controller_process.hpp"
#include "run/executive.hpp"
#include "run/realtime_setup.hpp"
#include "run/resolved_scenario.hpp"
#include "scenario/scenario_spec.hpp"

namespace cadmus {

// A sink that hands every record to the caller's function.
class CallbackSink final : public run::RecordSink {
 public:
  explicit CallbackSink(std::function<void(std::span<const double>)> f) : f_(std::move(f)) {}
  bool push(std::span<const double> record) noexcept override;
  bool push_event(const run::EventRecord&) noexcept override { return true; }
  void close() override {}
  [[nodiscard]] std::uint64_t lost() const noexcept override { return 0; }
  [[nodiscard]] std::uint64_t written() const noexcept override { return written_; }

 private:
  std::function<void(std::span<const double>)> f_;
  std::uint64_t written_ = 0;
};

struct Session::Impl {
  SessionOptions options;
  std::filesystem::path file;  // the scenario's, or the plant's
  scenario::ScenarioSpec spec;
  std::optional<plant::Plant> plant;
  std::optional<run::ResolvedScenario> resolved;
  run::RecordLayout layout;
  std::vector<std::vector<std::string>> first_plots;  // the monitor's

  // Started:
  bool started = false;
  bool finished = false;
  std::unique_ptr<link::RegisterMap> map;
  ControllerLink link;
  std::unique_ptr<record::Recording> recording;  // the binary log, a live CSV, an export
  run::LiveStatus live;
  run::CommandQueue commands;
  std::unique_ptr<monitor::MonitorServer> monitor;
  std::unique_ptr<run::ControllerProcess> controller;
  std::optional<run::RealtimePreparation> realtime;
  std::vector<run::RecordSink*> extra_sinks;
  std::vector<std::unique_ptr<CallbackSink>> callbacks;
  std::unique_ptr<run::Executive> executive;
  std::atomic<bool> pause_request{false};
  std::atomic<bool> stop_request{false};
  std::optional<run::ConditionCheck> until;  // run_until's, kept while the executive may read it
  run::RunReport report;

  void open_recordings();
  void open_monitor();
  void start_controller();
  run::RunStatus advance(const run::Hold& hold);
  void finish();
  void finish_recording();
  void linger();
};

// Reads, checks, builds and binds; throws cadmus::Error with diagnostics.
std::unique_ptr<Session::Impl> open_scenario_file(const std::filesystem::path& file, SessionOptions options);
std::unique_ptr<Session::Impl> open_scenario_text(const std::string& yaml, const std::filesystem::path& as_file,
                                                  SessionOptions options);
std::unique_ptr<Session::Impl> open_plant_offline(const std::filesystem::path& file, SessionOptions options);

// The end-of-run report from the executive's result and what was around it.
void fill_report(Session::Impl& s, const run::RunResult& result);

}  // namespace cadmus
