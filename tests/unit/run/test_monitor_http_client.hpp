// A deliberately small HTTP/1.1 client over a real loopback TCP socket, for the monitor's
// tests: one request per connection, every wait bounded by poll() with a deadline.
#pragma once

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cstring>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace monitor_test {

using Clock = std::chrono::steady_clock;
using Headers = std::vector<std::pair<std::string, std::string>>;

struct Reply {
  int status = 0;                              // 0: no reply within the deadline
  std::map<std::string, std::string> headers;  // names in lower case
  std::string body;
};

class Socket {
 public:
  explicit Socket(int port) {
    fd_ = ::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
    sockaddr_in addr{};
    addr.sin_family = AF_INET;
    addr.sin_port = htons(static_cast<std::uint16_t>(port));
    addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    if (::connect(fd_, reinterpret_cast<sockaddr*>(&addr), sizeof addr) != 0) {
      ::close(fd_);
      fd_ = -1;
    }
  }
  ~Socket() { close(); }
  Socket(const Socket&) = delete;
  Socket& operator=(const Socket&) = delete;

  [[nodiscard]] bool ok() const { return fd_ >= 0; }
  void close() {
    if (fd_ >= 0) ::close(fd_);
    fd_ = -1;
  }
  // Closes with a reset instead of an orderly end: the rudest way for a client to go.
  void reset() {
    linger l{1, 0};
    ::setsockopt(fd_, SOL_SOCKET, SO_LINGER, &l, sizeof l);
    close();
  }
  bool send_all(const std::string& data) {
    std::size_t sent = 0;
    while (sent < data.size()) {
      const auto n = ::send(fd_, data.data() + sent, data.size() - sent, MSG_NOSIGNAL);
      if (n <= 0) return false;
      sent += static_cast<std::size_t>(n);
    }
    return true;
  }
  // Appends what arrives to `into` until `until` passes; false once the peer has closed.
  bool receive(std::string& into, Clock::time_point until) {
    const auto left =
        std::chrono::duration_cast<std::chrono::milliseconds>(until - Clock::now()).count();
    pollfd p{fd_, POLLIN, 0};
    if (::poll(&p, 1, static_cast<int>(std::max<long long>(0, left))) <= 0) return true;
    char buffer[65536];
    const auto n = ::recv(fd_, buffer, sizeof buffer, 0);
    if (n <= 0) return false;
    into.append(buffer, static_cast<std::size_t>(n));
    return true;
  }

 private:
  int fd_ = -1;
};

inline std::string request_text(int port, const std::string& method, const std::string& target,
                                const std::string& body, const Headers& headers) {
  std::string text = method + " " + target + " HTTP/1.1\r\n";
  bool has_host = false;
  for (const auto& [name, value] : headers) has_host = has_host || name == "Host";
  if (!has_host) text += "Host: 127.0.0.1:" + std::to_string(port) + "\r\n";
  for (const auto& [name, value] : headers) text += name + ": " + value + "\r\n";
  if (!body.empty() || method == "POST")
    text += "Content-Length: " + std::to_string(body.size()) + "\r\n";
  text += "Connection: close\r\n\r\n" + body;
  return text;
}

// Splits a complete reply: status line, headers, body (to the end of the connection).
inline Reply parse_reply(const std::string& raw) {
  Reply r;
  const auto end = raw.find("\r\n\r\n");
  if (end == std::string::npos || raw.compare(0, 9, "HTTP/1.1 ") != 0) return r;
  r.status = std::stoi(raw.substr(9, 3));
  std::size_t line = raw.find("\r\n") + 2;
  while (line < end) {
    const auto eol = raw.find("\r\n", line);
    const auto colon = raw.find(':', line);
    std::string name = raw.substr(line, colon - line);
    for (auto& c : name) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    r.headers[name] = raw.substr(colon + 2, eol - colon - 2);
    line = eol + 2;
  }
  r.body = raw.substr(end + 4);
  return r;
}

// Sends `raw` as it is and reads the reply until the server closes (5 s at most).
inline Reply exchange_raw(int port, const std::string& raw) {
  Socket s(port);
  if (!s.ok() || !s.send_all(raw)) return {};
  std::string received;
  const auto until = Clock::now() + std::chrono::seconds(5);
  while (Clock::now() < until && s.receive(received, until)) {
  }
  return parse_reply(received);
}

inline Reply http(int port, const std::string& method, const std::string& target,
                  const std::string& body = "", const Headers& headers = {}) {
  return exchange_raw(port, request_text(port, method, target, body, headers));
}

inline Reply post_json(int port, const std::string& body, const Headers& extra = {}) {
  Headers headers{{"Content-Type", "application/json"}};
  headers.insert(headers.end(), extra.begin(), extra.end());
  return http(port, "POST", "/api/command", body, headers);
}

struct SseEvent {
  std::string event;
  std::string data;
};

// A client of the server-sent event stream that reads only when asked to.
class StreamClient {
 public:
  explicit StreamClient(int port, const std::string& target = "/api/stream") : socket_(port) {
    ok_ = socket_.ok() && socket_.send_all(request_text(port, "GET", target, "", {}));
  }
  [[nodiscard]] bool ok() const { return ok_; }
  Socket& socket() { return socket_; }

  // Reads until `want` returns true for an event, or `seconds` pass; the event or nothing.
  template <class Want>
  std::optional<SseEvent> next(Want want, double seconds = 5.0) {
    const auto until = Clock::now() + std::chrono::milliseconds(static_cast<long>(seconds * 1000));
    for (;;) {
      while (auto e = take()) {
        if (want(*e)) return e;
      }
      if (Clock::now() >= until || !socket_.receive(buffer_, until)) return std::nullopt;
    }
  }
  [[nodiscard]] const std::string& head() const { return head_; }

 private:
  std::optional<SseEvent> take() {
    if (head_.empty()) {
      const auto end = buffer_.find("\r\n\r\n");
      if (end == std::string::npos) return std::nullopt;
      head_ = buffer_.substr(0, end);
      buffer_.erase(0, end + 4);
    }
    const auto end = buffer_.find("\n\n");
    if (end == std::string::npos) return std::nullopt;
    const std::string block = buffer_.substr(0, end);
    buffer_.erase(0, end + 2);
    SseEvent e;
    std::size_t at = 0;
    while (at < block.size()) {
      auto eol = block.find('\n', at);
      if (eol == std::string::npos) eol = block.size();
      const auto line = block.substr(at, eol - at);
      if (line.rfind("event: ", 0) == 0) e.event = line.substr(7);
      if (line.rfind("data: ", 0) == 0) e.data += line.substr(6);
      at = eol + 1;
    }
    return e;
  }

  Socket socket_;
  bool ok_ = false;
  std::string buffer_;
  std::string head_;
};

}  // namespace monitor_test
