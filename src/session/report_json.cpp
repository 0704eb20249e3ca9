// The report as JSON, made by the JSON library (names escaped, non-finite
// values as null), for --timing-json, --score-json and scripts.
#include <cmath>
#include <nlohmann/json.hpp>

#include "cadmus/run/run_report.hpp"

namespace cadmus::run {
namespace {

using nlohmann::json;

json number_or_null(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }

json histogram(const DurationHistogram& h) {
  return {{"count", h.count()},
          {"mean_ns", h.mean_ns()},
          {"p50_ns", h.quantile_ns(0.5)},
          {"p99_ns", h.quantile_ns(0.99)},
          {"p999_ns", h.quantile_ns(0.999)},
          {"max_ns", h.max_ns()}};
}

std::string text(const json& j) { return j.dump(1, ' ', false, json::error_handler_t::replace) + "\n"; }

}  // namespace

std::string timing_json(const RunReport& r) {
  return text({{"status", to_string(r.status)},
               {"steps", r.steps},
               {"simulated_s", r.simulated_s},
               {"wall_s", r.wall_s},
               {"overruns", r.overruns},
               {"missed_periods", r.missed_periods},
               {"lost_records", r.lost_records()},
               {"compute", histogram(r.compute)},
               {"latency", histogram(r.latency)},
               {"cycle", histogram(r.cycle)}});
}

std::string score_json(const RunReport& r) {
  json out = json::object();
  for (const auto& f : r.score) out[f.name] = number_or_null(f.value);
  return text(out);
}

}  // namespace cadmus::run
