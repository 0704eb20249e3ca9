// The C++ side of the Python stepping benchmark (bench/python_steps.py,
// BENCHMARKS.md "Python"): the spindle plant offline through cadmus::Session,
// stepped one period per call or `batch` periods per call. Prints one line:
// the steps per second of wall time (steady_clock), then of the stepping
// thread's CPU time, which a machine loaded by other work disturbs less.
//
// usage: cadmus_bench_session_steps SPINDLE_FOLDER STEPS BATCH
#include <time.h>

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
    timespec c0{}, c1{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &c0);
    const auto t0 = std::chrono::steady_clock::now();
    for (long done = 0; done < steps; done += batch) s.step(batch);
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &c1);
    const double cpu = static_cast<double>(c1.tv_sec - c0.tv_sec) + 1e-9 * static_cast<double>(c1.tv_nsec - c0.tv_nsec);
    std::printf("%.1f %.1f\n", static_cast<double>(steps) / wall, static_cast<double>(steps) / cpu);
    return 0;
  } catch (const cadmus::Error& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 1;
  }
}
