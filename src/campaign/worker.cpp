// One run of a campaign, in this process: the scenario opened through
// cadmus::Session with the run's values and seed, its records folded into the
// campaign's recording metrics as they come (every record, whatever the
// recording file keeps), its score read from the report, its result written.
#include <fmt/core.h>

#include <chrono>
#include <cmath>
#include <fstream>
#include <limits>

#include "cadmus/campaign/backends.hpp"
#include "cadmus/session.hpp"

namespace cadmus::campaign {
namespace {

namespace fs = std::filesystem;
using K = Metric::Kind;

// A metric over the records, as the scenario's score figures are over steps.
class Accumulator {
 public:
  Accumulator(const Metric& m, std::size_t column) : m_(m), column_(column) {}
  void observe(std::span<const double> record) noexcept {
    constexpr double slack = 1e-9;  // a record's time is k h, rounded
    const double t = record[0];
    if (t < m_.from_s - slack || t > m_.until_s + slack) return;
    const double v = record[column_];
    switch (m_.kind) {
      case K::mean: sum_ += v; break;
      case K::rms: sum_ += v * v; break;
      case K::max_abs: extreme_ = std::max(extreme_, std::abs(v)); break;
      case K::max: extreme_ = count_ == 0 ? v : std::max(extreme_, v); break;
      case K::min: extreme_ = count_ == 0 ? v : std::min(extreme_, v); break;
      case K::fraction_above: sum_ += v > m_.threshold ? 1.0 : 0.0; break;
      case K::fraction_below: sum_ += v < m_.threshold ? 1.0 : 0.0; break;
      case K::final_value: extreme_ = v; break;
      case K::score: break;
    }
    ++count_;
  }
  [[nodiscard]] double value() const noexcept {
    if (count_ == 0) return std::numeric_limits<double>::quiet_NaN();
    switch (m_.kind) {
      case K::mean:
      case K::fraction_above:
      case K::fraction_below: return sum_ / static_cast<double>(count_);
      case K::rms: return std::sqrt(sum_ / static_cast<double>(count_));
      default: return extreme_;
    }
  }

 private:
  Metric m_;
  std::size_t column_;
  double sum_ = 0.0, extreme_ = 0.0;
  long long count_ = 0;
};

std::size_t column_of(const run::RecordLayout& layout, const std::string& name) {
  for (std::size_t i = 0; i < layout.columns.size(); ++i) {
    if (layout.columns[i].name == name) return i + 1;
  }
  return 0;  // time_s
}

SessionOptions options_for(const Campaign& c, const RunPlan& plan, const WorkerOptions& w) {
  SessionOptions o;
  o.duration_s = c.duration_s;
  o.clock = c.clock;
  o.controller = c.controller;
  o.controller_folder = c.controller_folder;
  o.monitor = false;
  const auto recording = recording_name(c, plan.index);
  o.record = recording.empty() ? std::string() : (c.results / recording).string();
  o.controller_output = (c.results / log_name(c, plan.index)).string();
  o.seed = plan.seed;
  o.interrupt = w.interrupt;
  for (const auto& [name, value] : plan.values) {
    if (name != "seed") o.sets.push_back(name + "=" + value);
  }
  return o;
}

std::string log_head(const Campaign& c, const RunPlan& plan) {
  std::string out = "campaign: " + c.file.string() + "\nscenario: " + c.scenario.string() + "\n";
  out += fmt::format("run: {}\n", plan.index);
  if (plan.seed) out += fmt::format("seed: {}\n", *plan.seed);
  for (const auto& [name, value] : plan.values) {
    if (name != "seed") out += name + ": " + value + "\n";
  }
  return out;
}

std::vector<double> score_metrics(const Campaign& c, const run::RunReport& report, const std::vector<double>& recorded) {
  std::vector<double> out = recorded;
  for (std::size_t m = 0; m < c.metrics.size(); ++m) {
    if (c.metrics[m].kind != K::score) continue;
    for (const auto& f : report.score) {
      if (f.name == c.metrics[m].source) out[m] = f.value;
    }
  }
  return out;
}

}  // namespace

RunResult run_in_process(const Campaign& c, const RunPlan& plan, const WorkerOptions& w) {
  RunResult result;
  result.index = plan.index;
  result.values = plan.values;
  result.seed = plan.seed.value_or(0);
  result.metrics.assign(c.metrics.size(), std::numeric_limits<double>::quiet_NaN());
  const auto options = options_for(c, plan, w);
  fs::create_directories(fs::path(options.controller_output).parent_path());
  std::ofstream(options.controller_output, std::ios::trunc) << log_head(c, plan);
  const auto start = std::chrono::steady_clock::now();
  std::string text;
  try {
    auto session = Session::open(c.scenario, options);
    std::vector<Accumulator> accumulators;
    std::vector<std::size_t> slots;
    for (std::size_t m = 0; m < c.metrics.size(); ++m) {
      if (c.metrics[m].kind == K::score) continue;
      accumulators.emplace_back(c.metrics[m], column_of(session.layout(), c.metrics[m].source));
      slots.push_back(m);
    }
    if (!accumulators.empty()) {
      session.on_record([&](std::span<const double> record) {
        for (auto& a : accumulators) a.observe(record);
      });
    }
    if (!plan.seed) text += fmt::format("seed: {} (the scenario's)\n", session.report().seed);
    session.run();
    const auto& report = session.finish();
    std::vector<double> recorded(c.metrics.size(), std::numeric_limits<double>::quiet_NaN());
    for (std::size_t i = 0; i < accumulators.size(); ++i) recorded[slots[i]] = accumulators[i].value();
    result.metrics = score_metrics(c, report, recorded);
    result.status = std::string(run::to_string(report.status));
    result.reason = report.reason;
    result.seed = report.seed;
    if (w.describe) text += w.describe(report);
  } catch (const Error& e) {
    result.status = "error";
    result.reason = e.what();
    text += std::string("cadmus: error: ") + e.what() + "\n";
  }
  result.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::ofstream(options.controller_output, std::ios::app) << text;
  write_result(c, result);
  return result;
}

}  // namespace cadmus::campaign
