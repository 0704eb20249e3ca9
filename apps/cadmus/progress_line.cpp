#include "progress_line.hpp"

#include <fmt/core.h>

#include <chrono>
#include <cstdio>

namespace cadmus::app {

ProgressLine::ProgressLine(const Session& session, bool enabled) : session_(session) {
  if (!enabled) return;
  thread_ = std::thread([this] {
    while (!done_.load()) {
      for (int i = 0; i < 20 && !done_.load(); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(10));
      if (!done_.load()) show(false);
    }
  });
}

ProgressLine::~ProgressLine() {
  if (!thread_.joinable()) return;
  done_.store(true);
  thread_.join();
  show(true);
}

void ProgressLine::show(bool final) const {
  const auto p = session_.progress();
  const double factor = p.wall_s > 0 ? p.simulated_s / p.wall_s : 0.0;
  std::string line = fmt::format("\r  t = {:.3f} s", p.simulated_s);
  if (p.duration_s > 0) {
    line += fmt::format(" / {:.3f} s ({:3.0f} %)", p.duration_s, 100.0 * p.simulated_s / p.duration_s);
  }
  line += fmt::format(", {:.3g} x real time", factor);
  if (p.duration_s > 0 && factor > 0 && !final) {
    line += fmt::format(", {:.0f} s left ", (p.duration_s - p.simulated_s) / factor);
  }
  fmt::print(stderr, "{}{}", line, final ? "\n" : "   ");
  std::fflush(stderr);
}

}  // namespace cadmus::app
