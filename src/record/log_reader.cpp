#include "cadmus/record/log_reader.hpp"

#include <algorithm>
#include <cerrno>
#include <numeric>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <optional>
#include <span>

#include <sys/types.h>

#include "byte_codec.hpp"
#include "cadmus/error.hpp"
#include "cadmus/record/log_format.hpp"
#include "log_header.hpp"

namespace cadmus::record {

using detail::get_f64;
using detail::get_le;

// The file, read front to back through one reusable buffer, so that a long
// log costs its records' memory once, not twice.
class LogReader::Source {
 public:
  explicit Source(const std::filesystem::path& path) : path_(path) {
    file_ = std::fopen(path.c_str(), "rb");
    if (!file_) fail("cannot open (" + std::string(std::strerror(errno)) + ")", 0);
    std::error_code ec;
    size_ = std::filesystem::file_size(path, ec);
    if (ec) fail("cannot read its size (" + ec.message() + ")", 0);
  }
  ~Source() { std::fclose(file_); }
  Source(const Source&) = delete;
  Source& operator=(const Source&) = delete;

  // The next n bytes, or nullptr when fewer than n are left (nothing consumed).
  const unsigned char* take(std::size_t n) {
    if (n > left()) return nullptr;
    buffer_.resize(n);
    if (n > 0 && std::fread(buffer_.data(), 1, n, file_) != n) {
      fail("read failed (" + std::string(std::strerror(errno)) + ")", offset_);
    }
    offset_ += n;
    return buffer_.data();
  }

  void seek(std::uint64_t offset) {
    if (offset > size_ || ::fseeko(file_, static_cast<off_t>(offset), SEEK_SET) != 0)
      fail("cannot seek (" + std::string(std::strerror(errno)) + ")", offset);
    offset_ = offset;
  }

  // The offset of the first occurrence of `pattern` at or after `from`, or
  // nothing; the position afterwards is undefined (seek() before reading on).
  std::optional<std::uint64_t> find(std::span<const unsigned char> pattern, std::uint64_t from) {
    constexpr std::uint64_t block = 64 * 1024;
    for (std::uint64_t at = from; at < size_ && size_ - at >= pattern.size();) {
      seek(at);
      const auto n = static_cast<std::size_t>(std::min(block, size_ - at));
      const unsigned char* p = take(n);
      const unsigned char* hit = std::search(p, p + n, pattern.begin(), pattern.end());
      if (hit != p + n) return at + static_cast<std::uint64_t>(hit - p);
      if (n < block) break;
      at += n - (pattern.size() - 1);  // a pattern across the blocks' border is found next time
    }
    return std::nullopt;
  }

  [[nodiscard]] std::uint64_t offset() const noexcept { return offset_; }
  [[nodiscard]] std::uint64_t size() const noexcept { return size_; }
  [[nodiscard]] std::uint64_t left() const noexcept { return size_ - offset_; }
  [[nodiscard]] std::string context() const { return "recording '" + path_.string() + "'"; }

  [[noreturn]] void fail(const std::string& why, std::uint64_t at) const {
    throw Error(ErrorCode::invalid_argument,
                context() + ": " + why + " at offset " + std::to_string(at));
  }

 private:
  std::filesystem::path path_;
  std::FILE* file_ = nullptr;
  std::uint64_t size_ = 0;
  std::uint64_t offset_ = 0;
  std::vector<unsigned char> buffer_;
};

namespace {

std::string hex32(std::uint32_t v) {
  char text[11];
  std::snprintf(text, sizeof text, "0x%08x", v);
  return text;
}

run::EventRecord decode_event(const unsigned char* in) {
  run::EventRecord e;
  e.step = static_cast<std::int64_t>(get_le(in, 8));
  e.time_s = get_f64(in + 8);
  e.value = get_f64(in + 16);
  e.index = static_cast<std::uint32_t>(get_le(in + 24, 4));
  e.element = static_cast<std::uint32_t>(get_le(in + 28, 4));
  e.register_id = static_cast<std::int32_t>(static_cast<std::uint32_t>(get_le(in + 32, 4)));
  e.fault = static_cast<std::int32_t>(static_cast<std::uint32_t>(get_le(in + 36, 4)));
  e.kind = static_cast<run::EventKind>(in[40]);
  return e;
}

LogEnd decode_end(const unsigned char* in) {
  LogEnd end;
  end.records_written = get_le(in, 8);
  end.records_lost = get_le(in + 8, 8);
  end.events_written = get_le(in + 16, 8);
  end.events_lost = get_le(in + 24, 8);
  end.end_unix_ns = static_cast<std::int64_t>(get_le(in + 32, 8));
  return end;
}

}  // namespace

LogReader::LogReader(const std::filesystem::path& file) : path_(file) {
  Source in(file);
  read_header(in);
  valid_bytes_ = in.offset();
  for (;;) {
    const std::uint64_t at = in.offset();
    const Outcome outcome = read_chunk(in);
    if (outcome == Outcome::chunk) {
      valid_bytes_ += in.offset() - at;
      continue;
    }
    if (outcome == Outcome::end) break;
    // A chunk that runs past the end of the file is a killed run's tail,
    // unless an intact chunk follows: then its length was damaged.
    const auto next = resynchronise(in, at);
    if (!next && outcome == Outcome::truncated) break;
    note_gap(at, next.value_or(in.size()), !next.has_value());
    if (!next) break;
    in.seek(*next);
    resynchronising_ = true;
  }
  ignored_bytes_ = in.size() - valid_bytes_;
  const std::uint64_t skipped = std::accumulate(
      gaps_.begin(), gaps_.end(), std::uint64_t{0}, [](std::uint64_t n, const LogGap& g) { return n + g.bytes; });
  if (end_ && ignored_bytes_ > skipped && tail_problem_.empty()) {
    tail_problem_ = std::to_string(ignored_bytes_ - skipped) + " bytes after the end marker at offset " +
                    std::to_string(in.size() - (ignored_bytes_ - skipped));
  }
  settle_gaps();
}

void LogReader::read_header(Source& in) {
  const unsigned char* pre = in.take(log_preamble_bytes);
  if (!pre) {
    in.fail("header truncated: the file has " + std::to_string(in.size()) + " bytes, fewer than " +
                std::to_string(log_preamble_bytes),
            in.size());
  }
  if (std::memcmp(pre, log_magic, sizeof log_magic) != 0)
    in.fail("not a Cadmus log: bad magic (expected \"CADMUSLG\")", 0);
  const auto version = static_cast<std::uint16_t>(get_le(pre + 8, 2));
  if (version != log_format_version) {
    in.fail("format version " + std::to_string(version) +
                " is not supported (this reader: " + std::to_string(log_format_version) + ")",
            8);
  }
  const auto body_bytes = static_cast<std::uint32_t>(get_le(pre + 12, 4));
  std::vector<unsigned char> block(pre, pre + log_preamble_bytes);
  const unsigned char* rest = in.take(std::size_t{body_bytes} + 4);
  if (!rest) {
    in.fail("header truncated: its body of " + std::to_string(body_bytes) +
                " bytes and checksum run past the end of the file (" + std::to_string(in.size()) +
                " bytes)",
            log_preamble_bytes);
  }
  block.insert(block.end(), rest, rest + body_bytes);
  const auto stored = static_cast<std::uint32_t>(get_le(rest + body_bytes, 4));
  const std::uint32_t computed = crc32(block);
  if (stored != computed) {
    in.fail(
        "header checksum mismatch (stored " + hex32(stored) + ", computed " + hex32(computed) + ")",
        log_preamble_bytes + body_bytes);
  }
  header_ = detail::decode_header_body(block.data() + log_preamble_bytes, body_bytes, in.context());
  header_.version = version;
}

LogReader::Outcome LogReader::stop_at(std::uint64_t offset, std::string problem, Outcome why) {
  last_problem_ = "chunk " + std::to_string(chunks_) + " at offset " + std::to_string(offset) +
                  ": " + std::move(problem);
  if (why == Outcome::truncated) tail_problem_ = last_problem_;  // unless resynchronised
  return why;
}

namespace {

struct ChunkHead {
  std::uint32_t magic, sequence, count, payload;
  std::uint16_t type;
};

ChunkHead decode_head(const unsigned char* h) {
  return {static_cast<std::uint32_t>(get_le(h, 4)), static_cast<std::uint32_t>(get_le(h + 4, 4)),
          static_cast<std::uint32_t>(get_le(h + 12, 4)),
          static_cast<std::uint32_t>(get_le(h + 16, 4)),
          static_cast<std::uint16_t>(get_le(h + 8, 2))};
}

// Why a chunk with this head cannot be the next one, or empty.
// After a skipped stretch (`any_later`) the chunk may carry any later sequence number.
std::string head_problem(const ChunkHead& h, std::uint64_t expected_sequence,
                         std::size_t record_size, bool any_later) {
  if (h.magic != chunk_magic) return "bad magic " + hex32(h.magic);
  if (any_later ? h.sequence < expected_sequence : h.sequence != expected_sequence) {
    return "sequence number " + std::to_string(h.sequence) + ", expected " +
           std::to_string(expected_sequence);
  }
  std::uint64_t expected = 0;
  switch (static_cast<ChunkType>(h.type)) {
    case ChunkType::records:
      expected = std::uint64_t{h.count} * record_size * 8;
      break;
    case ChunkType::events:
      expected = std::uint64_t{h.count} * event_bytes;
      break;
    case ChunkType::end:
      expected = end_payload_bytes;
      break;
    default:
      return "unknown chunk type " + std::to_string(h.type);
  }
  if (h.payload == expected) return {};
  return "payload of " + std::to_string(h.payload) + " bytes, expected " +
         std::to_string(expected) + " for its count " + std::to_string(h.count);
}

}  // namespace

LogReader::Outcome LogReader::read_chunk(Source& in) {
  if (in.left() == 0 || end_) return Outcome::end;
  const std::uint64_t at = in.offset();
  const unsigned char* h = in.take(chunk_header_bytes);
  if (!h) {
    return stop_at(at, "truncated: " + std::to_string(in.left()) + " of its " +
                           std::to_string(chunk_header_bytes) + " header bytes", Outcome::truncated);
  }
  unsigned char head[chunk_header_bytes];
  std::memcpy(head, h, chunk_header_bytes);  // take() reuses its buffer for the payload
  const ChunkHead c = decode_head(head);
  if (auto problem = head_problem(c, next_sequence_, record_size(), resynchronising_); !problem.empty())
    return stop_at(at, std::move(problem), Outcome::damaged);
  const unsigned char* body = in.take(std::size_t{c.payload} + chunk_crc_bytes);
  if (!body) {
    // A chunk cut short by the end of the file: what a killed run leaves.
    return stop_at(at, "truncated: " + std::to_string(in.left()) + " of its " +
                           std::to_string(c.payload + chunk_crc_bytes) +
                           " payload and checksum bytes", Outcome::truncated);
  }
  const auto stored = static_cast<std::uint32_t>(get_le(body + c.payload, 4));
  const std::uint32_t computed = crc32({body, c.payload}, crc32({head, chunk_header_bytes}));
  if (stored != computed) {
    return stop_at(
        at, "checksum mismatch (stored " + hex32(stored) + ", computed " + hex32(computed) + ")",
        Outcome::damaged);
  }
  if (resynchronising_ && !gaps_.empty()) gaps_.back().chunks_missing = c.sequence - next_sequence_;
  resynchronising_ = false;
  decode_payload(static_cast<ChunkType>(c.type), c.count, body);
  ++chunks_;
  next_sequence_ = std::uint64_t{c.sequence} + 1;
  return Outcome::chunk;
}

std::optional<std::uint64_t> LogReader::resynchronise(Source& in, std::uint64_t bad) {
  static constexpr unsigned char magic[4] = {chunk_magic & 0xFF, chunk_magic >> 8 & 0xFF,
                                             chunk_magic >> 16 & 0xFF, chunk_magic >> 24 & 0xFF};
  for (std::uint64_t from = bad + 1;;) {
    const auto candidate = in.find(magic, from);
    if (!candidate) return std::nullopt;
    in.seek(*candidate);
    if (intact_chunk_at(in)) {
      tail_problem_.clear();  // a truncated-looking chunk with more after it was damage
      return candidate;
    }
    from = *candidate + 1;
  }
}

// Whether a whole chunk that could come next starts at the position: its
// head, length and checksum, without decoding it.
bool LogReader::intact_chunk_at(Source& in) const {
  const unsigned char* h = in.take(chunk_header_bytes);
  if (!h) return false;
  unsigned char head[chunk_header_bytes];
  std::memcpy(head, h, chunk_header_bytes);
  const ChunkHead c = decode_head(head);
  if (!head_problem(c, next_sequence_, record_size(), true).empty()) return false;
  const unsigned char* body = in.take(std::size_t{c.payload} + chunk_crc_bytes);
  if (!body) return false;
  return static_cast<std::uint32_t>(get_le(body + c.payload, 4)) ==
         crc32({body, c.payload}, crc32({head, chunk_header_bytes}));
}

void LogReader::note_gap(std::uint64_t from, std::uint64_t to, bool to_end) {
  LogGap g;
  g.offset = from;
  g.bytes = to - from;
  g.problem = last_problem_;
  g.to_end = to_end;
  g.records_before = record_count();
  gaps_.push_back(std::move(g));
  if (to_end) tail_problem_ = last_problem_;
}

namespace {

// Saturating at the ends of int64: a damaged or crafted header and end marker may
// hold any count, and a gap's step numbers are arithmetic on them.
std::int64_t add_sat(std::int64_t a, std::int64_t b) noexcept {
  std::int64_t r = 0;
  if (!__builtin_add_overflow(a, b, &r)) return r;
  return b > 0 ? std::numeric_limits<std::int64_t>::max() : std::numeric_limits<std::int64_t>::min();
}

std::int64_t sub_sat(std::int64_t a, std::int64_t b) noexcept {
  std::int64_t r = 0;
  if (!__builtin_sub_overflow(a, b, &r)) return r;
  return b < 0 ? std::numeric_limits<std::int64_t>::max() : std::numeric_limits<std::int64_t>::min();
}

std::int64_t mul_sat(std::int64_t a, std::int64_t b) noexcept {
  std::int64_t r = 0;
  if (!__builtin_mul_overflow(a, b, &r)) return r;
  return (a < 0) != (b < 0) ? std::numeric_limits<std::int64_t>::min() : std::numeric_limits<std::int64_t>::max();
}

std::int64_t as_int64_sat(std::uint64_t v) noexcept {
  constexpr auto most = static_cast<std::uint64_t>(std::numeric_limits<std::int64_t>::max());
  return static_cast<std::int64_t>(std::min(v, most));
}

}  // namespace

// The steps each gap lost, once the records after it are known: a record's
// step is its time over the period; the recorder kept every record_every-th.
void LogReader::settle_gaps() {
  const std::int64_t every = std::max<std::int64_t>(1, as_int64_sat(header_.record_every));
  const auto step_of = [&](std::size_t i) -> std::int64_t {
    const double steps = record(i)[0] / header_.layout.step_s;
    return std::isfinite(steps) ? std::llround(std::clamp(steps, -9.0e18, 9.0e18)) : 0;
  };
  std::int64_t lost_before = 0;  // records lost in the gaps before, to share out the end's count
  for (auto& g : gaps_) {
    g.first_step_lost = g.records_before == 0 ? 0 : add_sat(step_of(g.records_before - 1), every);
    const std::int64_t unread =
        end_ ? sub_sat(sub_sat(as_int64_sat(end_->records_written), as_int64_sat(record_count())), lost_before) : 0;
    if (g.records_before < record_count()) {
      g.last_step_lost = sub_sat(step_of(g.records_before), every);
    } else if (unread > 0) {  // no record after it, but the end marker says how many were written
      g.last_step_lost = sub_sat(add_sat(g.first_step_lost, mul_sat(unread, every)), every);
    } else {
      g.last_step_lost = g.to_end ? std::numeric_limits<std::int64_t>::max() : sub_sat(g.first_step_lost, 1);
    }
    if (g.last_step_lost != std::numeric_limits<std::int64_t>::max() && g.last_step_lost >= g.first_step_lost)
      lost_before = add_sat(lost_before, add_sat(sub_sat(g.last_step_lost, g.first_step_lost) / every, 1));
  }
}

std::string LogGap::describe() const {
  std::string text = "offset " + std::to_string(offset) + ": " + std::to_string(bytes) +
                     " bytes skipped (" + problem + ")";
  if (chunks_missing > 0) text += ", " + std::to_string(chunks_missing) + " chunk(s) missing";
  if (last_step_lost == std::numeric_limits<std::int64_t>::max()) {
    text += "; the records from step " + std::to_string(first_step_lost) + " on are lost";
  } else if (first_step_lost <= last_step_lost) {
    text += "; steps " + std::to_string(first_step_lost) + " to " + std::to_string(last_step_lost) +
            " lost";
  } else {
    text += "; no record lost (events may be)";
  }
  return text;
}

void LogReader::decode_payload(ChunkType type, std::uint32_t count, const unsigned char* body) {
  if (type == ChunkType::records) {
    const std::size_t values = std::size_t{count} * record_size();
    const std::size_t at = records_.size();
    records_.resize(at + values);
    for (std::size_t i = 0; i < values; ++i) records_[at + i] = get_f64(body + 8 * i);
  } else if (type == ChunkType::events) {
    for (std::uint32_t i = 0; i < count; ++i)
      events_.push_back(decode_event(body + i * event_bytes));
  } else {
    end_ = decode_end(body);
  }
}

std::vector<double> LogReader::column(std::size_t position) const {
  std::vector<double> values(record_count());
  for (std::size_t i = 0; i < values.size(); ++i)
    values[i] = records_[i * record_size() + position];
  return values;
}

}  // namespace cadmus::record
