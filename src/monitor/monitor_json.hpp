// The JSON documents of the monitor's API (thesis section 6.3.1): the layout of a run, its live
// status, and the stream's frames and events. docs/monitor.md describes every field.
#pragma once

#include <nlohmann/json_fwd.hpp>
#include <span>
#include <string>
#include <tuple>
#include <vector>

#include "cadmus/monitor/monitor_server.hpp"
#include "cadmus/plant/plant.hpp"
#include "cadmus/run/live_status.hpp"
#include "cadmus/run/record_sink.hpp"

namespace cadmus::monitor {

// Compact JSON text; a string that is not valid UTF-8 (a request path of "%FF") has its
// bad bytes replaced instead of throwing.
std::string json_text(const nlohmann::json& value);

// GET /api/layout.
std::string layout_json(const run::RecordLayout& layout,
                        const std::vector<plant::VariableInfo>& variables,
                        const std::vector<SensorRegister>& sensors, double stream_rate_hz,
                        const std::vector<std::vector<std::string>>& default_plots = {},
                        const std::string& view = "none", const ProgrammedPath& path = {});

// What the monitor itself counts, shown beside the run's status.
struct MonitorCounters {
  std::uint64_t records = 0;  // records in frames the monitor received
  std::uint64_t frames = 0;
  std::uint64_t lost = 0;     // the monitor sink's own losses (part of lost_records)
  std::uint64_t clients = 0;  // open streams
};

// GET /api/status and the stream's status events.
// `score` is JSON already: "null" while running, the score_json array once ended.
std::string status_json(const run::LiveStatus& status, const MonitorCounters& counters,
                        const std::string& score = "null");
// [{"name", "unit", "what", "value"}, ...] from (name, unit, what, value) lines.
std::string score_json(const std::vector<std::tuple<std::string, std::string, std::string, double>>& lines);

// One frame from MonitorSink: {"t", "t0", "n", "v", "lo", "hi"}; non-finite values are null.
std::string frame_json(std::span<const double> frame, std::size_t columns);

// One applied event or command, with the text run::describe gives it.
std::string event_json(const run::EventRecord& event, const run::RecordLayout& layout,
                       const std::vector<plant::VariableInfo>& variables);

std::string_view to_string(run::EventKind kind) noexcept;

}  // namespace cadmus::monitor
