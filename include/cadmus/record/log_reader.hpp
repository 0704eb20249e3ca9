// Reads a binary log back (thesis sections 4.3.3 and 6.3.1, recording for other tools;
// docs/recording.md): validates the header, then every chunk in turn, and
// stops at the first one that is truncated or fails its checksum, which is
// what a run killed mid-write leaves behind.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "cadmus/plant/plant.hpp"
#include "cadmus/record/log_format.hpp"
#include "cadmus/run/record_sink.hpp"

namespace cadmus::record {

struct LogHeader {
  std::uint16_t version = 0;
  run::RecordLayout layout;                    // the recorded columns, after time_s
  std::vector<plant::VariableInfo> variables;  // the plant's, for naming events; may be empty
  std::int64_t start_unix_ns = 0;              // wall clock when the recording began (UTC)
  std::uint64_t record_every = 1;              // the recorder kept every N-th step's record
};

// The end marker's counts, written by a clean close().
struct LogEnd {
  std::uint64_t records_written = 0;
  std::uint64_t records_lost = 0;
  std::uint64_t events_written = 0;
  std::uint64_t events_lost = 0;
  std::int64_t end_unix_ns = 0;
};

class LogReader {
 public:
  // Reads the whole log. Throws cadmus::Error naming the file and the byte
  // offset when the file cannot be read or its header is missing, truncated,
  // of another version or fails its checksum. A bad or truncated chunk is not
  // an error: reading stops there and ignored_bytes() says how much was left.
  explicit LogReader(const std::filesystem::path& file);

  [[nodiscard]] const std::filesystem::path& file() const noexcept { return path_; }
  [[nodiscard]] const LogHeader& header() const noexcept { return header_; }

  // Records as read, row-major: record_size() doubles each, time_s first.
  [[nodiscard]] std::size_t record_size() const noexcept {
    return header_.layout.columns.size() + 1;
  }
  [[nodiscard]] std::size_t record_count() const noexcept {
    return records_.size() / record_size();
  }
  [[nodiscard]] std::span<const double> record(std::size_t i) const noexcept {
    return {records_.data() + i * record_size(), record_size()};
  }
  [[nodiscard]] const std::vector<double>& records() const noexcept { return records_; }
  // One position of every record: 0 is time_s, c + 1 is layout column c.
  [[nodiscard]] std::vector<double> column(std::size_t position) const;

  [[nodiscard]] const std::vector<run::EventRecord>& events() const noexcept { return events_; }
  [[nodiscard]] const std::optional<LogEnd>& end() const noexcept { return end_; }

  [[nodiscard]] std::uint64_t chunk_count() const noexcept { return chunks_; }
  [[nodiscard]] std::uint64_t valid_bytes() const noexcept { return valid_bytes_; }
  [[nodiscard]] std::uint64_t ignored_bytes() const noexcept { return ignored_bytes_; }
  // Why reading stopped early ("chunk 12 at offset 40960: checksum mismatch"), or empty.
  [[nodiscard]] const std::string& tail_problem() const noexcept { return tail_problem_; }
  // Closed cleanly: the end marker was read and nothing follows it.
  [[nodiscard]] bool complete() const noexcept { return end_.has_value() && ignored_bytes_ == 0; }

 private:
  class Source;
  void read_header(Source& in);
  bool read_chunk(Source& in);  // false: stop (end marker, end of file, bad chunk)
  void decode_payload(ChunkType type, std::uint32_t count, const unsigned char* body);
  bool stop_at(std::uint64_t offset, std::string problem);  // always false

  std::filesystem::path path_;
  LogHeader header_;
  std::vector<double> records_;
  std::vector<run::EventRecord> events_;
  std::optional<LogEnd> end_;
  std::uint64_t chunks_ = 0;
  std::uint64_t valid_bytes_ = 0;
  std::uint64_t ignored_bytes_ = 0;
  std::string tail_problem_;
};

}  // namespace cadmus::record
