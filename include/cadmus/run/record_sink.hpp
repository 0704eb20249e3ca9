// Where the executive's telemetry goes (docs/architecture.md "The executive"): a recording
// thread, the monitor's stream. The executive pushes one record per recorded
// step and one event record per applied event or command; a sink never blocks
// it, and counts what it had to drop.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "cadmus/plant/plant.hpp"

namespace cadmus::run {

// What each value of a record is. A record is [time_s, column 0, column 1, ...].
struct RecordColumnInfo {
  std::string name;  // "omega", "taps[2]"
  std::string unit;
  plant::Kind kind;
  plant::Type type;
};

struct RecordLayout {
  std::string plant_name;
  std::string scenario_file;
  std::uint64_t seed = 0;
  double step_s = 0.0;
  std::vector<RecordColumnInfo> columns;   // after time_s
  std::vector<std::string> scenario_events;  // texts of the scenario's events, by index
};

enum class EventKind : std::uint8_t {
  scenario_event,     // index: the scenario event
  set_variable,       // a command from the monitor: variable, element, value
  offset_variable,
  scale_disturbance,  // variable: the disturbance's variable index
  sensor_fault,       // register_id, fault (scenario::SensorFault as int), value
  pause,
  resume,
  stop,
};

// Plain data, so that it moves through a lock-free ring.
struct EventRecord {
  std::int64_t step = 0;  // applied before this step
  double time_s = 0.0;
  EventKind kind = EventKind::scenario_event;
  std::uint32_t index = 0;     // scenario event index, or plant variable index
  std::uint32_t element = 0;
  std::int32_t register_id = -1;
  std::int32_t fault = 0;
  double value = 0.0;
};

// A text for the log and the CSV "event" column: "set b = 0.012", or the
// scenario event's note.
std::string describe(const EventRecord& event, const RecordLayout& layout,
                     const std::vector<plant::VariableInfo>& variables);

class RecordSink {
 public:
  virtual ~RecordSink() = default;
  // [time_s, columns...]: layout.columns.size() + 1 values. Never blocks;
  // false when dropped (counted in lost()).
  virtual bool push(std::span<const double> record) noexcept = 0;
  virtual bool push_event(const EventRecord& event) noexcept = 0;
  // True when push() and push_event() would both be taken now. An offline run,
  // which owes no deadline, waits for this instead of losing records; a timed
  // run never asks. A sink that never refuses keeps the default.
  [[nodiscard]] virtual bool ready() const noexcept { return true; }
  // Drains what is queued and closes; idempotent. Called after the last push.
  virtual void close() = 0;
  [[nodiscard]] virtual std::uint64_t lost() const noexcept = 0;
  [[nodiscard]] virtual std::uint64_t written() const noexcept = 0;
};

}  // namespace cadmus::run
