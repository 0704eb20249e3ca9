// The Modbus RTU slave: libmodbus frames requests on a serial line (a device it opens, or the
// master side of a pty); frames with a bad CRC, cut short or too long are dropped and the
// line left to fall silent, as a slave on a bus does (Modbus over serial line v1.02, 2.5).
#include <fcntl.h>
#include <poll.h>
#include <sys/ioctl.h>
#include <termios.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <cstdlib>
#include <cstring>

#include "cadmus/error.hpp"
#include "cadmus/link/fd_wait.hpp"
#include "cadmus/link/modbus_link.hpp"
#include "modbus_session.hpp"

namespace cadmus::link {
namespace {

// How often a hung-up line (a pty whose master program has not opened it yet, or closed it)
// is looked at again.
constexpr std::chrono::milliseconds hangup_recheck(10);
constexpr int rtu_max_adu = 256;

[[noreturn]] void fail(const ModbusRtuSettings& s, const std::string& why) {
  throw Error(ErrorCode::invalid_argument, "Modbus RTU device '" + s.device + "': " + why);
}

char parity_letter(const ModbusRtuSettings& s) {
  const char p = static_cast<char>(std::toupper(static_cast<unsigned char>(s.parity)));
  if (p != 'N' && p != 'E' && p != 'O') fail(s, std::string("parity '") + s.parity + "' is not N, E or O");
  return p;
}

void check(const ModbusRtuSettings& s, const RegisterMap& registers, bool lockstep) {
  if (s.unit < 1 || s.unit > 247) fail(s, "unit " + std::to_string(s.unit) + " is outside 1..247");
  if (s.data_bits != 7 && s.data_bits != 8) fail(s, "only 7 or 8 data bits are supported");
  if (s.stop_bits != 1 && s.stop_bits != 2) fail(s, "only 1 or 2 stop bits are supported");
  if (s.byte_timeout <= std::chrono::nanoseconds::zero()) fail(s, "the byte timeout must be positive");
  parity_letter(s);
  require_lockstep_trigger(registers, lockstep, "Modbus RTU device '" + s.device + "'");
}

modbus::Context make_context(const ModbusRtuSettings& s) {
  modbus::Context ctx(modbus_new_rtu(s.device.empty() ? "borrowed" : s.device.c_str(), s.baud,
                                     parity_letter(s), s.data_bits, s.stop_bits));
  if (!ctx) fail(s, "libmodbus refuses the line settings (baud " + std::to_string(s.baud) + ")");
  if (modbus_set_slave(ctx.get(), s.unit) != 0) fail(s, "libmodbus refuses the unit");
  const auto us = std::max<std::int64_t>(
      1, std::chrono::duration_cast<std::chrono::microseconds>(s.byte_timeout).count());
  modbus_set_byte_timeout(ctx.get(), static_cast<std::uint32_t>(us / 1000000),
                          static_cast<std::uint32_t>(us % 1000000));
  modbus_set_indication_timeout(ctx.get(), static_cast<std::uint32_t>(us / 1000000),
                                static_cast<std::uint32_t>(us % 1000000));
  return ctx;
}

// The standard CRC-16 of Modbus RTU (polynomial 0xA001 reflected, initial 0xFFFF).
std::uint16_t crc16(const std::uint8_t* p, int n) noexcept {
  std::uint16_t crc = 0xFFFF;
  for (int i = 0; i < n; ++i) {
    crc ^= p[i];
    for (int b = 0; b < 8; ++b) crc = (crc & 1) != 0 ? static_cast<std::uint16_t>(crc >> 1 ^ 0xA001) : crc >> 1;
  }
  return crc;
}

bool crc_ok(const std::uint8_t* frame, int n) noexcept {
  if (n < 4) return false;
  const std::uint16_t crc = crc16(frame, n - 2);
  return frame[n - 2] == (crc & 0xFF) && frame[n - 1] == crc >> 8;
}

// Function codes libmodbus sizes from their header; of any other it reads only the slave
// address, the code and two CRC bytes.
bool sized_by_libmodbus(std::uint8_t f) noexcept {
  return (f >= 0x01 && f <= 0x06) || f == 0x0F || f == 0x10 || f == 0x16 || f == 0x17;
}

class ModbusRtuLink final : public ModbusLink {
 public:
  // A device libmodbus opens and configures.
  ModbusRtuLink(const ModbusRtuSettings& settings, RegisterMap& registers, bool lockstep)
      : session_(checked_context(settings, registers, lockstep), registers, settings.word_order, lockstep),
        byte_timeout_(settings.byte_timeout),
        unit_(settings.unit) {
    if (settings.device.empty()) fail(settings, "the device path is empty");
    if (modbus_connect(session_.ctx()) != 0) fail(settings, std::string("cannot open: ") + modbus_strerror(errno));
    fd_ = modbus_get_socket(session_.ctx());
    const auto give_up = [&](const std::string& why) {
      modbus_close(session_.ctx());  // the destructor does not run for a failed constructor
      fail(settings, why);
    };
    if (::isatty(fd_) == 0) give_up("not a serial device (a terminal was expected)");
    // A second program on the same line would take half of the master's requests.
    if (::ioctl(fd_, TIOCEXCL) != 0) give_up(std::string("cannot claim: ") + std::strerror(errno));
    owned_ = true;
    (void)::fcntl(fd_, F_SETFL, ::fcntl(fd_, F_GETFL) | O_NONBLOCK);
    ::tcflush(fd_, TCIOFLUSH);  // bytes from before the run belong to no request of this run
    description_ = describe_line(settings, settings.device);
  }

  // A descriptor the caller owns, such as a pty master.
  ModbusRtuLink(int fd, const ModbusRtuSettings& settings, RegisterMap& registers, bool lockstep)
      : session_(checked_context(settings, registers, lockstep), registers, settings.word_order, lockstep),
        byte_timeout_(settings.byte_timeout),
        unit_(settings.unit),
        fd_(fd) {
    const int flags = ::fcntl(fd, F_GETFL);
    if (flags < 0) fail(settings, "descriptor " + std::to_string(fd) + " is not open");
    if (::isatty(fd) == 0) fail(settings, "descriptor " + std::to_string(fd) + " is not a terminal");
    termios t{};
    if (::tcgetattr(fd, &t) == 0) {
      ::cfmakeraw(&t);
      t.c_cc[VMIN] = 1;
      t.c_cc[VTIME] = 0;
      (void)::tcsetattr(fd, TCSANOW, &t);
    }
    (void)::fcntl(fd, F_SETFL, flags | O_NONBLOCK);
    modbus_set_socket(session_.ctx(), fd);
    char slave[128];
    const bool pty = ::ptsname_r(fd, slave, sizeof slave) == 0;
    description_ = describe_line(settings, pty ? "pty " + std::string(slave) : settings.device);
  }

  ~ModbusRtuLink() override {
    if (owned_) {
      (void)::ioctl(fd_, TIOCNXCL);
      modbus_close(session_.ctx());  // restores the line's settings and closes it
    }
  }
  ModbusRtuLink(const ModbusRtuLink&) = delete;
  ModbusRtuLink& operator=(const ModbusRtuLink&) = delete;

  PollResult poll(std::chrono::nanoseconds timeout) noexcept override {
    if (session_.held()) return PollResult::step_requested;
    const auto until = deadline_after(timeout);
    for (;;) {
      const short got = wait_for(fd_, POLLIN, until);
      if ((got & POLLIN) != 0) {
        if (receive()) return PollResult::step_requested;
      } else if ((got & (POLLHUP | POLLERR | POLLNVAL)) != 0) {
        hung_up();
      }
      // Nobody on the other end: look again later instead of spinning on the hang-up.
      if (hung_up_) sleep_until(std::min(until, LinkClock::now() + hangup_recheck));
      if (LinkClock::now() >= until) return PollResult::idle;
    }
  }

  void stepped(std::uint64_t) noexcept override { session_.stepped(); }
  void finish(int status) noexcept override { session_.finish(status); }
  [[nodiscard]] Counters counters() const noexcept override { return session_.common(); }
  [[nodiscard]] ModbusCounters modbus_counters() const noexcept override { return session_.counters(); }
  [[nodiscard]] std::string describe() const override { return description_; }
  [[nodiscard]] std::string counters_text() const override { return session_.counters_text(); }

 private:
  static modbus::Context checked_context(const ModbusRtuSettings& s, const RegisterMap& registers,
                                         bool lockstep) {
    check(s, registers, lockstep);
    return make_context(s);
  }

  static std::string describe_line(const ModbusRtuSettings& s, const std::string& device) {
    return "modbus-rtu " + device + " " + std::to_string(s.baud) + " " + std::to_string(s.data_bits) +
           parity_letter(s) + std::to_string(s.stop_bits) + " unit " + std::to_string(s.unit);
  }

  // One frame off the line; true when it triggered a step.
  bool receive() noexcept {
    const int rc = modbus_receive(session_.ctx(), adu_.data());
    if (rc > 0) {
      hung_up_ = false;
      return session_.handle(adu_.data(), rc, fd_);
    }
    if (rc == 0) {  // for another slave: libmodbus also skips that slave's reply
      ++session_.counters().other_unit;
      return false;
    }
    const int e = errno;
    if (e == EMBBADCRC) return bad_crc();
    if (e == EMBBADDATA) {
      oversized();
    } else if (e == ETIMEDOUT) {
      ++session_.counters().malformed_frames;  // cut short: a gap longer than the byte timeout
      discard_until_silence(adu_.data(), 0);
    } else if (e == EIO || e == ECONNRESET) {
      hung_up();
    } else {
      ++session_.common().receive_errors;
    }
    return false;
  }

  // A frame of a function libmodbus does not size fails the CRC only because libmodbus cut
  // it short: its whole length is known from the silence after it, and with a good CRC it
  // is a request, answered 01.
  bool bad_crc() noexcept {
    if (!sized_by_libmodbus(adu_[1])) {
      const int total = discard_until_silence(adu_.data(), 4);
      if (crc_ok(adu_.data(), total)) {
        if (adu_[0] != unit_ && adu_[0] != 0) {
          ++session_.counters().other_unit;
          return false;
        }
        return session_.handle(adu_.data(), total, fd_);
      }
    } else {
      discard_until_silence(adu_.data(), 0);
    }
    ++session_.counters().bad_crc;  // no reply: the master retries after its timeout
    return false;
  }

  // Longer than an RTU frame may be: answered 03 from its header when it is for this unit.
  void oversized() noexcept {
    ++session_.counters().oversized_requests;
    if (adu_[0] == unit_ || adu_[0] == 0) {
      ++session_.counters().requests;
      session_.refuse(adu_.data(), fd_, modbus::Exception::illegal_value);
    } else {
      ++session_.counters().other_unit;
    }
    std::array<std::uint8_t, rtu_max_adu> skip{};
    discard_until_silence(skip.data(), 0);
  }

  // Reads until the line has been quiet for the byte timeout, keeping what fits after the
  // `kept` bytes already in `frame`; returns the bytes kept in all.
  int discard_until_silence(std::uint8_t* frame, int kept) noexcept {
    std::array<std::uint8_t, 64> chunk{};
    for (int rounds = 0; rounds < 1024; ++rounds) {  // bounded under an endless stream
      if ((wait_for(fd_, POLLIN, deadline_after(byte_timeout_)) & POLLIN) == 0) break;
      const ssize_t n = ::read(fd_, chunk.data(), chunk.size());
      if (n <= 0) break;
      const int fit = std::min(static_cast<int>(n), rtu_max_adu - kept);
      if (fit > 0) {
        std::copy_n(chunk.data(), fit, frame + kept);
        kept += fit;
      }
    }
    return kept;
  }

  void hung_up() noexcept {
    if (hung_up_) return;
    hung_up_ = true;
    ++session_.common().hangups;
  }

  modbus::Session session_;
  std::chrono::nanoseconds byte_timeout_;
  int unit_;
  int fd_ = -1;
  bool owned_ = false;
  bool hung_up_ = false;
  std::array<std::uint8_t, rtu_max_adu> adu_{};
  std::string description_;
};

}  // namespace

std::unique_ptr<ModbusLink> open_modbus_rtu(const ModbusRtuSettings& settings,
                                            RegisterMap& registers, bool lockstep) {
  return std::make_unique<ModbusRtuLink>(settings, registers, lockstep);
}

std::unique_ptr<ModbusLink> open_modbus_rtu_fd(int fd, const ModbusRtuSettings& settings,
                                               RegisterMap& registers, bool lockstep) {
  return std::make_unique<ModbusRtuLink>(fd, settings, registers, lockstep);
}

}  // namespace cadmus::link
