#include "log_writer.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstring>

#include "byte_codec.hpp"
#include "cadmus/error.hpp"
#include "cadmus/record/log_format.hpp"
#include "log_header.hpp"

namespace cadmus::record::detail {

namespace {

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
  put_le(out, static_cast<std::uint64_t>(e.step), 8);
  put_f64(out + 8, e.time_s);
  put_f64(out + 16, e.value);
  put_le(out + 24, e.index, 4);
  put_le(out + 28, e.element, 4);
  put_le(out + 32, static_cast<std::uint32_t>(e.register_id), 4);
  put_le(out + 36, static_cast<std::uint32_t>(e.fault), 4);
  out[40] = static_cast<unsigned char>(e.kind);
  std::memset(out + 41, 0, event_bytes - 41);
}

}  // namespace

LogWriter::LogWriter(const std::filesystem::path& file, const run::RecordLayout& layout,
                     const std::vector<plant::VariableInfo>& variables, std::uint64_t every,
                     std::size_t max_chunk_bytes)
    : path_(file), values_(layout.columns.size() + 1) {
  const std::size_t record_bytes = values_ * sizeof(double);
  records_per_chunk_ = std::max<std::size_t>(1, max_chunk_bytes / record_bytes);
  events_per_chunk_ = std::max<std::size_t>(1, max_chunk_bytes / event_bytes);
  record_chunk_.resize(chunk_header_bytes + records_per_chunk_ * record_bytes + chunk_crc_bytes);
  // The end marker's payload is built in the events buffer too.
  event_chunk_.resize(chunk_header_bytes +
                      std::max(events_per_chunk_ * event_bytes, end_payload_bytes) +
                      chunk_crc_bytes);
  fd_ = ::open(file.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd_ < 0) {
    throw Error(ErrorCode::io,
                "cannot write recording '" + file.string() + "': " + std::strerror(errno));
  }
  write_header(layout, variables, every);
}

LogWriter::~LogWriter() { close(); }

void LogWriter::write_header(const run::RecordLayout& layout,
                             const std::vector<plant::VariableInfo>& variables,
                             std::uint64_t every) {
  LogHeader header;
  header.version = log_format_version;
  header.layout = layout;
  header.variables = variables;
  header.start_unix_ns = unix_now_ns();
  header.record_every = every;
  const std::vector<unsigned char> block = encode_header(header);
  if (!write_all(fd_, block.data(), block.size()) || !sync_fd(fd_)) {
    const int error = errno;
    ::close(fd_);
    fd_ = -1;
    throw Error(ErrorCode::io, "cannot write recording '" + path_.string() + "': " +
                                                 std::strerror(error) + " (writing its header)");
  }
}

void LogWriter::add_event(const run::EventRecord& event) noexcept {
  encode_event(event_chunk_.data() + chunk_header_bytes + pending_events_ * event_bytes, event);
  if (++pending_events_ == events_per_chunk_) write_events_chunk();
}

bool LogWriter::add_record(std::span<const double> record) noexcept {
  unsigned char* out =
      record_chunk_.data() + chunk_header_bytes + pending_records_ * values_ * sizeof(double);
  for (std::size_t i = 0; i < values_; ++i) put_f64(out + 8 * i, record[i]);
  if (++pending_records_ < records_per_chunk_) return false;
  write_records_chunk();
  return true;
}

bool LogWriter::flush() noexcept {
  if (pending_records_ == 0) {
    if (pending_events_ > 0) write_events_chunk();
    return false;
  }
  write_records_chunk();
  return true;
}

// The events applied before these records go first, so that a log cut short
// after any chunk holds every event its records have seen.
void LogWriter::write_records_chunk() noexcept {
  if (pending_events_ > 0) write_events_chunk();
  const std::size_t n = pending_records_;
  pending_records_ = 0;
  if (!failed()) {
    write_chunk(record_chunk_, static_cast<std::uint16_t>(ChunkType::records),
                static_cast<std::uint32_t>(n), n * values_ * sizeof(double));
  }
  (failed() ? discarded_ : written_).fetch_add(n, std::memory_order_relaxed);
}

void LogWriter::write_events_chunk() noexcept {
  const std::size_t n = pending_events_;
  pending_events_ = 0;
  if (!failed()) {
    write_chunk(event_chunk_, static_cast<std::uint16_t>(ChunkType::events),
                static_cast<std::uint32_t>(n), n * event_bytes);
  }
  (failed() ? discarded_events_ : written_events_).fetch_add(n, std::memory_order_relaxed);
}

void LogWriter::write_chunk(std::vector<unsigned char>& chunk, std::uint16_t type,
                            std::uint32_t count, std::size_t payload_bytes) noexcept {
  unsigned char* p = chunk.data();
  put_le(p, chunk_magic, 4);
  put_le(p + 4, sequence_, 4);
  put_le(p + 8, type, 2);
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

void LogWriter::write_end(std::uint64_t records_lost, std::uint64_t events_lost) noexcept {
  if (failed()) return;
  // The end chunk's payload is built in the events buffer, which is empty now.
  unsigned char* out = event_chunk_.data() + chunk_header_bytes;
  put_le(out, written(), 8);
  put_le(out + 8, records_lost, 8);
  put_le(out + 16, written_events(), 8);
  put_le(out + 24, events_lost, 8);
  put_le(out + 32, static_cast<std::uint64_t>(unix_now_ns()), 8);
  write_chunk(event_chunk_, static_cast<std::uint16_t>(ChunkType::end), 0, end_payload_bytes);
}

void LogWriter::sync() noexcept {
  if (!unsynced_ || failed()) return;
  if (!sync_fd(fd_)) fail("syncing", errno);
  unsynced_ = false;
}

void LogWriter::close() noexcept {
  if (fd_ < 0) return;
  if (::close(fd_) != 0 && !failed()) fail("closing", errno);
  fd_ = -1;
}

void LogWriter::fail(const char* what, int error_number) noexcept {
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

}  // namespace cadmus::record::detail
