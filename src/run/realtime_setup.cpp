#include "realtime_setup.hpp"

#include <pthread.h>
#include <sched.h>
#include <sys/mman.h>

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdint>
#include <cstring>

namespace cadmus::run {

IdleLatencyHold::~IdleLatencyHold() {
  if (fd_ >= 0) close(fd_);
}

RealtimePreparation prepare_realtime(const scenario::ClockSpec& clock) {
  RealtimePreparation out;
  auto& warnings = out.warnings;
  const bool timed = clock.mode == scenario::ClockMode::realtime || clock.mode == scenario::ClockMode::scaled;
  if (!timed) return out;
  int idle_error = 0;
  if (const int fd = open("/dev/cpu_dma_latency", O_WRONLY | O_CLOEXEC); fd >= 0) {
    const std::int32_t zero = 0;
    if (write(fd, &zero, sizeof zero) == static_cast<ssize_t>(sizeof zero)) {
      out.idle_hold = IdleLatencyHold(fd);
    } else {
      idle_error = errno;
      close(fd);
    }
  } else {
    idle_error = errno;
  }
  if (!out.idle_hold.held()) {
    warnings.push_back(std::string("cannot hold the CPUs out of deep idle (/dev/cpu_dma_latency: ") +
                       std::strerror(idle_error) + "): wake-ups may take longer");
  }
  if (clock.priority > 0) {
    sched_param p{};
    p.sched_priority = clock.priority;
    if (const int rc = pthread_setschedparam(pthread_self(), SCHED_FIFO, &p); rc != 0) {
      warnings.push_back("SCHED_FIFO priority " + std::to_string(clock.priority) +
                         " refused (" + std::strerror(rc) +
                         "): running under the normal scheduler; wake-up latency is not bounded "
                         "(run as root or grant CAP_SYS_NICE / an rtprio limit)");
    }
  }
  if (mlockall(MCL_CURRENT | MCL_FUTURE) != 0) {
    warnings.push_back(std::string("mlockall refused (") + std::strerror(errno) +
                       "): page faults may delay steps (raise the memlock limit)");
  }
  if (clock.cpu >= 0) {
    cpu_set_t set;
    CPU_ZERO(&set);
    CPU_SET(clock.cpu, &set);
    if (const int rc = pthread_setaffinity_np(pthread_self(), sizeof set, &set); rc != 0) {
      warnings.push_back("pinning to CPU " + std::to_string(clock.cpu) + " refused (" +
                         std::strerror(rc) + ")");
    }
  }
  return out;
}

}  // namespace cadmus::run
