// Register exchanges over UDP with Cadmus's framing: one request datagram, one reply, held
// across the lockstep step it triggers (docs/protocols.md "UDP framing", the project's own).
#pragma once

#include <netinet/in.h>

#include <array>
#include <chrono>
#include <cstdint>
#include <memory>
#include <string>

#include "cadmus/link/fd_wait.hpp"
#include "cadmus/link/link.hpp"
#include "cadmus/link/register_map.hpp"
#include "cadmus/link/udp_frame.hpp"
#include "cadmus/link/unique_fd.hpp"

namespace cadmus::link {

struct UdpSettings {
  std::string bind_address = "127.0.0.1";  // numeric IPv4; "0.0.0.0" listens on every interface
  int port = 5600;                         // 0: an ephemeral port, see UdpLink::bound_port()
};

class UdpLink final : public Link {
 public:
  // Binds the socket. Throws cadmus::Error naming the address or port: not a numeric IPv4
  // address, not an address of this machine, a port outside 0..65535, a port in use or
  // reserved; lockstep with a register map that has no command register.
  UdpLink(const UdpSettings& settings, RegisterMap& registers, bool lockstep);

  PollResult poll(std::chrono::nanoseconds timeout) noexcept override;
  void stepped(std::uint64_t step_index) noexcept override;
  void finish(int status) noexcept override;
  [[nodiscard]] Counters counters() const noexcept override { return counters_; }
  [[nodiscard]] std::string describe() const override { return description_; }

  // The port actually bound (the ephemeral one when the settings asked for 0).
  [[nodiscard]] std::uint16_t bound_port() const noexcept { return port_; }
  [[nodiscard]] int port() const noexcept override { return port_; }

 private:
  // The last reply sent to one controller, kept to answer a retry of the same sequence.
  struct Answered {
    sockaddr_in peer{};
    std::uint32_t sequence = 0;
    std::size_t length = 0;
    std::array<std::uint8_t, udp_frame::max_reply_bytes> reply{};
    std::uint64_t last_used = 0;
    bool valid = false;
  };
  static constexpr std::size_t remembered_peers = 4;

  bool handle(std::size_t received, std::size_t length, const sockaddr_in& peer) noexcept;
  std::uint8_t apply_writes(const udp_frame::Request& request, bool& any_accepted) noexcept;
  std::uint8_t refusable_writes(const udp_frame::Request& request) const noexcept;
  void answer(const udp_frame::Request& request, const sockaddr_in& peer,
              std::uint8_t refused_writes) noexcept;
  Answered& entry_for(const sockaddr_in& peer) noexcept;
  Answered* find_entry(const sockaddr_in& peer) noexcept;
  void send(const Answered& entry) noexcept;
  void answer_held() noexcept;
  [[nodiscard]] bool set_receive_timeout(LinkClock::duration left) noexcept;  // false: refused

  UniqueFd fd_;
  std::uint16_t port_ = 0;
  std::string description_;
  RegisterMap& registers_;
  bool lockstep_;
  std::int64_t receive_timeout_ms_ = -1;  // SO_RCVTIMEO as last set; -1: never
  // Large enough that any datagram longer than a request is seen as too long, not cut.
  std::array<std::uint8_t, 2048> rx_{};
  // The request that triggered the step, answered in stepped().
  std::array<std::uint8_t, udp_frame::max_request_bytes> held_request_{};
  std::size_t held_length_ = 0;
  sockaddr_in held_peer_{};
  std::uint8_t held_refused_ = 0;
  bool held_ = false;
  std::array<Answered, remembered_peers> answered_{};
  std::uint64_t uses_ = 0;
  std::uint64_t step_index_ = 0;
  int status_ = status_running;
  Counters counters_;
};

// The contract's factory: a UdpLink behind the Link interface.
std::unique_ptr<Link> open_udp(const UdpSettings& settings, RegisterMap& registers, bool lockstep);

}  // namespace cadmus::link
