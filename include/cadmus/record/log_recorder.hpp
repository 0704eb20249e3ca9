// The recording thread for the binary log (docs/architecture.md "The executive";
// thesis section 4.3.3, recording with selectable variables): the executive pushes records and
// events into lock-free queues and never waits; a writer thread appends
// checksummed chunks and syncs them to disk at a bounded interval, so a run
// killed outright leaves a log readable up to its last written chunk.
#pragma once

#include <atomic>
#include <chrono>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <span>
#include <string>
#include <thread>
#include <vector>

#include "cadmus/plant/plant.hpp"
#include "cadmus/record/log_format.hpp"
#include "cadmus/run/record_sink.hpp"
#include "cadmus/run/spsc_queue.hpp"
#include "cadmus/run/spsc_ring.hpp"

namespace cadmus::record {

struct LogRecorderOptions {
  // Columns to keep, by name ("omega", "taps[2]") or an array's base name
  // ("taps": all its elements); empty keeps every column. Time is always kept.
  std::vector<std::string> variables;
  std::uint64_t every = 1;                        // keep the 1st, (every+1)-th, ... pushed record
  std::size_t capacity = 1 << 16;                 // records the ring holds between writer passes
  std::chrono::milliseconds flush_interval{100};  // write and fdatasync at least this often
  std::size_t max_chunk_bytes = 256 * 1024;       // a full chunk is written at once
};

class LogRecorder final : public run::RecordSink {
 public:
  // Opens `file` (created or truncated), writes and syncs the header, starts
  // the writer thread. `layout` describes the records push() receives;
  // `variables` (the plant's, may be empty) lets a reader name the variables
  // that events refer to. Throws cadmus::Error naming the file when it cannot
  // be written, and naming the option for an unknown variable, every == 0,
  // capacity == 0, a non-positive interval or a chunk size out of [1 KiB, 16 MiB].
  LogRecorder(const std::filesystem::path& file, const run::RecordLayout& layout,
              std::vector<plant::VariableInfo> variables = {}, LogRecorderOptions options = {});
  ~LogRecorder() override;
  LogRecorder(const LogRecorder&) = delete;
  LogRecorder& operator=(const LogRecorder&) = delete;

  // Producer side (one thread): never blocks, locks or allocates. push()
  // takes [time_s, every layout column]; a record skipped by `every` returns
  // true, a record refused (full ring, wrong size, writer failed) false.
  bool push(std::span<const double> record) noexcept override;
  bool push_event(const run::EventRecord& event) noexcept override;
  // A failed recorder is ready: its pushes are refused and counted, not waited for.
  [[nodiscard]] bool ready() const noexcept override {
    return failed_.load(std::memory_order_relaxed) || (!ring_.full() && !events_->full());
  }

  // Drains both queues, writes the end marker, syncs and closes. Idempotent;
  // never throws: a write failure is reported by failure().
  void close() override;

  // Records refused or discarded after a write failure; with written():
  // written() + lost() == records pushed and not skipped by `every`, after close().
  [[nodiscard]] std::uint64_t lost() const noexcept override;
  [[nodiscard]] std::uint64_t written() const noexcept override;
  [[nodiscard]] std::uint64_t lost_events() const noexcept;
  [[nodiscard]] std::uint64_t written_events() const noexcept;

  // True once a write or sync failed; the writer then keeps what it wrote
  // and discards (counts as lost) everything after.
  [[nodiscard]] bool failed() const noexcept { return failed_.load(std::memory_order_acquire); }
  // "cannot write recording 'run.log': No space left on device (after 1234 records)",
  // or empty. Valid once failed() is true.
  [[nodiscard]] std::string failure() const;

  [[nodiscard]] const std::filesystem::path& file() const noexcept { return path_; }
  // The layout as recorded: the kept columns only.
  [[nodiscard]] const run::RecordLayout& layout() const noexcept { return layout_; }

 private:
  static constexpr std::size_t event_capacity = 4096;

  void write_header(const std::vector<plant::VariableInfo>& variables);
  void writer_loop() noexcept;
  bool collect() noexcept;
  void flush_pending() noexcept;
  void write_chunk(std::vector<unsigned char>& chunk, ChunkType type, std::uint32_t count,
                   std::size_t payload_bytes) noexcept;
  void write_records_chunk() noexcept;
  void write_events_chunk() noexcept;
  void write_end() noexcept;
  void sync() noexcept;
  void fail(const char* what, int error_number) noexcept;

  std::filesystem::path path_;
  run::RecordLayout layout_;
  std::vector<std::size_t> selection_;  // kept positions of a pushed record (0 = time)
  bool copy_whole_;                     // every position is kept: push the record as it is
  std::size_t input_size_;              // values a pushed record has
  std::size_t every_;
  std::size_t phase_ = 0;        // producer only: position within `every`
  std::vector<double> scratch_;  // producer only: the kept values of one record
  std::chrono::milliseconds flush_interval_;

  run::SpscRing ring_;
  std::unique_ptr<run::SpscQueue<run::EventRecord, event_capacity>> events_;
  std::atomic<std::uint64_t> refused_{0};    // wrong size, or pushed after a failure
  std::atomic<std::uint64_t> discarded_{0};  // popped but not written: after a failure
  std::atomic<std::uint64_t> written_{0};
  std::atomic<std::uint64_t> lost_events_{0};
  std::atomic<std::uint64_t> written_events_{0};

  // Writer thread only.
  int fd_ = -1;
  std::uint32_t sequence_ = 0;
  std::vector<unsigned char> record_chunk_;  // header, payload, CRC of the chunk being built
  std::vector<unsigned char> event_chunk_;
  std::vector<double> record_;  // one popped record
  std::size_t records_per_chunk_ = 0;
  std::size_t pending_records_ = 0;  // encoded into record_chunk_, not yet written
  std::size_t events_per_chunk_ = 0;
  std::size_t pending_events_ = 0;  // encoded into event_chunk_, not yet written
  bool unsynced_ = false;
  std::string failure_;  // set once, before failed_ is raised

  std::atomic<bool> failed_{false};
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

}  // namespace cadmus::record
