// Protoc16 client over a real pty pair with the Linux serial HAL: the client on the
// slave, a small simulator-side responder on the master, every wait bounded by poll.
#include <gtest/gtest.h>

#include <atomic>
#include <cerrno>
#include <thread>

#include "cadmus_fw/linux_serial.h"
#include "cadmus_fw/protoc16.h"
#include "fw_support.hpp"

namespace {

// Answers Protoc16 on the master until told to stop; at most 400 polls of 10 ms.
class Responder {
 public:
  explicit Responder(int master) : master_(master) {}
  void start() {
    thread_ = std::thread([this] { loop(); });
  }
  void stop() {
    stop_ = true;
    if (thread_.joinable()) thread_.join();
  }
  ~Responder() { stop(); }
  fwtest::Protoc16Responder protocol;

 private:
  void loop() {
    for (int i = 0; i < 400 && !stop_; ++i) {
      for (uint8_t byte : fwtest::read_some(master_, 10)) {
        int written = -1;
        const auto reply = protocol.feed(byte, &written);
        if (!reply.empty()) fwtest::write_all(master_, reply);
      }
    }
  }
  int master_;
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

class Protoc16Pty : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_EQ(cadmus_linux_serial_open(&port, pty.slave_path().c_str(), 115200, 'n', 1), 0)
        << pty.slave_path() << ": " << std::strerror(errno);
    link.hal = cadmus_linux_serial_hal(&port);
    link.reply_timeout_ms = 2000;  // generous: the responder is a thread on a loaded VM
  }
  void TearDown() override { cadmus_linux_serial_close(&port); }
  fwtest::PtyPair pty{false};  // cooked: the HAL must make it raw
  cadmus_linux_serial port{-1, {}, 0, 0};
  cadmus_p16 link{};
};

TEST_F(Protoc16Pty, WritesThenReadsBackEveryByteUnchanged) {
  Responder responder(pty.master());
  responder.protocol.regs[1] = 0x1234;
  responder.start();
  // Values full of bytes a cooked terminal would eat or change: CR, LF, XON, XOFF,
  // ^C, DEL, 0xFF.
  const uint16_t values[] = {0x0230, 0x0D0A, 0x1113, 0x037F, 0xFFFF, 0x0000};
  uint16_t got = 0;
  ASSERT_EQ(cadmus_p16_read(&link, 1, &got), CADMUS_OK);
  EXPECT_EQ(got, 0x1234);
  for (uint8_t reg = 0; reg < 6; ++reg)
    ASSERT_EQ(cadmus_p16_write(&link, reg + 10, values[reg]), CADMUS_OK);
  for (uint8_t reg = 0; reg < 6; ++reg) {
    ASSERT_EQ(cadmus_p16_read(&link, reg + 10, &got), CADMUS_OK);
    EXPECT_EQ(got, values[reg]) << "register " << reg + 10;
  }
  responder.stop();
  std::vector<uint8_t> expected{'b'};
  for (uint8_t reg = 0; reg < 6; ++reg) {
    expected.push_back(static_cast<uint8_t>('K' + reg));
    expected.push_back(static_cast<uint8_t>(values[reg] >> 8));
    expected.push_back(static_cast<uint8_t>(values[reg] & 0xFF));
  }
  for (uint8_t reg = 0; reg < 6; ++reg) expected.push_back(static_cast<uint8_t>('k' + reg));
  EXPECT_EQ(responder.protocol.received, expected);
}

TEST_F(Protoc16Pty, ProtocolDocumentExampleOnTheWire) {
  Responder responder(pty.master());
  responder.protocol.regs[1] = 0x1234;
  responder.start();
  uint16_t got = 0;
  ASSERT_EQ(cadmus_p16_write(&link, 0, 0x0230), CADMUS_OK);
  ASSERT_EQ(cadmus_p16_read(&link, 1, &got), CADMUS_OK);
  responder.stop();
  EXPECT_EQ(responder.protocol.received, (std::vector<uint8_t>{0x41, 0x02, 0x30, 0x62}));
  EXPECT_EQ(got, 0x1234);
  EXPECT_EQ(responder.protocol.regs[0], 0x0230);
}

TEST_F(Protoc16Pty, SilentSimulatorTimesOut) {
  link.reply_timeout_ms = 50;
  uint16_t got = 9;
  EXPECT_EQ(cadmus_p16_read(&link, 4, &got), CADMUS_E_TIMEOUT);
  EXPECT_EQ(got, 9);
  // The request byte did go out.
  EXPECT_EQ(fwtest::read_some(pty.master(), 1000), std::vector<uint8_t>{'e'});
}

TEST_F(Protoc16Pty, ParityAndStopBitOptionsAreAccepted) {
  cadmus_linux_serial other{-1, {}, 0, 0};
  ASSERT_EQ(cadmus_linux_serial_open(&other, pty.slave_path().c_str(), 9600, 'e', 2), 0)
      << std::strerror(errno);
  cadmus_linux_serial_close(&other);
  EXPECT_EQ(other.fd, -1);
}

TEST(Protoc16PtyOpen, BadArgumentsAndMissingDevicesFailWithErrno) {
  fwtest::PtyPair pty;
  cadmus_linux_serial port{-1, {}, 0, 0};
  EXPECT_EQ(cadmus_linux_serial_open(&port, pty.slave_path().c_str(), 12345, 'n', 1), -1);
  EXPECT_EQ(errno, EINVAL) << "12345 is not a termios baud rate";
  EXPECT_EQ(cadmus_linux_serial_open(&port, pty.slave_path().c_str(), 9600, 'x', 1), -1);
  EXPECT_EQ(errno, EINVAL);
  EXPECT_EQ(cadmus_linux_serial_open(&port, "/dev/cadmus-no-such-device", 9600, 'n', 1), -1);
  EXPECT_EQ(errno, ENOENT);
  EXPECT_EQ(port.fd, -1);
}

}  // namespace
