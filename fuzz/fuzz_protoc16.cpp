// Protoc16's byte decoder with a register map of every encoding: any byte
// stream, cut into pieces as a serial line delivers it, with a reply buffer
// of any room. The decoder must take bytes in order, never write past the
// room it was given and count every command or garbage byte it sees.
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "cadmus/link/protoc16_server.hpp"
#include "fuzz_support.hpp"

using cadmus::fuzz::require;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 2) return 0;
  // The first byte picks the mode and the reply room; the rest is the line.
  const bool lockstep = (data[0] & 1) != 0;
  const std::size_t room = data[0] >> 1;  // 0 .. 127 bytes of reply room
  const std::size_t piece = 1 + (data[1] & 15);
  std::span<const std::uint8_t> line(data + 2, size - 2);

  cadmus::link::RegisterMap registers(cadmus::fuzz::every_encoding());
  registers.set_sensor(1, -12.3);
  registers.set_sensor(5, 0.5);
  cadmus::link::Protoc16Server server(registers, lockstep);
  std::vector<std::uint8_t> out(room + 8, 0xA5);  // 8 guard bytes past the room
  std::size_t replies = 0;
  while (!line.empty()) {
    const auto chunk = line.first(std::min(piece, line.size()));
    const auto r = server.feed(chunk, std::span<std::uint8_t>(out.data(), room));
    require(r.consumed <= chunk.size(), "consumed more than given");
    require(r.produced <= room, "produced more than the room");
    replies += r.produced;
    for (std::size_t i = room; i < out.size(); ++i) require(out[i] == 0xA5, "wrote past the room");
    if (r.step_requested) {
      require(lockstep, "a step requested outside lockstep");
      require(registers.commands_complete(), "a step before the command set was complete");
      registers.clear_written();
    }
    if (r.consumed == 0 && !r.step_requested) break;  // no room for a read's reply
    line = line.subspan(r.consumed);
  }
  if (server.mid_write()) server.drop_partial_write();
  const auto& c = server.counters();
  require(replies == 2 * c.reads, "a read answered with other than two bytes");
  require(c.reads + 3 * c.writes + c.garbage_bytes <= size - 2, "more commands counted than bytes seen");
  return 0;
}
