// The lockstep side of the link benchmark: a scenario's real executive, plant, register map
// and link, driven by a controller thread built on the firmware library (thesis 4.3.3, 6.3.3).
#pragma once

#include <filesystem>

#include "link_bench.hpp"

namespace cadmus::bench {

struct LockstepSetup {
  std::filesystem::path scenario;           // a lockstep scenario with a serial pty or UDP link
  std::filesystem::path controller_config;  // the control law (cadmus_reference_controller format)
  std::filesystem::path plant_cache;        // where the scenario's plant is compiled and kept
};

// The registers one cycle writes (the scenario's command registers) and reads (its sensor
// registers). Throws cadmus::Error when the scenario or the control law cannot be used, e.g.
// a control law that does not write exactly the scenario's command registers.
CycleShape lockstep_cycle_shape(const LockstepSetup& setup);

// Loads the scenario (compiling its plant into the cache when needed), opens its link (UDP on
// 127.0.0.1 with an ephemeral port, or a pty pair with the link on the master), and runs the
// executive in this thread against a controller thread that runs the control law over the
// firmware's Protoc16 or UDP client: plan.warmup cycles, then plan.steps timed ones. The
// measurement's problem names any inconsistency (steps lost, resends, step index mismatches).
Measurement lockstep_run(const LockstepSetup& setup, RunPlan plan);

}  // namespace cadmus::bench
