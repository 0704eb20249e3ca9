#include "cadmus/record/recording.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <exception>

#include "cadmus/error.hpp"
#include "cadmus/record/column_selection.hpp"
#include "cadmus/record/dat_export.hpp"
#include "cadmus/record/log_reader.hpp"
#include "live_csv.hpp"
#include "log_writer.hpp"

namespace cadmus::record {

namespace {

// The writer sleeps this long when both queues were empty: at 10 kHz the ring
// gains 20 records meanwhile, far below its capacity.
constexpr auto idle_sleep = std::chrono::milliseconds(2);

void check_options(const RecordingOptions& o) {
  auto refuse = [](const std::string& what) {
    throw Error(ErrorCode::invalid_argument, "recording option " + what);
  };
  if (o.every == 0) refuse("every = 0: must keep every N-th record with N >= 1");
  if (o.capacity == 0) refuse("capacity = 0: the ring must hold at least one record");
  if (o.flush_interval.count() <= 0)
    refuse("flush_interval = " + std::to_string(o.flush_interval.count()) + " ms: must be > 0");
  if (o.max_chunk_bytes < 1024 || o.max_chunk_bytes > (16u << 20))
    refuse("max_chunk_bytes = " + std::to_string(o.max_chunk_bytes) +
           ": must be in [1024, 16777216]");
}

// Positions in a pushed record of the values kept: 0 (time), then each kept
// column's. Checks the options first, so that nothing is allocated for bad ones.
std::vector<std::size_t> kept_positions(const RecordTarget& target,
                                        const run::RecordLayout& layout,
                                        const RecordingOptions& options) {
  check_options(options);
  std::vector<std::size_t> positions{0};
  for (const std::size_t c : select_columns(layout.columns, options.variables,
                                            "recording '" + target.path.string() + "'"))
    positions.push_back(c + 1);
  return positions;
}

// `capacity` records, or as many as `max_ring_bytes` hold when records are wide (a
// plant of 100 000 values makes 800 kB records: 65536 of them would be 52 GB), but
// never fewer than a few, so that the writer can fall a little behind.
std::size_t ring_records(const RecordingOptions& o, std::size_t values) {
  constexpr std::size_t fewest = 16;
  const std::size_t fit = o.max_ring_bytes / (values * sizeof(double));
  return std::min(o.capacity, std::max(fewest, fit));
}

run::RecordLayout kept_layout(const run::RecordLayout& layout,
                              const std::vector<std::size_t>& positions) {
  run::RecordLayout kept = layout;
  kept.columns.clear();
  for (std::size_t i = 1; i < positions.size(); ++i)
    kept.columns.push_back(layout.columns[positions[i] - 1]);
  return kept;
}

// The end-of-run export of a .mat or .dat target: the files it wrote.
std::vector<std::filesystem::path> export_target(const RecordTarget& target,
                                                 MatVersion version) {
  if (target.format != RecordFormat::mat && target.format != RecordFormat::dat) return {};
  const LogReader log(target.log);
  if (target.format == RecordFormat::mat) {
    export_mat(log, target.out, {}, version);
    return {target.out};
  }
  return export_dat(log, target.out, {});
}

}  // namespace

Recording::Recording(const std::filesystem::path& path, const run::RecordLayout& layout,
                     std::vector<plant::VariableInfo> variables, RecordingOptions options)
    : Recording(RecordTarget::for_path(path), layout, std::move(variables), std::move(options)) {}

Recording::Recording(RecordTarget target, const run::RecordLayout& layout,
                     std::vector<plant::VariableInfo> variables, RecordingOptions options)
    : target_(std::move(target)),
      options_(std::move(options)),
      selection_(kept_positions(target_, layout, options_)),
      copy_whole_(options_.variables.empty()),
      input_size_(layout.columns.size() + 1),
      scratch_(selection_.size()),
      ring_(ring_records(options_, selection_.size()), selection_.size()),
      events_(std::make_unique<run::SpscQueue<run::EventRecord, event_capacity>>()) {
  layout_ = kept_layout(layout, selection_);
  record_.resize(ring_.record_size());
  // One pass of the writer takes at most a chunk's worth of records.
  records_per_pass_ = std::max<std::size_t>(1, options_.max_chunk_bytes / (record_.size() * 8));
  log_ = std::make_unique<detail::LogWriter>(target_.log, layout_, variables, options_.every,
                                             options_.max_chunk_bytes);
  if (target_.format == RecordFormat::csv)
    csv_ = std::make_unique<detail::LiveCsv>(target_.csv, layout_, std::move(variables));
  thread_ = std::thread([this] { writer_loop(); });
}

Recording::~Recording() { close(); }

bool Recording::push(std::span<const double> record) noexcept {
  if (record.size() != input_size_ || log_->failed()) {
    refused_.fetch_add(1, std::memory_order_relaxed);
    return false;
  }
  if (options_.every > 1) {
    const bool keep = phase_ == 0;
    if (++phase_ == options_.every) phase_ = 0;
    if (!keep) return true;
  }
  if (copy_whole_) return ring_.push(record);
  for (std::size_t i = 0; i < selection_.size(); ++i) scratch_[i] = record[selection_[i]];
  return ring_.push(scratch_);
}

bool Recording::push_event(const run::EventRecord& event) noexcept {
  if (log_->failed() || !events_->push(event)) {
    refused_events_.fetch_add(1, std::memory_order_relaxed);
    return false;
  }
  return true;
}

bool Recording::ready() const noexcept {
  return log_->failed() || (!ring_.full() && !events_->full());
}

void Recording::close() {
  if (thread_.joinable()) {
    stop_.store(true, std::memory_order_release);
    thread_.join();
  }
  log_->close();
  if (csv_) csv_->close();
}

RecordingSummary Recording::finish() {
  close();
  if (finished_) return summary_;
  finished_ = true;
  summary_.target = target_;
  try {
    summary_.exported = export_target(target_, options_.mat_version);
  } catch (const std::exception& e) {
    summary_.failure = e.what();
  }
  summary_.records_written = written();
  summary_.records_lost = lost();
  summary_.events_written = written_events();
  summary_.events_lost = lost_events();
  summary_.csv_rows = csv_rows();
  const std::string writing = failure();
  if (!writing.empty())
    summary_.failure = writing + (summary_.failure.empty() ? "" : "; " + summary_.failure);
  return summary_;
}

std::uint64_t Recording::lost() const noexcept {
  return ring_.lost() + refused_.load(std::memory_order_relaxed) + log_->discarded();
}
std::uint64_t Recording::written() const noexcept { return log_->written(); }
std::uint64_t Recording::lost_events() const noexcept {
  return refused_events_.load(std::memory_order_relaxed) + log_->discarded_events();
}
std::uint64_t Recording::written_events() const noexcept { return log_->written_events(); }
std::uint64_t Recording::csv_rows() const noexcept { return csv_ ? csv_->rows() : 0; }

bool Recording::failed() const noexcept { return log_->failed(); }

std::string Recording::failure() const {
  std::string text = log_->failed() ? log_->failure() : std::string();
  if (csv_ && csv_->failed()) text += (text.empty() ? "" : "; ") + csv_->failure();
  return text;
}

void Recording::writer_loop() noexcept {
  auto last_sync = std::chrono::steady_clock::now();
  for (;;) {
    // stop_ is raised after the producer's last push, so one empty pass
    // after seeing it means both queues are drained.
    const bool stopping = stop_.load(std::memory_order_acquire);
    const bool any = collect();
    const auto now = std::chrono::steady_clock::now();
    if (now - last_sync >= options_.flush_interval) {
      flush();
      log_->sync();
      last_sync = now;
    }
    if (stopping && !any) break;
    if (!any) std::this_thread::sleep_for(idle_sleep);
  }
  flush();
  log_->write_end(lost(), lost_events());
  log_->sync();
}

bool Recording::drain_events() noexcept {
  bool any = false;
  for (run::EventRecord event; events_->pop(event);) {
    any = true;
    log_->add_event(event);
    if (csv_) csv_->add_event(event);
  }
  return any;
}

// Pops every queued event and up to a chunk of records. Events are drained
// again before each record: those applied before its step were pushed before
// it, so they are visible once it is, and its CSV row shows them.
bool Recording::collect() noexcept {
  bool any = drain_events();
  for (std::size_t n = 0; n < records_per_pass_ && ring_.pop(record_); ++n) {
    any = true;
    drain_events();
    if (csv_ && !log_->failed()) csv_->add_row(record_);
    if (log_->add_record(record_)) after_records_written();
  }
  return any;
}

void Recording::flush() noexcept {
  if (log_->flush()) after_records_written();
}

// The log's chunk is written: the CSV rows of the same records may follow.
void Recording::after_records_written() noexcept {
  if (!csv_) return;
  if (log_->failed()) {
    csv_->discard();
  } else {
    csv_->commit();
  }
}

std::string RecordingSummary::describe() const {
  std::string text = fmt::format("  recorded {} steps to {} ({} lost)\n", records_written,
                                 target.log.string(), records_lost);
  if (target.format == RecordFormat::csv)
    text += fmt::format("  and as CSV to {} ({} rows)\n", target.csv.string(), csv_rows);
  if (target.format == RecordFormat::mat && !exported.empty())
    text += fmt::format("  exported to {}\n", target.out.string());
  if (target.format == RecordFormat::dat && !exported.empty())
    text += fmt::format("  exported {} float32 files: {}_*.dat\n", exported.size(), target.out.string());
  if (!failure.empty()) text += fmt::format("  recording failed: {}\n", failure);
  return text;
}

}  // namespace cadmus::record
