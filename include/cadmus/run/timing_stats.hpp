// Durations of every step (wake-up latency, compute time) in a fixed histogram
// allocated once: recording one is an increment, so it can run inside the
// real-time loop; percentiles come out at the end, to 100 ns.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace cadmus::run {

class DurationHistogram {
 public:
  static constexpr std::int64_t bin_ns = 100;
  static constexpr std::size_t bins = 100'000;  // 0 to 10 ms in 100 ns bins, then overflow

  DurationHistogram() : counts_(bins + 1, 0) {}

  void add(std::int64_t ns) noexcept {
    if (ns < 0) ns = 0;
    const auto bin = static_cast<std::size_t>(ns / bin_ns);
    ++counts_[bin < bins ? bin : bins];
    ++count_;
    sum_ns_ += static_cast<double>(ns);
    if (ns > max_ns_) max_ns_ = ns;
  }

  [[nodiscard]] std::uint64_t count() const noexcept { return count_; }
  [[nodiscard]] std::int64_t max_ns() const noexcept { return max_ns_; }
  [[nodiscard]] double mean_ns() const noexcept { return count_ ? sum_ns_ / count_ : 0.0; }
  // The upper edge of the bin holding the q-quantile (q in [0, 1]); max when
  // it falls in the overflow bin.
  [[nodiscard]] std::int64_t quantile_ns(double q) const noexcept;

 private:
  std::vector<std::uint64_t> counts_;
  std::uint64_t count_ = 0;
  double sum_ns_ = 0.0;
  std::int64_t max_ns_ = 0;
};

}  // namespace cadmus::run
