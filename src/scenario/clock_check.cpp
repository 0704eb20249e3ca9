#include "clock_check.hpp"

#include <fmt/core.h>

#include "format_table.hpp"

namespace cadmus::scenario {

double wall_period_s(const ClockSpec& clock, double sample_time_s) {
  switch (clock.mode) {
    case ClockMode::realtime: return sample_time_s;
    case ClockMode::scaled: return sample_time_s / clock.factor;
    case ClockMode::offline:
    case ClockMode::lockstep: break;
  }
  return 0.0;
}

void check_wall_period(const ClockSpec& clock, double sample_time_s, plantdef::Diagnostics& d) {
  const double wall_s = wall_period_s(clock, sample_time_s);
  if (clock.mode != ClockMode::realtime && clock.mode != ClockMode::scaled) return;
  const bool scaled = clock.mode == ClockMode::scaled;
  const Location where = scaled && clock.factor_at.line > 0 ? clock.factor_at : clock.where;
  const std::string clock_text = scaled ? fmt::format("a scaled clock of factor {:g}", clock.factor)
                                        : std::string("a realtime clock");
  if (wall_s * 1e9 < 0.5) {  // the executive waits llround(wall_s * 1e9) ns
    const std::string bound = scaled ? fmt::format(": at most factor {:g} for this plant", sample_time_s * 2e9) : "";
    d.error(where, fmt::format("{} runs a sampling period of {:g} s in {:g} ns of wall time, which rounds "
                               "to 0 ns{}",
                               clock_text, sample_time_s, wall_s * 1e9, bound));
  } else if (wall_s > format::max_seconds) {
    d.error(where, fmt::format("{} runs a sampling period of {:g} s in {:g} s of wall time, beyond {}",
                               clock_text, sample_time_s, wall_s, format::max_seconds_text));
  }
}

}  // namespace cadmus::scenario
