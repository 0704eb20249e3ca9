#include "realtime_setup.hpp"

#include <pthread.h>
#include <sched.h>
#include <sys/mman.h>

#include <cerrno>
#include <cstring>

namespace cadmus::run {

std::vector<std::string> prepare_realtime(const scenario::ClockSpec& clock) {
  std::vector<std::string> warnings;
  const bool timed = clock.mode == scenario::ClockMode::realtime || clock.mode == scenario::ClockMode::scaled;
  if (!timed) return warnings;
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
  return warnings;
}

}  // namespace cadmus::run
