#include "monitor_sink.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "cadmus/error.hpp"

namespace cadmus::monitor {
namespace {

std::int64_t monotonic_ns() noexcept {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
             std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

// A frame is 3 + 3 x columns doubles: 512 of them for a plant of 100 000 values would be
// 1.2 GB, so wide frames get a shorter ring (at least 4 frames).
constexpr std::size_t max_ring_bytes = 32u << 20;

}  // namespace

MonitorSink::MonitorSink(std::size_t columns, std::int64_t period_ns, std::size_t ring_frames)
    : columns_(columns),
      period_ns_(period_ns),
      ring_(std::min(ring_frames, std::max<std::size_t>(4, max_ring_bytes / ((3 + 3 * columns) * sizeof(double)))),
            3 + 3 * columns),
      frame_(3 + 3 * columns, 0.0) {
  if (period_ns < 0) {
    throw Error(ErrorCode::invalid_argument,
                "monitor sink: period " + std::to_string(period_ns) + " ns is negative");
  }
  if (ring_frames == 0) throw Error(ErrorCode::invalid_argument, "monitor sink: ring of 0 frames");
}

bool MonitorSink::push(std::span<const double> record) noexcept {
  if (closed_ || record.size() != columns_ + 1) {
    lost_.fetch_add(1, std::memory_order_relaxed);
    return false;
  }
  const double* values = record.data() + 1;
  double* last = frame_.data() + 3;
  double* lo = last + columns_;
  double* hi = lo + columns_;
  if (pending_ == 0) {
    frame_[1] = record[0];
    std::copy_n(values, columns_, lo);
    std::copy_n(values, columns_, hi);
  } else {
    // fmin/fmax skip a NaN, so one non-finite value does not hide the window's range.
    for (std::size_t i = 0; i < columns_; ++i) {
      lo[i] = std::fmin(lo[i], values[i]);
      hi[i] = std::fmax(hi[i], values[i]);
    }
  }
  std::copy_n(values, columns_, last);
  frame_[0] = record[0];
  ++pending_;
  const auto now = monotonic_ns();
  if (now >= next_emit_ns_) emit(now);
  return true;
}

void MonitorSink::emit(std::int64_t now_ns) noexcept {
  frame_[2] = static_cast<double>(pending_);
  if (ring_.push(frame_)) {
    written_.fetch_add(pending_, std::memory_order_relaxed);
  } else {
    lost_.fetch_add(pending_, std::memory_order_relaxed);
  }
  pending_ = 0;
  next_emit_ns_ = now_ns + period_ns_;
}

bool MonitorSink::push_event(const run::EventRecord& event) noexcept {
  // An event (a pause above all) may be followed by a long quiet: the window in progress
  // goes out now, so the view shows the state the event met.
  if (pending_ > 0) emit(monotonic_ns());
  if (events_.push(event)) return true;
  lost_.fetch_add(1, std::memory_order_relaxed);
  return false;
}

void MonitorSink::close() {
  if (closed_) return;
  if (pending_ > 0) emit(monotonic_ns());
  closed_ = true;
}

std::uint64_t MonitorSink::lost() const noexcept { return lost_.load(std::memory_order_relaxed); }

std::uint64_t MonitorSink::written() const noexcept {
  return written_.load(std::memory_order_relaxed);
}

}  // namespace cadmus::monitor
