// The recording's binary log format, version 1 (docs/recording.md, byte by
// byte; docs/architecture.md "The executive": append-only): a checksummed header
// with the layout, then checksummed chunks of records and events, then an end
// marker. All integers and doubles are little-endian.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>

namespace cadmus::record {

inline constexpr unsigned char log_magic[8] = {'C', 'A', 'D', 'M', 'U', 'S', 'L', 'G'};
inline constexpr std::uint16_t log_format_version = 1;
inline constexpr std::size_t log_preamble_bytes = 16;  // magic, version, flags, body length

inline constexpr std::uint32_t chunk_magic = 0x4B4E4843;  // the bytes "CHNK"
inline constexpr std::size_t chunk_header_bytes = 20;
inline constexpr std::size_t chunk_crc_bytes = 4;

enum class ChunkType : std::uint16_t { records = 1, events = 2, end = 3 };

inline constexpr std::size_t event_bytes = 48;  // one EventRecord in an events chunk
inline constexpr std::size_t end_payload_bytes = 40;

// CRC-32 as in zlib, PNG and Ethernet: polynomial 0x04C11DB7 (reflected
// 0xEDB88320), initial value and final xor 0xFFFFFFFF; "123456789" gives 0xCBF43926.
// Pass the CRC of the bytes before to continue it: crc32(b, crc32(a)) is the CRC of a then b.
[[nodiscard]] std::uint32_t crc32(std::span<const unsigned char> bytes,
                                  std::uint32_t before = 0) noexcept;

}  // namespace cadmus::record
