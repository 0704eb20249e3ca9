// Exact validation of request datagrams and the fixed reply header.
#include "cadmus/link/udp_frame.hpp"

namespace cadmus::link::udp_frame {

std::optional<Request> parse_request(std::span<const std::uint8_t> datagram,
                                     std::size_t length) noexcept {
  if (length < request_header_bytes || datagram.size() < request_header_bytes) return std::nullopt;
  const std::uint8_t* d = datagram.data();
  if (d[0] != magic_0 || d[1] != magic_1 || d[2] != version || d[3] != type_exchange)
    return std::nullopt;
  const std::size_t w = d[8];
  const std::size_t r = d[9];
  if (w > max_items || r > max_items) return std::nullopt;
  const std::size_t expected = request_header_bytes + 3 * w + r;
  if (length != expected || datagram.size() < expected) return std::nullopt;
  Request q;
  q.sequence = get_u32(d + 4);
  q.writes = datagram.subspan(request_header_bytes, 3 * w);
  q.reads = datagram.subspan(request_header_bytes + 3 * w, r);
  return q;
}

void write_reply_header(std::span<std::uint8_t> out, std::uint32_t sequence,
                        std::uint32_t step_index, std::uint8_t status, std::uint8_t refused,
                        std::uint8_t read_count) noexcept {
  std::uint8_t* p = out.data();
  p[0] = magic_0;
  p[1] = magic_1;
  p[2] = version;
  p[3] = type_reply;
  put_u32(p + 4, sequence);
  put_u32(p + 8, step_index);
  p[12] = status;
  p[13] = refused;
  p[14] = read_count;
}

}  // namespace cadmus::link::udp_frame
