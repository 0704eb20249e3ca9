// What the fuzz targets share: a check that stops the fuzzer with a message
// when an invariant of the code under test does not hold (a crash, not a
// silent pass), and a register map shaped like a real scenario's.
#pragma once

#include <cstdio>
#include <cstdlib>
#include <vector>

#include "cadmus/link/register_map.hpp"

namespace cadmus::fuzz {

// abort(), so that libFuzzer keeps the input and replay_main fails the test.
inline void require(bool holds, const char* what) {
  if (holds) return;
  std::fprintf(stderr, "fuzz invariant broken: %s\n", what);
  std::abort();
}

// One register of every encoding, both directions, as a scenario maps them.
inline std::vector<link::RegisterSpec> every_encoding() {
  using link::Direction;
  using link::Encoding;
  std::vector<link::RegisterSpec> r(6);
  r[0] = {.id = 0, .name = "torque", .direction = Direction::command,
          .encoding = Encoding::unsigned_offset, .offset = 32767.5, .scale = 1e-3};
  r[1] = {.id = 1, .name = "speed", .direction = Direction::sensor,
          .encoding = Encoding::signed_scaled, .scale = 0.1};
  r[2] = {.id = 2, .name = "counts", .direction = Direction::sensor, .encoding = Encoding::counter};
  r[3] = {.id = 3, .name = "voltage", .direction = Direction::command, .encoding = Encoding::float32};
  r[4] = {.id = 5, .name = "angle", .direction = Direction::sensor, .encoding = Encoding::float32};
  r[5] = {.id = 7, .name = "duty", .direction = Direction::command, .encoding = Encoding::pwm,
          .offset = 0, .scale = 1.0 / 1023, .pwm_period_ticks = 1024};
  return r;
}

}  // namespace cadmus::fuzz
