// A run's recording (docs/recording.md): one writer thread that takes the
// executive's records and events from lock-free queues and writes the binary
// log, checksummed chunk by chunk and synced at a bounded interval so that a
// run killed outright keeps a readable log, and, for a .csv, the live CSV
// from the same records, each row only after the log holds it. Finishing the
// recording closes both and, for a .mat or .dat, exports the log; the caller
// names a path and gets a summary.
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
#include "cadmus/record/mat_export.hpp"
#include "cadmus/record/record_target.hpp"
#include "cadmus/run/record_sink.hpp"
#include "cadmus/run/spsc_queue.hpp"
#include "cadmus/run/spsc_ring.hpp"

namespace cadmus::record {

namespace detail {
class LogWriter;
class LiveCsv;
}  // namespace detail

struct RecordingOptions {
  // Columns to keep, by name ("omega", "taps[2]") or an array's base name
  // ("taps": all its elements); empty keeps every column. Time is always kept.
  std::vector<std::string> variables;
  std::uint64_t every = 1;                        // keep the 1st, (every+1)-th, ... pushed record
  std::size_t capacity = 1 << 16;                 // records the ring holds between writer passes
  std::size_t max_ring_bytes = 64u << 20;         // fewer records when they are this large
  std::chrono::milliseconds flush_interval{100};  // write and fdatasync at least this often
  std::size_t max_chunk_bytes = 256 * 1024;       // a full chunk is written at once
  MatVersion mat_version = MatVersion::v5;        // of a .mat target's export
};

// What a finished recording wrote.
struct RecordingSummary {
  RecordTarget target;
  std::uint64_t records_written = 0;  // into the log
  std::uint64_t records_lost = 0;     // refused (full ring) or discarded after a write failure
  std::uint64_t events_written = 0;
  std::uint64_t events_lost = 0;
  std::uint64_t csv_rows = 0;                   // rows of the live CSV (a .csv target)
  std::vector<std::filesystem::path> exported;  // the .mat, or the .dat files
  std::string failure;                          // empty when every file was written whole

  // The lines a run's report prints, each indented by two spaces:
  // "  recorded 5001 steps to run.csv.cadlog (0 lost)\n  and as CSV to run.csv (5001 rows)\n".
  [[nodiscard]] std::string describe() const;
};

class Recording : public run::RecordSink {
 public:
  // Opens the target's files (created or truncated), writes and syncs the
  // log's header, writes the CSV's, starts the writer thread. `layout`
  // describes the records push() receives; `variables` (the plant's, may be
  // empty) lets a reader name the variables that events refer to. Throws
  // cadmus::Error naming the file when it cannot be written, and naming the
  // option for an unknown variable, every == 0, capacity == 0, a
  // non-positive interval or a chunk size out of [1 KiB, 16 MiB].
  Recording(RecordTarget target, const run::RecordLayout& layout,
            std::vector<plant::VariableInfo> variables = {}, RecordingOptions options = {});
  // Record to `path`, by its extension (RecordTarget::for_path).
  Recording(const std::filesystem::path& path, const run::RecordLayout& layout,
            std::vector<plant::VariableInfo> variables = {}, RecordingOptions options = {});
  ~Recording() override;
  Recording(const Recording&) = delete;
  Recording& operator=(const Recording&) = delete;

  // Producer side (one thread): never blocks, locks or allocates. push()
  // takes [time_s, every layout column]; a record skipped by `every` returns
  // true, a record refused (full ring, wrong size, log failed) false.
  bool push(std::span<const double> record) noexcept override;
  bool push_event(const run::EventRecord& event) noexcept override;
  // A failed recording is ready: its pushes are refused and counted, not waited for.
  [[nodiscard]] bool ready() const noexcept override;

  // Drains both queues, writes the log's end marker, syncs and closes every
  // file. Idempotent; never throws: a write failure is reported by failure().
  void close() override;
  // close(), then the export of a .mat or .dat target (once). Never throws:
  // an export that fails is in the summary's failure.
  RecordingSummary finish();

  // Records refused or discarded after a write failure; with written():
  // written() + lost() == records pushed and not skipped by `every`, after close().
  [[nodiscard]] std::uint64_t lost() const noexcept override;
  [[nodiscard]] std::uint64_t written() const noexcept override;
  [[nodiscard]] std::uint64_t lost_events() const noexcept;
  [[nodiscard]] std::uint64_t written_events() const noexcept;
  [[nodiscard]] std::uint64_t csv_rows() const noexcept;

  // True once a write or sync of the log failed; the writer then keeps what
  // it wrote and discards (counts as lost) everything after, from the CSV too.
  [[nodiscard]] bool failed() const noexcept;
  // "cannot write recording 'run.log': No space left on device (writing after
  // 1234 records)", then the CSV's own failure if it had one; or empty.
  [[nodiscard]] std::string failure() const;

  [[nodiscard]] const RecordTarget& target() const noexcept { return target_; }
  [[nodiscard]] const std::filesystem::path& file() const noexcept { return target_.log; }
  // The layout as recorded: the kept columns only.
  [[nodiscard]] const run::RecordLayout& layout() const noexcept { return layout_; }

 private:
  static constexpr std::size_t event_capacity = 4096;

  void writer_loop() noexcept;
  bool drain_events() noexcept;
  bool collect() noexcept;
  void flush() noexcept;
  void after_records_written() noexcept;

  RecordTarget target_;
  RecordingOptions options_;
  run::RecordLayout layout_;
  std::vector<std::size_t> selection_;  // kept positions of a pushed record (0 = time)
  bool copy_whole_;                     // every position is kept: push the record as it is
  std::size_t input_size_;              // values a pushed record has
  std::size_t phase_ = 0;               // producer only: position within `every`
  std::vector<double> scratch_;         // producer only: the kept values of one record

  run::SpscRing ring_;
  std::unique_ptr<run::SpscQueue<run::EventRecord, event_capacity>> events_;
  std::atomic<std::uint64_t> refused_{0};         // wrong size, or pushed after a failure
  std::atomic<std::uint64_t> refused_events_{0};  // full queue, or pushed after a failure

  // Writer thread only, once it runs.
  std::unique_ptr<detail::LogWriter> log_;
  std::unique_ptr<detail::LiveCsv> csv_;
  std::vector<double> record_;  // one popped record
  std::size_t records_per_pass_ = 0;

  bool finished_ = false;
  RecordingSummary summary_;
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

}  // namespace cadmus::record
