// The UDP frame decoder: any datagram, with a claimed length at or beyond
// the bytes received (a truncated datagram). A request it accepts must be
// exactly what docs/protocols.md describes; its writes then go to a register
// map, whose counters must add up.
#include <cstddef>
#include <cstdint>
#include <span>

#include "cadmus/link/register_map.hpp"
#include "cadmus/link/udp_frame.hpp"
#include "fuzz_support.hpp"

namespace frame = cadmus::link::udp_frame;
using cadmus::fuzz::require;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  const std::size_t extra = data[0] & 3;  // the kernel may say the datagram was longer
  std::span<const std::uint8_t> datagram(data + 1, size - 1);
  const auto request = frame::parse_request(datagram, datagram.size() + extra);
  if (!request) return 0;
  require(extra == 0, "a truncated datagram accepted");
  require(request->writes.size() % 3 == 0, "a write of other than 3 bytes");
  require(request->write_count() <= frame::max_items, "too many writes");
  require(request->reads.size() <= frame::max_items, "too many reads");
  require(frame::request_header_bytes + request->writes.size() + request->reads.size() ==
              datagram.size(),
          "length other than 10 + 3 W + R");
  require(datagram[0] == frame::magic_0 && datagram[1] == frame::magic_1, "another magic");

  cadmus::link::RegisterMap registers(cadmus::fuzz::every_encoding());
  std::uint64_t accepted = 0;
  for (std::size_t i = 0; i < request->write_count(); ++i)
    accepted += registers.write_raw(request->write_id(i), request->write_value(i)) ? 1 : 0;
  for (const std::uint8_t id : request->reads) (void)registers.read_raw(id);
  const auto& c = registers.counters();
  require(c.writes == accepted, "accepted writes miscounted");
  require(c.writes + c.refused_writes == request->write_count(), "a write neither accepted nor refused");
  require(c.reads + c.unmapped_reads == request->reads.size(), "a read neither mapped nor unmapped");

  std::uint8_t reply[frame::max_reply_bytes];
  frame::write_reply_header(reply, request->sequence, 7, 0, 0,
                            static_cast<std::uint8_t>(request->reads.size()));
  require(frame::get_u32(reply + 4) == request->sequence, "the reply's sequence is not the request's");
  return 0;
}
