// A window of a stored record played one sample per step (recorded_source.hpp).
#include <cmath>
#include <string>
#include <utility>

#include "cadmus/error.hpp"
#include "cadmus/model/disturbance/recorded_source.hpp"

namespace cadmus::model {
namespace {

// The window's samples; every refusal names the record and what it holds.
std::vector<double> cut_window(std::vector<double> record, const RecordWindow& window,
                               const std::string& origin) {
  const auto found = static_cast<std::int64_t>(record.size());
  if (found == 0) {
    throw Error(ErrorCode::invalid_argument, origin + ": found 0 samples");
  }
  if (window.start_sample < 0) {
    throw Error(ErrorCode::invalid_argument, origin + ": start offset must be >= 0 samples, got " +
                                                 std::to_string(window.start_sample));
  }
  if (window.count && *window.count <= 0) {
    throw Error(ErrorCode::invalid_argument,
                origin + ": sample count must be positive, got " + std::to_string(*window.count));
  }
  if (!window.count && window.start_sample >= found) {
    throw Error(ErrorCode::size_mismatch, origin + ": found " + std::to_string(found) +
                                              " samples, none after the start offset " +
                                              std::to_string(window.start_sample));
  }
  const std::int64_t count = window.count.value_or(found - window.start_sample);
  if (window.start_sample > found - count) {  // start + count > found without overflow
    throw Error(ErrorCode::size_mismatch,
                origin + ": found " + std::to_string(found) + " samples, fewer than start offset " +
                    std::to_string(window.start_sample) + " + count " + std::to_string(count));
  }
  for (std::int64_t i = 0; i < found; ++i) {
    const double value = record[static_cast<std::size_t>(i)];
    if (!std::isfinite(value)) {
      throw Error(ErrorCode::invalid_argument, origin + ": sample " + std::to_string(i) +
                                                   " (counted from 0) is " + std::to_string(value));
    }
  }
  if (window.start_sample == 0 && count == found) return record;
  const auto first = record.begin() + window.start_sample;
  return std::vector<double>(first, first + count);
}

}  // namespace

RecordedSource::RecordedSource(std::vector<double> record, const RecordWindow& window,
                               double step_s, const std::string& origin)
    : DisturbanceSource(step_s),
      values_(cut_window(std::move(record), window, origin)),
      end_(window.end) {}

double RecordedSource::sample(std::int64_t step) noexcept {
  const auto n = static_cast<std::int64_t>(values_.size());
  std::int64_t i = 0;
  if (end_ == RecordEnd::repeat) {
    i = step % n;
    if (i < 0) i += n;  // the periodic continuation also runs backwards
  } else {
    i = step < 0 ? 0 : (step < n ? step : n - 1);
  }
  return values_[static_cast<std::size_t>(i)];
}

}  // namespace cadmus::model
