#include "replay_log.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>

#include "monitor_json.hpp"

namespace cadmus::monitor {
namespace {

using nlohmann::json;

json finite_or_null(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }

// "12.5", "0.005", "155.2": seconds to the tenth of a millisecond, without trailing zeros.
std::string seconds(double t) {
  auto text = fmt::format("{:.4f}", t);
  while (text.size() > 1 && text.back() == '0') text.pop_back();
  if (text.back() == '.') text.pop_back();
  return text;
}

std::string join(const std::vector<std::string>& parts, const std::string& between) {
  std::string out;
  for (std::size_t i = 0; i < parts.size(); ++i) out += (i ? between : "") + parts[i];
  return out;
}

// The last, lowest and highest of each column over records [a, b) of the log.
json bucket_json(const record::LogReader& log, std::size_t a, std::size_t b,
                 const std::vector<std::size_t>& columns) {
  json v = json::array(), lo = json::array(), hi = json::array();
  for (const auto c : columns) {
    double low = std::numeric_limits<double>::infinity();
    double high = -low;
    for (std::size_t i = a; i < b; ++i) {
      const double x = log.record(i)[c + 1];
      if (std::isnan(x)) continue;  // a NaN would hide the others' extremes
      low = std::min(low, x);
      high = std::max(high, x);
    }
    v.push_back(finite_or_null(log.record(b - 1)[c + 1]));
    lo.push_back(low <= high ? finite_or_null(low) : json(nullptr));
    hi.push_back(low <= high ? finite_or_null(high) : json(nullptr));
  }
  return json{{"t", finite_or_null(log.record(b - 1)[0])},
              {"t0", finite_or_null(log.record(a)[0])},
              {"n", b - a},
              {"v", std::move(v)},
              {"lo", std::move(lo)},
              {"hi", std::move(hi)}};
}

// Where a damaged chunk's records are missing: nulls, so that the plot shows a gap.
json gap_json(const record::LogReader& log, std::size_t after, std::size_t columns) {
  const double t = 0.5 * (log.record(after - 1)[0] + log.record(after)[0]);
  const json nulls = json(std::vector<std::nullptr_t>(columns, nullptr));
  return json{{"t", finite_or_null(t)}, {"t0", finite_or_null(t)}, {"n", 0},
              {"v", nulls},           {"lo", nulls},              {"hi", nulls}};
}

}  // namespace

ReplayLog::ReplayLog(const std::filesystem::path& file) : log_(file) {
  for (const auto& g : log_.gaps()) {
    const bool lost_records = g.first_step_lost <= g.last_step_lost;
    if (lost_records && g.records_before > 0 && g.records_before < log_.record_count())
      gap_starts_.push_back(g.records_before);
  }
  std::sort(gap_starts_.begin(), gap_starts_.end());
  gap_starts_.erase(std::unique(gap_starts_.begin(), gap_starts_.end()), gap_starts_.end());
}

double ReplayLog::first_time() const noexcept { return records() ? log_.record(0)[0] : 0.0; }

double ReplayLog::last_time() const noexcept {
  return records() ? log_.record(records() - 1)[0] : 0.0;
}

std::int64_t ReplayLog::step_of(double time_s) const noexcept {
  const double steps = time_s / log_.header().layout.step_s;
  return std::isfinite(steps) ? std::llround(std::clamp(steps, -9.0e18, 9.0e18)) : 0;
}

std::size_t ReplayLog::lower_index(double time_s) const noexcept {
  std::size_t lo = 0, hi = records();
  while (lo < hi) {  // records are in time order, also across a damaged chunk skipped
    const std::size_t mid = lo + (hi - lo) / 2;
    if (log_.record(mid)[0] < time_s) lo = mid + 1;
    else hi = mid;
  }
  return lo;
}

// The time between records as recorded (a scenario's `record.every` keeps every N-th step):
// the smallest spacing among the first records, or the plant's step for fewer than two.
double ReplayLog::record_step_s() const noexcept {
  double step = std::numeric_limits<double>::infinity();
  for (std::size_t i = 1; i < std::min<std::size_t>(records(), 65); ++i) {
    const double d = log_.record(i)[0] - log_.record(i - 1)[0];
    if (d > 0.0) step = std::min(step, d);
  }
  return std::isfinite(step) ? step : log_.header().layout.step_s;
}

std::string ReplayLog::end_message() const {
  const auto where = [&](std::size_t i) {
    const double t = log_.record(i)[0];
    return "step " + std::to_string(step_of(t)) + ", t = " + seconds(t) + " s";
  };
  const std::string last = records() ? where(records() - 1) : std::string("no record");
  if (log_.complete()) {
    const auto& e = *log_.end();
    std::string text = "closed cleanly at " + last + " (end marker: " +
                       std::to_string(e.records_written) + " records and " +
                       std::to_string(e.events_written) + " events written";
    if (e.records_lost > 0) text += "; the recorder lost " + std::to_string(e.records_lost) + " records";
    return text + ")";
  }
  std::vector<std::string> parts;
  for (const auto& g : log_.gaps()) {
    const std::string after =
        g.records_before == 0 ? "before the first record" : "after " + where(g.records_before - 1);
    parts.push_back("the file has a damaged chunk " + after + " (" + g.describe() + ")" +
                    (g.to_end ? "; nothing intact follows it" : ""));
  }
  const bool lost_to_end = !log_.gaps().empty() && log_.gaps().back().to_end;
  if (!log_.end() && !lost_to_end) {
    parts.push_back("the file stops after " + last + " (" +
                    (log_.tail_problem().empty() ? std::string("")
                                                 : log_.tail_problem() + "; ") +
                    "no end marker: the run did not close its recording)");
  } else if (log_.end() && !log_.tail_problem().empty() && !lost_to_end) {
    parts.push_back(log_.tail_problem());
  }
  return "ends at " + last + ": " + join(parts, "; ");
}

std::string ReplayLog::layout_json(const std::vector<std::vector<std::string>>& default_plots,
                                   const std::string& view) const {
  const auto& h = log_.header();
  auto out = json::parse(monitor::layout_json(h.layout, h.variables, {}, 30.0, default_plots, view));
  json events = json::array();
  for (const auto& e : log_.events()) events.push_back(json::parse(event_json(e, h.layout, h.variables)));
  out["replay"] = {{"file", log_.file().string()},
                   {"from", first_time()},
                   {"to", last_time()},
                   {"records", records()},
                   {"record_every", h.record_every},
                   {"record_step_s", record_step_s()},
                   {"start_unix_ns", h.start_unix_ns},
                   {"events", std::move(events)}};
  return json_text(out);
}

std::string ReplayLog::status_json() const {
  json gaps = json::array();
  for (const auto& g : log_.gaps()) {
    gaps.push_back({{"offset", g.offset}, {"bytes", g.bytes}, {"to_end", g.to_end}, {"text", g.describe()}});
  }
  const auto& end = log_.end();
  const char* status = log_.complete() ? "recorded" : log_.damaged() ? "damaged" : "cut short";
  return json_text(json{{"replay", true},
                        {"ended", true},
                        {"running", false},
                        {"paused", false},
                        {"status", status},
                        {"complete", log_.complete()},
                        {"damaged", log_.damaged()},
                        {"message", end_message()},
                        {"steps", records() ? step_of(last_time()) : 0},
                        {"simulated_s", last_time()},
                        {"records", records()},
                        {"lost_records", end ? json(end->records_lost) : json(nullptr)},
                        {"gaps", std::move(gaps)},
                        {"score", nullptr}});
}

std::string ReplayLog::data_json(const ReplayQuery& q) const {
  json frames = json::array();
  const std::size_t count = records();
  const std::size_t i0 = lower_index(q.from);
  const std::size_t i1 = std::max(i0, lower_index(std::nextafter(q.to, q.to + 1.0)));  // past `to`
  const std::size_t n = i1 - i0;
  const std::size_t points = std::max<std::size_t>(1, q.points);
  // Buckets of `size` records on a grid fixed to the log, one more on either side.
  const std::size_t size = n <= points ? 1 : (n + points - 1) / points;
  std::size_t a = i0 / size * size;
  a = a >= size ? a - size : 0;
  const std::size_t b_end = std::min(count, (i1 + size - 1) / size * size + size);
  auto gap = std::upper_bound(gap_starts_.begin(), gap_starts_.end(), a);
  while (a < b_end) {
    std::size_t b = std::min(b_end, a + size - a % size);
    if (gap != gap_starts_.end() && *gap < b) b = *gap;  // a bucket ends where records are missing
    frames.push_back(bucket_json(log_, a, b, q.columns));
    if (gap != gap_starts_.end() && *gap == b && b < b_end) {
      frames.push_back(gap_json(log_, b, q.columns.size()));
      ++gap;
    }
    a = b;
  }
  json names = json::array();
  for (const auto c : q.columns) names.push_back(log_.header().layout.columns[c].name);
  return json_text(json{{"from", q.from},
                        {"to", q.to},
                        {"records", n},
                        {"bucket", size},
                        {"full", size == 1},
                        {"columns", std::move(names)},
                        {"frames", std::move(frames)}});
}

std::string ReplayLog::record_json(double time_s) const {
  if (records() == 0) return json_text(json{{"t", nullptr}, {"step", nullptr}, {"index", nullptr}, {"v", json::array()}});
  // A record within a millionth of the record step after `time_s` counts as at it: the
  // slider's 90 s shows the record of 90 s however its time was rounded (89.99999999999999).
  const double at = time_s + 1e-6 * record_step_s();
  const std::size_t after = lower_index(std::nextafter(at, at + 1.0));
  const std::size_t i = after == 0 ? 0 : after - 1;
  const auto r = log_.record(i);
  json v = json::array();
  for (std::size_t c = 1; c < r.size(); ++c) v.push_back(finite_or_null(r[c]));
  return json_text(json{{"t", finite_or_null(r[0])}, {"step", step_of(r[0])}, {"index", i}, {"v", std::move(v)}});
}

}  // namespace cadmus::monitor
