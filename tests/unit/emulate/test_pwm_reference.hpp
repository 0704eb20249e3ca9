// A tick-by-tick reference for PWM tests: the level at every tick from a list
// of edges, and the high ticks in a window counted one tick at a time.
#pragma once

#include <cstdint>
#include <vector>

#include "cadmus/emulate/pwm_generator.hpp"

namespace cadmus::emulate::test {

struct LineHistory {
  bool initial = false;
  std::vector<PwmEdge> edges;  // in non-decreasing tick order

  // The level during tick t: that of the last edge at or before t.
  [[nodiscard]] bool level_at(std::int64_t t) const {
    bool level = initial;
    for (const auto& e : edges) {
      if (e.tick > t) break;
      level = e.level;
    }
    return level;
  }

  // High ticks in [from, to), counted one tick at a time.
  [[nodiscard]] std::int64_t high_ticks(std::int64_t from, std::int64_t to) const {
    std::int64_t n = 0;
    std::size_t i = 0;
    bool level = initial;
    for (std::int64_t t = from; t < to; ++t) {
      while (i < edges.size() && edges[i].tick <= t) level = edges[i++].level;
      if (level) ++n;
    }
    return n;
  }
};

}  // namespace cadmus::emulate::test
