// The monitor's connection slots over real loopback sockets: clients that never show
// the token cannot keep out one that does, and one client cannot hold every slot with
// event streams. Every wait is bounded by a deadline; nothing is timed.
#include <gtest/gtest.h>

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <memory>
#include <vector>

#include "cadmus/monitor/monitor_server.hpp"
#include "test_monitor_http_client.hpp"
#include "test_monitor_plant.hpp"

using cadmus::monitor::MonitorOptions;
using monitor_test::Clock;
using monitor_test::http;
using monitor_test::Socket;
using monitor_test::StreamClient;

namespace {

using Running = monitor_test::RunningMonitor;

bool is_history(const monitor_test::SseEvent& e) { return e.event == "history"; }

// A stream request from another loopback address than 127.0.0.1 (all of 127/8 is
// loopback): another client as the monitor counts them. Returns the reply's status.
int stream_status_from(const char* source, int port) {
  const int fd = ::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
  sockaddr_in from{};
  from.sin_family = AF_INET;
  ::inet_pton(AF_INET, source, &from.sin_addr);
  sockaddr_in to{};
  to.sin_family = AF_INET;
  to.sin_port = htons(static_cast<std::uint16_t>(port));
  to.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  int status = 0;
  if (::bind(fd, reinterpret_cast<sockaddr*>(&from), sizeof from) == 0 &&
      ::connect(fd, reinterpret_cast<sockaddr*>(&to), sizeof to) == 0) {
    const auto request = monitor_test::request_text(port, "GET", "/api/stream", "", {});
    if (::send(fd, request.data(), request.size(), MSG_NOSIGNAL) == static_cast<ssize_t>(request.size())) {
      std::string head;
      const auto until = Clock::now() + std::chrono::seconds(5);
      pollfd p{fd, POLLIN, 0};
      while (head.size() < 12 && Clock::now() < until && ::poll(&p, 1, 100) >= 0) {
        if (!(p.revents & POLLIN)) continue;
        char buffer[256];
        const auto n = ::recv(fd, buffer, sizeof buffer, 0);
        if (n <= 0) break;
        head.append(buffer, static_cast<std::size_t>(n));
      }
      if (head.size() >= 12 && head.compare(0, 9, "HTTP/1.1 ") == 0) status = std::stoi(head.substr(9, 3));
    }
  }
  ::close(fd);
  return status;
}

}  // namespace

// 80 connections that send nothing once filled all 64 slots: the client with the
// token then got 503 until they timed out, 10 s later.
TEST(MonitorSlots, SilentClientsCannotKeepOutOneThatShowsTheToken) {
  MonitorOptions o;
  o.token = "s3cret-token";
  Running m(o);
  std::vector<std::unique_ptr<Socket>> silent;
  for (int i = 0; i < 80; ++i) {
    silent.push_back(std::make_unique<Socket>(m.port()));
    ASSERT_TRUE(silent.back()->ok());
  }
  EXPECT_EQ(http(m.port(), "GET", "/api/status").status, 401) << "no token, no slot";
  const auto r =
      http(m.port(), "GET", "/api/status", "", {{"Authorization", "Bearer s3cret-token"}});
  EXPECT_EQ(r.status, 200) << r.body;
  StreamClient stream(m.port(), "/api/stream?token=s3cret-token");
  ASSERT_TRUE(stream.ok());
  EXPECT_TRUE(stream.next(is_history)) << "a stream with the token is served";

  // The oldest of those waiting was sent away to make room, with the reason.
  std::string received;
  const auto until = Clock::now() + std::chrono::seconds(5);
  while (Clock::now() < until && silent.front()->receive(received, until)) {
  }
  const auto away = monitor_test::parse_reply(received);
  EXPECT_EQ(away.status, 503);
  EXPECT_NE(away.body.find("waiting"), std::string::npos) << away.body;
}

// One client (an address) once could open all 64 slots as streams.
TEST(MonitorSlots, AClientHoldsAtMostEightStreams) {
  Running m;
  std::vector<std::unique_ptr<StreamClient>> streams;
  for (int i = 0; i < 8; ++i) {
    streams.push_back(std::make_unique<StreamClient>(m.port()));
    ASSERT_TRUE(streams.back()->ok());
    ASSERT_TRUE(streams.back()->next(is_history)) << "stream " << i;
  }
  const auto refused = http(m.port(), "GET", "/api/stream");
  EXPECT_EQ(refused.status, 429);
  EXPECT_NE(refused.body.find("close one"), std::string::npos) << refused.body;
  EXPECT_EQ(http(m.port(), "GET", "/api/status").status, 200) << "other requests are served";
  EXPECT_EQ(stream_status_from("127.0.0.2", m.port()), 200) << "another client has its own streams";

  // A stream that ends frees its place; the server may need a round to see it go.
  streams.pop_back();
  bool served = false;
  for (int attempt = 0; attempt < 50 && !served; ++attempt) {
    StreamClient again(m.port());
    served = again.ok() && again.next(is_history).has_value();
  }
  EXPECT_TRUE(served);
}
