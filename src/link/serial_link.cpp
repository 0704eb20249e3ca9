// Protoc16 over termios: exclusive raw open, non-blocking I/O bounded by ppoll, input held
// across lockstep steps, replies queued when the line cannot take them at once.
#include "cadmus/link/serial_link.hpp"

#include <fcntl.h>
#include <linux/serial.h>
#include <poll.h>
#include <sys/file.h>
#include <sys/ioctl.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstdlib>
#include <cstring>

#include "cadmus/error.hpp"

namespace cadmus::link {
namespace {

struct BaudRate {
  int rate;
  speed_t code;
};

constexpr BaudRate baud_rates[] = {
    {50, B50},           {75, B75},           {110, B110},         {134, B134},
    {150, B150},         {200, B200},         {300, B300},         {600, B600},
    {1200, B1200},       {1800, B1800},       {2400, B2400},       {4800, B4800},
    {9600, B9600},       {19200, B19200},     {38400, B38400},     {57600, B57600},
    {115200, B115200},   {230400, B230400},   {460800, B460800},   {500000, B500000},
    {576000, B576000},   {921600, B921600},   {1000000, B1000000}, {1152000, B1152000},
    {1500000, B1500000}, {2000000, B2000000}, {2500000, B2500000}, {3000000, B3000000},
    {3500000, B3500000}, {4000000, B4000000},
};

// Under a continuous stream a poll still ends at its deadline, after this many more reads.
constexpr int max_reads_past_deadline = 4;
// How often a hung-up line is looked at again.
constexpr std::chrono::milliseconds hangup_recheck(10);

// A setting that can never work, and a device that cannot be opened as asked.
[[noreturn]] void fail(const SerialSettings& s, const std::string& why) {
  throw Error(ErrorCode::invalid_argument, "serial device '" + s.device + "': " + why);
}
[[noreturn]] void fail_open(const SerialSettings& s, const std::string& why) {
  throw Error(ErrorCode::link_open, "serial device '" + s.device + "': " + why);
}

speed_t baud_code(const SerialSettings& s) {
  for (const BaudRate& b : baud_rates)
    if (b.rate == s.baud) return b.code;
  std::string list;
  for (const BaudRate& b : baud_rates) list += (list.empty() ? "" : ", ") + std::to_string(b.rate);
  fail(s, "baud rate " + std::to_string(s.baud) + " is not supported; supported: " + list);
}

char parity_letter(const SerialSettings& s) {
  const char p = static_cast<char>(std::toupper(static_cast<unsigned char>(s.parity)));
  if (p != 'N' && p != 'E' && p != 'O')
    fail(s, std::string("parity '") + s.parity + "' is not N, E or O");
  return p;
}

void check_settings(const SerialSettings& s) {
  if (s.device.empty()) throw Error(ErrorCode::invalid_argument, "serial device path is empty");
  if (s.data_bits != 7 && s.data_bits != 8)
    fail(s, std::to_string(s.data_bits) + " data bits: only 7 or 8 are supported");
  if (s.stop_bits != 1 && s.stop_bits != 2)
    fail(s, std::to_string(s.stop_bits) + " stop bits: only 1 or 2 are supported");
  if (s.inter_byte_timeout <= std::chrono::nanoseconds::zero())
    fail(s, "the inter-byte timeout must be positive");
}

void check_all(const SerialSettings& s, const RegisterMap& registers, bool lockstep) {
  check_settings(s);
  baud_code(s);
  parity_letter(s);
  require_lockstep_trigger(registers, lockstep, "serial device '" + s.device + "'");
}

int open_device(const SerialSettings& s) {
  const int fd = ::open(s.device.c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK | O_CLOEXEC);
  if (fd >= 0) return fd;
  const int e = errno;
  if (e == ENOENT) fail_open(s, "no such device");
  if (e == EBUSY) fail_open(s, "busy: another program has it open exclusively");
  if (e == EACCES) fail_open(s, "permission denied (is the user in the dialout group?)");
  fail_open(s, std::string("cannot open: ") + std::strerror(e));
}

// flock catches a second opener even when it is root, whom TIOCEXCL does not stop.
void claim_exclusively(const SerialSettings& s, int fd) {
  if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
    if (errno == EWOULDBLOCK) fail_open(s, "busy: another program has it open");
    fail_open(s, std::string("cannot lock: ") + std::strerror(errno));
  }
  if (::ioctl(fd, TIOCEXCL) != 0) fail_open(s, std::string("cannot claim: ") + std::strerror(errno));
}

termios raw_settings(const SerialSettings& s, termios t) {
  ::cfmakeraw(&t);
  t.c_cflag &= ~static_cast<tcflag_t>(CSIZE | PARENB | PARODD | CSTOPB | CRTSCTS);
  t.c_cflag |= CLOCAL | CREAD | (s.data_bits == 7 ? CS7 : CS8);
  const char p = parity_letter(s);
  if (p != 'N') {
    t.c_cflag |= PARENB | (p == 'O' ? PARODD : 0);
    // A byte with a parity error is discarded by the driver; the write it belonged to
    // then times out and is counted as truncated.
    t.c_iflag |= INPCK | IGNPAR;
  }
  if (s.stop_bits == 2) t.c_cflag |= CSTOPB;
  // VMIN 1 with O_NONBLOCK: a read with no data fails with EAGAIN, and 0 means hang-up.
  t.c_cc[VMIN] = 1;
  t.c_cc[VTIME] = 0;
  const speed_t code = baud_code(s);
  ::cfsetispeed(&t, code);
  ::cfsetospeed(&t, code);
  return t;
}

void configure(const SerialSettings& s, int fd, termios& saved) {
  if (::tcgetattr(fd, &saved) != 0)
    fail_open(s, std::string("cannot read the line settings: ") + std::strerror(errno));
  const termios wanted = raw_settings(s, saved);
  if (::tcsetattr(fd, TCSANOW, &wanted) != 0)
    fail_open(s, std::string("cannot apply the line settings: ") + std::strerror(errno));
  termios got{};
  // tcsetattr succeeds when any part of the request was applied; a driver that cannot do
  // the rate leaves another one in place.
  if (::tcgetattr(fd, &got) != 0 || ::cfgetospeed(&got) != ::cfgetospeed(&wanted))
    fail_open(s, "the device does not accept " + std::to_string(s.baud) + " baud");
  ::tcflush(fd, TCIOFLUSH);  // bytes from before the run belong to no request of this run
}

// USB-serial adapters hold received bytes up to 16 ms before passing them on, a whole
// sampling period for thesis 4.3.4's controllers; ask the driver not to. Best effort: a pty
// or a plain UART has no such setting, and the link works without it.
void request_low_latency(int fd) noexcept {
  serial_struct serial{};
  if (::ioctl(fd, TIOCGSERIAL, &serial) != 0) return;
  serial.flags |= ASYNC_LOW_LATENCY;
  (void)::ioctl(fd, TIOCSSERIAL, &serial);
}

std::string describe_line(const SerialSettings& s, const std::string& device) {
  const char p = static_cast<char>(std::toupper(static_cast<unsigned char>(s.parity)));
  return "serial " + device + " " + std::to_string(s.baud) + " " + std::to_string(s.data_bits) + p +
         std::to_string(s.stop_bits);
}

}  // namespace

SerialLink::SerialLink(const SerialSettings& settings, RegisterMap& registers, bool lockstep)
    : inter_byte_timeout_(settings.inter_byte_timeout),
      registers_(registers),
      server_(registers, lockstep) {
  check_all(settings, registers, lockstep);
  owned_ = UniqueFd(open_device(settings));
  if (::isatty(owned_.get()) == 0) fail_open(settings, "not a serial device (a terminal was expected)");
  claim_exclusively(settings, owned_.get());
  configure(settings, owned_.get(), saved_);
  request_low_latency(owned_.get());
  description_ = describe_line(settings, settings.device);
  fd_ = owned_.get();
}

SerialLink::SerialLink(int borrowed_fd, const SerialSettings& settings, RegisterMap& registers,
                       bool lockstep)
    : inter_byte_timeout_(settings.inter_byte_timeout),
      registers_(registers),
      server_(registers, lockstep) {
  check_all(settings, registers, lockstep);
  const int flags = ::fcntl(borrowed_fd, F_GETFL);
  if (flags < 0) fail(settings, "descriptor " + std::to_string(borrowed_fd) + " is not open");
  if (::isatty(borrowed_fd) == 0)
    fail(settings, "descriptor " + std::to_string(borrowed_fd) + " is not a terminal");
  if (::fcntl(borrowed_fd, F_SETFL, flags | O_NONBLOCK) != 0)
    fail(settings, std::string("cannot make the descriptor non-blocking: ") + std::strerror(errno));
  configure(settings, borrowed_fd, saved_);
  char slave[128];
  const bool pty = ::ptsname_r(borrowed_fd, slave, sizeof slave) == 0;
  description_ = describe_line(settings, pty ? "pty " + std::string(slave) : settings.device);
  fd_ = borrowed_fd;
}

// A borrowed descriptor is left alone: its owner may already have closed it, and the number
// may belong to something else by now. An owned one is restored and closed (owned_'s
// destructor, after this body), which also releases the flock.
SerialLink::~SerialLink() {
  if (!owned_.valid()) return;
  ::tcsetattr(fd_, TCSANOW, &saved_);
  ::ioctl(fd_, TIOCNXCL);
}

std::vector<int> SerialLink::supported_baud_rates() {
  std::vector<int> rates;
  for (const BaudRate& b : baud_rates) rates.push_back(b.rate);
  return rates;
}

PollResult SerialLink::poll(std::chrono::nanoseconds timeout) noexcept {
  if (step_pending_) return PollResult::step_requested;
  const auto until = deadline_after(timeout);
  int reads_past_deadline = 0;
  for (;;) {
    if (process_buffered()) {
      flush_output();
      return PollResult::step_requested;
    }
    flush_output();  // an answer goes out at once, not after a wait for room
    const auto now = LinkClock::now();
    // A write is dropped only when the line is seen empty after its deadline: bytes that
    // waited in the kernel while the executive was busy stepping still count as on time.
    const bool overdue = server_.mid_write() && now >= partial_deadline_;
    // After a read that left the kernel's buffer empty, wait rather than look again: the
    // look would be a read that finds nothing, every cycle. Only a real look may find a
    // write overdue, and a poll that may not wait must look.
    const bool look = !line_drained_ || overdue || now >= until;
    const Input got = look ? read_input() : Input::empty;
    if (got == Input::got_bytes) {
      if (now >= until && ++reads_past_deadline > max_reads_past_deadline) return PollResult::idle;
      continue;
    }
    if (got == Input::empty && overdue) server_.drop_partial_write();
    if (now >= until) return PollResult::idle;
    if (got == Input::hung_up) {
      // Waiting on the descriptor would return at once and spin; look again shortly, as
      // the other end may come back (a controller reopening its pty).
      sleep_until(std::min(until, now + hangup_recheck));
      continue;
    }
    wait(now, until);
    line_drained_ = false;  // woken by input (or the deadline): look
  }
}

void SerialLink::stepped(std::uint64_t /*step_index*/) noexcept {
  step_pending_ = false;
  registers_.clear_written();
}

void SerialLink::finish(int /*status*/) noexcept {
  finished_ = true;
  step_pending_ = false;
  server_.reset();
  counters_.ignored_after_finish += in_end_ - in_begin_;
  in_begin_ = in_end_ = 0;
}

Link::Counters SerialLink::counters() const noexcept {
  Counters c = counters_;
  const Protoc16Server::Counters& p = server_.counters();
  c.garbage_bytes = p.garbage_bytes;
  c.truncated_writes = p.truncated_writes;
  c.reads = p.reads;
  c.writes = p.writes;
  c.requests = p.reads + p.writes;
  c.replies = p.reads;
  return c;
}

// Feeds the held input to the protocol; true when it requested a step.
bool SerialLink::process_buffered() noexcept {
  if (in_begin_ == in_end_) return false;
  if (finished_) {
    counters_.ignored_after_finish += in_end_ - in_begin_;
    in_begin_ = in_end_ = 0;
    return false;
  }
  if (out_begin_ > 0) {  // replies are short; keep the unsent ones at the front
    std::memmove(out_.data(), out_.data() + out_begin_, out_end_ - out_begin_);
    out_end_ -= out_begin_;
    out_begin_ = 0;
  }
  const Protoc16Server::Result r =
      server_.feed(std::span(in_.data() + in_begin_, in_end_ - in_begin_),
                   std::span(out_.data() + out_end_, out_.size() - out_end_));
  in_begin_ += r.consumed;
  out_end_ += r.produced;
  if (in_begin_ == in_end_) in_begin_ = in_end_ = 0;
  const bool blocked = !r.step_requested && in_begin_ != in_end_;
  if (blocked && !output_blocked_) ++counters_.output_stalls;
  output_blocked_ = blocked;
  if (r.consumed > 0 && server_.mid_write())
    partial_deadline_ = LinkClock::now() + inter_byte_timeout_;
  if (!r.step_requested) return false;
  step_pending_ = true;
  ++counters_.steps_requested;
  return true;
}

SerialLink::Input SerialLink::read_input() noexcept {
  if (in_begin_ > 0 && in_end_ == in_.size()) {
    std::memmove(in_.data(), in_.data() + in_begin_, in_end_ - in_begin_);
    in_end_ -= in_begin_;
    in_begin_ = 0;
  }
  if (in_end_ == in_.size()) return Input::no_room;
  const std::size_t room = in_.size() - in_end_;
  const ssize_t n = ::read(fd_, in_.data() + in_end_, room);
  line_drained_ = n >= 0 && static_cast<std::size_t>(n) < room;  // less than asked: nothing left
  if (n > 0) {
    in_end_ += static_cast<std::size_t>(n);
    counters_.bytes_in += static_cast<std::uint64_t>(n);
    hung_up_ = false;
    return Input::got_bytes;
  }
  if (n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK || errno == EINTR)) {
    line_drained_ = errno != EINTR;
    hung_up_ = false;  // the line is up again, merely quiet
    return Input::empty;
  }
  if (n == 0 || errno == EIO) {
    note_hangup();
    return Input::hung_up;
  }
  ++counters_.receive_errors;
  return Input::hung_up;  // an unknown failure: do not spin on it
}

void SerialLink::flush_output() noexcept {
  while (out_begin_ < out_end_) {
    const ssize_t n = ::write(fd_, out_.data() + out_begin_, out_end_ - out_begin_);
    if (n > 0) {
      out_begin_ += static_cast<std::size_t>(n);
      counters_.bytes_out += static_cast<std::uint64_t>(n);
    } else if (n < 0 && errno == EINTR) {
      continue;
    } else if (n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK)) {
      break;  // the line is full: the rest goes on a later POLLOUT
    } else {
      counters_.send_failures += out_end_ - out_begin_;  // the line is gone
      out_begin_ = out_end_;
    }
  }
  if (out_begin_ == out_end_) out_begin_ = out_end_ = 0;
}

void SerialLink::wait(LinkClock::time_point now, LinkClock::time_point until) noexcept {
  short events = output_blocked_ ? POLLOUT : POLLIN;
  if (out_begin_ < out_end_) events |= POLLOUT;
  auto wake = until;
  if (server_.mid_write() && partial_deadline_ > now && partial_deadline_ < until)
    wake = partial_deadline_;
  const short got = wait_for(fd_, events, wake);
  if ((got & (POLLHUP | POLLERR | POLLNVAL)) != 0 && (got & POLLIN) == 0) {
    note_hangup();
    sleep_until(std::min(until, LinkClock::now() + hangup_recheck));
  }
}

// A write cut off by the hang-up can never be completed by the same controller; left
// open, it would swallow the first bytes of the next session.
void SerialLink::note_hangup() noexcept {
  if (hung_up_) return;
  hung_up_ = true;
  ++counters_.hangups;
  server_.drop_partial_write();
}

std::unique_ptr<Link> open_serial_protoc16(const SerialSettings& settings, RegisterMap& registers,
                                           bool lockstep) {
  return std::make_unique<SerialLink>(settings, registers, lockstep);
}

std::unique_ptr<Link> open_serial_protoc16_fd(int fd, const SerialSettings& settings,
                                              RegisterMap& registers, bool lockstep) {
  return std::make_unique<SerialLink>(fd, settings, registers, lockstep);
}

}  // namespace cadmus::link
