// The monitor's POST /api/command body: JSON checked against the plant's variables and
// the scenario's sensor registers, then turned into a run::Command (thesis section 6.3.1).
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "cadmus/monitor/monitor_server.hpp"
#include "cadmus/plant/plant.hpp"
#include "cadmus/run/command_queue.hpp"

namespace cadmus::monitor {

// A valid command, or the HTTP status (400: not the shape of a command, 422: names,
// kinds or values the run cannot take) and the reason.
struct ParsedCommand {
  std::optional<run::Command> command;
  int status = 0;
  std::string reason;
  std::string text;  // what it does, for the reply: "set torque_command = 30"
};

ParsedCommand parse_command(std::string_view body,
                            const std::vector<plant::VariableInfo>& variables,
                            const std::vector<SensorRegister>& sensors);

// "bias" -> scenario::SensorFault::bias as int; -1 for an unknown kind.
int fault_from_name(std::string_view name) noexcept;
std::string_view fault_name(int fault) noexcept;

}  // namespace cadmus::monitor
