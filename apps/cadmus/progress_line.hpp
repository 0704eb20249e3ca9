// A one-line progress on a terminal while a run goes on: simulated time, its
// share of the duration, the real-time factor and the time left. Its own
// thread reads the session's progress (atomics) five times a second, and
// nothing is printed when the output is not a terminal.
#pragma once

#include <atomic>
#include <thread>

#include "cadmus/session.hpp"

namespace cadmus::app {

class ProgressLine {
 public:
  ProgressLine(const Session& session, bool enabled);
  ~ProgressLine();  // ends the line
  ProgressLine(const ProgressLine&) = delete;
  ProgressLine& operator=(const ProgressLine&) = delete;

 private:
  void show(bool final) const;
  const Session& session_;
  std::atomic<bool> done_{false};
  std::thread thread_;
};

}  // namespace cadmus::app
