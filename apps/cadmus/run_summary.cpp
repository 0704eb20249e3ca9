#include "run_summary.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>

#include "cadmus/error.hpp"

namespace cadmus::app {
namespace {

std::string timing(const run::RunReport& r) {
  std::string out = fmt::format(
      "  {} step{} of {} s = {:.6g} s simulated in {:.3f} s wall (real-time factor {:.3g})\n", r.steps,
      r.steps == 1 ? "" : "s", r.step_s, r.simulated_s, r.wall_s, r.wall_s > 0 ? r.simulated_s / r.wall_s : 0.0);
  const auto& c = r.compute;
  out += fmt::format("  compute per step: mean {:.2f} us, p50 {:.1f} us, p99 {:.1f} us, p99.9 {:.1f} us, max {:.1f} us\n",
                     c.mean_ns() / 1e3, c.quantile_ns(0.5) / 1e3, c.quantile_ns(0.99) / 1e3,
                     c.quantile_ns(0.999) / 1e3, c.max_ns() / 1e3);
  if (r.latency.count() > 0) {
    const auto& w = r.latency;
    out += fmt::format("  wake-up latency: p50 {:.1f} us, p99 {:.1f} us, p99.9 {:.1f} us, max {:.1f} us; "
                       "{} overruns (policy {}), {} periods skipped\n",
                       w.quantile_ns(0.5) / 1e3, w.quantile_ns(0.99) / 1e3, w.quantile_ns(0.999) / 1e3,
                       w.max_ns() / 1e3, r.overruns, r.overrun_policy, r.missed_periods);
  }
  if (r.cycle.count() > 0) {
    const auto& k = r.cycle;
    out += fmt::format("  controller cycle: p50 {:.1f} us, p99 {:.1f} us, p99.9 {:.1f} us, max {:.1f} us\n",
                       k.quantile_ns(0.5) / 1e3, k.quantile_ns(0.99) / 1e3, k.quantile_ns(0.999) / 1e3,
                       k.max_ns() / 1e3);
  }
  return out;
}

std::string events(const run::RunReport& r) {
  std::string out;
  for (const auto& e : r.events) {
    const std::string from = e.source == run::EventSource::scenario ? "" : fmt::format(" ({})", run::to_string(e.source));
    out += fmt::format("  event at t = {:.6g} s (step {}){}: {}\n", e.time_s, e.step, from, e.text);
  }
  if (r.events_not_listed > 0) out += fmt::format("  and {} more events, not listed\n", r.events_not_listed);
  return out;
}

std::string counters(const run::RunReport& r) {
  std::string out;
  if (r.link) {
    const auto& k = *r.link;
    out += fmt::format("  link {}: {} bytes in, {} out, {} garbage bytes, {} truncated writes, "
                       "{} malformed datagrams, {} retries answered\n",
                       r.link_name, k.bytes_in, k.bytes_out, k.garbage_bytes, k.truncated_writes,
                       k.malformed_datagrams, k.retries_answered);
    if (!r.link_detail.empty()) out += fmt::format("  link {}: {}\n", r.link_name, r.link_detail);
  }
  if (r.registers) {
    const auto& k = *r.registers;
    out += fmt::format("  registers: {} unmapped reads, {} refused writes, {} saturated sensor values\n",
                       k.unmapped_reads, k.refused_writes, k.saturated_sensors);
  }
  if (r.commands_refused > 0) out += fmt::format("  {} commands refused\n", r.commands_refused);
  return out;
}

std::string recordings(const run::RunReport& r) {
  std::string out;
  std::size_t dat_files = 0;
  for (const auto& rec : r.recordings) {
    if (rec.format == "cadlog") {
      out += fmt::format("  recorded {} step{} to {} ({} lost)\n", rec.written, rec.written == 1 ? "" : "s",
                         rec.path, rec.lost);
    } else if (rec.format == "csv") {
      out += fmt::format("  and as CSV to {} ({} row{})\n", rec.path, rec.written, rec.written == 1 ? "" : "s");
    } else if (rec.format == "mat") {
      out += fmt::format("  exported to {}\n", rec.path);
    } else {
      ++dat_files;
    }
    if (!rec.failure.empty()) out += fmt::format("  recording failed: {}\n", rec.failure);
  }
  if (dat_files > 0) {
    out += fmt::format("  exported {} float32 files, e.g. {}\n", dat_files, r.recordings.back().path);
  }
  return out;
}

std::string score(const run::RunReport& r) {
  if (r.score.empty()) return {};
  std::size_t width = 0;
  for (const auto& f : r.score) width = std::max(width, f.name.size());
  std::string out = "score:\n";
  for (const auto& f : r.score) {
    const std::string value = std::isnan(f.value) ? "-" : fmt::format("{:.4g}", f.value);
    out += fmt::format("  {:<{}}  {:>10} {:<6} {}\n", f.name, width, value, f.unit, f.what);
  }
  return out;
}

}  // namespace

std::string run_summary(const run::RunReport& r) {
  std::string out;
  if (!r.controller.empty()) out += fmt::format("controller {}: {}\n", r.controller, r.controller_ending);
  out += fmt::format("run {}{}{}\n", run::to_string(r.status), r.reason.empty() ? "" : ": ", r.reason);
  out += timing(r) + events(r) + counters(r);
  for (const auto& w : r.warnings) out += fmt::format("  warning: {}\n", w);
  return out + score(r) + recordings(r);
}

int exit_status(run::RunStatus status) noexcept {
  switch (status) {
    case run::RunStatus::running:
    case run::RunStatus::finished:
    case run::RunStatus::stopped: return 0;
    case run::RunStatus::failed: return 1;
    case run::RunStatus::stalled: return 2;
    case run::RunStatus::interrupted: return 130;
  }
  return 1;
}

int exit_status(ErrorCode code) noexcept {
  switch (code) {
    case ErrorCode::compile:
    case ErrorCode::load:
    case ErrorCode::abi_mismatch: return 3;
    case ErrorCode::link_open:
    case ErrorCode::bind:
    case ErrorCode::controller_exit: return 4;
    default: return 1;
  }
}

}  // namespace cadmus::app
