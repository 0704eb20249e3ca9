// Protoc16 byte handling: reads are answered at once, writes assembled over three bytes.
#include "cadmus/link/protoc16_server.hpp"

namespace cadmus::link {
namespace {

constexpr std::uint8_t first_read = 'a';
constexpr std::uint8_t first_write = 'A';

bool is_read(std::uint8_t b) noexcept { return b >= first_read && b < first_read + register_count; }
bool is_write(std::uint8_t b) noexcept {
  return b >= first_write && b < first_write + register_count;
}

}  // namespace

Protoc16Server::Result Protoc16Server::feed(std::span<const std::uint8_t> in,
                                            std::span<std::uint8_t> out) noexcept {
  Result r;
  for (; r.consumed < in.size(); ++r.consumed) {
    const std::uint8_t b = in[r.consumed];
    switch (state_) {
      case State::command:
        if (is_read(b)) {
          if (out.size() - r.produced < 2) return r;  // the reply must fit: leave the byte
          const std::uint16_t v = registers_.read_raw(b - first_read);
          out[r.produced++] = static_cast<std::uint8_t>(v >> 8);
          out[r.produced++] = static_cast<std::uint8_t>(v & 0xFFu);
          ++counters_.reads;
        } else if (is_write(b)) {
          write_id_ = b - first_write;
          state_ = State::high_byte;
        } else {
          ++counters_.garbage_bytes;
        }
        break;
      case State::high_byte:
        high_ = b;
        state_ = State::low_byte;
        break;
      case State::low_byte: {
        state_ = State::command;
        ++counters_.writes;
        const auto raw = static_cast<std::uint16_t>(high_ << 8 | b);
        if (registers_.write_raw(write_id_, raw) && lockstep_ && registers_.commands_complete()) {
          ++r.consumed;
          r.step_requested = true;
          return r;
        }
        break;
      }
    }
  }
  return r;
}

void Protoc16Server::drop_partial_write() noexcept {
  if (state_ == State::command) return;
  state_ = State::command;
  ++counters_.truncated_writes;
}

}  // namespace cadmus::link
