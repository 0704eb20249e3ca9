// Where a campaign's runs execute: the worker that runs one (in this process,
// through cadmus::Session), a local pool of worker processes, and Slurm job
// arrays whose tasks run chunks of runs through the same pool.
#pragma once

#include <atomic>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "cadmus/campaign/campaign.hpp"
#include "cadmus/campaign/results.hpp"
#include "cadmus/run/run_report.hpp"

namespace cadmus::campaign {

struct WorkerOptions {
  // The run's printout for its log (the command line's run summary).
  std::function<std::string(const run::RunReport&)> describe;
  // Set (by a signal handler) to end the run cleanly, status interrupted.
  std::atomic<bool>* interrupt = nullptr;
};

// Runs one planned run in this process through cadmus::Session and writes
// its result file and its log. Never throws for a run that fails: the
// failure is the result.
RunResult run_in_process(const Campaign& c, const RunPlan& plan, const WorkerOptions& options);

// How to start a worker for one run: the program and its arguments.
struct WorkerCommand {
  std::filesystem::path program;  // the cadmus executable
  std::vector<std::string> args;  // before "--run N"
};

struct PoolOptions {
  int jobs = 1;
  // Called in the pool's thread after each run's result is known.
  std::function<void(const RunResult&, std::size_t done, std::size_t total)> on_result;
  // Set (by a signal handler) to start no more runs and end the running ones.
  std::atomic<bool>* stop = nullptr;
};

// Runs the given plans, `jobs` worker processes at a time (posix_spawn of
// `program args... --run N`), each killed after the campaign's timeout; a
// worker that ends without a result file gets one saying how it ended.
// Returns the results in the plans' order.
std::vector<RunResult> run_pool(const Campaign& c, const std::vector<RunPlan>& plans,
                                const WorkerCommand& worker, const PoolOptions& options);

// The runs still to do: those without a complete result for their plan.
std::vector<RunPlan> pending_runs(const Campaign& c, const std::vector<RunPlan>& plans);

struct SlurmOptions {
  std::size_t chunk = 10;             // runs per array task
  std::vector<std::string> sbatch_args;  // passed to sbatch before the script
  bool wait = false;
  double poll_s = 2.0;
  std::function<void(const std::string&)> on_progress;
};

// Submits the pending runs as one job array (unless a job of this results
// folder is still queued or running, which is followed instead); with wait,
// follows it with squeue (and sacct where accounting is on) until it has
// left the queue. Returns the job id. Throws cadmus::Error when the
// scheduler cannot be reached, before anything is submitted.
std::string run_slurm(const Campaign& c, const std::vector<RunPlan>& plans, const WorkerCommand& worker,
                      const SlurmOptions& options);

// Inside an array task: the runs of chunk `task` of batch file `batch`.
std::vector<RunPlan> chunk_of(const Campaign& c, const std::vector<RunPlan>& plans,
                              const std::filesystem::path& batch, std::size_t task, std::size_t chunk);

}  // namespace cadmus::campaign
