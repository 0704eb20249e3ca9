// The executive waiting on its controller: for a complete set of commands (every
// lockstep step, and the start of a realtime or scaled run), and for the exit of a
// controller program Cadmus started, which ends the run in every clock.
#include <fmt/core.h>

#include <algorithm>
#include <chrono>

#include "controller_process.hpp"
#include "executive.hpp"
#include "cadmus/link/link.hpp"
#include "cadmus/link/register_map.hpp"

namespace cadmus::run {
namespace {

using Clock = std::chrono::steady_clock;

// A lockstep link's poll returns as soon as the set completes; a clocked one's
// reads until its timeout, so it is asked in short turns to start the clock promptly.
constexpr auto lockstep_turn = std::chrono::milliseconds(100);
constexpr auto clocked_turn = std::chrono::milliseconds(1);
// How often a clocked run looks for its controller's exit: a waitpid per step would
// cost a system call in the step path; 20 ms is "at once" for a person.
constexpr std::int64_t controller_check_ns = 20'000'000;

Clock::duration seconds(double s) {
  return std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(s));
}

}  // namespace

Executive::Wait Executive::wait_for_commands(RunResult& result, const Hold& hold, bool first) {
  const bool lockstep = options_.clock.mode == scenario::ClockMode::lockstep;
  const double limit_s = first ? options_.clock.start_timeout_s : options_.clock.stall_timeout_s;
  auto now = Clock::now();
  const auto deadline = limit_s > 0.0 ? now + seconds(limit_s) : Clock::time_point::max();
  const auto turn = lockstep ? Clock::duration(lockstep_turn) : Clock::duration(clocked_turn);
  // The stop, interrupt, hold and controller are looked at only when a turn ends
  // without the commands, so that a prompt controller's cycle reads the clock once.
  for (;;) {
    if (now >= deadline) {
      result.status = RunStatus::stalled;
      result.reason = fmt::format("no {}complete set of commands for {:g} s", first ? "first " : "", limit_s);
      return Wait::end;
    }
    const auto wait = std::min<Clock::duration>(deadline - now, turn);
    if (link_->poll(wait) == link::PollResult::step_requested) return Wait::commands;
    if (!lockstep && registers_->commands_complete()) return Wait::commands;
    if (ended_by_request(result) || controller_ended(result)) return Wait::end;
    if (hold.request && hold.request->load()) return Wait::hold;
    now = Clock::now();
  }
}

Executive::Wait Executive::wait_for_start(RunResult& result, const Hold& hold) {
  const bool has_commands = link_ && registers_ && registers_->command_register_count() > 0;
  if (!options_.clock.start_on_commands || !has_commands || plant_.step_index() > 0) return Wait::commands;
  return wait_for_commands(result, hold, true);
}

bool Executive::controller_ended(RunResult& result) {
  if (!options_.controller || options_.controller->running()) return false;
  result.status = RunStatus::failed;
  result.reason = "controller " + options_.controller->ending();
  return true;
}

bool Executive::controller_ended(RunResult& result, std::int64_t now_ns) {
  if (!options_.controller || now_ns < controller_check_ns_) return false;
  controller_check_ns_ = now_ns + controller_check_ns;
  return controller_ended(result);
}

}  // namespace cadmus::run
