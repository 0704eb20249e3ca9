// Commands to a running executive from another thread (the monitor): pause,
// single step, stop, change a variable, inject a sensor fault. A bounded
// lock-free single-producer single-consumer queue of plain structs; the
// executive applies them between steps and logs each as an event.
#pragma once

#include <cstdint>

#include "cadmus/run/spsc_queue.hpp"

namespace cadmus::run {

enum class CommandKind : std::uint8_t {
  pause,              // stop stepping until resume or single_step (timed clocks re-anchor on resume)
  resume,
  single_step,        // while paused: exactly one step
  stop,               // end the run cleanly, status stopped
  set_variable,       // variable, element, value: a parameter, state, variable or input
  offset_variable,    // variable, element, value added
  scale_disturbance,  // variable (a disturbance fed by a source), value multiplies its scale
  sensor_fault,       // register_id, fault (scenario::SensorFault as int), value
};

struct Command {
  CommandKind kind = CommandKind::pause;
  std::uint32_t variable = 0;  // index into Plant::variables()
  std::uint32_t element = 0;
  std::int32_t register_id = -1;
  std::int32_t fault = 0;
  double value = 0.0;
};

// The monitor thread pushes; the executive pops between steps.
using CommandQueue = SpscQueue<Command, 256>;

}  // namespace cadmus::run
