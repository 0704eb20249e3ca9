#include "campaign_command.hpp"

#include <fmt/core.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <thread>

#include "cadmus/campaign/backends.hpp"
#include "cadmus/error.hpp"
#include "run_summary.hpp"
#include "stop_signal.hpp"

namespace cadmus::app {
namespace {

namespace fs = std::filesystem;

// This program, for the workers: /proc/self/exe survives a relative argv[0]
// and a changed folder.
fs::path self() {
  std::error_code ec;
  auto p = fs::read_symlink("/proc/self/exe", ec);
  if (ec) throw Error(ErrorCode::io, "cannot find the cadmus program itself (/proc/self/exe): " + ec.message());
  return p;
}

campaign::WorkerCommand worker_for(const campaign::Campaign& c) {
  return {self(), {"campaign-run", c.file.string()}};
}

std::string label(const campaign::RunResult& r) {
  std::string out;
  for (const auto& [k, v] : r.values) out += (out.empty() ? "" : " ") + k + "=" + v;
  return out;
}

void print_result(const campaign::Campaign& c, const campaign::RunResult& r, std::size_t done, std::size_t total) {
  fmt::print("run {} ({}/{}){}{}: {}{} (log {})\n", r.index, done, total, r.values.empty() ? "" : " ", label(r),
             r.status, r.reason.empty() ? "" : ": " + r.reason.substr(0, r.reason.find('\n')),
             (c.results / campaign::log_name(c, r.index)).string());
  std::fflush(stdout);
}

// 0 when every run is complete and passes its rules.
int verdict(const campaign::Campaign& c, const std::vector<campaign::RunResult>& results) {
  for (const auto& r : results) {
    if (!campaign::passes(c, r)) return 1;
  }
  return 0;
}

int finish(const campaign::Campaign& c, const std::vector<campaign::RunPlan>& plans, bool quiet) {
  const auto results = campaign::collect(c, plans);
  campaign::write_tables(c, results);
  if (!quiet) fmt::print("\n{}", campaign::summary_md(c, results));
  fmt::print("results: {} and {}\n", (c.results / "runs.csv").string(), (c.results / "summary.md").string());
  return verdict(c, results);
}

int local(const CampaignOptions& o, const campaign::Campaign& c, const std::vector<campaign::RunPlan>& plans) {
  auto& stop_requested = stop_on_signals();
  const auto pending = campaign::pending_runs(c, plans);
  const int jobs = o.jobs > 0 ? o.jobs : std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
  fmt::print("campaign {}: {} runs, {} to do ({} already complete), {} at a time\n", c.file.string(), plans.size(),
             pending.size(), plans.size() - pending.size(), jobs);
  std::fflush(stdout);
  campaign::PoolOptions pool;
  pool.jobs = jobs;
  pool.stop = &stop_requested;
  pool.on_result = [&](const campaign::RunResult& r, std::size_t done, std::size_t total) {
    if (!o.quiet) print_result(c, r, done, total);
  };
  campaign::run_pool(c, pending, worker_for(c), pool);
  const int status = finish(c, plans, o.quiet);
  if (stop_requested.load()) {
    fmt::print("campaign interrupted: run it again to do the rest\n");
    return 130;
  }
  return status;
}

int slurm(const CampaignOptions& o, const campaign::Campaign& c, const std::vector<campaign::RunPlan>& plans) {
  campaign::SlurmOptions s;
  s.chunk = o.chunk;
  s.sbatch_args = o.sbatch_args;
  s.wait = o.wait;
  s.poll_s = o.poll_s;
  s.on_progress = [](const std::string& line) {
    fmt::print("{}\n", line);
    std::fflush(stdout);
  };
  const auto job = campaign::run_slurm(c, plans, worker_for(c), s);
  if (!o.wait && !job.empty()) {
    const auto results = campaign::collect(c, plans);
    campaign::write_tables(c, results);
    fmt::print("job {} queued; `cadmus campaign {} --backend slurm --wait` follows it and writes the tables\n", job, o.file);
    return 0;
  }
  return finish(c, plans, o.quiet);
}

}  // namespace

int campaign_command(const CampaignOptions& o) {
  const auto c = campaign::read_campaign(o.file);
  const auto plans = campaign::plan_runs(c);
  if (o.check_only) {
    fmt::print("{}: ok ({} runs of {}, {} metrics, {} rules)\n", o.file, plans.size(), c.scenario.string(),
               c.metrics.size(), c.rules.size());
    return 0;
  }
  if (o.backend == "slurm") return slurm(o, c, plans);
  return local(o, c, plans);
}

int campaign_run_command(const CampaignRunOptions& o) {
  auto& stop_requested = stop_on_signals();  // first: an interruption while reading still ends cleanly
  const auto c = campaign::read_campaign(o.file, false);
  const auto plans = campaign::plan_runs(c);
  if (o.run > 0) {
    if (o.run > plans.size()) {
      throw Error(ErrorCode::invalid_argument, fmt::format("{} plans {} runs; there is no run {}", o.file, plans.size(), o.run));
    }
    campaign::WorkerOptions w;
    w.describe = [](const run::RunReport& r) { return run_summary(r); };
    w.interrupt = &stop_requested;
    const auto r = campaign::run_in_process(c, plans[o.run - 1], w);
    return r.complete() ? 0 : 1;
  }
  // An array task: its chunk, one worker process per run, as the local pool does.
  const auto mine = campaign::chunk_of(c, plans, o.batch, o.task, o.chunk);
  campaign::PoolOptions pool;
  pool.jobs = 1;
  pool.stop = &stop_requested;
  pool.on_result = [&](const campaign::RunResult& r, std::size_t done, std::size_t total) { print_result(c, r, done, total); };
  const auto results = campaign::run_pool(c, mine, worker_for(c), pool);
  for (const auto& r : results) {
    if (!r.complete()) return 1;
  }
  return 0;
}

}  // namespace cadmus::app
