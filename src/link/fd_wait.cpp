// ppoll-based waits with nanosecond deadlines on the monotonic clock.
#include "cadmus/link/fd_wait.hpp"

#include <poll.h>

#include <ctime>

namespace cadmus::link {
namespace {

timespec remaining(LinkClock::time_point until) noexcept {
  const auto left = until - LinkClock::now();
  if (left <= LinkClock::duration::zero()) return {0, 0};
  const auto ns = std::chrono::duration_cast<std::chrono::nanoseconds>(left).count();
  return {static_cast<time_t>(ns / 1'000'000'000), static_cast<long>(ns % 1'000'000'000)};
}

}  // namespace

LinkClock::time_point deadline_after(std::chrono::nanoseconds timeout) noexcept {
  constexpr std::chrono::nanoseconds day = std::chrono::hours(24);
  if (timeout < std::chrono::nanoseconds::zero()) timeout = std::chrono::nanoseconds::zero();
  if (timeout > day) timeout = day;
  return LinkClock::now() + std::chrono::duration_cast<LinkClock::duration>(timeout);
}

short wait_for(int fd, short events, LinkClock::time_point until) noexcept {
  pollfd p{fd, events, 0};
  const timespec t = remaining(until);
  if (::ppoll(&p, 1, &t, nullptr) <= 0) return 0;
  return p.revents;
}

void sleep_until(LinkClock::time_point until) noexcept {
  const timespec t = remaining(until);
  ::ppoll(nullptr, 0, &t, nullptr);
}

}  // namespace cadmus::link
