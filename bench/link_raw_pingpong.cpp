#include "link_raw_pingpong.hpp"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <termios.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <cstring>
#include <thread>

#include "cadmus/error.hpp"
#include "cadmus/link/unique_fd.hpp"
#include "link_pty.hpp"

namespace cadmus::bench {
namespace {

using link::UniqueFd;

constexpr int wait_ms = 2000;  // any single wait: a peer that stopped ends the run, never hangs it

std::string errno_text() { return std::strerror(errno); }

// ---- UDP ----------------------------------------------------------------------------------

sockaddr_in loopback(std::uint16_t port) {
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_port = htons(port);
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  return a;
}

UniqueFd udp_socket() {
  UniqueFd fd(socket(AF_INET, SOCK_DGRAM | SOCK_CLOEXEC, 0));
  const timeval receive_timeout{wait_ms / 1000, 0};
  if (!fd.valid() || setsockopt(fd.get(), SOL_SOCKET, SO_RCVTIMEO, &receive_timeout,
                                sizeof receive_timeout) != 0) {
    throw Error(ErrorCode::invalid_argument,
                "raw UDP peer: cannot create a socket: " + errno_text());
  }
  return fd;
}

// Binds to an ephemeral port on 127.0.0.1 and returns it.
std::uint16_t bind_ephemeral(int fd) {
  sockaddr_in a = loopback(0);
  socklen_t length = sizeof a;
  if (bind(fd, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0 ||
      getsockname(fd, reinterpret_cast<sockaddr*>(&a), &length) != 0) {
    throw Error(ErrorCode::invalid_argument,
                "raw UDP peer: cannot bind 127.0.0.1:0: " + errno_text());
  }
  return ntohs(a.sin_port);
}

// The simulator's side: answers `total` requests, each with a reply of the reply's size.
std::string udp_responder(int fd, const CycleShape& shape, std::int64_t total) {
  std::array<std::uint8_t, 2048> in{};
  const std::vector<std::uint8_t> out(shape.udp_reply_bytes(), 0x5a);
  for (std::int64_t i = 0; i < total; ++i) {
    sockaddr_in peer{};
    socklen_t length = sizeof peer;
    ssize_t n;
    do {
      n = recvfrom(fd, in.data(), in.size(), 0, reinterpret_cast<sockaddr*>(&peer), &length);
    } while (n < 0 && errno == EINTR);
    if (n < 0) return "responder: no request within 2 s after " + std::to_string(i);
    if (static_cast<std::size_t>(n) != shape.udp_request_bytes()) {
      return "responder: a request of " + std::to_string(n) + " bytes";
    }
    if (sendto(fd, out.data(), out.size(), 0, reinterpret_cast<sockaddr*>(&peer), length) !=
        static_cast<ssize_t>(out.size())) {
      return "responder: send failed: " + errno_text();
    }
  }
  return {};
}

// The controller's side: one datagram out, one back, per cycle.
void udp_requester(int fd, const CycleShape& shape, RunPlan plan, Measurement& m) {
  const std::vector<std::uint8_t> out(shape.udp_request_bytes(), 0xa5);
  std::array<std::uint8_t, 2048> in{};
  auto cycle = [&] {
    if (send(fd, out.data(), out.size(), 0) != static_cast<ssize_t>(out.size())) {
      m.problem = "requester: send failed: " + errno_text();
      return false;
    }
    ssize_t n;
    do {
      n = recv(fd, in.data(), in.size(), 0);
    } while (n < 0 && errno == EINTR);
    if (static_cast<std::size_t>(n) != shape.udp_reply_bytes()) {
      m.problem = n < 0 ? "requester: no reply within 2 s"
                        : "requester: a reply of " + std::to_string(n) + " bytes";
      return false;
    }
    return true;
  };
  if (cycle()) run_timed(plan, cycle, m);  // the first exchange stands for the controller's y_0
}

// ---- pty ----------------------------------------------------------------------------------

void make_raw(int fd, const std::string& what) {
  termios t{};
  if (tcgetattr(fd, &t) != 0)
    throw Error(ErrorCode::invalid_argument, "raw pty peer: " + what + ": " + errno_text());
  cfmakeraw(&t);
  t.c_cc[VMIN] = 1;
  t.c_cc[VTIME] = 0;
  if (tcsetattr(fd, TCSANOW, &t) != 0)
    throw Error(ErrorCode::invalid_argument, "raw pty peer: " + what + ": " + errno_text());
}

// Reads exactly n bytes: poll() for each chunk (at most 2 s), then read() what is wanted.
bool read_exact(int fd, std::uint8_t* buf, std::size_t n) {
  std::size_t got = 0;
  while (got < n) {
    pollfd p{fd, POLLIN, 0};
    const int ready = poll(&p, 1, wait_ms);
    if (ready < 0 && errno == EINTR) continue;
    if (ready <= 0 || (p.revents & POLLIN) == 0) return false;
    const ssize_t k = read(fd, buf + got, n - got);
    if (k < 0 && (errno == EINTR || errno == EAGAIN)) continue;
    if (k <= 0) return false;
    got += static_cast<std::size_t>(k);
  }
  return true;
}

bool write_all(int fd, const std::uint8_t* buf, std::size_t n) {
  std::size_t sent = 0;
  while (sent < n) {
    const ssize_t k = write(fd, buf + sent, n - sent);
    if (k < 0 && errno == EINTR) continue;
    if (k <= 0) return false;
    sent += static_cast<std::size_t>(k);
  }
  return true;
}

// The simulator's side on the master: per round, take the round's bytes, answer 2.
std::string pty_responder(int fd, const CycleShape& shape, std::int64_t total) {
  const auto rounds = shape.serial_rounds();
  std::array<std::uint8_t, 256> in{};
  const std::array<std::uint8_t, 2> out{0x12, 0x34};
  for (std::int64_t i = 0; i < total; ++i) {
    for (const auto& [bytes_in, bytes_out] : rounds) {
      if (!read_exact(fd, in.data(), bytes_in))
        return "responder: input stopped after " + std::to_string(i) + " cycles";
      if (!write_all(fd, out.data(), bytes_out)) return "responder: write failed: " + errno_text();
    }
  }
  return {};
}

bool send_round(int fd, std::size_t n, ByteCalls calls) {
  static const std::array<std::uint8_t, 256> bytes{};  // the values are irrelevant here
  if (calls == ByteCalls::per_message) return write_all(fd, bytes.data(), n);
  for (std::size_t i = 0; i < n; ++i) {
    if (!write_all(fd, bytes.data(), 1)) return false;
  }
  return true;
}

bool receive_round(int fd, std::size_t n, ByteCalls calls) {
  std::array<std::uint8_t, 256> in{};
  if (calls == ByteCalls::per_message) return read_exact(fd, in.data(), n);
  for (std::size_t i = 0; i < n; ++i) {
    if (!read_exact(fd, in.data() + i, 1)) return false;
  }
  return true;
}

// The controller's side on the slave: the rounds of one Protoc16 cycle.
void pty_requester(int fd, const CycleShape& shape, RunPlan plan, ByteCalls calls, Measurement& m) {
  const auto rounds = shape.serial_rounds();
  auto cycle = [&] {
    for (const auto& [bytes_out, bytes_back] : rounds) {
      if (!send_round(fd, bytes_out, calls) || !receive_round(fd, bytes_back, calls)) {
        m.problem = "requester: no answer within 2 s";
        return false;
      }
    }
    return true;
  };
  if (cycle()) run_timed(plan, cycle, m);
}

void append_problem(Measurement& m, const std::string& problem) {
  if (problem.empty()) return;
  m.problem += (m.problem.empty() ? "" : "; ") + problem;
}

}  // namespace

Measurement raw_udp_pingpong(const CycleShape& shape, RunPlan plan) {
  UniqueFd responder = udp_socket();
  const std::uint16_t port = bind_ephemeral(responder.get());
  UniqueFd requester = udp_socket();
  const sockaddr_in to = loopback(port);
  if (connect(requester.get(), reinterpret_cast<const sockaddr*>(&to), sizeof to) != 0) {
    throw Error(ErrorCode::invalid_argument,
                "raw UDP peer: cannot connect to port " + std::to_string(port));
  }
  Measurement m;
  std::thread controller([&] {
    pin_to_cpu(plan.controller_cpu);
    udp_requester(requester.get(), shape, plan, m);
  });
  const std::string problem = udp_responder(responder.get(), shape, 1 + plan.warmup + plan.steps);
  controller.join();
  append_problem(m, problem);
  return m;
}

Measurement raw_pty_pingpong(const CycleShape& shape, RunPlan plan, ByteCalls calls) {
  PtyPair pty = open_pty_pair();
  make_raw(pty.master.get(), "master");
  UniqueFd slave(open(pty.slave_path.c_str(), O_RDWR | O_NOCTTY | O_CLOEXEC));
  if (!slave.valid())
    throw Error(ErrorCode::invalid_argument, "raw pty peer: cannot open " + pty.slave_path);
  make_raw(slave.get(), pty.slave_path);
  Measurement m;
  std::thread controller([&] {
    pin_to_cpu(plan.controller_cpu);
    pty_requester(slave.get(), shape, plan, calls, m);
  });
  const std::string problem = pty_responder(pty.master.get(), shape, 1 + plan.warmup + plan.steps);
  controller.join();
  append_problem(m, problem);
  return m;
}

}  // namespace cadmus::bench
