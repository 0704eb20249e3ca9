// Bounded waiting on a file descriptor against a monotonic deadline: the only clock the link
// reads, for its own timeouts (thesis section 1.3: simulated time never comes from here).
#pragma once

#include <chrono>

namespace cadmus::link {

using LinkClock = std::chrono::steady_clock;

// now + timeout, with negative timeouts taken as 0 and huge ones capped at a day so the
// addition cannot overflow.
[[nodiscard]] LinkClock::time_point deadline_after(std::chrono::nanoseconds timeout) noexcept;

// Waits until `fd` reports one of `events` (POLLIN, POLLOUT) or `until` passes, and returns
// the reported events (POLLHUP and POLLERR included), 0 on timeout or interruption.
[[nodiscard]] short wait_for(int fd, short events, LinkClock::time_point until) noexcept;

// Sleeps until `until` (returns early only on a signal).
void sleep_until(LinkClock::time_point until) noexcept;

}  // namespace cadmus::link
