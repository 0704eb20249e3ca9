// The end-of-run report: the executive's result with texts for its events,
// the score's values, and every recording with what it wrote and lost.
#include "session_impl.hpp"

namespace cadmus {

void fill_report(Session::Impl& s, const run::RunResult& result) {
  auto& r = s.report;
  r.status = result.status;
  r.reason = result.reason;
  r.steps = result.steps;
  r.simulated_s = result.simulated_s;
  r.wall_s = result.wall_s;
  r.compute = result.compute;
  r.latency = result.latency;
  r.cycle = result.cycle;
  r.overruns = result.overruns;
  r.missed_periods = result.missed_periods;
  r.commands_applied = result.commands_applied;
  r.commands_refused = result.commands_refused;
  r.events_not_listed = result.events_not_listed;
  for (const auto& e : result.events) {
    r.events.push_back({e.record.step, e.record.time_s, e.source, run::describe(e.record, s.layout, s.plant->variables())});
  }
  for (const auto& f : s.resolved->score) r.score.push_back({f.name(), f.unit(), f.describe(), f.value()});
}

}  // namespace cadmus
