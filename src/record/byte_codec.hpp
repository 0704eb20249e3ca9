// Little-endian fields of the log (docs/recording.md), whatever the host's
// byte order: a writer that appends them to a byte vector, and a cursor that
// reads them back and refuses, naming the field and offset, to read past its end.
#pragma once

#include <bit>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "cadmus/error.hpp"

namespace cadmus::record::detail {

inline void put_le(unsigned char* out, std::uint64_t value, std::size_t bytes) noexcept {
  for (std::size_t i = 0; i < bytes; ++i) out[i] = static_cast<unsigned char>(value >> (8 * i));
}

inline std::uint64_t get_le(const unsigned char* in, std::size_t bytes) noexcept {
  std::uint64_t value = 0;
  for (std::size_t i = 0; i < bytes; ++i) value |= std::uint64_t{in[i]} << (8 * i);
  return value;
}

inline void put_f64(unsigned char* out, double value) noexcept {
  put_le(out, std::bit_cast<std::uint64_t>(value), 8);
}
inline double get_f64(const unsigned char* in) noexcept {
  return std::bit_cast<double>(get_le(in, 8));
}

class ByteWriter {
 public:
  explicit ByteWriter(std::vector<unsigned char>& out) : out_(out) {}
  void u8(std::uint8_t v) { put(v, 1); }
  void u16(std::uint16_t v) { put(v, 2); }
  void u32(std::uint32_t v) { put(v, 4); }
  void u64(std::uint64_t v) { put(v, 8); }
  void i64(std::int64_t v) { put(static_cast<std::uint64_t>(v), 8); }
  void f64(double v) { put(std::bit_cast<std::uint64_t>(v), 8); }
  // u32 byte length, then the UTF-8 bytes, no terminator.
  void str(std::string_view s) {
    u32(static_cast<std::uint32_t>(s.size()));
    out_.insert(out_.end(), s.begin(), s.end());
  }

 private:
  void put(std::uint64_t v, std::size_t bytes) {
    const std::size_t at = out_.size();
    out_.resize(at + bytes);
    put_le(out_.data() + at, v, bytes);
  }
  std::vector<unsigned char>& out_;
};

// Reads fields from bytes that start at `base_offset` in the file; a field
// that does not fit throws cadmus::Error "<context>: header truncated: ...".
class ByteCursor {
 public:
  ByteCursor(const unsigned char* data, std::size_t size, std::uint64_t base_offset,
             std::string context)
      : data_(data), size_(size), base_(base_offset), context_(std::move(context)) {}

  std::uint8_t u8(std::string_view what) { return static_cast<std::uint8_t>(get(what, 1)); }
  std::uint16_t u16(std::string_view what) { return static_cast<std::uint16_t>(get(what, 2)); }
  std::uint32_t u32(std::string_view what) { return static_cast<std::uint32_t>(get(what, 4)); }
  std::uint64_t u64(std::string_view what) { return get(what, 8); }
  std::int64_t i64(std::string_view what) { return static_cast<std::int64_t>(get(what, 8)); }
  double f64(std::string_view what) { return std::bit_cast<double>(get(what, 8)); }
  std::string str(std::string_view what) {
    const std::uint32_t n = u32(what);
    need(what, n);
    std::string s(reinterpret_cast<const char*>(data_ + at_), n);
    at_ += n;
    return s;
  }

  [[nodiscard]] std::uint64_t offset() const noexcept { return base_ + at_; }
  [[nodiscard]] std::size_t left() const noexcept { return size_ - at_; }
  [[noreturn]] void fail(const std::string& why, std::uint64_t at) const {
    throw Error(ErrorCode::invalid_argument,
                context_ + ": " + why + " at offset " + std::to_string(at));
  }

 private:
  void need(std::string_view what, std::size_t bytes) const {
    if (bytes > left()) {
      fail("header truncated: " + std::string(what) + " needs " + std::to_string(bytes) +
               " bytes, " + std::to_string(left()) + " left in the header",
           offset());
    }
  }
  std::uint64_t get(std::string_view what, std::size_t bytes) {
    need(what, bytes);
    const std::uint64_t v = get_le(data_ + at_, bytes);
    at_ += bytes;
    return v;
  }

  const unsigned char* data_;
  std::size_t size_;
  std::size_t at_ = 0;
  std::uint64_t base_;
  std::string context_;
};

}  // namespace cadmus::record::detail
