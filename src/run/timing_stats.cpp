#include "cadmus/run/timing_stats.hpp"

#include <cmath>
#include <cstdio>

namespace cadmus::run {

std::int64_t DurationHistogram::quantile_ns(double q) const noexcept {
  if (count_ == 0) return 0;
  const auto rank = static_cast<std::uint64_t>(std::ceil(q * static_cast<double>(count_)));
  std::uint64_t seen = 0;
  for (std::size_t i = 0; i < bins; ++i) {
    seen += counts_[i];
    if (seen >= rank && seen > 0) {
      const auto edge = static_cast<std::int64_t>(i + 1) * bin_ns;
      return edge < max_ns_ ? edge : max_ns_;
    }
  }
  return max_ns_;
}

}  // namespace cadmus::run
