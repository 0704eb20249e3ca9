// The UDP exchange over a scripted in-memory HAL: resends repeat the request's bytes and
// sequence number, stale and malformed replies are skipped, attempts are bounded.
#include <gtest/gtest.h>

#include <functional>
#include <vector>

#include "cadmus_fw/udp_client.h"
#include "fw_support.hpp"

namespace {

using Bytes = std::vector<uint8_t>;

// Each recv call asks script(n, sent) for a datagram (nullopt = timeout); n counts calls.
struct ScriptedSocket {
  std::vector<Bytes> sent;
  std::function<std::optional<Bytes>(int, const std::vector<Bytes>&)> script;
  int recv_calls = 0;
  int send_error = 0;
  int recv_error = 0;
};

int scripted_send(void* ctx, const uint8_t* buf, size_t n) {
  auto* s = static_cast<ScriptedSocket*>(ctx);
  if (s->send_error != 0) return s->send_error;
  s->sent.emplace_back(buf, buf + n);
  return static_cast<int>(n);
}

int scripted_recv(void* ctx, uint8_t* buf, size_t cap, uint32_t /*timeout_ms*/) {
  auto* s = static_cast<ScriptedSocket*>(ctx);
  if (s->recv_error != 0) return s->recv_error;
  const auto d = s->script(s->recv_calls++, s->sent);
  if (!d) return CADMUS_E_TIMEOUT;
  const size_t n = std::min(cap, d->size());
  std::copy(d->begin(), d->begin() + static_cast<long>(n), buf);
  return static_cast<int>(n);
}

// The simulator's answer to the last request sent: register r holds 0x0100 + r.
Bytes answer(const std::vector<Bytes>& sent, uint32_t sequence_delta = 0) {
  const fwtest::Request r = fwtest::parse_request(sent.back());
  std::array<uint16_t, 26> regs{};
  for (uint16_t i = 0; i < 26; ++i) regs[i] = static_cast<uint16_t>(0x0100 + i);
  return fwtest::build_reply(r.sequence + sequence_delta, 5, 0, 0, r.reads, regs);
}

class UdpClient : public ::testing::Test {
 protected:
  void SetUp() override {
    cadmus_udp_client_init(&client, {&socket, scripted_send, scripted_recv}, 100, 3, 40);
    req.n_writes = 1;
    req.writes[0] = {0, 0x0230};
    req.n_reads = 2;
    req.reads[0] = 1;
    req.reads[1] = 2;
  }
  ScriptedSocket socket;
  cadmus_udp_client client{};
  cadmus_udp_request req{};
  cadmus_udp_reply reply{};
};

TEST_F(UdpClient, FirstReplyCompletesTheExchange) {
  socket.script = [](int, const std::vector<Bytes>& sent) { return answer(sent); };
  ASSERT_EQ(cadmus_udp_exchange(&client, &req, &reply), CADMUS_OK);
  EXPECT_EQ(req.sequence, 40u);
  EXPECT_EQ(socket.sent.size(), 1u);
  EXPECT_EQ(reply.step_index, 5u);
  EXPECT_EQ(reply.reads[1].value, 0x0102);
  EXPECT_EQ(client.resends, 0u);
}

TEST_F(UdpClient, ResendsKeepTheSequenceNumberAndTheBytes) {
  socket.script = [](int call, const std::vector<Bytes>& sent) -> std::optional<Bytes> {
    if (call < 2) return std::nullopt;  // two lost replies
    return answer(sent);
  };
  ASSERT_EQ(cadmus_udp_exchange(&client, &req, &reply), CADMUS_OK);
  ASSERT_EQ(socket.sent.size(), 3u);
  EXPECT_EQ(socket.sent[1], socket.sent[0]);
  EXPECT_EQ(socket.sent[2], socket.sent[0]);
  EXPECT_EQ(fwtest::parse_request(socket.sent[2]).sequence, 40u);
  EXPECT_EQ(client.resends, 2u);
  EXPECT_EQ(reply.sequence, 40u);
}

TEST_F(UdpClient, GivesUpAfterTheLastRetry) {
  socket.script = [](int, const std::vector<Bytes>&) -> std::optional<Bytes> {
    return std::nullopt;
  };
  EXPECT_EQ(cadmus_udp_exchange(&client, &req, &reply), CADMUS_E_TIMEOUT);
  EXPECT_EQ(socket.sent.size(), 4u) << "the first attempt and 3 retries";
  EXPECT_EQ(socket.recv_calls, 4);
}

TEST_F(UdpClient, NextExchangeTakesTheNextSequenceNumber) {
  socket.script = [](int, const std::vector<Bytes>& sent) { return answer(sent); };
  ASSERT_EQ(cadmus_udp_exchange(&client, &req, &reply), CADMUS_OK);
  ASSERT_EQ(cadmus_udp_exchange(&client, &req, &reply), CADMUS_OK);
  EXPECT_EQ(fwtest::parse_request(socket.sent[0]).sequence, 40u);
  EXPECT_EQ(fwtest::parse_request(socket.sent[1]).sequence, 41u);
}

TEST_F(UdpClient, SequenceZeroIsNeverSent) {
  socket.script = [](int, const std::vector<Bytes>& sent) { return answer(sent); };
  cadmus_udp_client_init(&client, {&socket, scripted_send, scripted_recv}, 100, 0, 0xFFFFFFFFu);
  ASSERT_EQ(cadmus_udp_exchange(&client, &req, &reply), CADMUS_OK);
  ASSERT_EQ(cadmus_udp_exchange(&client, &req, &reply), CADMUS_OK);
  EXPECT_EQ(fwtest::parse_request(socket.sent[0]).sequence, 0xFFFFFFFFu);
  EXPECT_EQ(fwtest::parse_request(socket.sent[1]).sequence, 1u) << "the wrap skips 0";
  cadmus_udp_client_init(&client, {&socket, scripted_send, scripted_recv}, 100, 0, 0);
  EXPECT_EQ(client.next_sequence, 1u);
}

TEST_F(UdpClient, StaleReplyIsSkippedWithoutResending) {
  // The late reply to the previous request arrives first, then the right one.
  socket.script = [](int call, const std::vector<Bytes>& sent) {
    return call == 0 ? answer(sent, static_cast<uint32_t>(-1)) : answer(sent);
  };
  ASSERT_EQ(cadmus_udp_exchange(&client, &req, &reply), CADMUS_OK);
  EXPECT_EQ(socket.sent.size(), 1u);
  EXPECT_EQ(client.discarded, 1u);
  EXPECT_EQ(reply.sequence, 40u);
}

TEST_F(UdpClient, EndlessGarbageEndsTheAttemptAndResends) {
  // CADMUS_UDP_MAX_DISCARDS + 1 unusable datagrams end the first attempt.
  constexpr int garbage = static_cast<int>(CADMUS_UDP_MAX_DISCARDS) + 1;
  socket.script = [](int call, const std::vector<Bytes>& sent) {
    return call < garbage ? Bytes{0x00, 0x01, 0x02} : answer(sent);
  };
  ASSERT_EQ(cadmus_udp_exchange(&client, &req, &reply), CADMUS_OK);
  EXPECT_EQ(socket.sent.size(), 2u);
  EXPECT_EQ(socket.sent[1], socket.sent[0]);
  EXPECT_EQ(client.discarded, static_cast<uint32_t>(garbage));
  EXPECT_EQ(client.resends, 1u);
}

TEST_F(UdpClient, OverlongReplyIsNotTakenForAGoodOne) {
  socket.script = [](int call, const std::vector<Bytes>& sent) {
    Bytes d = answer(sent);
    if (call == 0) d.resize(CADMUS_UDP_REPLY_MAX + 40, 0);  // cut to the buffer by the HAL
    return d;
  };
  ASSERT_EQ(cadmus_udp_exchange(&client, &req, &reply), CADMUS_OK);
  EXPECT_EQ(client.discarded, 1u);
}

TEST_F(UdpClient, TransportErrorsEndTheExchange) {
  socket.script = [](int, const std::vector<Bytes>& sent) { return answer(sent); };
  socket.send_error = -7;
  EXPECT_EQ(cadmus_udp_exchange(&client, &req, &reply), CADMUS_E_IO);
  socket.send_error = 0;
  socket.recv_error = -7;
  EXPECT_EQ(cadmus_udp_exchange(&client, &req, &reply), CADMUS_E_IO);
  EXPECT_EQ(socket.sent.size(), 1u);
}

TEST_F(UdpClient, UnencodableRequestSendsNothing) {
  req.reads[0] = 30;
  EXPECT_EQ(cadmus_udp_exchange(&client, &req, &reply), CADMUS_E_ARG);
  EXPECT_TRUE(socket.sent.empty());
}

}  // namespace
