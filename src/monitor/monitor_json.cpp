#include "monitor_json.hpp"

#include <cmath>
#include <nlohmann/json.hpp>

#include "command_json.hpp"
#include "cadmus/run/run_status.hpp"

namespace cadmus::monitor {
namespace {

using nlohmann::json;

// JSON has no infinity: an unbounded range is null.
json finite_or_null(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }

json histogram_json(const run::LiveHistogram& h) {
  json counts = json::array();
  for (const auto& c : h.counts) counts.push_back(c.load(std::memory_order_relaxed));
  // Bin b holds durations in [2^b, 2^(b+1)) ns.
  return json{{"counts", std::move(counts)}, {"bin", "[2^b, 2^(b+1)) ns"}};
}

std::string run_status_name(run::RunStatus status) { return std::string(run::to_string(status)); }

json values(std::span<const double> v) {
  json out = json::array();
  for (double x : v) out.push_back(finite_or_null(x));
  return out;
}

// {"file", "variables": {"x", "y", "z"}, "chord_error_m", "points": [[x, y, z], ...]}, or
// null for a run without a programmed path.
json path_json(const ProgrammedPath& path) {
  if (path.points.empty()) return nullptr;
  json points = json::array();
  for (const auto& p : path.points) points.push_back({p[0], p[1], p[2]});
  return json{{"file", path.file},
              {"variables", {{"x", path.variables[0]}, {"y", path.variables[1]}, {"z", path.variables[2]}}},
              {"chord_error_m", path.chord_error_m},
              {"points", std::move(points)}};
}

}  // namespace

std::string json_text(const nlohmann::json& value) {
  return value.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
}

std::string layout_json(const run::RecordLayout& layout,
                        const std::vector<plant::VariableInfo>& variables,
                        const std::vector<SensorRegister>& sensors, double stream_rate_hz,
                        const std::vector<std::vector<std::string>>& default_plots,
                        const std::string& view, const ProgrammedPath& path) {
  json columns = json::array();
  for (const auto& c : layout.columns) {
    columns.push_back({{"name", c.name},
                       {"unit", c.unit},
                       {"kind", plant::to_string(c.kind)},
                       {"type", plant::to_string(c.type)}});
  }
  json vars = json::array();
  for (const auto& v : variables) {
    vars.push_back({{"name", v.name},
                    {"unit", v.unit},
                    {"kind", plant::to_string(v.kind)},
                    {"type", plant::to_string(v.type)},
                    {"length", v.length},
                    {"min", finite_or_null(v.min)},
                    {"max", finite_or_null(v.max)}});
  }
  json regs = json::array();
  for (const auto& s : sensors) {
    regs.push_back({{"register", s.register_id}, {"name", s.name}, {"variable", s.variable}});
  }
  return json{{"plant", layout.plant_name},
              {"scenario", layout.scenario_file},
              {"seed", layout.seed},
              {"step_s", layout.step_s},
              {"columns", std::move(columns)},
              {"variables", std::move(vars)},
              {"sensors", std::move(regs)},
              {"events", layout.scenario_events},
              {"stream_rate_hz", stream_rate_hz},
              {"default_plots", default_plots},
              {"view", view},
              {"programmed_path", path_json(path)}}
      .dump(-1, ' ', false, json::error_handler_t::replace);
}

std::string score_json(const std::vector<std::tuple<std::string, std::string, std::string, double>>& lines) {
  json out = json::array();
  for (const auto& [name, unit, what, value] : lines) {
    out.push_back({{"name", name}, {"unit", unit}, {"what", what}, {"value", finite_or_null(value)}});
  }
  return out.dump(-1, ' ', false, json::error_handler_t::replace);
}

std::string status_json(const run::LiveStatus& s, const MonitorCounters& counters,
                        const std::string& score) {
  const auto steps = s.steps.load(std::memory_order_relaxed);
  const double sim = s.simulated_s.load(std::memory_order_relaxed);
  const double wall = s.wall_s.load(std::memory_order_relaxed);
  const auto status = s.status.load(std::memory_order_relaxed);
  return json{{"steps", steps},
              {"simulated_s", sim},
              {"wall_s", wall},
              {"real_time_factor", wall > 0.0 ? json(sim / wall) : json(nullptr)},
              {"steps_per_s", wall > 0.0 ? json(static_cast<double>(steps) / wall) : json(nullptr)},
              {"overruns", s.overruns.load(std::memory_order_relaxed)},
              {"missed_periods", s.missed_periods.load(std::memory_order_relaxed)},
              {"lost_records", s.lost_records.load(std::memory_order_relaxed)},
              {"paused", s.paused.load(std::memory_order_relaxed)},
              {"running", s.running.load(std::memory_order_relaxed)},
              {"ended", status != run::RunStatus::running},
              {"status", run_status_name(status)},
              {"reason", s.end_reason()},
              {"compute", histogram_json(s.compute)},
              {"latency", histogram_json(s.latency)},
              {"cycle", histogram_json(s.cycle)},
              {"monitor",
               {{"records", counters.records},
                {"frames", counters.frames},
                {"lost", counters.lost},
                {"clients", counters.clients}}},
              {"score", json::parse(score)}}
      .dump(-1, ' ', false, json::error_handler_t::replace);
}

std::string frame_json(std::span<const double> frame, std::size_t columns) {
  return json{{"t", finite_or_null(frame[0])},
              {"t0", finite_or_null(frame[1])},
              {"n", static_cast<std::uint64_t>(frame[2])},
              {"v", values(frame.subspan(3, columns))},
              {"lo", values(frame.subspan(3 + columns, columns))},
              {"hi", values(frame.subspan(3 + 2 * columns, columns))}}
      .dump(-1, ' ', false, json::error_handler_t::replace);
}

std::string_view to_string(run::EventKind kind) noexcept {
  using run::EventKind;
  switch (kind) {
    case EventKind::scenario_event:
      return "scenario_event";
    case EventKind::set_variable:
      return "set_variable";
    case EventKind::offset_variable:
      return "offset_variable";
    case EventKind::scale_disturbance:
      return "scale_disturbance";
    case EventKind::sensor_fault:
      return "sensor_fault";
    case EventKind::pause:
      return "pause";
    case EventKind::resume:
      return "resume";
    case EventKind::stop:
      return "stop";
  }
  return "unknown";
}

std::string event_json(const run::EventRecord& e, const run::RecordLayout& layout,
                       const std::vector<plant::VariableInfo>& variables) {
  json out{{"step", e.step},
           {"t", finite_or_null(e.time_s)},
           {"kind", to_string(e.kind)},
           {"text", run::describe(e, layout, variables)}};
  using run::EventKind;
  switch (e.kind) {
    case EventKind::scenario_event:
      out["index"] = e.index;
      break;
    case EventKind::set_variable:
    case EventKind::offset_variable:
    case EventKind::scale_disturbance:
      out["variable"] = e.index < variables.size() ? json(variables[e.index].name) : json(nullptr);
      out["element"] = e.element;
      out["value"] = finite_or_null(e.value);
      break;
    case EventKind::sensor_fault:
      out["register"] = e.register_id;
      out["fault"] = fault_name(e.fault);
      out["value"] = finite_or_null(e.value);
      break;
    case EventKind::pause:
    case EventKind::resume:
    case EventKind::stop:
      break;
  }
  return json_text(out);
}

}  // namespace cadmus::monitor
