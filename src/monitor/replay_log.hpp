// A finished recording as the monitor's replay serves it (docs/monitor.md "Replay"): the
// binary log read once with record::LogReader, then answered from memory: the layout with
// the run's span and events, how the recording ends, frames for a time range within a
// point budget, and the record at a time.
#pragma once

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "cadmus/record/log_reader.hpp"

namespace cadmus::monitor {

// What a data request asks for: a time range (seconds), at most `points` frames, and
// the columns (layout positions) each frame carries.
struct ReplayQuery {
  double from = 0.0;
  double to = 0.0;
  std::size_t points = 2000;
  std::vector<std::size_t> columns;
};

class ReplayLog {
 public:
  // Throws cadmus::Error naming the file when the log cannot be read at all.
  explicit ReplayLog(const std::filesystem::path& file);

  [[nodiscard]] const record::LogReader& log() const noexcept { return log_; }
  [[nodiscard]] std::size_t records() const noexcept { return log_.record_count(); }
  [[nodiscard]] double first_time() const noexcept;
  [[nodiscard]] double last_time() const noexcept;
  [[nodiscard]] double record_step_s() const noexcept;  // the time between two records
  // The step a record's time stands for (time / step_s, rounded).
  [[nodiscard]] std::int64_t step_of(double time_s) const noexcept;

  // "ends at step K, t = T s: ..." for a log cut short or damaged; "closed cleanly at step
  // K, t = T s ..." for one the run closed.
  [[nodiscard]] std::string end_message() const;

  // GET api/layout: the live layout's fields, and `replay` with the span and events.
  [[nodiscard]] std::string layout_json(const std::vector<std::vector<std::string>>& default_plots,
                                        const std::string& view) const;
  // GET api/status: ended, and how.
  [[nodiscard]] std::string status_json() const;
  // GET api/data: frames in the live stream's shape ({t, t0, n, v, lo, hi}); every record
  // when the range holds no more than the budget, else buckets of a fixed number of
  // records (last, minimum and maximum of each), aligned on the log so that panning keeps
  // them; a null frame where a damaged chunk's records are missing. The record before and
  // the one after the range come too, so that a line reaches the plot's edges.
  [[nodiscard]] std::string data_json(const ReplayQuery& query) const;
  // GET api/record: the last record at or before `time_s` (the first one before the run),
  // one a millionth of the record step after it counting as at it.
  [[nodiscard]] std::string record_json(double time_s) const;

  // The index of the first record whose time is at or after `time_s`.
  [[nodiscard]] std::size_t lower_index(double time_s) const noexcept;

 private:
  record::LogReader log_;
  std::vector<std::size_t> gap_starts_;  // record indices after which a damaged chunk lost records
};

}  // namespace cadmus::monitor
