// The monitor's record sink: decimates the executive's records to what a browser can draw
// (thesis section 6.3.1; the host-to-monitor stream of listings B.14-B.15) without blocking it.
#pragma once

#include <atomic>
#include <cstdint>
#include <span>
#include <vector>

#include "cadmus/run/record_sink.hpp"
#include "cadmus/run/spsc_queue.hpp"
#include "cadmus/run/spsc_ring.hpp"

namespace cadmus::monitor {

// The executive's thread pushes every record; the sink folds them into frames of one
// window of wall time each (the stream period): the window's last record, and the
// minimum and maximum of every column over the window, so that a peak between two
// frames still shows. A frame goes into a bounded SPSC ring that the monitor thread
// drains. A frame is [t_last_s, t_first_s, records, last[C], min[C], max[C]].
//
// Producer side (push, push_event, close): one thread, never blocks, locks or allocates.
// Consumer side (pop_frame, pop_event): one other thread.
class MonitorSink final : public run::RecordSink {
 public:
  // `columns`: the record's values after time_s. `period_ns`: the window; the first
  // record after a window has ended closes it, so a frame is sent at most once per
  // period and at once after a pause. An event (pause, a command applied) and close()
  // also close the window, so the last values before a quiet spell are shown.
  // `ring_frames`: frames waiting for the monitor.
  MonitorSink(std::size_t columns, std::int64_t period_ns, std::size_t ring_frames = 512);

  bool push(std::span<const double> record) noexcept override;
  // Sends the window in progress, then queues the event.
  bool push_event(const run::EventRecord& event) noexcept override;
  // Sends the window in progress, so the last values of a run are shown. Idempotent.
  void close() override;
  // Records inside frames the ring refused, records of the wrong size, and refused events.
  [[nodiscard]] std::uint64_t lost() const noexcept override;
  // Records inside frames queued for the monitor thread.
  [[nodiscard]] std::uint64_t written() const noexcept override;

  [[nodiscard]] std::size_t columns() const noexcept { return columns_; }
  [[nodiscard]] std::size_t frame_size() const noexcept { return 3 + 3 * columns_; }
  bool pop_frame(std::span<double> frame) noexcept { return ring_.pop(frame); }
  bool pop_event(run::EventRecord& event) noexcept { return events_.pop(event); }

 private:
  void emit(std::int64_t now_ns) noexcept;

  const std::size_t columns_;
  const std::int64_t period_ns_;
  run::SpscRing ring_;
  run::SpscQueue<run::EventRecord, 1024> events_;
  // The window in progress: the producer's alone.
  std::vector<double> frame_;
  std::uint64_t pending_ = 0;
  std::int64_t next_emit_ns_ = 0;
  bool closed_ = false;
  std::atomic<std::uint64_t> written_{0};
  std::atomic<std::uint64_t> lost_{0};
};

}  // namespace cadmus::monitor
