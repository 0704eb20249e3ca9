// The live CSV of a recording (docs/recording.md "The live CSV"): rows made
// by csv_rows.hpp from the records the log gets, held in memory until the
// log's chunk with the same records is written, then written with write(2),
// so that the CSV never holds a row the log does not. Used by the
// recording's writer thread alone; its counters are read by any thread.
// Internal to the record library.
#pragma once

#include <atomic>
#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <vector>

#include "cadmus/record/csv_rows.hpp"

namespace cadmus::record::detail {

class LiveCsv {
 public:
  // Opens `file` (created or truncated) and writes the header of `layout`'s
  // columns. Throws cadmus::Error naming the file when it cannot be written.
  LiveCsv(const std::filesystem::path& file, const run::RecordLayout& layout,
          std::vector<plant::VariableInfo> variables);
  ~LiveCsv();
  LiveCsv(const LiveCsv&) = delete;
  LiveCsv& operator=(const LiveCsv&) = delete;

  void add_event(const run::EventRecord& event) noexcept;
  void add_row(std::span<const double> record) noexcept;
  void commit() noexcept;   // writes the rows added since the last commit
  void discard() noexcept;  // drops them: the log could not keep their records
  void close() noexcept;

  [[nodiscard]] bool failed() const noexcept { return failed_.load(std::memory_order_acquire); }
  [[nodiscard]] const std::string& failure() const noexcept { return failure_; }  // once failed()
  [[nodiscard]] std::uint64_t rows() const noexcept { return rows_.load(std::memory_order_relaxed); }

 private:
  void fail(const char* what, int error_number) noexcept;

  std::filesystem::path path_;
  int fd_ = -1;
  std::vector<std::size_t> positions_;  // 0, 1, ... every value of a record, in order
  CsvEventColumn events_;
  std::string text_;  // rows not yet written
  std::size_t pending_rows_ = 0;
  std::string failure_;  // set once, before failed_ is raised
  std::atomic<bool> failed_{false};
  std::atomic<std::uint64_t> rows_{0};
};

}  // namespace cadmus::record::detail
