// Reads a binary log back (thesis sections 4.3.3 and 6.3.1, recording for other tools;
// docs/recording.md): validates the header, then every chunk in turn. A chunk
// cut short by the end of the file (what a run killed mid-write leaves) ends
// the reading; a damaged chunk with more of the file after it is skipped: the
// reader resynchronises at the next intact chunk and says what was lost.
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

// A stretch of the file skipped between two intact chunks (or before the end
// of the file): where, how long, why, and the steps whose records it held.
struct LogGap {
  std::uint64_t offset = 0;  // of the first byte skipped
  std::uint64_t bytes = 0;
  std::string problem;       // what was wrong with the chunk found there
  std::uint64_t chunks_missing = 0;  // sequence numbers skipped (0 when unknown: at the end)
  // The recorded steps known to be lost, first and last (step = time / step_s),
  // from the records on either side; first > last when no record is known lost.
  std::int64_t first_step_lost = 0;
  std::int64_t last_step_lost = -1;
  bool to_end = false;  // nothing intact after it: the rest of the file is lost
  std::size_t records_before = 0;  // records read before it
  // "offset 1234: 1072 bytes skipped (checksum mismatch ...); steps 192 to 223 lost"
  [[nodiscard]] std::string describe() const;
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
  // Damaged chunks skipped, in file order (a cut-short tail is not one: see tail_problem()).
  [[nodiscard]] const std::vector<LogGap>& gaps() const noexcept { return gaps_; }
  // True when a damaged chunk was skipped: records or events inside the file are lost.
  [[nodiscard]] bool damaged() const noexcept { return !gaps_.empty(); }

 private:
  class Source;
  void read_header(Source& in);
  enum class Outcome { chunk, end, truncated, damaged };
  Outcome read_chunk(Source& in);
  // After a damaged chunk at `bad`: the offset of the next intact chunk, or nothing.
  std::optional<std::uint64_t> resynchronise(Source& in, std::uint64_t bad);
  [[nodiscard]] bool intact_chunk_at(Source& in) const;
  void note_gap(std::uint64_t from, std::uint64_t to, bool to_end);
  void settle_gaps();
  void decode_payload(ChunkType type, std::uint32_t count, const unsigned char* body);
  Outcome stop_at(std::uint64_t offset, std::string problem, Outcome why);

  std::filesystem::path path_;
  LogHeader header_;
  std::vector<double> records_;
  std::vector<run::EventRecord> events_;
  std::optional<LogEnd> end_;
  std::uint64_t chunks_ = 0;
  std::uint64_t next_sequence_ = 0;
  bool resynchronising_ = false;  // the next chunk may have any later sequence number
  std::vector<LogGap> gaps_;
  std::uint64_t valid_bytes_ = 0;
  std::uint64_t ignored_bytes_ = 0;
  std::string tail_problem_;
  std::string last_problem_;  // of the chunk that stopped the last read
};

}  // namespace cadmus::record
