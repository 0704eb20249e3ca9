#include "cadmus/record/log_recorder.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>

#include "byte_codec.hpp"
#include "cadmus/error.hpp"
#include "cadmus/record/column_selection.hpp"
#include "log_header.hpp"

namespace cadmus::record {

namespace {

// The writer sleeps this long when both queues were empty: at 10 kHz the ring
// gains 20 records meanwhile, far below its capacity.
constexpr auto idle_sleep = std::chrono::milliseconds(2);

std::int64_t unix_now_ns() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
             std::chrono::system_clock::now().time_since_epoch())
      .count();
}

// write(2) until done; false with errno set when the file refuses.
bool write_all(int fd, const unsigned char* data, std::size_t size) noexcept {
  while (size > 0) {
    const ssize_t n = ::write(fd, data, size);
    if (n < 0) {
      if (errno == EINTR) continue;
      return false;
    }
    data += n;
    size -= static_cast<std::size_t>(n);
  }
  return true;
}

// A pipe or a character device cannot be synced, and need not be.
bool sync_fd(int fd) noexcept { return ::fdatasync(fd) == 0 || errno == EINVAL || errno == EROFS; }

void encode_event(unsigned char* out, const run::EventRecord& e) noexcept {
  using detail::put_le;
  put_le(out, static_cast<std::uint64_t>(e.step), 8);
  detail::put_f64(out + 8, e.time_s);
  detail::put_f64(out + 16, e.value);
  put_le(out + 24, e.index, 4);
  put_le(out + 28, e.element, 4);
  put_le(out + 32, static_cast<std::uint32_t>(e.register_id), 4);
  put_le(out + 36, static_cast<std::uint32_t>(e.fault), 4);
  out[40] = static_cast<unsigned char>(e.kind);
  std::memset(out + 41, 0, event_bytes - 41);
}

void check_options(const LogRecorderOptions& o) {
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
std::vector<std::size_t> kept_positions(const std::filesystem::path& file,
                                        const run::RecordLayout& layout,
                                        const LogRecorderOptions& options) {
  check_options(options);
  std::vector<std::size_t> positions{0};
  for (const std::size_t c :
       select_columns(layout.columns, options.variables, "recording '" + file.string() + "'"))
    positions.push_back(c + 1);
  return positions;
}

}  // namespace

LogRecorder::LogRecorder(const std::filesystem::path& file, const run::RecordLayout& layout,
                         std::vector<plant::VariableInfo> variables, LogRecorderOptions options)
    : path_(file),
      selection_(kept_positions(file, layout, options)),
      copy_whole_(options.variables.empty()),
      input_size_(layout.columns.size() + 1),
      every_(options.every),
      scratch_(selection_.size()),
      flush_interval_(options.flush_interval),
      ring_(options.capacity, selection_.size()),
      events_(std::make_unique<run::SpscQueue<run::EventRecord, event_capacity>>()) {
  layout_ = layout;
  layout_.columns.clear();
  for (std::size_t i = 1; i < selection_.size(); ++i)
    layout_.columns.push_back(layout.columns[selection_[i] - 1]);
  const std::size_t record_bytes = ring_.record_size() * sizeof(double);
  records_per_chunk_ = std::max<std::size_t>(1, options.max_chunk_bytes / record_bytes);
  events_per_chunk_ = std::max<std::size_t>(1, options.max_chunk_bytes / event_bytes);
  record_chunk_.resize(chunk_header_bytes + records_per_chunk_ * record_bytes + chunk_crc_bytes);
  event_chunk_.resize(chunk_header_bytes + events_per_chunk_ * event_bytes + chunk_crc_bytes);
  record_.resize(ring_.record_size());

  fd_ = ::open(file.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd_ < 0) {
    throw Error(ErrorCode::invalid_argument,
                "cannot write recording '" + file.string() + "': " + std::strerror(errno));
  }
  write_header(variables);
  thread_ = std::thread([this] { writer_loop(); });
}

LogRecorder::~LogRecorder() { close(); }

void LogRecorder::write_header(const std::vector<plant::VariableInfo>& variables) {
  LogHeader header;
  header.version = log_format_version;
  header.layout = layout_;
  header.variables = variables;
  header.start_unix_ns = unix_now_ns();
  header.record_every = every_;
  const std::vector<unsigned char> block = detail::encode_header(header);
  if (!write_all(fd_, block.data(), block.size()) || !sync_fd(fd_)) {
    const int error = errno;
    ::close(fd_);
    fd_ = -1;
    throw Error(ErrorCode::invalid_argument, "cannot write recording '" + path_.string() + "': " +
                                                 std::strerror(error) + " (writing its header)");
  }
}

bool LogRecorder::push(std::span<const double> record) noexcept {
  if (record.size() != input_size_ || failed_.load(std::memory_order_relaxed)) {
    refused_.fetch_add(1, std::memory_order_relaxed);
    return false;
  }
  if (every_ > 1) {
    const bool keep = phase_ == 0;
    if (++phase_ == every_) phase_ = 0;
    if (!keep) return true;
  }
  if (copy_whole_) return ring_.push(record);
  for (std::size_t i = 0; i < selection_.size(); ++i) scratch_[i] = record[selection_[i]];
  return ring_.push(scratch_);
}

bool LogRecorder::push_event(const run::EventRecord& event) noexcept {
  if (failed_.load(std::memory_order_relaxed) || !events_->push(event)) {
    lost_events_.fetch_add(1, std::memory_order_relaxed);
    return false;
  }
  return true;
}

void LogRecorder::close() {
  if (thread_.joinable()) {
    stop_.store(true, std::memory_order_release);
    thread_.join();
  }
  if (fd_ >= 0) {
    if (::close(fd_) != 0 && !failed()) fail("closing", errno);
    fd_ = -1;
  }
}

std::uint64_t LogRecorder::lost() const noexcept {
  return ring_.lost() + refused_.load(std::memory_order_relaxed) +
         discarded_.load(std::memory_order_relaxed);
}
std::uint64_t LogRecorder::written() const noexcept {
  return written_.load(std::memory_order_relaxed);
}
std::uint64_t LogRecorder::lost_events() const noexcept {
  return lost_events_.load(std::memory_order_relaxed);
}
std::uint64_t LogRecorder::written_events() const noexcept {
  return written_events_.load(std::memory_order_relaxed);
}

std::string LogRecorder::failure() const { return failed() ? failure_ : std::string(); }

void LogRecorder::writer_loop() noexcept {
  auto last_sync = std::chrono::steady_clock::now();
  for (;;) {
    // stop_ is raised after the producer's last push, so one empty pass
    // after seeing it means both queues are drained.
    const bool stopping = stop_.load(std::memory_order_acquire);
    const bool any = collect();
    const auto now = std::chrono::steady_clock::now();
    if (now - last_sync >= flush_interval_) {
      flush_pending();
      sync();
      last_sync = now;
    }
    if (stopping && !any) break;
    if (!any) std::this_thread::sleep_for(idle_sleep);
  }
  flush_pending();
  write_end();
  sync();
}

// Pops every queued event and up to one chunk of records, writing chunks
// that fill up. True when anything was popped.
bool LogRecorder::collect() noexcept {
  bool any = false;
  run::EventRecord event;
  while (events_->pop(event)) {
    any = true;
    encode_event(event_chunk_.data() + chunk_header_bytes + pending_events_ * event_bytes, event);
    if (++pending_events_ == events_per_chunk_) write_events_chunk();
  }
  const std::size_t record_bytes = record_.size() * sizeof(double);
  for (std::size_t n = 0; n < records_per_chunk_ && ring_.pop(record_); ++n) {
    any = true;
    unsigned char* out =
        record_chunk_.data() + chunk_header_bytes + pending_records_ * record_bytes;
    for (std::size_t i = 0; i < record_.size(); ++i) detail::put_f64(out + 8 * i, record_[i]);
    if (++pending_records_ == records_per_chunk_) write_records_chunk();
  }
  return any;
}

void LogRecorder::flush_pending() noexcept {
  if (pending_events_ > 0) write_events_chunk();
  if (pending_records_ > 0) write_records_chunk();
}

void LogRecorder::write_records_chunk() noexcept {
  const std::size_t n = pending_records_;
  pending_records_ = 0;
  if (failed()) {
    discarded_.fetch_add(n, std::memory_order_relaxed);
    return;
  }
  write_chunk(record_chunk_, ChunkType::records, static_cast<std::uint32_t>(n),
              n * record_.size() * sizeof(double));
  if (failed()) {
    discarded_.fetch_add(n, std::memory_order_relaxed);
  } else {
    written_.fetch_add(n, std::memory_order_relaxed);
  }
}

void LogRecorder::write_events_chunk() noexcept {
  const std::size_t n = pending_events_;
  pending_events_ = 0;
  if (!failed())
    write_chunk(event_chunk_, ChunkType::events, static_cast<std::uint32_t>(n), n * event_bytes);
  (failed() ? lost_events_ : written_events_).fetch_add(n, std::memory_order_relaxed);
}

void LogRecorder::write_chunk(std::vector<unsigned char>& chunk, ChunkType type,
                              std::uint32_t count, std::size_t payload_bytes) noexcept {
  using detail::put_le;
  unsigned char* p = chunk.data();
  put_le(p, chunk_magic, 4);
  put_le(p + 4, sequence_, 4);
  put_le(p + 8, static_cast<std::uint16_t>(type), 2);
  put_le(p + 10, 0, 2);
  put_le(p + 12, count, 4);
  put_le(p + 16, payload_bytes, 4);
  const std::size_t body = chunk_header_bytes + payload_bytes;
  put_le(p + body, crc32({p, body}), 4);
  if (!write_all(fd_, p, body + chunk_crc_bytes)) {
    fail("writing", errno);
    return;
  }
  ++sequence_;
  unsynced_ = true;
}

void LogRecorder::write_end() noexcept {
  if (failed()) return;
  // The end chunk's payload fits in the events buffer, which is empty now.
  unsigned char* out = event_chunk_.data() + chunk_header_bytes;
  detail::put_le(out, written(), 8);
  detail::put_le(out + 8, lost(), 8);
  detail::put_le(out + 16, written_events(), 8);
  detail::put_le(out + 24, lost_events(), 8);
  detail::put_le(out + 32, static_cast<std::uint64_t>(unix_now_ns()), 8);
  write_chunk(event_chunk_, ChunkType::end, 0, end_payload_bytes);
}

void LogRecorder::sync() noexcept {
  if (!unsynced_ || failed()) return;
  if (!sync_fd(fd_)) fail("syncing", errno);
  unsynced_ = false;
}

void LogRecorder::fail(const char* what, int error_number) noexcept {
  if (failed()) return;
  // The message is built once, off the real-time thread; a bad_alloc here
  // would leave a shorter message, never a lost failure flag.
  try {
    failure_ = "cannot write recording '" + path_.string() + "': " + std::strerror(error_number) +
               " (" + what + " after " + std::to_string(written()) + " records)";
  } catch (...) {
  }
  failed_.store(true, std::memory_order_release);
}

}  // namespace cadmus::record
