// The UDP server: validates each datagram exactly, applies writes, holds the triggering
// request across a lockstep step, and answers retries from the stored reply.
#include "cadmus/link/udp_link.hpp"

#include <arpa/inet.h>
#include <poll.h>
#include <sys/socket.h>
#include <sys/time.h>

#include <algorithm>
#include <cerrno>
#include <cstring>

#include "cadmus/error.hpp"
#include "cadmus/link/fd_wait.hpp"

namespace cadmus::link {
namespace {

// Under a continuous stream a poll still ends at its deadline, after this many more datagrams.
constexpr int max_datagrams_past_deadline = 16;

// A setting that can never work, and a socket the system will not give.
[[noreturn]] void fail(const std::string& why) { throw Error(ErrorCode::invalid_argument, why); }
[[noreturn]] void fail_bind(const std::string& why) { throw Error(ErrorCode::bind, why); }

std::string endpoint(const UdpSettings& s) { return s.bind_address + ":" + std::to_string(s.port); }

sockaddr_in address_of(const UdpSettings& s) {
  if (s.port < 0 || s.port > 65535)
    fail("UDP port " + std::to_string(s.port) + " is outside 0..65535");
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_port = htons(static_cast<std::uint16_t>(s.port));
  if (::inet_pton(AF_INET, s.bind_address.c_str(), &a.sin_addr) != 1)
    fail("UDP bind address '" + s.bind_address + "' is not a numeric IPv4 address");
  return a;
}

void bind_or_explain(int fd, const sockaddr_in& a, const UdpSettings& s) {
  if (::bind(fd, reinterpret_cast<const sockaddr*>(&a), sizeof a) == 0) return;
  const int e = errno;
  if (e == EADDRINUSE)
    fail_bind("UDP port " + std::to_string(s.port) + " on " + s.bind_address + " is already in use");
  if (e == EADDRNOTAVAIL)
    fail_bind("UDP bind address '" + s.bind_address + "' is not an address of this machine");
  if (e == EACCES) fail_bind("UDP port " + std::to_string(s.port) + " needs privileges to bind");
  fail_bind("cannot bind UDP " + endpoint(s) + ": " + std::strerror(e));
}

bool same_peer(const sockaddr_in& a, const sockaddr_in& b) noexcept {
  return a.sin_addr.s_addr == b.sin_addr.s_addr && a.sin_port == b.sin_port;
}

}  // namespace

UdpLink::UdpLink(const UdpSettings& settings, RegisterMap& registers, bool lockstep)
    : registers_(registers), lockstep_(lockstep) {
  const sockaddr_in wanted = address_of(settings);
  require_lockstep_trigger(registers, lockstep, "UDP " + endpoint(settings));
  // Blocking, so that a wait is the receive itself (its timeout SO_RCVTIMEO): one system
  // call per datagram; a look without waiting asks MSG_DONTWAIT.
  UniqueFd fd(::socket(AF_INET, SOCK_DGRAM | SOCK_CLOEXEC, 0));
  if (!fd.valid()) fail_bind("cannot create a UDP socket: " + std::string(std::strerror(errno)));
  bind_or_explain(fd.get(), wanted, settings);
  sockaddr_in bound{};
  socklen_t length = sizeof bound;
  if (::getsockname(fd.get(), reinterpret_cast<sockaddr*>(&bound), &length) != 0)
    fail_bind("cannot read the bound UDP port: " + std::string(std::strerror(errno)));
  port_ = ntohs(bound.sin_port);
  description_ = "udp " + settings.bind_address + ":" + std::to_string(port_);
  fd_ = std::move(fd);
}

PollResult UdpLink::poll(std::chrono::nanoseconds timeout) noexcept {
  if (held_) return PollResult::step_requested;
  const auto until = deadline_after(timeout);
  int past_deadline = 0;
  for (;;) {
    // The wait is the receive: blocking up to the time left, or a look when none is.
    const auto left = until - LinkClock::now();
    bool wait = left > LinkClock::duration::zero();
    // Should the socket refuse its timeout, a receive could block past any deadline:
    // wait with poll instead and only look.
    if (wait && !set_receive_timeout(left)) {
      (void)wait_for(fd_.get(), POLLIN, until);
      wait = false;
    }
    sockaddr_in peer{};
    socklen_t peer_length = sizeof peer;
    // MSG_TRUNC makes the call return the datagram's real length even when it is longer
    // than the buffer, so an oversized datagram is recognised by its length.
    const ssize_t n = ::recvfrom(fd_.get(), rx_.data(), rx_.size(), MSG_TRUNC | (wait ? 0 : MSG_DONTWAIT),
                                 reinterpret_cast<sockaddr*>(&peer), &peer_length);
    if (n >= 0) {
      const auto length = static_cast<std::size_t>(n);
      if (handle(std::min(length, rx_.size()), length, peer)) return PollResult::step_requested;
      if (!wait && ++past_deadline > max_datagrams_past_deadline) return PollResult::idle;
      continue;
    }
    if (errno == EINTR) continue;
    // EAGAIN: nothing came within the timeout (rounded up to whole milliseconds, so the
    // deadline has passed). A pending socket error is consumed by this call: no spin.
    if (errno != EAGAIN && errno != EWOULDBLOCK) ++counters_.receive_errors;
    if (!wait || LinkClock::now() >= until) return PollResult::idle;
  }
}

// SO_RCVTIMEO in whole milliseconds, rounded up, set only when it changes: the
// executive waits in equal turns, so a lockstep cycle costs no setsockopt.
bool UdpLink::set_receive_timeout(LinkClock::duration left) noexcept {
  const auto ms = std::chrono::ceil<std::chrono::milliseconds>(left).count();
  if (ms == receive_timeout_ms_) return true;
  timeval tv{static_cast<time_t>(ms / 1000), static_cast<suseconds_t>(ms % 1000 * 1000)};
  if (::setsockopt(fd_.get(), SOL_SOCKET, SO_RCVTIMEO, &tv, sizeof tv) != 0) return false;
  receive_timeout_ms_ = ms;
  return true;
}

void UdpLink::stepped(std::uint64_t step_index) noexcept {
  step_index_ = step_index;
  registers_.clear_written();
  if (held_) answer_held();
}

void UdpLink::finish(int status) noexcept {
  status_ = status;
  if (held_) answer_held();  // its step never happens: the reply says why
}

// One received datagram; true when it triggered a step and is now held.
bool UdpLink::handle(std::size_t received, std::size_t length, const sockaddr_in& peer) noexcept {
  counters_.bytes_in += length;
  const auto request = udp_frame::parse_request(std::span(rx_.data(), received), length);
  if (!request) {
    ++counters_.malformed_datagrams;
    return false;
  }
  ++counters_.requests;
  counters_.writes += request->write_count();
  counters_.reads += request->reads.size();
  if (Answered* last = find_entry(peer); last != nullptr && last->sequence == request->sequence) {
    ++counters_.retries_answered;  // the reply was lost: same answer, no second step
    send(*last);
    return false;
  }
  if (status_ != status_running) {  // the run is over: report it, change nothing
    answer(*request, peer, refusable_writes(*request));
    return false;
  }
  bool any_accepted = false;
  const std::uint8_t refused = apply_writes(*request, any_accepted);
  if (lockstep_ && any_accepted && registers_.commands_complete()) {
    std::copy_n(rx_.data(), length, held_request_.data());
    held_length_ = length;
    held_peer_ = peer;
    held_refused_ = refused;
    held_ = true;
    ++counters_.steps_requested;
    return true;
  }
  answer(*request, peer, refused);
  return false;
}

std::uint8_t UdpLink::apply_writes(const udp_frame::Request& request, bool& any_accepted) noexcept {
  std::uint8_t refused = 0;
  for (std::size_t i = 0; i < request.write_count(); ++i) {
    if (registers_.write_raw(request.write_id(i), request.write_value(i)))
      any_accepted = true;
    else
      ++refused;
  }
  return refused;
}

std::uint8_t UdpLink::refusable_writes(const udp_frame::Request& request) const noexcept {
  std::uint8_t refused = 0;
  for (std::size_t i = 0; i < request.write_count(); ++i)
    if (!registers_.is_command(request.write_id(i))) ++refused;
  return refused;
}

// Takes the reads now, stores the reply for a possible retry and sends it.
void UdpLink::answer(const udp_frame::Request& request, const sockaddr_in& peer,
                     std::uint8_t refused_writes) noexcept {
  Answered& e = entry_for(peer);
  std::uint8_t refused = refused_writes;
  std::uint8_t* item = e.reply.data() + udp_frame::reply_header_bytes;
  for (const std::uint8_t id : request.reads) {
    if (!registers_.is_mapped(id)) ++refused;
    item[0] = id;
    udp_frame::put_u16(item + 1, registers_.read_raw(id));
    item += 3;
  }
  udp_frame::write_reply_header(
      e.reply, request.sequence, static_cast<std::uint32_t>(step_index_ & 0xFFFFFFFFu),
      static_cast<std::uint8_t>(status_), refused, static_cast<std::uint8_t>(request.reads.size()));
  e.sequence = request.sequence;
  e.length = udp_frame::reply_header_bytes + 3 * request.reads.size();
  e.valid = true;
  send(e);
}

void UdpLink::answer_held() noexcept {
  held_ = false;
  const auto request =
      udp_frame::parse_request(std::span(held_request_.data(), held_length_), held_length_);
  if (request) answer(*request, held_peer_, held_refused_);
}

UdpLink::Answered* UdpLink::find_entry(const sockaddr_in& peer) noexcept {
  for (Answered& e : answered_)
    if (e.valid && same_peer(e.peer, peer)) return &e;
  return nullptr;
}

// The peer's entry, or the least recently used one given over to it.
UdpLink::Answered& UdpLink::entry_for(const sockaddr_in& peer) noexcept {
  Answered* e = find_entry(peer);
  if (e == nullptr) {
    e = &*std::min_element(answered_.begin(), answered_.end(),
                           [](const Answered& a, const Answered& b) {
                             return a.valid != b.valid ? !a.valid : a.last_used < b.last_used;
                           });
    e->valid = false;
    e->peer = peer;
  }
  e->last_used = ++uses_;
  return *e;
}

void UdpLink::send(const Answered& entry) noexcept {
  const ssize_t n =
      ::sendto(fd_.get(), entry.reply.data(), entry.length, MSG_DONTWAIT | MSG_NOSIGNAL,
               reinterpret_cast<const sockaddr*>(&entry.peer), sizeof entry.peer);
  if (n == static_cast<ssize_t>(entry.length)) {
    ++counters_.replies;
    counters_.bytes_out += entry.length;
  } else {
    ++counters_.send_failures;
  }
}

std::unique_ptr<Link> open_udp(const UdpSettings& settings, RegisterMap& registers, bool lockstep) {
  return std::make_unique<UdpLink>(settings, registers, lockstep);
}

}  // namespace cadmus::link
