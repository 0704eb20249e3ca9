// Protoc16 client bytes over an in-memory serial HAL: exactly the thesis's listing B.8
// behaviour as docs/protocols.md writes it down.
#include <gtest/gtest.h>

#include <deque>
#include <vector>

#include "cadmus_fw/protoc16.h"

namespace {

struct MemoryLine {
  std::vector<uint8_t> sent;
  std::deque<uint8_t> incoming;
  std::vector<uint32_t> timeouts;  // the timeout of every getc call
  int put_error = 0;               // returned by putc when not 0
};

int memory_putc(void* ctx, uint8_t byte) {
  auto* line = static_cast<MemoryLine*>(ctx);
  if (line->put_error != 0) return line->put_error;
  line->sent.push_back(byte);
  return 0;
}

int memory_getc(void* ctx, uint8_t* byte, uint32_t timeout_ms) {
  auto* line = static_cast<MemoryLine*>(ctx);
  line->timeouts.push_back(timeout_ms);
  if (line->incoming.empty()) return CADMUS_E_TIMEOUT;
  *byte = line->incoming.front();
  line->incoming.pop_front();
  return 0;
}

class Protoc16Memory : public ::testing::Test {
 protected:
  MemoryLine line;
  cadmus_p16 link{{&line, memory_putc, memory_getc, nullptr}, 75};
};

// A HAL with the optional whole-command write: it records each call's bytes.
struct BlockLine {
  std::vector<std::vector<uint8_t>> writes;
  std::vector<uint8_t> single_bytes;
  int error = 0;
};

int block_putc(void* ctx, uint8_t byte) {
  static_cast<BlockLine*>(ctx)->single_bytes.push_back(byte);
  return 0;
}

int block_getc(void*, uint8_t*, uint32_t) { return CADMUS_E_TIMEOUT; }

int block_write(void* ctx, const uint8_t* buf, size_t n) {
  auto* line = static_cast<BlockLine*>(ctx);
  if (line->error != 0) return line->error;
  line->writes.emplace_back(buf, buf + n);
  return 0;
}

TEST(Protoc16Block, AWriteGoesOutAsOneCallWithTheSameBytes) {
  BlockLine line;
  const cadmus_p16 link{{&line, block_putc, block_getc, block_write}, 75};
  ASSERT_EQ(cadmus_p16_write(&link, 0, 0x0230), CADMUS_OK);
  ASSERT_EQ(line.writes.size(), 1u);
  EXPECT_EQ(line.writes[0], (std::vector<uint8_t>{0x41, 0x02, 0x30}));
  EXPECT_TRUE(line.single_bytes.empty());
  uint16_t value = 0;
  EXPECT_EQ(cadmus_p16_read(&link, 1, &value), CADMUS_E_TIMEOUT);
  EXPECT_EQ(line.single_bytes, (std::vector<uint8_t>{0x62})) << "a read's one byte uses putc";
  line.error = -5;
  EXPECT_EQ(cadmus_p16_write(&link, 2, 1), CADMUS_E_IO);
}

using Bytes = std::vector<uint8_t>;

TEST_F(Protoc16Memory, ReadSendsLowercaseLetterAndTakesHighByteFirst) {
  line.incoming = {0x12, 0x34};
  uint16_t value = 0;
  ASSERT_EQ(cadmus_p16_read(&link, 1, &value), CADMUS_OK);
  EXPECT_EQ(line.sent, Bytes{0x62});
  EXPECT_EQ(value, 0x1234);
  EXPECT_EQ(line.timeouts, (std::vector<uint32_t>{75, 75}));
}

TEST_F(Protoc16Memory, WriteSendsUppercaseLetterThenHighThenLow) {
  ASSERT_EQ(cadmus_p16_write(&link, 0, 0x0230), CADMUS_OK);
  EXPECT_EQ(line.sent, (Bytes{0x41, 0x02, 0x30}));
  EXPECT_TRUE(line.timeouts.empty()) << "a write waits for nothing";
}

TEST_F(Protoc16Memory, ProtocolDocumentExample) {
  // docs/protocols.md: write 0x0230 to register 0, then read register 1 = 0x1234.
  line.incoming = {0x12, 0x34};
  uint16_t value = 0;
  ASSERT_EQ(cadmus_p16_write(&link, 0, 0x0230), CADMUS_OK);
  ASSERT_EQ(cadmus_p16_read(&link, 1, &value), CADMUS_OK);
  EXPECT_EQ(line.sent, (Bytes{0x41, 0x02, 0x30, 0x62}));
  EXPECT_EQ(value, 0x1234);
}

TEST_F(Protoc16Memory, EveryRegisterHasItsLetter) {
  for (uint8_t reg = 0; reg < 26; ++reg) {
    line.sent.clear();
    line.incoming = {0x00, reg};
    uint16_t value = 0xFFFF;
    ASSERT_EQ(cadmus_p16_read(&link, reg, &value), CADMUS_OK);
    ASSERT_EQ(cadmus_p16_write(&link, reg, 0xA55A), CADMUS_OK);
    EXPECT_EQ(line.sent, (Bytes{static_cast<uint8_t>('a' + reg), static_cast<uint8_t>('A' + reg),
                                0xA5, 0x5A}));
    EXPECT_EQ(value, reg);
  }
}

TEST_F(Protoc16Memory, ValuesCoverTheWhole16Bits) {
  for (uint16_t v : {uint16_t{0x0000}, uint16_t{0x00FF}, uint16_t{0x8000}, uint16_t{0xFFFF}}) {
    line.incoming = {static_cast<uint8_t>(v >> 8), static_cast<uint8_t>(v & 0xFF)};
    uint16_t got = 0x1111;
    ASSERT_EQ(cadmus_p16_read(&link, 25, &got), CADMUS_OK);
    EXPECT_EQ(got, v);
  }
}

TEST_F(Protoc16Memory, RegisterBeyond25IsRefusedBeforeAnyByteIsSent) {
  uint16_t value = 7;
  EXPECT_EQ(cadmus_p16_read(&link, 26, &value), CADMUS_E_ARG);
  EXPECT_EQ(cadmus_p16_write(&link, 255, 1), CADMUS_E_ARG);
  EXPECT_TRUE(line.sent.empty());
  EXPECT_EQ(value, 7);
}

TEST_F(Protoc16Memory, MissingReplyBytesTimeOutAndLeaveTheValue) {
  uint16_t value = 7;
  EXPECT_EQ(cadmus_p16_read(&link, 3, &value), CADMUS_E_TIMEOUT);
  EXPECT_EQ(line.timeouts.size(), 1u) << "no second wait after the first timed out";
  line.incoming = {0x12};  // the low byte never comes
  EXPECT_EQ(cadmus_p16_read(&link, 3, &value), CADMUS_E_TIMEOUT);
  EXPECT_EQ(value, 7);
  EXPECT_EQ(line.sent, (Bytes{'d', 'd'}));
}

TEST_F(Protoc16Memory, HalErrorsBecomeTransportErrors) {
  line.put_error = -42;
  uint16_t value = 0;
  EXPECT_EQ(cadmus_p16_write(&link, 0, 1), CADMUS_E_IO);
  EXPECT_EQ(cadmus_p16_read(&link, 0, &value), CADMUS_E_IO);
  EXPECT_TRUE(line.timeouts.empty()) << "no wait for a reply to a request never sent";
}

TEST(Protoc16Status, EveryCodeHasADescription) {
  for (int code = CADMUS_E_MISMATCH; code <= CADMUS_OK; ++code)
    EXPECT_STRNE(cadmus_status_text(code), "unknown status") << code;
  EXPECT_STREQ(cadmus_status_text(-100), "unknown status");
}

}  // namespace
