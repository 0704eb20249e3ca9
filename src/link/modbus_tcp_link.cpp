// The Modbus TCP server: a listening socket of its own (for exact errors), up to max_masters
// connections served in turn, libmodbus framing each request on whichever socket is ready.
// A master that disconnects frees its slot for the next (or the same one reconnecting).
#include <arpa/inet.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <sys/socket.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <cstring>
#include <vector>

#include "cadmus/error.hpp"
#include "cadmus/link/fd_wait.hpp"
#include "cadmus/link/modbus_link.hpp"
#include "cadmus/link/unique_fd.hpp"
#include "modbus_session.hpp"

namespace cadmus::link {
namespace {

constexpr int mbap_bytes = 7;
constexpr int most_masters = 32;
constexpr int max_rounds_past_deadline = 8;

[[noreturn]] void fail(const ModbusTcpSettings& s, const std::string& why) {
  throw Error(ErrorCode::invalid_argument,
              "Modbus TCP " + s.bind_address + ":" + std::to_string(s.port) + ": " + why);
}

sockaddr_in address_of(const ModbusTcpSettings& s) {
  if (s.port < 0 || s.port > 65535) fail(s, "the port is outside 0..65535");
  if (s.max_masters < 1 || s.max_masters > most_masters)
    fail(s, "max_masters must be 1.." + std::to_string(most_masters) + ", got " +
                std::to_string(s.max_masters));
  if (s.byte_timeout <= std::chrono::nanoseconds::zero()) fail(s, "the byte timeout must be positive");
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_port = htons(static_cast<std::uint16_t>(s.port));
  if (::inet_pton(AF_INET, s.bind_address.c_str(), &a.sin_addr) != 1)
    fail(s, "the bind address is not a numeric IPv4 address");
  return a;
}

UniqueFd listen_on(const ModbusTcpSettings& s, const sockaddr_in& a) {
  UniqueFd fd(::socket(AF_INET, SOCK_STREAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0));
  if (!fd.valid()) fail(s, std::string("cannot create a socket: ") + std::strerror(errno));
  const int on = 1;
  (void)::setsockopt(fd.get(), SOL_SOCKET, SO_REUSEADDR, &on, sizeof on);  // restart at once
  if (::bind(fd.get(), reinterpret_cast<const sockaddr*>(&a), sizeof a) != 0) {
    const int e = errno;
    if (e == EADDRINUSE) fail(s, "the port is already in use");
    if (e == EADDRNOTAVAIL) fail(s, "the bind address is not an address of this machine");
    if (e == EACCES) fail(s, "the port needs privileges (Modbus's 502 does; use 1502)");
    fail(s, std::string("cannot bind: ") + std::strerror(e));
  }
  if (::listen(fd.get(), 8) != 0) fail(s, std::string("cannot listen: ") + std::strerror(errno));
  return fd;
}

void set_timeouts(modbus_t* ctx, std::chrono::nanoseconds t) {
  const auto us = std::max<std::int64_t>(1, std::chrono::duration_cast<std::chrono::microseconds>(t).count());
  const auto sec = static_cast<std::uint32_t>(us / 1000000);
  const auto usec = static_cast<std::uint32_t>(us % 1000000);
  modbus_set_byte_timeout(ctx, sec, usec);
  modbus_set_indication_timeout(ctx, sec, usec);
}

// Bytes after the function code libmodbus reads before the data of a request it sizes by a
// byte count (the ones it can find too long); 0 for the others.
int meta_bytes(std::uint8_t function) noexcept {
  if (function == modbus::write_coils || function == modbus::write_registers) return 5;
  if (function == modbus::read_write_registers) return 9;
  return 0;
}

class ModbusTcpLink final : public ModbusLink {
 public:
  ModbusTcpLink(const ModbusTcpSettings& settings, RegisterMap& registers, bool lockstep)
      : session_(make_context(), registers, settings.word_order, lockstep),
        byte_timeout_(settings.byte_timeout),
        masters_(static_cast<std::size_t>(settings.max_masters)) {
    const sockaddr_in wanted = address_of(settings);
    require_lockstep_trigger(registers, lockstep,
                             "Modbus TCP " + settings.bind_address + ":" + std::to_string(settings.port));
    listener_ = listen_on(settings, wanted);
    sockaddr_in bound{};
    socklen_t length = sizeof bound;
    if (::getsockname(listener_.get(), reinterpret_cast<sockaddr*>(&bound), &length) != 0)
      fail(settings, std::string("cannot read the bound port: ") + std::strerror(errno));
    port_ = ntohs(bound.sin_port);
    set_timeouts(session_.ctx(), settings.byte_timeout);
    description_ = "modbus-tcp " + settings.bind_address + ":" + std::to_string(port_);
  }

  PollResult poll(std::chrono::nanoseconds timeout) noexcept override {
    if (session_.held()) return PollResult::step_requested;
    const auto until = deadline_after(timeout);
    // Past the deadline, requests already waiting are still served, a bounded number of rounds:
    // a realtime run polls with no timeout once a period, and a master that sent a request
    // just before should not wait a whole period more.
    int past_deadline = 0;
    for (;;) {
      const bool ready = wait(until);
      if (ready && serve_ready()) return PollResult::step_requested;
      if (LinkClock::now() >= until && (!ready || ++past_deadline > max_rounds_past_deadline))
        return PollResult::idle;
    }
  }

  void stepped(std::uint64_t) noexcept override { session_.stepped(); }
  void finish(int status) noexcept override { session_.finish(status); }
  [[nodiscard]] Counters counters() const noexcept override { return session_.common(); }
  [[nodiscard]] ModbusCounters modbus_counters() const noexcept override { return session_.counters(); }
  [[nodiscard]] std::string describe() const override { return description_; }
  [[nodiscard]] std::string counters_text() const override { return session_.counters_text(); }
  [[nodiscard]] int port() const noexcept override { return port_; }

 private:
  static modbus::Context make_context() {
    // Framing only: the context never connects; each call is given a master's socket.
    modbus::Context ctx(modbus_new_tcp("127.0.0.1", 0));
    if (!ctx) throw Error(ErrorCode::invalid_argument, "cannot create a libmodbus TCP context");
    return ctx;
  }

  // Waits for a connection or a request; true when something is ready.
  bool wait(LinkClock::time_point until) noexcept {
    std::size_t n = 0;
    fds_[n++] = {listener_.get(), POLLIN, 0};
    for (const UniqueFd& m : masters_)
      if (m.valid()) fds_[n++] = {m.get(), POLLIN, 0};
    const auto left = std::max(until - LinkClock::now(), LinkClock::duration::zero());
    const auto ns = std::chrono::duration_cast<std::chrono::nanoseconds>(left).count();
    const timespec ts{static_cast<time_t>(ns / 1000000000), static_cast<long>(ns % 1000000000)};
    polled_ = n;
    return ::ppoll(fds_.data(), n, &ts, nullptr) > 0;
  }

  // Accepts what is waiting, then serves one request of each ready master; true when one
  // triggered a step (the other masters' requests wait for the next poll).
  bool serve_ready() noexcept {
    if ((fds_[0].revents & POLLIN) != 0) accept_all();
    for (UniqueFd& m : masters_) {
      if (!m.valid() || !ready(m.get())) continue;
      if (serve(m)) return true;
    }
    return false;
  }

  bool ready(int fd) const noexcept {
    for (std::size_t i = 1; i < polled_; ++i)
      if (fds_[i].fd == fd) return (fds_[i].revents & (POLLIN | POLLHUP | POLLERR)) != 0;
    return false;
  }

  void accept_all() noexcept {
    for (;;) {
      UniqueFd fd(::accept4(listener_.get(), nullptr, nullptr, SOCK_NONBLOCK | SOCK_CLOEXEC));
      if (!fd.valid()) return;  // EAGAIN: none left (or a transient failure of one)
      auto free = std::find_if(masters_.begin(), masters_.end(), [](const UniqueFd& m) { return !m.valid(); });
      if (free == masters_.end()) {
        ++session_.counters().refused_connections;  // closed at once: the master sees it
        continue;
      }
      const int on = 1;  // a reply is one small segment: send it now, not after the next ACK
      (void)::setsockopt(fd.get(), IPPROTO_TCP, TCP_NODELAY, &on, sizeof on);
      *free = std::move(fd);
      ++session_.counters().connections;
    }
  }

  void close_master(UniqueFd& m) noexcept {
    m = UniqueFd();
    ++session_.counters().disconnections;
  }

  // One request on a ready master; true when it triggered a step.
  bool serve(UniqueFd& m) noexcept {
    modbus_set_socket(session_.ctx(), m.get());
    const int rc = modbus_receive(session_.ctx(), adu_.data());
    if (rc > 0) return framed(m, rc);
    const int e = errno;
    if (e == EMBBADDATA) {
      oversized(m);
    } else if (e == ECONNRESET) {
      close_master(m);
    } else {
      // Cut off mid-request (or a socket error): the stream's framing is lost.
      ++(e == ETIMEDOUT ? session_.counters().malformed_frames : session_.common().receive_errors);
      close_master(m);
    }
    return false;
  }

  // A request libmodbus framed by its function code, checked against the MBAP header.
  bool framed(UniqueFd& m, int rc) noexcept {
    const int protocol = adu_[2] << 8 | adu_[3];
    const int total = 6 + (adu_[4] << 8 | adu_[5]);
    const std::uint8_t function = adu_[mbap_bytes];
    const bool served = function <= modbus::write_register || function == modbus::write_coils ||
                        function == modbus::write_registers ||
                        function == modbus::read_write_registers;
    if (protocol == 0 && total > rc && !served && total <= MODBUS_MAX_ADU_LENGTH &&
        drain(m.get(), adu_.data() + rc, total - rc)) {
      return session_.handle(adu_.data(), total, m.get());  // unknown function: exception 01
    }
    if (protocol != 0 || total != rc) {
      ++session_.counters().malformed_frames;
      close_master(m);
      return false;
    }
    return session_.handle(adu_.data(), rc, m.get());
  }

  // Longer than a Modbus frame may be: answered 03 from its header, its data skipped.
  void oversized(UniqueFd& m) noexcept {
    const int total = 6 + (adu_[4] << 8 | adu_[5]);
    const int read = mbap_bytes + 1 + meta_bytes(adu_[mbap_bytes]);
    ++session_.counters().requests;
    ++session_.counters().oversized_requests;
    session_.refuse(adu_.data(), m.get(), modbus::Exception::illegal_value);
    if (total > read && total - read <= 4096) {
      std::array<std::uint8_t, 4096> skip{};
      if (drain(m.get(), skip.data(), total - read)) return;
    }
    ++session_.counters().malformed_frames;  // its length cannot be skipped: framing lost
    close_master(m);
  }

  // Reads exactly `count` more bytes of the request, each within the byte timeout.
  bool drain(int fd, std::uint8_t* into, int count) noexcept {
    while (count > 0) {
      if ((wait_for(fd, POLLIN, deadline_after(byte_timeout_)) & POLLIN) == 0) return false;
      const ssize_t n = ::recv(fd, into, static_cast<std::size_t>(count), 0);
      if (n <= 0) {
        if (n < 0 && (errno == EAGAIN || errno == EINTR)) continue;
        return false;
      }
      into += n;
      count -= static_cast<int>(n);
    }
    return true;
  }

  modbus::Session session_;
  std::chrono::nanoseconds byte_timeout_;
  UniqueFd listener_;
  std::vector<UniqueFd> masters_;  // sized once: nothing allocates while serving
  std::array<pollfd, most_masters + 1> fds_{};
  std::size_t polled_ = 0;  // entries of fds_ the last wait filled
  std::array<std::uint8_t, MODBUS_MAX_ADU_LENGTH> adu_{};
  int port_ = 0;
  std::string description_;
};

}  // namespace

std::unique_ptr<ModbusLink> open_modbus_tcp(const ModbusTcpSettings& settings,
                                            RegisterMap& registers, bool lockstep) {
  return std::make_unique<ModbusTcpLink>(settings, registers, lockstep);
}

}  // namespace cadmus::link
