// The Slurm backend: the runs still to do written to a batch file, one job
// array submitted with sbatch, each array task running its chunk of the
// batch through the local pool (one worker process per run, as on this
// machine), progress followed with squeue and, where accounting is on,
// sacct. The job's id is kept in the results folder, so running the campaign
// again while it is queued follows it instead of submitting it twice.
#include <fmt/core.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <sstream>
#include <thread>

#include "cadmus/campaign/backends.hpp"
#include "cadmus/error.hpp"
#include "command_output.hpp"

namespace cadmus::campaign {
namespace {

namespace fs = std::filesystem;

std::string quoted(const std::string& s) {
  std::string out = "'";
  for (char ch : s) out += ch == '\'' ? std::string("'\\''") : std::string(1, ch);
  return out + "'";
}

std::string trimmed(std::string s) {
  while (!s.empty() && (s.back() == '\n' || s.back() == ' ' || s.back() == '\r')) s.pop_back();
  return s;
}

// Before anything is written or submitted: the controller answers.
void check_scheduler() {
  const auto r = run_command({"sinfo", "--noheader", "--format=%P"});
  if (r.status != 0) {
    throw Error(ErrorCode::invalid_argument, "the Slurm scheduler cannot be reached (sinfo " + r.ending + "): " +
                                                 trimmed(r.err.empty() ? r.out : r.err));
  }
}

// The array's tasks still queued or running, by state ("PENDING 3, RUNNING 2"); "" when none.
std::string queued(const std::string& job) {
  const auto r = run_command({"squeue", "--noheader", "--array", "--jobs=" + job, "--format=%T"});
  if (r.status != 0) return "";  // an unknown (long finished) job
  std::vector<std::pair<std::string, int>> counts;
  std::istringstream lines(r.out);
  for (std::string state; std::getline(lines, state);) {
    state = trimmed(state);
    if (state.empty()) continue;
    auto it = std::find_if(counts.begin(), counts.end(), [&](const auto& p) { return p.first == state; });
    if (it == counts.end()) counts.emplace_back(state, 1); else ++it->second;
  }
  std::string out;
  for (const auto& [state, n] : counts) out += fmt::format("{}{} {}", out.empty() ? "" : ", ", n, state);
  return out;
}

// sacct's view of the array's tasks that did not complete, or "" (no accounting).
std::string accounting(const std::string& job) {
  const auto r = run_command({"sacct", "--noheader", "--parsable2", "--allocations", "--jobs=" + job,
                              "--format=JobID,State,ExitCode"});
  if (r.status != 0) return "";
  std::string out;
  std::istringstream lines(r.out);
  for (std::string line; std::getline(lines, line);) {
    if (!line.empty() && line.find("COMPLETED") == std::string::npos) out += (out.empty() ? "" : "; ") + line;
  }
  return out;
}

fs::path slurm_folder(const Campaign& c) { return c.results / "slurm"; }

std::size_t next_batch(const Campaign& c) {
  std::size_t n = 1;
  while (fs::exists(slurm_folder(c) / fmt::format("batch-{}.runs", n))) ++n;
  return n;
}

std::string script(const Campaign& c, const WorkerCommand& w, const fs::path& batch, std::size_t tasks,
                   std::size_t chunk, const std::string& stem) {
  std::string command = quoted(w.program.string());
  for (const auto& a : w.args) command += " " + quoted(a);
  return fmt::format(
      "#!/bin/sh\n"
      "# Written by cadmus campaign for {}: task K runs lines K*{}+1 .. (K+1)*{} of {}.\n"
      "#SBATCH --job-name=cadmus-{}\n"
      "#SBATCH --array=0-{}\n"
      "#SBATCH --output={}\n"
      "exec {} --batch {} --task \"$SLURM_ARRAY_TASK_ID\" --chunk {}\n",
      c.file.string(), chunk, chunk, batch.filename().string(), c.file.stem().string(), tasks - 1,
      (slurm_folder(c) / (stem + "-task-%a.out")).string(), command, quoted(batch.string()), chunk);
}

std::string submit(const Campaign& c, const std::vector<RunPlan>& pending, const WorkerCommand& w,
                   const SlurmOptions& o) {
  fs::create_directories(slurm_folder(c));
  fs::create_directories(c.runs_folder);
  const std::size_t n = next_batch(c);
  const std::string stem = fmt::format("batch-{}", n);
  const fs::path batch = slurm_folder(c) / (stem + ".runs");
  {
    std::ofstream out(batch);
    for (const auto& p : pending) out << p.index << "\n";
    if (!out) throw Error(ErrorCode::io, "cannot write '" + batch.string() + "'");
  }
  const std::size_t chunk = std::max<std::size_t>(1, o.chunk);
  const std::size_t tasks = (pending.size() + chunk - 1) / chunk;
  const fs::path sh = slurm_folder(c) / (stem + ".sh");
  std::ofstream(sh) << script(c, w, batch, tasks, chunk, stem);
  std::vector<std::string> args{"sbatch", "--parsable"};
  args.insert(args.end(), o.sbatch_args.begin(), o.sbatch_args.end());
  args.push_back(sh.string());
  const auto r = run_command(args);
  if (r.status != 0) throw Error(ErrorCode::invalid_argument, "sbatch refused the campaign's job array (" + r.ending + "): " + trimmed(r.err + r.out));
  const std::string job = trimmed(r.out.substr(0, r.out.find(';')));
  std::ofstream(slurm_folder(c) / "job") << job << "\n" << batch.string() << "\n";
  return job;
}

// The runs of a job that left the queue without a result: reported, with
// the task's output, so that none is lost or taken for done.
void mark_missing(const Campaign& c, const std::vector<RunPlan>& plans, const fs::path& batch, const std::string& job,
                  const std::string& acct) {
  std::ifstream in(batch);
  std::vector<std::size_t> indices;
  for (std::size_t i; in >> i;) indices.push_back(i);
  const std::string stem = batch.stem().string();
  std::size_t chunk = 1;
  if (std::ifstream sh(slurm_folder(c) / (stem + ".sh")); sh) {
    std::string text((std::istreambuf_iterator<char>(sh)), {});
    if (const auto at = text.rfind("--chunk "); at != std::string::npos) chunk = std::stoul(text.substr(at + 8));
  }
  for (std::size_t k = 0; k < indices.size(); ++k) {
    const auto it = std::find_if(plans.begin(), plans.end(), [&](const RunPlan& p) { return p.index == indices[k]; });
    if (it == plans.end() || read_result(c, *it)) continue;
    RunResult r;
    r.index = it->index;
    r.values = it->values;
    r.seed = it->seed.value_or(0);
    r.metrics.assign(c.metrics.size(), NAN);
    r.status = "missing";
    r.reason = fmt::format("Slurm job {} ended without this run's result; see slurm/{}-task-{}.out{}", job, stem,
                           k / chunk, acct.empty() ? "" : " (sacct: " + acct + ")");
    write_result(c, r);
  }
}

std::size_t with_result(const Campaign& c, const std::vector<RunPlan>& plans) {
  std::size_t n = 0;
  for (const auto& p : plans) n += read_result(c, p) ? 1 : 0;
  return n;
}

}  // namespace

std::vector<RunPlan> chunk_of(const Campaign& c, const std::vector<RunPlan>& plans, const fs::path& batch,
                              std::size_t task, std::size_t chunk) {
  std::ifstream in(batch);
  if (!in) throw Error(ErrorCode::file_not_found, "cannot open the batch file '" + batch.string() + "'");
  std::vector<std::size_t> indices;
  for (std::size_t i; in >> i;) indices.push_back(i);
  std::vector<RunPlan> out;
  for (std::size_t k = task * chunk; k < indices.size() && k < (task + 1) * chunk; ++k) {
    const auto it = std::find_if(plans.begin(), plans.end(), [&](const RunPlan& p) { return p.index == indices[k]; });
    if (it == plans.end()) throw Error(ErrorCode::invalid_argument, fmt::format("batch '{}' names run {}, which {} does not plan", batch.string(), indices[k], c.file.string()));
    out.push_back(*it);
  }
  return out;
}

namespace {

// Until the job has left the queue, a line each time its state changes; then
// its runs without a result get one saying so.
void follow(const Campaign& c, const std::vector<RunPlan>& plans, const std::string& job, const fs::path& batch,
            const SlurmOptions& o) {
  std::string last;
  for (;;) {
    const auto state = queued(job);
    const auto line = fmt::format("job {}: {}; {}/{} runs have a result", job, state.empty() ? "done" : state,
                                  with_result(c, plans), plans.size());
    if (o.on_progress && line != last) o.on_progress(line);
    last = line;
    if (state.empty()) break;
    std::this_thread::sleep_for(std::chrono::duration<double>(o.poll_s));
  }
  mark_missing(c, plans, batch, job, accounting(job));
}

// The job this results folder last submitted, and its batch file.
std::pair<std::string, fs::path> last_job(const Campaign& c) {
  std::ifstream in(slurm_folder(c) / "job");
  std::string job, batch;
  if (in >> job) std::getline(in >> std::ws, batch);
  return {job, batch};
}

}  // namespace

std::string run_slurm(const Campaign& c, const std::vector<RunPlan>& plans, const WorkerCommand& worker,
                      const SlurmOptions& o) {
  check_scheduler();
  if (const auto [job, batch] = last_job(c); !job.empty() && !queued(job).empty()) {
    if (o.on_progress) o.on_progress("job " + job + " of this results folder is still queued: following it");
    if (!o.wait) return job;
    follow(c, plans, job, batch, o);
  }
  const auto pending = pending_runs(c, plans);
  if (pending.empty()) {
    if (o.on_progress) o.on_progress("every run is complete; nothing submitted");
    return "";
  }
  const auto job = submit(c, pending, worker, o);
  if (o.on_progress) {
    o.on_progress(fmt::format("submitted job array {} ({} runs, {} a task)", job, pending.size(), std::max<std::size_t>(1, o.chunk)));
  }
  if (o.wait) follow(c, plans, job, last_job(c).second, o);
  return job;
}

}  // namespace cadmus::campaign
