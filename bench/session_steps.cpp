// The C++ side of the Python stepping benchmark (bench/python_steps.py,
// BENCHMARKS.md "Python"): the spindle plant offline through cadmus::Session,
// stepped one period per call or `batch` periods per call, timed with
// steady_clock. Prints one line: the steps per second.
//
// usage: cadmus_bench_session_steps SPINDLE_FOLDER STEPS BATCH
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "cadmus/session.hpp"

int main(int argc, char** argv) {
  if (argc != 4) {
    std::fprintf(stderr, "usage: %s SPINDLE_FOLDER STEPS BATCH\n", argv[0]);
    return 2;
  }
  const long steps = std::atol(argv[2]), batch = std::atol(argv[3]);
  try {
    // Long enough never to end inside the timed loop.
    auto s = cadmus::Session::open_text(
        "plant: spindle_ode.yaml\nclock: {mode: offline}\nduration: 1e6\ninputs: {torque_command: 1}\n", argv[1]);
    s.step(1);  // the start (recording, real-time setup) outside the timing
    const auto t0 = std::chrono::steady_clock::now();
    for (long done = 0; done < steps; done += batch) s.step(batch);
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::printf("%.1f\n", static_cast<double>(steps) / wall);
    return 0;
  } catch (const cadmus::Error& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 1;
  }
}
