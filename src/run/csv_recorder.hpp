// The recording thread for CSV: the executive pushes one record per recorded
// step into a bounded SPSC ring and never waits; this thread writes them out,
// flushing at least every 100 ms so a run that dies keeps nearly everything.
#pragma once

#include <atomic>
#include <cstdio>
#include <filesystem>
#include <span>
#include <string>
#include <thread>
#include <vector>

#include "cadmus/run/record_sink.hpp"
#include "cadmus/run/spsc_queue.hpp"
#include "cadmus/run/spsc_ring.hpp"

namespace cadmus::run {

class CsvRecorder final : public RecordSink {
 public:
  // Columns: time_s, the layout's columns, then `event`: the text of every
  // event applied before the step that row ends (run::describe). Throws
  // cadmus::Error naming the file when it cannot be written: the run must
  // not start without its recording.
  CsvRecorder(const std::filesystem::path& file, RecordLayout layout,
              std::vector<plant::VariableInfo> variables, std::size_t capacity = 1 << 16);
  ~CsvRecorder() override;
  CsvRecorder(const CsvRecorder&) = delete;
  CsvRecorder& operator=(const CsvRecorder&) = delete;

  bool push(std::span<const double> record) noexcept override { return ring_.push(record); }
  bool push_event(const EventRecord& event) noexcept override;
  [[nodiscard]] bool ready() const noexcept override { return !ring_.full() && !events_.full(); }
  void close() override;
  [[nodiscard]] std::uint64_t lost() const noexcept override {
    return ring_.lost() + lost_events_.load(std::memory_order_relaxed);
  }
  [[nodiscard]] std::uint64_t written() const noexcept override { return written_.load(); }
  [[nodiscard]] const std::filesystem::path& file() const noexcept { return path_; }

 private:
  void drain_loop();
  void write_record(std::span<const double> record);

  std::filesystem::path path_;
  std::FILE* file_ = nullptr;
  RecordLayout layout_;
  std::vector<plant::VariableInfo> variables_;
  SpscRing ring_;
  SpscQueue<EventRecord, 1024> events_;
  std::vector<EventRecord> pending_events_;  // the writer's, waiting for their row
  std::atomic<std::uint64_t> lost_events_{0};
  std::atomic<bool> stop_{false};
  std::atomic<std::uint64_t> written_{0};
  std::thread thread_;
};

}  // namespace cadmus::run
