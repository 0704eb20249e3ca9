// A pre-recorded disturbance (thesis sections 6.2.2 and 6.3.1, listing B.17's behaviour):
// a window of a stored record played one sample per step, repeated or held.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "cadmus/model/disturbance/disturbance_source.hpp"

namespace cadmus::model {

// What step k gives once k runs past the end of the window.
enum class RecordEnd {
  repeat,     // sample k % n: a periodic disturbance (listing B.17's default)
  hold_last,  // the last sample for every k >= n (and the first for k < 0)
};

// Which part of the record to play: samples [start, start + count).
struct RecordWindow {
  std::int64_t start_sample = 0;        // offset into the record, in samples, >= 0
  std::optional<std::int64_t> count{};  // samples to play, > 0; empty = all after start
  RecordEnd end = RecordEnd::repeat;
};

// The record is assumed to be sampled at the solver step: sample i of the
// window is the disturbance at step i. All values are checked when the source
// is built, so sample() is an index computation and one load.
class RecordedSource final : public DisturbanceSource {
 public:
  // `origin` names the record in error messages, e.g. "float32 file 'x.dat'".
  // Throws cadmus::Error: invalid_argument for an empty record, a negative
  // offset, a non-positive count or a non-finite sample; size_mismatch when
  // the record holds fewer samples than the window needs.
  RecordedSource(std::vector<double> record, const RecordWindow& window, double step_s,
                 const std::string& origin);

  [[nodiscard]] double sample(std::int64_t step) noexcept override;

  // The samples of the window, in playing order.
  [[nodiscard]] std::span<const double> values() const noexcept { return values_; }
  [[nodiscard]] std::size_t size() const noexcept { return values_.size(); }
  [[nodiscard]] RecordEnd end() const noexcept { return end_; }

 private:
  std::vector<double> values_;
  RecordEnd end_;
};

}  // namespace cadmus::model
