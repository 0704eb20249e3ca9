// Protoc16 over a real pty pair: the protocol document's example byte for byte, garbage and
// truncated writes counted and survived, random line noise checked against an independent
// model of the protocol, the lockstep ordering guarantee, back-pressure when the controller
// does not read, hang-up, and every error a serial link reports before the run.
#include <gtest/gtest.h>

#include <array>
#include <random>
#include <string>

#include "cadmus/error.hpp"
#include "cadmus/link/serial_link.hpp"
#include "test_link_support.hpp"

namespace {

using namespace cadmus::link;
using namespace cadmus::link::test;

SerialSettings settings_for(const PtyPair& pty) {
  SerialSettings s;
  s.device = pty.slave_path();
  return s;
}

TEST(SerialLink, AnswersTheProtocolDocumentsExample) {
  PtyPair pty;
  RegisterMap map({{0, "torque", Direction::command, Encoding::unsigned_offset, 512, 0.0625},
                   {1, "angle", Direction::sensor, Encoding::counter}});
  map.set_sensor(1, 0x1234);
  SerialLink link(settings_for(pty), map, false);
  const Bytes reply = serial_exchange(pty, pump_of(link), {0x41, 0x02, 0x30, 0x62}, 2);
  EXPECT_EQ(reply, (Bytes{0x12, 0x34}));
  EXPECT_EQ(map.command_value(0), 3.0);
  const Link::Counters c = link.counters();
  EXPECT_EQ(c.bytes_in, 4u);
  EXPECT_EQ(c.bytes_out, 2u);
  EXPECT_EQ(c.reads, 1u);
  EXPECT_EQ(c.writes, 1u);
  EXPECT_EQ(c.requests, 2u);
  EXPECT_EQ(c.replies, 1u);
  EXPECT_EQ(c.garbage_bytes, 0u);
  EXPECT_EQ(c.steps_requested, 0u) << "not in lockstep";
}

TEST(SerialLink, DescribesTheLine) {
  PtyPair pty;
  RegisterMap map({});
  SerialSettings s = settings_for(pty);
  EXPECT_EQ(SerialLink(s, map, false).describe(), "serial " + pty.slave_path() + " 115200 8N1");
  EXPECT_EQ(SerialLink(s, map, false).port(), 0) << "a serial line has no port";
  s.baud = 9600;
  s.parity = 'e';
  s.data_bits = 7;
  s.stop_bits = 2;
  EXPECT_EQ(SerialLink(s, map, false).describe(), "serial " + pty.slave_path() + " 9600 7E2");
  s.parity = 'O';
  s.baud = 4000000;
  EXPECT_EQ(open_serial_protoc16(s, map, false)->describe(),
            "serial " + pty.slave_path() + " 4000000 7O2");
}

// Every byte that is neither 'a'..'z' nor 'A'..'Z' where a command is due is skipped.
TEST(SerialLink, CountsAndSkipsGarbage) {
  PtyPair pty;
  RegisterMap map({{2, "s", Direction::sensor, Encoding::counter}});
  map.set_sensor(2, 0xCAFE);
  SerialLink link(settings_for(pty), map, false);
  Bytes noise;
  for (int b = 0; b < 256; ++b) {
    const bool letter = (b >= 'a' && b <= 'z') || (b >= 'A' && b <= 'Z');
    if (!letter) noise.push_back(static_cast<std::uint8_t>(b));
  }
  noise.push_back('c');
  EXPECT_EQ(serial_exchange(pty, pump_of(link), noise, 2), (Bytes{0xCA, 0xFE}));
  EXPECT_EQ(link.counters().garbage_bytes, 256u - 52u);
  EXPECT_EQ(link.counters().reads, 1u);
}

// Unmapped reads get 0x0000 (the protocol has no error reply); writes to a sensor or an
// unmapped register are ignored; both are counted by the map.
TEST(SerialLink, AnswersUnmappedReadsWithZeroAndIgnoresRefusedWrites) {
  PtyPair pty;
  RegisterMap map({{0, "u", Direction::command, Encoding::signed_scaled},
                   {1, "y", Direction::sensor, Encoding::counter}});
  map.set_sensor(1, 0x0102);
  SerialLink link(settings_for(pty), map, true);
  StepCounter exec{link, map, 1};
  const Bytes reply = serial_exchange(
      pty, [&](auto t) { exec.pump(t); }, {'B', 0x00, 0x05, 'Z', 0xFF, 0xFF, 'z', 'b'}, 4);
  EXPECT_EQ(reply, (Bytes{0x00, 0x00, 0x01, 0x02}));
  EXPECT_EQ(exec.steps, 0u) << "refused writes never complete the command set";
  EXPECT_EQ(map.counters().refused_writes, 2u);
  EXPECT_EQ(map.counters().unmapped_reads, 1u);
  EXPECT_EQ(link.counters().writes, 2u);
  EXPECT_EQ(link.counters().reads, 2u);
}

// A write missing value bytes is dropped once the line has been quiet for the inter-byte
// timeout; the bytes after it are then read as commands again.
TEST(SerialLink, DropsTruncatedWritesAndCarriesOn) {
  PtyPair pty;
  RegisterMap map({{0, "u", Direction::command, Encoding::unsigned_offset, 0, 1},
                   {1, "y", Direction::sensor, Encoding::counter}});
  map.set_sensor(1, 0x0BAD);
  SerialSettings s = settings_for(pty);
  s.inter_byte_timeout = 20ms;
  SerialLink link(s, map, false);
  const Bytes partial_writes[] = {{'A', 0x02}, {'A'}};
  std::uint64_t expected_truncated = 0;
  for (const Bytes& partial : partial_writes) {
    serial_exchange(pty, pump_of(link), partial, 0);
    ++expected_truncated;
    for (int i = 0; i < 1000 && link.counters().truncated_writes < expected_truncated; ++i)
      link.poll(5ms);
    EXPECT_EQ(link.counters().truncated_writes, expected_truncated);
    EXPECT_EQ(serial_exchange(pty, pump_of(link), {'b'}, 2), (Bytes{0x0B, 0xAD}))
        << "the read after a dropped write is answered, not taken as a value byte";
  }
  EXPECT_EQ(map.command_value(0), 0.0) << "no truncated write reached the register";
  serial_exchange(pty, pump_of(link), {'A', 0x01, 0x02}, 0);
  for (int i = 0; i < 1000 && map.counters().writes < 1; ++i) link.poll(2ms);
  EXPECT_EQ(map.command_value(0), 0x0102);
}

// With a timeout far longer than the test, bytes of one write that arrive in separate
// pieces, with polls in between, form one write.
TEST(SerialLink, KeepsAWriteWhoseBytesArriveInPieces) {
  PtyPair pty;
  RegisterMap map({{0, "u", Direction::command, Encoding::unsigned_offset, 0, 1}});
  SerialSettings s = settings_for(pty);
  s.inter_byte_timeout = std::chrono::seconds(30);
  SerialLink link(s, map, false);
  for (const Bytes& piece : {Bytes{'A'}, Bytes{0x12}, Bytes{0x34}}) {
    serial_exchange(pty, pump_of(link), piece, 0);
    for (int i = 0; i < 5; ++i) link.poll(1ms);
  }
  for (int i = 0; i < 1000 && map.counters().writes < 1; ++i) link.poll(2ms);
  EXPECT_EQ(map.command_value(0), 0x1234);
  EXPECT_EQ(link.counters().truncated_writes, 0u);
}

// The controller writes every command then reads the sensor; the read must see the plant
// after the step those writes caused, even when many cycles arrive in one burst, because
// the link stops consuming input at the step.
TEST(SerialLink, LockstepReadAfterWritesSeesThePostStepValue) {
  PtyPair pty;
  RegisterMap map({{0, "az", Direction::command, Encoding::unsigned_offset, 512, 0.0625},
                   {1, "el", Direction::command, Encoding::unsigned_offset, 512, 0.0625},
                   {2, "steps", Direction::sensor, Encoding::counter}});
  SerialLink link(settings_for(pty), map, true);
  StepCounter exec{link, map, 2};
  const int cycles = 50;
  Bytes burst;
  for (int k = 0; k < cycles; ++k) {
    const std::uint8_t v = static_cast<std::uint8_t>(k);
    burst.insert(burst.end(), {'A', 0x02, v, 'c', 'B', 0x02, v, 'c'});
  }
  const Bytes reply = serial_exchange(
      pty, [&](auto t) { exec.pump(t); }, burst, 4 * cycles);
  ASSERT_EQ(reply.size(), 4u * cycles);
  for (int k = 0; k < cycles; ++k) {
    const auto at = static_cast<std::size_t>(4 * k);
    EXPECT_EQ(reply[at] << 8 | reply[at + 1], k)
        << "a read before the set is complete, cycle " << k;
    EXPECT_EQ(reply[at + 2] << 8 | reply[at + 3], k + 1) << "the read after the step, cycle " << k;
  }
  EXPECT_EQ(exec.steps, static_cast<std::uint64_t>(cycles));
  EXPECT_EQ(link.counters().steps_requested, static_cast<std::uint64_t>(cycles));
}

// Until the executive calls stepped(), poll keeps reporting the step and reads nothing.
TEST(SerialLink, HoldsInputUntilStepped) {
  PtyPair pty;
  RegisterMap map({{0, "u", Direction::command, Encoding::signed_scaled},
                   {1, "y", Direction::sensor, Encoding::counter}});
  SerialLink link(settings_for(pty), map, true);
  const Bytes burst = {'A', 0x00, 0x01, 'b', 'b'};
  std::size_t sent = 0;
  for (int i = 0; i < 100 && sent < burst.size(); ++i)
    sent += pty.write_some(burst.data() + sent, burst.size() - sent);
  PollResult r = PollResult::idle;
  for (int i = 0; i < 500 && r != PollResult::step_requested; ++i) r = link.poll(2ms);
  ASSERT_EQ(r, PollResult::step_requested);
  for (int i = 0; i < 3; ++i) EXPECT_EQ(link.poll(1ms), PollResult::step_requested);
  EXPECT_EQ(link.counters().reads, 0u);
  map.set_sensor(1, 7);
  link.stepped(1);
  Bytes got;
  for (int i = 0; i < 500 && got.size() < 4; ++i) {
    EXPECT_EQ(link.poll(2ms), PollResult::idle);
    pty.read_available(got);
  }
  EXPECT_EQ(got, (Bytes{0x00, 0x07, 0x00, 0x07}));
  EXPECT_EQ(link.counters().steps_requested, 1u);
}

// An independent model of Protoc16 as docs/protocols.md states it, run over the same bytes,
// predicts every reply byte and count.
struct Protoc16Model {
  std::array<std::uint16_t, 26> value{};
  std::array<bool, 26> mapped{}, command{};
  Bytes replies;
  std::uint64_t garbage = 0, reads = 0, writes = 0, refused = 0, unmapped = 0;
  int state = 0, id = 0;
  std::uint8_t high = 0;

  void feed(std::uint8_t b) {
    if (state == 1) {
      high = b;
      state = 2;
    } else if (state == 2) {
      state = 0;
      ++writes;
      if (command[id])
        value[id] = static_cast<std::uint16_t>(high << 8 | b);
      else
        ++refused;
    } else if (b >= 'a' && b <= 'z') {
      ++reads;
      const int r = b - 'a';
      if (!mapped[r]) ++unmapped;
      const std::uint16_t v = mapped[r] ? value[r] : 0;
      replies.push_back(static_cast<std::uint8_t>(v >> 8));
      replies.push_back(static_cast<std::uint8_t>(v & 0xFF));
    } else if (b >= 'A' && b <= 'Z') {
      id = b - 'A';
      state = 1;
    } else {
      ++garbage;
    }
  }
};

TEST(SerialLink, SurvivesRandomLineNoise) {
  PtyPair pty;
  RegisterMap map({{0, "u", Direction::command, Encoding::unsigned_offset, 512, 1},
                   {1, "v", Direction::command, Encoding::signed_scaled},
                   {2, "y", Direction::sensor, Encoding::counter},
                   {3, "f", Direction::sensor, Encoding::float32}});
  map.set_sensor(2, 0xBEEF);
  map.set_sensor(3, 2.5);
  SerialSettings s = settings_for(pty);
  s.inter_byte_timeout = std::chrono::seconds(30);  // noise, not slowness, is under test
  SerialLink link(s, map, false);
  Protoc16Model model;
  for (int r : {0, 1, 2, 3, 4}) model.mapped[r] = true;
  model.command[0] = model.command[1] = true;
  model.value = {512, 0, 0xBEEF, 0x4020, 0x0000};  // 2.5f is 0x40200000

  std::mt19937 random(20100601);
  std::uniform_int_distribution<int> byte(0, 255);
  Bytes stream;
  for (int i = 0; i < 4000; ++i) stream.push_back(static_cast<std::uint8_t>(byte(random)));
  // Two zero bytes finish any write the noise left open; then a read that must be right.
  stream.insert(stream.end(), {0x00, 0x00, 'c', 'd', 'e'});
  for (const std::uint8_t b : stream) model.feed(b);

  const Bytes got = serial_exchange(pty, pump_of(link), stream, model.replies.size(), 5000);
  ASSERT_EQ(got.size(), model.replies.size());
  EXPECT_EQ(got, model.replies);
  EXPECT_EQ(Bytes(got.end() - 6, got.end()), (Bytes{0xBE, 0xEF, 0x40, 0x20, 0x00, 0x00}));
  const Link::Counters c = link.counters();
  EXPECT_EQ(c.bytes_in, stream.size());
  EXPECT_EQ(c.garbage_bytes, model.garbage);
  EXPECT_EQ(c.reads, model.reads);
  EXPECT_EQ(c.writes, model.writes);
  EXPECT_EQ(c.truncated_writes, 0u);
  EXPECT_EQ(c.garbage_bytes + c.reads + 3 * c.writes, c.bytes_in) << "every byte accounted for";
  EXPECT_EQ(map.counters().refused_writes, model.refused);
  EXPECT_EQ(map.counters().unmapped_reads, model.unmapped);
  EXPECT_EQ(map.peek_raw(0), model.value[0]);
  EXPECT_EQ(map.peek_raw(1), model.value[1]);
}

// A controller that sends reads without taking the replies fills every buffer on the way;
// the link then stops taking input instead of dropping replies, and delivers them all once
// the controller reads again.
TEST(SerialLink, PausesInputWhileRepliesCannotGoOut) {
  PtyPair pty;
  RegisterMap map({{0, "y", Direction::sensor, Encoding::counter}});
  map.set_sensor(0, 0x1357);
  SerialLink link(settings_for(pty), map, false);
  const std::size_t reads = 100'000;  // 200 kB of replies, beyond the pty's buffering
  const Bytes requests(reads, 'a');
  std::size_t sent = 0;
  for (int round = 0; round < 300 && sent < requests.size(); ++round) {
    sent += pty.write_some(requests.data() + sent, requests.size() - sent);
    link.poll(1ms);
  }
  EXPECT_LT(sent, requests.size()) << "the input side should have filled up";
  EXPECT_GE(link.counters().output_stalls, 1u);
  Bytes got;
  for (int round = 0; round < 20000 && got.size() < 2 * reads; ++round) {
    if (sent < requests.size())
      sent += pty.write_some(requests.data() + sent, requests.size() - sent);
    link.poll(1ms);
    pty.read_available(got);
  }
  ASSERT_EQ(got.size(), 2 * reads);
  std::size_t wrong = 0;
  for (std::size_t i = 0; i < got.size(); i += 2) wrong += got[i] != 0x13 || got[i + 1] != 0x57;
  EXPECT_EQ(wrong, 0u);
  EXPECT_EQ(link.counters().replies, reads);
  EXPECT_EQ(link.counters().bytes_out, 2 * reads);
  EXPECT_EQ(link.counters().send_failures, 0u);
}

TEST(SerialLink, IgnoresInputAfterFinish) {
  PtyPair pty;
  RegisterMap map({{0, "y", Direction::sensor, Encoding::counter}});
  SerialLink link(settings_for(pty), map, false);
  link.finish(status_finished);
  const Bytes got = serial_exchange(pty, pump_of(link), {'a', 'a', 'a'}, 0);
  for (int i = 0; i < 500 && link.counters().ignored_after_finish < 3; ++i) link.poll(2ms);
  Bytes late = got;
  pty.read_available(late);
  EXPECT_TRUE(late.empty());
  EXPECT_EQ(link.counters().ignored_after_finish, 3u);
  EXPECT_EQ(link.counters().reads, 0u);
}

TEST(SerialLink, SurvivesTheControllerHangingUp) {
  PtyPair pty;
  RegisterMap map({{0, "y", Direction::sensor, Encoding::counter}});
  SerialLink link(settings_for(pty), map, false);
  EXPECT_EQ(serial_exchange(pty, pump_of(link), {'a'}, 2), (Bytes{0, 0}));
  pty.close_master();
  for (int i = 0; i < 5; ++i) EXPECT_EQ(link.poll(5ms), PollResult::idle);
  EXPECT_EQ(link.counters().hangups, 1u) << "one hang-up, counted once";
}

void expect_refused(const SerialSettings& s, bool lockstep, RegisterMap& map,
                    const std::string& fragment, cadmus::ErrorCode code = cadmus::ErrorCode::invalid_argument) {
  expect_open_refused([&] { SerialLink link(s, map, lockstep); }, fragment, code);
}

TEST(SerialLink, RefusesBadSettingsBeforeTheRun) {
  PtyPair pty;
  RegisterMap map({{0, "u", Direction::command, Encoding::signed_scaled}});
  RegisterMap sensors_only({{0, "y", Direction::sensor, Encoding::counter}});
  const SerialSettings good = settings_for(pty);
  SerialSettings s = good;
  s.device = "/dev/cadmus-no-such-tty";
  expect_refused(s, false, map, "serial device '/dev/cadmus-no-such-tty': no such device",
                 cadmus::ErrorCode::link_open);
  s.device = "/dev/null";
  expect_refused(s, false, map, "serial device '/dev/null': not a serial device",
                 cadmus::ErrorCode::link_open);
  s.device = "";
  expect_refused(s, false, map, "serial device path is empty");
  s = good;
  s.baud = 12345;
  expect_refused(s, false, map, "baud rate 12345 is not supported; supported: 50, 75, 110");
  expect_refused(s, false, map, "115200, 230400");
  s = good;
  s.parity = 'X';
  expect_refused(s, false, map, "parity 'X' is not N, E or O");
  s = good;
  s.data_bits = 6;
  expect_refused(s, false, map, "6 data bits");
  s = good;
  s.stop_bits = 3;
  expect_refused(s, false, map, "3 stop bits");
  s = good;
  s.inter_byte_timeout = 0ms;
  expect_refused(s, false, map, "inter-byte timeout must be positive");
  expect_refused(good, true, sensors_only, "lockstep needs at least one command register");
  EXPECT_NO_THROW(SerialLink(good, sensors_only, false));
}

// Two links on one line would split the controller's bytes between them.
TEST(SerialLink, RefusesADeviceAlreadyInUse) {
  PtyPair pty;
  RegisterMap map({{0, "u", Direction::command, Encoding::signed_scaled}});
  SerialLink first(settings_for(pty), map, false);
  expect_refused(settings_for(pty), false, map, "serial device '" + pty.slave_path() + "': busy",
                 cadmus::ErrorCode::link_open);
  {
    auto again = [&] { SerialLink second(settings_for(pty), map, false); };
    EXPECT_THROW(again(), cadmus::Error);
  }
}

TEST(SerialLink, ReleasesTheDeviceWhenClosed) {
  PtyPair pty;
  RegisterMap map({{0, "u", Direction::command, Encoding::signed_scaled}});
  { SerialLink first(settings_for(pty), map, false); }
  EXPECT_NO_THROW(SerialLink(settings_for(pty), map, false));
}

// The run command creates a pty for a controller process and serves on the master side.
TEST(SerialLink, ServesOnABorrowedPtyMaster) {
  PtyPair pty;
  RegisterMap map({{0, "u", Direction::command, Encoding::signed_scaled},
                   {1, "steps", Direction::sensor, Encoding::counter}});
  SerialSettings s;
  s.device = "pty";
  {
    SerialLink link(pty.master(), s, map, true);
    EXPECT_EQ(link.describe(), "serial pty " + pty.slave_path() + " 115200 8N1");
    StepCounter exec{link, map, 1};
    const auto pump = [&](auto t) { exec.pump(t); };
    for (std::uint64_t session = 1; session <= 2; ++session) {  // the controller comes back
      {
        // The first session leaves a write half sent when it closes its end.
        const Bytes cycle = session == 1 ? Bytes{'A', 0x00, 0x01, 'b', 'A', 0x00}
                                         : Bytes{'b', 'A', 0x00, 0x01, 'b'};
        const Bytes expected = session == 1 ? Bytes{0x00, 0x01} : Bytes{0x00, 0x01, 0x00, 0x02};
        SlaveEnd controller(pty.slave_path());
        EXPECT_EQ(serial_exchange(controller, pump, cycle, expected.size()), expected)
            << "session " << session;
      }
      for (int i = 0; i < 200 && link.counters().hangups < session; ++i) link.poll(2ms);
      EXPECT_EQ(link.counters().hangups, session) << "each close is one hang-up";
    }
    EXPECT_EQ(link.counters().truncated_writes, 1u) << "the write cut off by the hang-up";
    EXPECT_EQ(exec.steps, 2u);
  }
  EXPECT_NE(::fcntl(pty.master(), F_GETFD), -1) << "the borrowed descriptor stays open";
  RegisterMap other({});
  expect_open_refused([&] { SerialLink l(-1, s, other, false); }, "descriptor -1 is not open");
  const int not_a_terminal = ::open("/dev/null", O_RDWR | O_CLOEXEC);
  expect_open_refused([&] { SerialLink l(not_a_terminal, s, other, false); },
                      "descriptor " + std::to_string(not_a_terminal) + " is not a terminal");
  ::close(not_a_terminal);
}

TEST(SerialLink, ListsTheSupportedBaudRates) {
  const std::vector<int> rates = SerialLink::supported_baud_rates();
  ASSERT_FALSE(rates.empty());
  EXPECT_EQ(rates.front(), 50);
  EXPECT_EQ(rates.back(), 4000000);
  EXPECT_NE(std::find(rates.begin(), rates.end(), 115200), rates.end());
}

}  // namespace
