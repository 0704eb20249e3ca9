// The UDP exchange over real sockets on 127.0.0.1: the Linux HAL and the client against
// a small simulator-side responder thread; every wait bounded by poll timeouts.
#include <gtest/gtest.h>

#include <atomic>
#include <cerrno>
#include <thread>

#include "cadmus_fw/linux_udp.h"
#include "cadmus_fw/udp_client.h"
#include "fw_support.hpp"

namespace {

// Answers exchange requests from a register file (writes applied first), ignoring the
// first drop_first requests; at most 300 polls of 10 ms.
class Responder {
 public:
  explicit Responder(int drop_first = 0) : drop_first_(drop_first) {
    for (uint16_t i = 0; i < 26; ++i) regs_[i] = static_cast<uint16_t>(0x1000 + i);
  }
  ~Responder() { stop(); }
  void start() {
    thread_ = std::thread([this] { loop(); });
  }
  void stop() {
    stop_ = true;
    if (thread_.joinable()) thread_.join();
  }
  [[nodiscard]] uint16_t port() const { return server_.port(); }
  std::vector<std::vector<uint8_t>> received;  // read after stop()
  std::array<uint16_t, 26> regs_{};

 private:
  void loop() {
    for (int i = 0; i < 300 && !stop_; ++i) {
      const auto d = server_.receive(10);
      if (!d) continue;
      received.push_back(*d);
      if (static_cast<int>(received.size()) <= drop_first_) continue;
      const fwtest::Request r = fwtest::parse_request(*d);
      if (!r.ok) continue;
      for (auto [reg, value] : r.writes) regs_[reg] = value;
      server_.reply(fwtest::build_reply(r.sequence, step_++, 0, 0, r.reads, regs_));
    }
  }
  fwtest::UdpServer server_;
  int drop_first_;
  uint32_t step_ = 0;
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

class UdpLoopback : public ::testing::Test {
 protected:
  void open(uint16_t port, uint32_t timeout_ms, uint8_t retries) {
    ASSERT_EQ(cadmus_linux_udp_open(&sock, "127.0.0.1", port), 0) << std::strerror(errno);
    cadmus_udp_client_init(&client, cadmus_linux_udp_hal(&sock), timeout_ms, retries, 7);
  }
  void TearDown() override { cadmus_linux_udp_close(&sock); }
  static cadmus_udp_request doc_request() {
    cadmus_udp_request req{};
    req.n_writes = 1;
    req.writes[0] = {0, 0x0230};
    req.n_reads = 2;
    req.reads[0] = 0;
    req.reads[1] = 2;
    return req;
  }
  cadmus_linux_udp sock{-1, -1};
  cadmus_udp_client client{};
  cadmus_udp_reply reply{};
};

TEST_F(UdpLoopback, ExchangeWritesThenReads) {
  Responder responder;
  responder.start();
  open(responder.port(), 2000, 2);  // generous: a thread on a loaded VM
  cadmus_udp_request req = doc_request();
  ASSERT_EQ(cadmus_udp_exchange(&client, &req, &reply), CADMUS_OK);
  responder.stop();
  ASSERT_EQ(responder.received.size(), 1u);
  EXPECT_EQ(responder.received[0],
            (std::vector<uint8_t>{0x43, 0x44, 0x01, 0x01, 0x00, 0x00, 0x00, 0x07, 0x01, 0x02, 0x00,
                                  0x02, 0x30, 0x00, 0x02}));
  ASSERT_EQ(reply.n_reads, 2);
  EXPECT_EQ(reply.reads[0].value, 0x0230) << "the write is applied before the read";
  EXPECT_EQ(reply.reads[1].value, 0x1002);
}

TEST_F(UdpLoopback, LostRequestIsResentWithTheSameSequence) {
  Responder responder(1);
  responder.start();
  open(responder.port(), 200, 3);
  cadmus_udp_request req = doc_request();
  ASSERT_EQ(cadmus_udp_exchange(&client, &req, &reply), CADMUS_OK);
  // A second exchange gets the next sequence number.
  ASSERT_EQ(cadmus_udp_exchange(&client, &req, &reply), CADMUS_OK);
  responder.stop();
  ASSERT_EQ(responder.received.size(), 3u);
  EXPECT_EQ(responder.received[1], responder.received[0]);
  EXPECT_EQ(fwtest::parse_request(responder.received[1]).sequence, 7u);
  EXPECT_EQ(fwtest::parse_request(responder.received[2]).sequence, 8u);
  EXPECT_EQ(client.resends, 1u);
}

TEST_F(UdpLoopback, ClosedPortTimesOutRatherThanFailing) {
  // A port nobody listens on: ICMP "port unreachable" must read as no answer.
  uint16_t port = 0;
  {
    fwtest::UdpServer gone;
    port = gone.port();
  }
  open(port, 50, 1);
  cadmus_udp_request req = doc_request();
  EXPECT_EQ(cadmus_udp_exchange(&client, &req, &reply), CADMUS_E_TIMEOUT);
  EXPECT_EQ(client.resends, 1u);
}

TEST(UdpLoopbackOpen, UnknownHostFails) {
  cadmus_linux_udp sock{-1, -1};
  EXPECT_EQ(cadmus_linux_udp_open(&sock, "no-such-host.invalid", 5000), -1);
  EXPECT_EQ(sock.fd, -1);
}

}  // namespace
