#include "cadmus/record/log_format.hpp"

#include <zlib.h>

namespace cadmus::record {

std::uint32_t crc32(std::span<const unsigned char> bytes, std::uint32_t before) noexcept {
  // zlib's crc32 takes at most a uInt per call; chunks stay far below that,
  // but feeding it in pieces keeps any size correct.
  uLong crc = before;
  const unsigned char* p = bytes.data();
  std::size_t left = bytes.size();
  while (left > 0) {
    const uInt n = left > (1u << 30) ? (1u << 30) : static_cast<uInt>(left);
    crc = ::crc32(crc, p, n);
    p += n;
    left -= n;
  }
  return static_cast<std::uint32_t>(crc);
}

}  // namespace cadmus::record
