// A scenario bound to a loaded plant: every name resolved to a handle, every
// disturbance source built, every event scheduled, before the run starts. A
// name that does not exist, or of the wrong kind, is reported with the
// scenario file's line and column; nothing is looked up during the run.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "cadmus/emulate/encoder_emulator.hpp"
#include "cadmus/model/disturbance/disturbance_source.hpp"
#include "cadmus/plant/plant.hpp"
#include "cadmus/run/record_sink.hpp"
#include "scenario/scenario_spec.hpp"
#include "score.hpp"

namespace cadmus::run {

struct CommandBinding {
  int register_id;
  plant::Handle input;
};

struct SensorState {
  scenario::SensorFault fault = scenario::SensorFault::none;
  double value = 0.0;   // bias, gain or noise standard deviation
  double frozen = 0.0;  // the value held by a frozen sensor
  double last = 0.0;    // the last value published, which a freeze holds
};

struct SensorBinding {
  int register_id;
  plant::Handle source;
  // An encoder on an angle: the register carries its count, quantised by the
  // emulator's rule (floor of the angle in counts, 4 per line).
  std::optional<emulate::EncoderEmulator> encoder;
  SensorState state;
  std::unique_ptr<model::DisturbanceSource> noise;  // unit normal, its own stream
};

struct DisturbanceFeed {
  plant::Handle target;
  std::unique_ptr<model::DisturbanceSource> source;
  double scale = 1.0;  // the scenario's, times any event's
};

struct ConditionCheck {
  plant::Handle value;
  scenario::Comparison comparison;
  double threshold;
  std::string text;
  [[nodiscard]] bool holds() const noexcept;
};

struct ResolvedAction {
  scenario::ActionKind kind;
  plant::Handle target;          // set, offset
  std::size_t index = 0;         // scale: the disturbance feed; fault: the sensor binding
  scenario::SensorFault fault = scenario::SensorFault::none;
  double value = 0.0;
};

struct ScheduledEvent {
  std::optional<std::int64_t> at_step;  // fires before the step that starts at or after `at`
  std::optional<ConditionCheck> when;   // or before the first step where it holds
  std::vector<ResolvedAction> actions;
  std::string text;
  bool fired = false;
};

struct RecordColumn {
  std::string header;
  plant::Handle value;
  std::size_t variable = 0;  // index into Plant::variables()
};

struct ResolvedScenario {
  std::vector<CommandBinding> commands;
  std::vector<SensorBinding> sensors;
  std::vector<DisturbanceFeed> disturbances;
  std::vector<ScheduledEvent> events;
  std::vector<ConditionCheck> stop_when;
  std::vector<ConditionCheck> finish_when;
  std::vector<RecordColumn> record;
  std::vector<ScoreFigure> score;
  std::int64_t duration_steps = 0;  // 0: until a stop condition or the controller ends it
};

// Binds `spec` to `plant`; problems go to `diagnostics` (file:line:column of
// the scenario). Applies the parameter, initial-state and input overrides.
// What the scenario's records carry, for the sinks (recording, monitor).
RecordLayout record_layout(const scenario::ScenarioSpec& spec, const plant::Plant& plant,
                           const ResolvedScenario& resolved);

std::optional<ResolvedScenario> resolve_scenario(const scenario::ScenarioSpec& spec,
                                                 plant::Plant& plant,
                                                 plantdef::Diagnostics& diagnostics);

// One condition ("omega > 800") bound to the plant, for a caller's own stop.
std::optional<ConditionCheck> resolve_condition(const scenario::Condition& condition, plant::Plant& plant,
                                                plantdef::Diagnostics& diagnostics);

}  // namespace cadmus::run
