// Setting a plant variable from outside the run (`--set`, the API): which
// variables may be set, and the one rule for values out of range: refused,
// with the range in the message, never clamped silently.
#pragma once

#include <string>
#include <string_view>

#include "cadmus/plant/plant.hpp"
#include "cadmus/run/command_queue.hpp"

namespace cadmus {

struct Assignment {
  std::string name;
  std::size_t variable = 0;  // index into Plant::variables()
  std::size_t element = 0;
  double value = 0.0;
  plant::Kind kind = plant::Kind::input;
};

// "name" or "name[i]" to a variable and element; throws cadmus::Error
// (validation) naming `origin` and the unknown name or element.
Assignment resolve_name(const plant::Plant& plant, std::string_view name, const std::string& origin);

// `name=value` or `name[i]=value`, checked as assign() checks.
Assignment parse_assignment(const plant::Plant& plant, const std::string& text, const std::string& origin);

// Throws cadmus::Error (validation) for a constant or an output, or a value
// outside the variable's [min, max].
void check_assignment(const plant::Plant& plant, const Assignment& a, const std::string& origin);

// The command that applies `value` to the assignment's element between steps
// (set_variable, offset_variable or scale_disturbance), as the monitor's are.
run::Command variable_command(run::CommandKind kind, const Assignment& a, double value);

}  // namespace cadmus
