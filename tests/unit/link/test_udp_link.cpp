// The UDP framing over real sockets on 127.0.0.1: the protocol document's example byte for
// byte, every kind of malformed or truncated datagram counted and left unanswered, random
// datagrams survived, the lockstep ordering guarantee, retries answered without a second
// step, refusals, the status after the run, and the errors reported before the run.
#include <gtest/gtest.h>

#include <random>
#include <string>

#include "cadmus/error.hpp"
#include "cadmus/link/udp_link.hpp"
#include "test_link_support.hpp"

namespace {

using namespace cadmus::link;
using namespace cadmus::link::test;

const UdpSettings ephemeral{"127.0.0.1", 0};

RegisterMap example_map() {
  return RegisterMap({{0, "torque", Direction::command, Encoding::unsigned_offset, 512, 0.0625},
                      {1, "angle", Direction::sensor, Encoding::counter},
                      {2, "count", Direction::sensor, Encoding::counter}});
}

TEST(UdpLink, AnswersTheProtocolDocumentsExample) {
  RegisterMap map = example_map();
  map.set_sensor(1, 0x1234);
  map.set_sensor(2, 0x0005);
  UdpLink link(ephemeral, map, false);
  link.stepped(42);  // 42 steps simulated so far
  UdpClient client;
  client.send(link.bound_port(), {0x43, 0x44, 0x01, 0x01, 0x00, 0x00, 0x00, 0x07, 0x01, 0x02, 0x00,
                                  0x02, 0x30, 0x01, 0x02});
  const auto reply = udp_reply(client, pump_of(link));
  ASSERT_TRUE(reply);
  EXPECT_EQ(*reply, (Bytes{0x43, 0x44, 0x01, 0x81, 0x00, 0x00, 0x00, 0x07, 0x00, 0x00, 0x00,
                           0x2a, 0x00, 0x00, 0x02, 0x01, 0x12, 0x34, 0x02, 0x00, 0x05}));
  EXPECT_EQ(map.command_value(0), 3.0);
  const Link::Counters c = link.counters();
  EXPECT_EQ(c.requests, 1u);
  EXPECT_EQ(c.replies, 1u);
  EXPECT_EQ(c.writes, 1u);
  EXPECT_EQ(c.reads, 2u);
  EXPECT_EQ(c.bytes_in, 15u);
  EXPECT_EQ(c.bytes_out, 21u);
}

TEST(UdpLink, BindsAnEphemeralPortAndDescribesIt) {
  RegisterMap map = example_map();
  UdpLink link(ephemeral, map, false);
  EXPECT_NE(link.bound_port(), 0);
  EXPECT_EQ(link.describe(), "udp 127.0.0.1:" + std::to_string(link.bound_port()));
  const std::unique_ptr<Link> through_interface = open_udp(ephemeral, map, true);
  EXPECT_NE(through_interface->port(), 0);
  EXPECT_NE(through_interface->port(), link.port());
  EXPECT_EQ(through_interface->describe(),
            "udp 127.0.0.1:" + std::to_string(through_interface->port()));
}

// Malformed datagrams get no answer: the first reply the client sees is the one to the
// well-formed request sent after them.
void expect_only_the_good_request_answered(UdpLink& link, const UdpClient& client,
                                           std::uint32_t sequence) {
  client.send(link.bound_port(), udp_request(sequence, {}, {1}));
  const auto reply = udp_reply(client, pump_of(link));
  ASSERT_TRUE(reply);
  EXPECT_EQ(reply_sequence(*reply), sequence);
  for (int i = 0; i < 5; ++i) link.poll(1ms);
  EXPECT_FALSE(client.receive_now()) << "nothing else was answered";
}

TEST(UdpLink, CountsMalformedDatagramsAndLeavesThemUnanswered) {
  RegisterMap map = example_map();
  UdpLink link(ephemeral, map, false);
  UdpClient client;
  const Bytes good = udp_request(5, {{0, 0x0230}}, {1, 2});
  std::vector<Bytes> bad;
  Bytes b = good;
  b[0] = 0x44;  // magic
  bad.push_back(b);
  b = good;
  b[1] = 0x43;
  bad.push_back(b);
  b = good;
  b[2] = 2;  // version
  bad.push_back(b);
  b = good;
  b[3] = 0x81;  // a reply is not a request
  bad.push_back(b);
  b = good;
  b[8] = 2;  // W disagrees with the length
  bad.push_back(b);
  b = good;
  b[9] = 3;  // R disagrees with the length
  bad.push_back(b);
  b = good;
  b.push_back(1);  // one byte too many
  bad.push_back(b);
  Bytes many = udp_request(6, std::vector<Write>(27, Write{0, 0}), {});  // W = 27 > 26
  bad.push_back(many);
  many = udp_request(6, {}, std::vector<std::uint8_t>(27, 1));  // R = 27 > 26
  bad.push_back(many);
  bad.push_back(Bytes(3000, 0x43));  // longer than the receive buffer
  for (const Bytes& d : bad) client.send(link.bound_port(), d);
  expect_only_the_good_request_answered(link, client, 77);
  EXPECT_EQ(link.counters().malformed_datagrams, bad.size());
  EXPECT_EQ(link.counters().requests, 1u);
  EXPECT_EQ(map.command_value(0), 0.0) << "no write of a malformed request was applied";
}

TEST(UdpLink, CountsEveryTruncationOfARequest) {
  RegisterMap map = example_map();
  UdpLink link(ephemeral, map, false);
  UdpClient client;
  const Bytes good = udp_request(9, {{0, 0x0230}, {1, 5}}, {1, 2, 20});
  for (std::size_t n = 0; n < good.size(); ++n)
    client.send(link.bound_port(), Bytes(good.begin(), good.begin() + static_cast<long>(n)));
  expect_only_the_good_request_answered(link, client, 10);
  EXPECT_EQ(link.counters().malformed_datagrams, good.size());
  EXPECT_EQ(map.command_value(0), 0.0);
}

TEST(UdpLink, SurvivesRandomDatagrams) {
  RegisterMap map = example_map();
  map.set_sensor(1, 0x4242);
  UdpLink link(ephemeral, map, true);
  UdpClient client;
  std::mt19937 random(20100601);
  std::uniform_int_distribution<int> byte(0, 255), length(0, 130);
  const int count = 300;
  for (int i = 0; i < count; ++i) {
    Bytes d(static_cast<std::size_t>(length(random)));
    for (auto& x : d) x = static_cast<std::uint8_t>(byte(random));
    if (i % 2 == 0 && d.size() >= 4) {  // a valid header with a random body, to get past magic
      d[0] = 0x43, d[1] = 0x44, d[2] = 0x01, d[3] = 0x01;
    }
    client.send(link.bound_port(), d);
    if (i % 50 == 0) link.poll(0ms);  // keep the socket's receive queue from overflowing
  }
  expect_only_the_good_request_answered(link, client, 1234);
  EXPECT_EQ(link.counters().malformed_datagrams, static_cast<std::uint64_t>(count));
  EXPECT_EQ(link.counters().steps_requested, 0u);
}

// One datagram with every command and the sensor read is one controller cycle; its reply
// carries the sensor after the step the commands caused.
TEST(UdpLink, LockstepReplyCarriesThePostStepValues) {
  RegisterMap map = example_map();
  UdpLink link(ephemeral, map, true);
  StepCounter exec{link, map, 1};
  UdpClient client;
  for (std::uint32_t k = 1; k <= 20; ++k) {
    client.send(link.bound_port(), udp_request(100 + k, {{0, static_cast<std::uint16_t>(k)}}, {1}));
    const auto reply = udp_reply(client, [&](auto t) { exec.pump(t); });
    ASSERT_TRUE(reply) << k;
    EXPECT_EQ(reply_sequence(*reply), 100 + k);
    EXPECT_EQ(reply_step(*reply), k);
    EXPECT_EQ(reply_value(*reply, 0), k) << "the sensor after step " << k;
    EXPECT_EQ(reply_status(*reply), 0);
  }
  EXPECT_EQ(exec.steps, 20u);
}

// A request that does not complete the set is answered at once, with pre-step values.
TEST(UdpLink, LockstepRequestWithoutTheFullSetIsAnsweredAtOnce) {
  RegisterMap map({{0, "a", Direction::command, Encoding::signed_scaled},
                   {1, "b", Direction::command, Encoding::signed_scaled},
                   {2, "y", Direction::sensor, Encoding::counter}});
  UdpLink link(ephemeral, map, true);
  StepCounter exec{link, map, 2};
  UdpClient client;
  client.send(link.bound_port(), udp_request(1, {{0, 1}}, {2}));
  auto reply = udp_reply(client, [&](auto t) { exec.pump(t); });
  ASSERT_TRUE(reply);
  EXPECT_EQ(reply_value(*reply, 0), 0);
  EXPECT_EQ(exec.steps, 0u);
  client.send(link.bound_port(), udp_request(2, {{1, 1}}, {2}));
  reply = udp_reply(client, [&](auto t) { exec.pump(t); });
  ASSERT_TRUE(reply);
  EXPECT_EQ(reply_value(*reply, 0), 1);
  EXPECT_EQ(exec.steps, 1u);
}

// The datagram behind the triggering one stays in the socket until the step is done.
TEST(UdpLink, HoldsTheTriggeringRequestAndLeavesTheRestQueued) {
  RegisterMap map = example_map();
  UdpLink link(ephemeral, map, true);
  UdpClient client;
  client.send(link.bound_port(), udp_request(1, {{0, 1}}, {1}));
  client.send(link.bound_port(), udp_request(2, {{0, 2}}, {1}));
  PollResult r = PollResult::idle;
  for (int i = 0; i < 500 && r != PollResult::step_requested; ++i) r = link.poll(2ms);
  ASSERT_EQ(r, PollResult::step_requested);
  EXPECT_EQ(link.poll(1ms), PollResult::step_requested);
  EXPECT_EQ(link.counters().requests, 1u);
  EXPECT_FALSE(client.receive_now()) << "the reply waits for the step";
  map.set_sensor(1, 11);
  link.stepped(1);
  auto reply = udp_reply(client, [](auto) {});
  ASSERT_TRUE(reply);
  EXPECT_EQ(reply_sequence(*reply), 1u);
  EXPECT_EQ(reply_value(*reply, 0), 11);
  r = PollResult::idle;
  for (int i = 0; i < 500 && r != PollResult::step_requested; ++i) r = link.poll(2ms);
  ASSERT_EQ(r, PollResult::step_requested);
  EXPECT_EQ(link.counters().requests, 2u);
  map.set_sensor(1, 22);
  link.stepped(2);
  reply = udp_reply(client, [](auto) {});
  ASSERT_TRUE(reply);
  EXPECT_EQ(reply_sequence(*reply), 2u);
  EXPECT_EQ(reply_step(*reply), 2u);
  EXPECT_EQ(reply_value(*reply, 0), 22);
}

// A lost reply makes the controller send the same request again: it gets the same answer,
// and the plant does not take a second step nor see the writes again.
TEST(UdpLink, AnswersARetryFromTheStoredReplyWithoutStepping) {
  RegisterMap map = example_map();
  UdpLink link(ephemeral, map, true);
  StepCounter exec{link, map, 1};
  UdpClient client;
  const auto pump = [&](auto t) { exec.pump(t); };
  client.send(link.bound_port(), udp_request(9, {{0, 600}}, {1, 2}));
  const auto first = udp_reply(client, pump);
  ASSERT_TRUE(first);
  client.send(link.bound_port(), udp_request(9, {{0, 700}}, {1, 2}));
  const auto retry = udp_reply(client, pump);
  ASSERT_TRUE(retry);
  EXPECT_EQ(*retry, *first);
  EXPECT_EQ(exec.steps, 1u);
  EXPECT_EQ(map.peek_raw(0), 600) << "the retry's writes were not applied";
  EXPECT_EQ(link.counters().retries_answered, 1u);
  client.send(link.bound_port(), udp_request(10, {{0, 700}}, {1}));
  const auto next = udp_reply(client, pump);
  ASSERT_TRUE(next);
  EXPECT_EQ(reply_step(*next), 2u);
  EXPECT_EQ(map.peek_raw(0), 700);
}

// Each controller's last reply is its own: one peer's sequence does not answer another's.
TEST(UdpLink, KeepsRetriesApartPerPeer) {
  RegisterMap map = example_map();
  UdpLink link(ephemeral, map, false);
  UdpClient one, two;
  map.set_sensor(1, 1);
  one.send(link.bound_port(), udp_request(5, {}, {1}));
  const auto a = udp_reply(one, pump_of(link));
  map.set_sensor(1, 2);
  two.send(link.bound_port(), udp_request(5, {}, {1}));
  const auto b = udp_reply(two, pump_of(link));
  ASSERT_TRUE(a && b);
  EXPECT_EQ(reply_value(*a, 0), 1);
  EXPECT_EQ(reply_value(*b, 0), 2) << "a new request from another peer, not a retry";
  one.send(link.bound_port(), udp_request(5, {}, {1}));
  const auto again = udp_reply(one, pump_of(link));
  ASSERT_TRUE(again);
  EXPECT_EQ(*again, *a);
  EXPECT_EQ(link.counters().retries_answered, 1u);
}

TEST(UdpLink, CountsRefusedWritesAndReadsInTheReply) {
  RegisterMap map = example_map();
  map.set_sensor(1, 0x0101);
  UdpLink link(ephemeral, map, false);
  UdpClient client;
  client.send(link.bound_port(), udp_request(3, {{1, 5}, {30, 5}, {0, 0x0230}}, {9, 1, 200}));
  const auto reply = udp_reply(client, pump_of(link));
  ASSERT_TRUE(reply);
  EXPECT_EQ(reply_refused(*reply), 4) << "sensor write, unmapped write, two unmapped reads";
  EXPECT_EQ(reply.value().at(14), 3);
  EXPECT_EQ(reply.value().at(15), 9);
  EXPECT_EQ(reply_value(*reply, 0), 0);
  EXPECT_EQ(reply_value(*reply, 1), 0x0101);
  EXPECT_EQ(reply.value().at(21), 200);
  EXPECT_EQ(reply_value(*reply, 2), 0);
  EXPECT_EQ(map.peek_raw(1), 0x0101);
  EXPECT_EQ(map.command_value(0), 3.0);
  EXPECT_EQ(map.counters().refused_writes, 2u);
  EXPECT_EQ(map.counters().unmapped_reads, 2u);
}

TEST(UdpLink, ReportsTheEndOfTheRunAndAppliesNoMoreWrites) {
  for (const int status : {status_finished, status_stalled}) {
    RegisterMap map = example_map();
    map.set_sensor(1, 0x0033);
    UdpLink link(ephemeral, map, true);
    UdpClient client;
    link.stepped(17);
    link.finish(status);
    client.send(link.bound_port(), udp_request(1, {{0, 0x0230}, {1, 0}}, {1}));
    const auto reply = udp_reply(client, pump_of(link));
    ASSERT_TRUE(reply);
    EXPECT_EQ(reply_status(*reply), status);
    EXPECT_EQ(reply_step(*reply), 17u);
    EXPECT_EQ(reply_refused(*reply), 1) << "the sensor write would have been refused";
    EXPECT_EQ(reply_value(*reply, 0), 0x0033);
    EXPECT_EQ(map.command_value(0), 0.0) << "the run is over: no writes";
    EXPECT_EQ(link.counters().steps_requested, 0u);
  }
}

// The run may end while a step is held (the executive stops instead of stepping): the held
// request is answered with the final status.
TEST(UdpLink, AnswersAHeldRequestWhenTheRunEnds) {
  RegisterMap map = example_map();
  UdpLink link(ephemeral, map, true);
  UdpClient client;
  client.send(link.bound_port(), udp_request(4, {{0, 1}}, {1}));
  PollResult r = PollResult::idle;
  for (int i = 0; i < 500 && r != PollResult::step_requested; ++i) r = link.poll(2ms);
  ASSERT_EQ(r, PollResult::step_requested);
  link.finish(status_stalled);
  const auto reply = udp_reply(client, pump_of(link));
  ASSERT_TRUE(reply);
  EXPECT_EQ(reply_sequence(*reply), 4u);
  EXPECT_EQ(reply_status(*reply), status_stalled);
  EXPECT_EQ(link.poll(1ms), PollResult::idle);
}

void expect_refused(const UdpSettings& s, RegisterMap& map, bool lockstep,
                    const std::string& fragment, cadmus::ErrorCode code = cadmus::ErrorCode::invalid_argument) {
  expect_open_refused([&] { UdpLink link(s, map, lockstep); }, fragment, code);
}

TEST(UdpLink, RefusesAPortInUseAndBadAddresses) {
  RegisterMap map = example_map();
  RegisterMap sensors_only({{0, "y", Direction::sensor, Encoding::counter}});
  UdpLink first(ephemeral, map, false);
  const int port = first.bound_port();
  expect_refused({"127.0.0.1", port}, map, false,
                 "UDP port " + std::to_string(port) + " on 127.0.0.1 is already in use", cadmus::ErrorCode::bind);
  expect_refused({"300.1.2.3", 5600}, map, false,
                 "UDP bind address '300.1.2.3' is not a numeric IPv4 address");
  expect_refused({"localhost", 5600}, map, false, "'localhost' is not a numeric IPv4 address");
  expect_refused({"192.0.2.1", 0}, map, false,
                 "UDP bind address '192.0.2.1' is not an address of this machine", cadmus::ErrorCode::bind);
  expect_refused({"127.0.0.1", 70000}, map, false, "UDP port 70000 is outside 0..65535");
  expect_refused({"127.0.0.1", -1}, map, false, "UDP port -1 is outside 0..65535");
  expect_refused(ephemeral, sensors_only, true, "lockstep needs at least one command register");
}

}  // namespace
