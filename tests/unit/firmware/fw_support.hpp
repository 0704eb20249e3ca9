// Test plumbing for the firmware tests: a real pty pair, a UDP socket on 127.0.0.1, and
// the simulator's side of both protocols written independently of the library.
#pragma once

#include <fcntl.h>
#include <netinet/in.h>
#include <poll.h>
#include <stdlib.h>
#include <sys/socket.h>
#include <termios.h>
#include <unistd.h>

#include <array>
#include <cstdint>
#include <cstring>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace fwtest {

// A pseudo-terminal: the test keeps the master, the code under test opens slave_path.
// The test also holds the slave open so that the master never sees a hang-up while the
// other side is not (or no longer) open. With raw = false the slave keeps the cooked
// defaults (echo, CR to LF, XON/XOFF), which the code under test must switch off.
class PtyPair {
 public:
  explicit PtyPair(bool raw = true) {
    master_ = posix_openpt(O_RDWR | O_NOCTTY);
    if (master_ < 0 || grantpt(master_) != 0 || unlockpt(master_) != 0)
      throw std::runtime_error("cannot open a pty");
    const char* name = ptsname(master_);
    if (name == nullptr) throw std::runtime_error("ptsname failed");
    slave_path_ = name;
    keep_slave_ = open(name, O_RDWR | O_NOCTTY);
    if (keep_slave_ < 0) throw std::runtime_error("cannot open the pty's slave");
    if (!raw) return;
    termios tio{};
    tcgetattr(keep_slave_, &tio);
    cfmakeraw(&tio);
    tcsetattr(keep_slave_, TCSANOW, &tio);
  }
  ~PtyPair() {
    close(keep_slave_);
    close(master_);
  }
  PtyPair(const PtyPair&) = delete;
  PtyPair& operator=(const PtyPair&) = delete;
  [[nodiscard]] int master() const { return master_; }
  [[nodiscard]] const std::string& slave_path() const { return slave_path_; }

 private:
  int master_ = -1;
  int keep_slave_ = -1;
  std::string slave_path_;
};

// Reads what is there within timeout_ms (at most cap bytes); empty on timeout.
inline std::vector<uint8_t> read_some(int fd, int timeout_ms, size_t cap = 256) {
  pollfd p{fd, POLLIN, 0};
  std::vector<uint8_t> out;
  if (poll(&p, 1, timeout_ms) <= 0 || (p.revents & POLLIN) == 0) return out;
  out.resize(cap);
  const ssize_t n = read(fd, out.data(), cap);
  out.resize(n > 0 ? static_cast<size_t>(n) : 0u);
  return out;
}

inline void write_all(int fd, const std::vector<uint8_t>& bytes) {
  size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = write(fd, bytes.data() + done, bytes.size() - done);
    if (n <= 0) throw std::runtime_error("write failed");
    done += static_cast<size_t>(n);
  }
}

// The simulator's side of Protoc16, fed byte by byte: reads answer from regs, writes
// land in regs. on_write is told of each completed write.
class Protoc16Responder {
 public:
  std::array<uint16_t, 26> regs{};
  bool silent = false;  // ignores everything, answers nothing
  std::vector<uint8_t> received;

  // Returns the bytes to send back for this input byte; sets *written_reg when the
  // byte completed a write.
  std::vector<uint8_t> feed(uint8_t byte, int* written_reg) {
    *written_reg = -1;
    if (silent) return {};
    received.push_back(byte);
    if (pending_ >= 0) {
      value_ = static_cast<uint16_t>(value_ << 8 | byte);
      if (++value_bytes_ == 2) {
        regs[static_cast<size_t>(pending_)] = value_;
        *written_reg = pending_;
        pending_ = -1;
      }
      return {};
    }
    if (byte >= 'a' && byte <= 'z') {
      const uint16_t v = regs[byte - 'a'];
      return {static_cast<uint8_t>(v >> 8), static_cast<uint8_t>(v & 0xFF)};
    }
    if (byte >= 'A' && byte <= 'Z') {
      pending_ = byte - 'A';
      value_ = 0;
      value_bytes_ = 0;
    }
    return {};
  }

 private:
  int pending_ = -1;
  uint16_t value_ = 0;
  int value_bytes_ = 0;
};

// A UDP socket bound to 127.0.0.1 on a port the kernel picks.
class UdpServer {
 public:
  UdpServer() {
    fd_ = socket(AF_INET, SOCK_DGRAM, 0);
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    if (fd_ < 0 || bind(fd_, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0)
      throw std::runtime_error("cannot bind a UDP socket on 127.0.0.1");
    socklen_t len = sizeof a;
    getsockname(fd_, reinterpret_cast<sockaddr*>(&a), &len);
    port_ = ntohs(a.sin_port);
  }
  ~UdpServer() { close(fd_); }
  UdpServer(const UdpServer&) = delete;
  UdpServer& operator=(const UdpServer&) = delete;
  [[nodiscard]] uint16_t port() const { return port_; }

  // One datagram within timeout_ms, with its sender; nullopt on timeout.
  std::optional<std::vector<uint8_t>> receive(int timeout_ms) {
    pollfd p{fd_, POLLIN, 0};
    if (poll(&p, 1, timeout_ms) <= 0) return std::nullopt;
    std::vector<uint8_t> buf(2048);
    peer_len_ = sizeof peer_;
    const ssize_t n =
        recvfrom(fd_, buf.data(), buf.size(), 0, reinterpret_cast<sockaddr*>(&peer_), &peer_len_);
    if (n < 0) return std::nullopt;
    buf.resize(static_cast<size_t>(n));
    return buf;
  }
  // Sends to the sender of the last datagram received.
  void reply(const std::vector<uint8_t>& bytes) {
    sendto(fd_, bytes.data(), bytes.size(), 0, reinterpret_cast<sockaddr*>(&peer_), peer_len_);
  }

 private:
  int fd_ = -1;
  uint16_t port_ = 0;
  sockaddr_in peer_{};
  socklen_t peer_len_ = 0;
};

// A request as the simulator reads it (docs/protocols.md), or ok = false.
struct Request {
  bool ok = false;
  uint32_t sequence = 0;
  std::vector<std::pair<uint8_t, uint16_t>> writes;
  std::vector<uint8_t> reads;
};

inline Request parse_request(const std::vector<uint8_t>& d) {
  Request r;
  if (d.size() < 10 || d[0] != 0x43 || d[1] != 0x44 || d[2] != 1 || d[3] != 0x01) return r;
  const size_t w = d[8], n = d[9];
  if (d.size() != 10 + 3 * w + n) return r;
  r.sequence = uint32_t{d[4]} << 24 | uint32_t{d[5]} << 16 | uint32_t{d[6]} << 8 | d[7];
  for (size_t i = 0; i < w; ++i)
    r.writes.emplace_back(d[10 + 3 * i], static_cast<uint16_t>(d[11 + 3 * i] << 8 | d[12 + 3 * i]));
  for (size_t i = 0; i < n; ++i) r.reads.push_back(d[10 + 3 * w + i]);
  r.ok = true;
  return r;
}

inline std::vector<uint8_t> build_reply(uint32_t sequence, uint32_t step, uint8_t status,
                                        uint8_t refused, const std::vector<uint8_t>& reads,
                                        const std::array<uint16_t, 26>& regs) {
  std::vector<uint8_t> d{0x43, 0x44, 0x01, 0x81};
  for (int shift = 24; shift >= 0; shift -= 8) d.push_back(static_cast<uint8_t>(sequence >> shift));
  for (int shift = 24; shift >= 0; shift -= 8) d.push_back(static_cast<uint8_t>(step >> shift));
  d.push_back(status);
  d.push_back(refused);
  d.push_back(static_cast<uint8_t>(reads.size()));
  for (uint8_t reg : reads) {
    const uint16_t v = reg < 26 ? regs[reg] : 0;
    d.push_back(reg);
    d.push_back(static_cast<uint8_t>(v >> 8));
    d.push_back(static_cast<uint8_t>(v & 0xFF));
  }
  return d;
}

}  // namespace fwtest
