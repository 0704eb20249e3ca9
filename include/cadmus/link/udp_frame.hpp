// Cadmus's UDP framing of register exchanges: the request a controller sends and the reply it
// gets, byte for byte (docs/protocols.md "UDP framing", the project's own).
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>

namespace cadmus::link::udp_frame {

inline constexpr std::uint8_t magic_0 = 0x43;  // 'C'
inline constexpr std::uint8_t magic_1 = 0x44;  // 'D'
inline constexpr std::uint8_t version = 1;
inline constexpr std::uint8_t type_exchange = 0x01;
inline constexpr std::uint8_t type_reply = 0x81;
inline constexpr std::size_t request_header_bytes = 10;
inline constexpr std::size_t reply_header_bytes = 15;
inline constexpr std::size_t max_items = 26;  // writes or reads in one request
inline constexpr std::size_t max_request_bytes = request_header_bytes + 3 * max_items + max_items;
inline constexpr std::size_t max_reply_bytes = reply_header_bytes + 3 * max_items;

// A well-formed request, viewing the datagram it was parsed from.
struct Request {
  std::uint32_t sequence = 0;
  std::span<const std::uint8_t> writes;  // 3 bytes each: register id, value high, value low
  std::span<const std::uint8_t> reads;   // 1 byte each: register id
  [[nodiscard]] std::size_t write_count() const noexcept { return writes.size() / 3; }
  [[nodiscard]] int write_id(std::size_t i) const noexcept { return writes[3 * i]; }
  [[nodiscard]] std::uint16_t write_value(std::size_t i) const noexcept {
    return static_cast<std::uint16_t>(writes[3 * i + 1] << 8 | writes[3 * i + 2]);
  }
};

// The request in `datagram`, or nothing when it is malformed: shorter than the header, another
// magic, version or type, more than 26 writes or reads, or a length other than 10 + 3 W + R.
// `length` is the datagram's real length, which may exceed the bytes received.
[[nodiscard]] std::optional<Request> parse_request(std::span<const std::uint8_t> datagram,
                                                   std::size_t length) noexcept;

// Writes the reply header (magic to R) into out[0..15); `out` must hold max_reply_bytes.
void write_reply_header(std::span<std::uint8_t> out, std::uint32_t sequence,
                        std::uint32_t step_index, std::uint8_t status, std::uint8_t refused,
                        std::uint8_t read_count) noexcept;

// Big-endian helpers shared by the framing's fields.
inline void put_u16(std::uint8_t* p, std::uint16_t v) noexcept {
  p[0] = static_cast<std::uint8_t>(v >> 8);
  p[1] = static_cast<std::uint8_t>(v & 0xFFu);
}
inline void put_u32(std::uint8_t* p, std::uint32_t v) noexcept {
  put_u16(p, static_cast<std::uint16_t>(v >> 16));
  put_u16(p + 2, static_cast<std::uint16_t>(v & 0xFFFFu));
}
[[nodiscard]] inline std::uint32_t get_u32(const std::uint8_t* p) noexcept {
  return static_cast<std::uint32_t>(p[0]) << 24 | static_cast<std::uint32_t>(p[1]) << 16 |
         static_cast<std::uint32_t>(p[2]) << 8 | p[3];
}

}  // namespace cadmus::link::udp_frame
