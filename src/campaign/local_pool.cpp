// The local backend: `jobs` worker processes at a time, each one run (a
// child `cadmus campaign-run FILE --run N`, started with posix_spawn), so a
// run that crashes, hangs or leaks takes nothing else with it. A run past
// the campaign's timeout is ended (SIGTERM, then SIGKILL) and reported as
// timed out; a worker that ends without a result gets one saying how.
#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fmt/core.h>

#include <chrono>
#include <cmath>
#include <cstring>
#include <fstream>
#include <thread>

#include "cadmus/campaign/backends.hpp"
#include "cadmus/error.hpp"

extern char** environ;

namespace cadmus::campaign {
namespace {

namespace fs = std::filesystem;
using clock_type = std::chrono::steady_clock;

struct Running {
  pid_t pid = -1;
  const RunPlan* plan = nullptr;
  clock_type::time_point started;
  bool timed_out = false;
  bool stopped = false;  // ended because the campaign was interrupted
  clock_type::time_point term_sent;
};

pid_t spawn(const Campaign& c, const RunPlan& plan, const WorkerCommand& w) {
  std::vector<std::string> args{w.program.string()};
  args.insert(args.end(), w.args.begin(), w.args.end());
  args.push_back("--run");
  args.push_back(std::to_string(plan.index));
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  // The worker's own output (a crash, a message before its log exists) goes
  // to the end of the run's log.
  const std::string log = (c.results / log_name(c, plan.index)).string();
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, log.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
  posix_spawn_file_actions_adddup2(&actions, STDOUT_FILENO, STDERR_FILENO);
  pid_t pid = -1;
  const int rc = posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0) throw Error(ErrorCode::controller_exit, "cannot start the campaign worker '" + args[0] + "': " + std::strerror(rc));
  return pid;
}

std::string ending(int status) {
  if (WIFEXITED(status)) return fmt::format("exited with status {}", WEXITSTATUS(status));
  if (WIFSIGNALED(status)) return fmt::format("was killed by signal {} ({})", WTERMSIG(status), strsignal(WTERMSIG(status)));
  return "ended";
}

// What a reaped worker leaves: its own result, or one the pool writes for it.
RunResult outcome(const Campaign& c, const Running& r, int status) {
  if (!r.timed_out) {
    if (auto result = read_result(c, *r.plan)) return *result;
  }
  RunResult out;
  out.index = r.plan->index;
  out.values = r.plan->values;
  out.seed = r.plan->seed.value_or(0);
  out.metrics.assign(c.metrics.size(), NAN);
  out.wall_s = std::chrono::duration<double>(clock_type::now() - r.started).count();
  if (r.timed_out) {
    out.status = "timeout";
    out.reason = fmt::format("no end after {:g} s of wall time; ended", c.timeout_s);
  } else if (r.stopped) {
    out.status = "interrupted";
    out.reason = "the campaign was interrupted; the worker " + ending(status) + " without a result";
  } else {
    out.status = "crashed";
    out.reason = "the worker " + ending(status) + " without a result";
  }
  // Said in the run's log too, where whoever looks into the run looks first.
  std::ofstream(c.results / log_name(c, out.index), std::ios::app) << "cadmus campaign: " << out.status << ": " << out.reason << "\n";
  write_result(c, out);
  return out;
}

void watch_timeout(const Campaign& c, Running& r, bool stopping) {
  const auto now = clock_type::now();
  const bool late = c.timeout_s > 0.0 && now - r.started > std::chrono::duration<double>(c.timeout_s);
  if ((late || stopping) && r.term_sent == clock_type::time_point{}) {
    r.timed_out = late;
    r.stopped = !late;
    r.term_sent = now;
    kill(r.pid, SIGTERM);
  } else if (r.term_sent != clock_type::time_point{} && now - r.term_sent > std::chrono::seconds(5)) {
    kill(r.pid, SIGKILL);  // it did not end its run within 5 s of being asked
  }
}

}  // namespace

std::vector<RunPlan> pending_runs(const Campaign& c, const std::vector<RunPlan>& plans) {
  std::vector<RunPlan> out;
  for (const auto& p : plans) {
    const auto r = read_result(c, p);
    if (!r || !r->complete()) out.push_back(p);
  }
  return out;
}

std::vector<RunResult> run_pool(const Campaign& c, const std::vector<RunPlan>& plans, const WorkerCommand& worker,
                                const PoolOptions& options) {
  fs::create_directories(c.runs_folder);
  std::vector<RunResult> results(plans.size());
  std::vector<Running> running;
  std::size_t next = 0, done = 0;
  const auto jobs = static_cast<std::size_t>(std::max(1, options.jobs));
  while (done < plans.size()) {
    const bool stopping = options.stop && options.stop->load();
    while (!stopping && next < plans.size() && running.size() < jobs) {
      const RunPlan& p = plans[next++];
      fs::remove(result_path(c, p.index));  // a failed attempt's result must not stand for this one
      running.push_back({spawn(c, p, worker), &p, clock_type::now(), false, false, {}});
    }
    if (stopping && running.empty()) break;
    bool reaped = false;
    for (auto it = running.begin(); it != running.end();) {
      int status = 0;
      if (stopping) it->stopped = it->stopped || !it->timed_out;
      if (waitpid(it->pid, &status, WNOHANG) == it->pid) {
        const std::size_t slot = static_cast<std::size_t>(it->plan - plans.data());
        results[slot] = outcome(c, *it, status);
        ++done;
        if (options.on_result) options.on_result(results[slot], done, plans.size());
        it = running.erase(it);
        reaped = true;
      } else {
        watch_timeout(c, *it, stopping);
        ++it;
      }
    }
    if (!reaped) std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  // Runs never started (the pool was stopped) stay as they were.
  for (std::size_t i = 0; i < plans.size(); ++i) {
    if (results[i].index == 0) {
      results[i].index = plans[i].index;
      results[i].values = plans[i].values;
      results[i].metrics.assign(c.metrics.size(), NAN);
    }
  }
  return results;
}

}  // namespace cadmus::campaign
