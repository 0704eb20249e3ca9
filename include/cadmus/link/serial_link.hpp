// Protoc16 over a serial line (RS-232, a USB-serial adapter or a pty), the thesis's controller
// link (thesis section 4.3.5; docs/protocols.md "Protoc16 over a serial line").
#pragma once

#include <termios.h>

#include <array>
#include <chrono>
#include <memory>
#include <string>
#include <vector>

#include "cadmus/link/fd_wait.hpp"
#include "cadmus/link/link.hpp"
#include "cadmus/link/protoc16_server.hpp"
#include "cadmus/link/register_map.hpp"
#include "cadmus/link/unique_fd.hpp"

namespace cadmus::link {

struct SerialSettings {
  std::string device;  // "/dev/ttyUSB0", "/dev/pts/3"
  int baud = 115200;   // one of SerialLink::supported_baud_rates()
  char parity = 'N';   // 'N', 'E' or 'O' (either case)
  int data_bits = 8;   // 7 or 8
  int stop_bits = 1;   // 1 or 2
  // Longest gap between the bytes of one write before the write is dropped; the executive
  // scales it in scaled-time runs.
  std::chrono::nanoseconds inter_byte_timeout = std::chrono::milliseconds(50);
};

class SerialLink final : public Link {
 public:
  // Opens the device exclusively (flock and TIOCEXCL), raw, non-blocking, and discards stale
  // input. Throws cadmus::Error naming the device or the setting: a device that does not
  // exist, is busy, is not permitted or is not a terminal; a baud rate not in the list (the
  // message lists them); parity, data or stop bits out of range; a non-positive inter-byte
  // timeout; lockstep with a register map that has no command register.
  SerialLink(const SerialSettings& settings, RegisterMap& registers, bool lockstep);
  // Serves on a terminal descriptor the caller opened and keeps owning, such as the master
  // side of a pty whose slave a controller process opens. It is made raw and non-blocking
  // with the settings' frame and rate, not locked, and never touched after destruction;
  // settings.device only names it where it is not a pty master (whose slave path
  // describe() shows). Throws for a descriptor that is not open or not a terminal, and for
  // the settings as above.
  SerialLink(int borrowed_fd, const SerialSettings& settings, RegisterMap& registers,
             bool lockstep);
  ~SerialLink() override;  // an opened device: restores its settings and releases it
  SerialLink(const SerialLink&) = delete;
  SerialLink& operator=(const SerialLink&) = delete;

  PollResult poll(std::chrono::nanoseconds timeout) noexcept override;
  void stepped(std::uint64_t step_index) noexcept override;
  void finish(int status) noexcept override;
  [[nodiscard]] Counters counters() const noexcept override;
  [[nodiscard]] std::string describe() const override { return description_; }

  // The rates termios can set, ascending.
  [[nodiscard]] static std::vector<int> supported_baud_rates();

 private:
  enum class Input { got_bytes, empty, no_room, hung_up };
  static constexpr std::size_t buffer_bytes = 4096;

  bool process_buffered() noexcept;
  Input read_input() noexcept;
  void flush_output() noexcept;
  void wait(LinkClock::time_point now, LinkClock::time_point until) noexcept;
  void note_hangup() noexcept;

  UniqueFd owned_;  // empty for a borrowed descriptor
  int fd_ = -1;
  termios saved_{};
  std::string description_;
  std::chrono::nanoseconds inter_byte_timeout_;
  RegisterMap& registers_;
  Protoc16Server server_;
  // Bytes read but not yet handled (held across a lockstep step) and replies not yet sent.
  std::array<std::uint8_t, buffer_bytes> in_{};
  std::size_t in_begin_ = 0, in_end_ = 0;
  std::array<std::uint8_t, buffer_bytes> out_{};
  std::size_t out_begin_ = 0, out_end_ = 0;
  LinkClock::time_point partial_deadline_{};
  bool output_blocked_ = false;  // a read waits for room in out_
  bool step_pending_ = false;
  bool finished_ = false;
  bool hung_up_ = false;
  bool line_drained_ = false;  // the last read left nothing in the kernel's buffer
  Counters counters_;
};

// The contract's factories: a SerialLink behind the Link interface, on the device the settings
// name, or on a borrowed descriptor.
std::unique_ptr<Link> open_serial_protoc16(const SerialSettings& settings, RegisterMap& registers,
                                           bool lockstep);
std::unique_ptr<Link> open_serial_protoc16_fd(int fd, const SerialSettings& settings,
                                              RegisterMap& registers, bool lockstep);

}  // namespace cadmus::link
