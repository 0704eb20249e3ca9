// Real endpoints for the link tests: a pty pair whose master plays the controller's serial
// port, a UDP client socket on 127.0.0.1, and an executive stand-in that steps on request.
// Every loop here is bounded in count and every wait in time.
#pragma once

#include <arpa/inet.h>
#include <fcntl.h>
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <termios.h>
#include <unistd.h>

#include <chrono>
#include <cstdint>
#include <cstdlib>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "cadmus/error.hpp"
#include "cadmus/link/link.hpp"
#include "cadmus/link/register_map.hpp"

namespace cadmus::link::test {

using Bytes = std::vector<std::uint8_t>;
using namespace std::chrono_literals;

// Writes as much as `fd` takes now; returns the count.
inline std::size_t write_some_to(int fd, const std::uint8_t* data, std::size_t n) {
  const ssize_t w = ::write(fd, data, n);
  return w > 0 ? static_cast<std::size_t>(w) : 0;
}
// Appends whatever can be read from `fd` now.
inline void read_available_from(int fd, Bytes& into) {
  std::uint8_t buffer[4096];
  for (int i = 0; i < 1000; ++i) {
    const ssize_t n = ::read(fd, buffer, sizeof buffer);
    if (n <= 0) return;
    into.insert(into.end(), buffer, buffer + n);
  }
}

// The controller's end of a pseudo-terminal; the link opens slave_path().
class PtyPair {
 public:
  PtyPair() {
    master_ = ::posix_openpt(O_RDWR | O_NOCTTY | O_NONBLOCK);
    if (master_ < 0 || ::grantpt(master_) != 0 || ::unlockpt(master_) != 0)
      throw std::runtime_error("cannot create a pty pair");
    char name[128];
    if (::ptsname_r(master_, name, sizeof name) != 0) throw std::runtime_error("no pty name");
    slave_ = name;
    termios t{};
    ::tcgetattr(master_, &t);
    ::cfmakeraw(&t);
    ::tcsetattr(master_, TCSANOW, &t);
  }
  ~PtyPair() { close_master(); }
  PtyPair(const PtyPair&) = delete;
  PtyPair& operator=(const PtyPair&) = delete;

  [[nodiscard]] const std::string& slave_path() const { return slave_; }
  [[nodiscard]] int master() const { return master_; }
  void close_master() {
    if (master_ >= 0) ::close(master_);
    master_ = -1;
  }

  std::size_t write_some(const std::uint8_t* data, std::size_t n) {
    return write_some_to(master_, data, n);
  }
  void read_available(Bytes& into) { read_available_from(master_, into); }

 private:
  int master_ = -1;
  std::string slave_;
};

// The controller's end when the link serves on the pty master: the slave, opened raw.
class SlaveEnd {
 public:
  explicit SlaveEnd(const std::string& path) {
    fd_ = ::open(path.c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK);
    if (fd_ < 0) throw std::runtime_error("cannot open the pty slave " + path);
    termios t{};
    ::tcgetattr(fd_, &t);
    ::cfmakeraw(&t);
    ::tcsetattr(fd_, TCSANOW, &t);
  }
  ~SlaveEnd() { ::close(fd_); }
  SlaveEnd(const SlaveEnd&) = delete;
  SlaveEnd& operator=(const SlaveEnd&) = delete;
  std::size_t write_some(const std::uint8_t* data, std::size_t n) {
    return write_some_to(fd_, data, n);
  }
  void read_available(Bytes& into) { read_available_from(fd_, into); }

 private:
  int fd_ = -1;
};

// Plays the executive: on step_requested it advances a step counter, shows it to the
// controller through a sensor register (the "plant" output after the step) and releases the
// link, as the run loop does.
struct StepCounter {
  Link& link;
  RegisterMap& registers;
  int sensor_id;
  std::uint64_t steps = 0;

  PollResult pump(std::chrono::nanoseconds timeout) {
    const PollResult r = link.poll(timeout);
    if (r == PollResult::step_requested) {
      ++steps;
      registers.set_sensor(sensor_id, static_cast<double>(steps));
      link.stepped(steps);
    }
    return r;
  }
};

// Polls the link without stepping, for tests outside lockstep.
inline auto pump_of(Link& link) {
  return [&link](std::chrono::nanoseconds t) { link.poll(t); };
}

// Sends `bytes` from the controller's end and pumps the link until `reply_bytes` have come back
// (or the bounded number of rounds runs out). Returns what came back.
template <typename End, typename Pump>
Bytes serial_exchange(End& pty, Pump&& pump, const Bytes& bytes, std::size_t reply_bytes,
                      int max_rounds = 2000) {
  Bytes got;
  std::size_t sent = 0;
  for (int round = 0; round < max_rounds && (sent < bytes.size() || got.size() < reply_bytes);
       ++round) {
    if (sent < bytes.size()) sent += pty.write_some(bytes.data() + sent, bytes.size() - sent);
    pump(2ms);
    pty.read_available(got);
  }
  return got;
}

// A controller's UDP socket on 127.0.0.1 with an ephemeral port.
class UdpClient {
 public:
  UdpClient() {
    fd_ = ::socket(AF_INET, SOCK_DGRAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0);
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    if (fd_ < 0 || ::bind(fd_, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0)
      throw std::runtime_error("cannot bind a UDP client");
  }
  ~UdpClient() { ::close(fd_); }
  UdpClient(const UdpClient&) = delete;
  UdpClient& operator=(const UdpClient&) = delete;

  void send(std::uint16_t port, const Bytes& datagram) const {
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_port = htons(port);
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    if (::sendto(fd_, datagram.data(), datagram.size(), 0, reinterpret_cast<sockaddr*>(&a),
                 sizeof a) != static_cast<ssize_t>(datagram.size()))
      throw std::runtime_error("sendto failed");
  }
  // A datagram already waiting, if any.
  [[nodiscard]] std::optional<Bytes> receive_now() const {
    std::uint8_t buffer[2048];
    const ssize_t n = ::recv(fd_, buffer, sizeof buffer, MSG_DONTWAIT);
    if (n < 0) return std::nullopt;
    return Bytes(buffer, buffer + n);
  }

 private:
  int fd_ = -1;
};

// Pumps the link until the client has a reply (bounded), and returns it.
template <typename Pump>
std::optional<Bytes> udp_reply(const UdpClient& client, Pump&& pump, int max_rounds = 500) {
  for (int round = 0; round < max_rounds; ++round) {
    if (auto r = client.receive_now()) return r;
    pump(2ms);
  }
  return client.receive_now();
}

// The test's own encoding of an exchange request (docs/protocols.md), independent of the
// library's: magic "CD", version 1, type 1, sequence, W, R, writes, reads.
struct Write {
  std::uint8_t id;
  std::uint16_t value;
};
inline Bytes udp_request(std::uint32_t sequence, const std::vector<Write>& writes,
                         const std::vector<std::uint8_t>& reads) {
  Bytes d = {0x43, 0x44, 0x01, 0x01};
  for (int shift = 24; shift >= 0; shift -= 8)
    d.push_back(static_cast<std::uint8_t>(sequence >> shift));
  d.push_back(static_cast<std::uint8_t>(writes.size()));
  d.push_back(static_cast<std::uint8_t>(reads.size()));
  for (const Write& w : writes) {
    d.push_back(w.id);
    d.push_back(static_cast<std::uint8_t>(w.value >> 8));
    d.push_back(static_cast<std::uint8_t>(w.value & 0xFF));
  }
  d.insert(d.end(), reads.begin(), reads.end());
  return d;
}

// Reply fields at the offsets docs/protocols.md gives.
inline std::uint32_t reply_u32(const Bytes& r, std::size_t at) {
  return static_cast<std::uint32_t>(r.at(at)) << 24 |
         static_cast<std::uint32_t>(r.at(at + 1)) << 16 |
         static_cast<std::uint32_t>(r.at(at + 2)) << 8 | r.at(at + 3);
}
inline std::uint32_t reply_sequence(const Bytes& r) { return reply_u32(r, 4); }
inline std::uint32_t reply_step(const Bytes& r) { return reply_u32(r, 8); }
inline std::uint8_t reply_status(const Bytes& r) { return r.at(12); }
inline std::uint8_t reply_refused(const Bytes& r) { return r.at(13); }
inline std::uint16_t reply_value(const Bytes& r, std::size_t read_index) {
  const std::size_t at = 15 + 3 * read_index + 1;
  return static_cast<std::uint16_t>(r.at(at) << 8 | r.at(at + 1));
}

// Expects `open()` to throw cadmus::Error with `code` and `fragment` in its message:
// invalid_argument for a setting that can never work, link_open or bind for a
// device or socket the system would not give.
template <typename Open>
void expect_open_refused(Open&& open, const std::string& fragment,
                         cadmus::ErrorCode code = cadmus::ErrorCode::invalid_argument) {
  try {
    open();
    ADD_FAILURE() << "opened a link that should fail with: " << fragment;
  } catch (const cadmus::Error& e) {
    EXPECT_EQ(e.code(), code) << e.what();
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
  }
}

}  // namespace cadmus::link::test
