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

#include "cadmus/run/spsc_ring.hpp"

namespace cadmus::run {

class CsvRecorder {
 public:
  // Columns: the headers given (time first), then `event`. Each record is
  // headers.size() values plus the index of the event that fired at that step
  // in `event_texts` (or -1). Throws cadmus::Error naming the file when it
  // cannot be written: the run must not start without its recording.
  CsvRecorder(const std::filesystem::path& file, std::vector<std::string> headers,
              std::vector<std::string> event_texts, std::size_t capacity = 1 << 16);
  ~CsvRecorder();
  CsvRecorder(const CsvRecorder&) = delete;
  CsvRecorder& operator=(const CsvRecorder&) = delete;

  // Real-time side: never blocks; false (counted as lost) when the ring is full.
  bool push(std::span<const double> record) noexcept { return ring_.push(record); }
  // Drains what is left, closes the file. Idempotent.
  void close();

  [[nodiscard]] std::uint64_t lost() const noexcept { return ring_.lost(); }
  [[nodiscard]] std::uint64_t written() const noexcept { return written_.load(); }
  [[nodiscard]] std::size_t record_size() const noexcept { return ring_.record_size(); }
  [[nodiscard]] const std::filesystem::path& file() const noexcept { return path_; }

 private:
  void drain_loop();
  void write_record(std::span<const double> record);

  std::filesystem::path path_;
  std::FILE* file_ = nullptr;
  std::vector<std::string> event_texts_;
  SpscRing ring_;
  std::atomic<bool> stop_{false};
  std::atomic<std::uint64_t> written_{0};
  std::thread thread_;
};

}  // namespace cadmus::run
