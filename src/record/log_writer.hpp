// The binary log's file side (docs/recording.md "The binary format"): the
// header, then records and events encoded into chunks in memory, each chunk
// written with one write(2) and synced when asked. Used by the recording's
// writer thread alone; its counters are read by any thread. Internal to the
// record library.
#pragma once

#include <atomic>
#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <vector>

#include "cadmus/plant/plant.hpp"
#include "cadmus/run/record_sink.hpp"

namespace cadmus::record::detail {

class LogWriter {
 public:
  // Opens `file` (created or truncated), writes and syncs the header for
  // records of `layout` (time and its columns) kept every `every`-th step.
  // Throws cadmus::Error naming the file when it cannot be written.
  LogWriter(const std::filesystem::path& file, const run::RecordLayout& layout,
            const std::vector<plant::VariableInfo>& variables, std::uint64_t every,
            std::size_t max_chunk_bytes);
  ~LogWriter();
  LogWriter(const LogWriter&) = delete;
  LogWriter& operator=(const LogWriter&) = delete;

  void add_event(const run::EventRecord& event) noexcept;
  // True when this record filled its chunk, which was then written (or,
  // after a failure, discarded) together with the events before it.
  bool add_record(std::span<const double> record) noexcept;
  // Writes what is pending: the events chunk, then the records chunk. True
  // when records were among it.
  bool flush() noexcept;
  // The end marker with the recording's final counts.
  void write_end(std::uint64_t records_lost, std::uint64_t events_lost) noexcept;
  void sync() noexcept;
  void close() noexcept;

  [[nodiscard]] bool failed() const noexcept { return failed_.load(std::memory_order_acquire); }
  [[nodiscard]] const std::string& failure() const noexcept { return failure_; }  // once failed()
  [[nodiscard]] std::uint64_t written() const noexcept { return written_.load(std::memory_order_relaxed); }
  // Records encoded but not written because the file had failed.
  [[nodiscard]] std::uint64_t discarded() const noexcept {
    return discarded_.load(std::memory_order_relaxed);
  }
  [[nodiscard]] std::uint64_t written_events() const noexcept {
    return written_events_.load(std::memory_order_relaxed);
  }
  [[nodiscard]] std::uint64_t discarded_events() const noexcept {
    return discarded_events_.load(std::memory_order_relaxed);
  }

 private:
  void write_header(const run::RecordLayout& layout,
                    const std::vector<plant::VariableInfo>& variables, std::uint64_t every);
  void write_chunk(std::vector<unsigned char>& chunk, std::uint16_t type, std::uint32_t count,
                   std::size_t payload_bytes) noexcept;
  void write_records_chunk() noexcept;
  void write_events_chunk() noexcept;
  void fail(const char* what, int error_number) noexcept;

  std::filesystem::path path_;
  int fd_ = -1;
  std::size_t values_;  // doubles a record has
  std::uint32_t sequence_ = 0;
  std::vector<unsigned char> record_chunk_;  // header, payload, CRC of the chunk being built
  std::vector<unsigned char> event_chunk_;
  std::size_t records_per_chunk_ = 0;
  std::size_t pending_records_ = 0;  // encoded into record_chunk_, not yet written
  std::size_t events_per_chunk_ = 0;
  std::size_t pending_events_ = 0;  // encoded into event_chunk_, not yet written
  bool unsynced_ = false;
  std::string failure_;  // set once, before failed_ is raised

  std::atomic<bool> failed_{false};
  std::atomic<std::uint64_t> written_{0};
  std::atomic<std::uint64_t> discarded_{0};
  std::atomic<std::uint64_t> written_events_{0};
  std::atomic<std::uint64_t> discarded_events_{0};
};

}  // namespace cadmus::record::detail
