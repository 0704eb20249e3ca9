// Reading scenario.yaml into a ScenarioSpec, every problem reported as
// file:line:column (docs/scenario-format.md). Names are not checked against
// the plant here; resolve_scenario does that once the plant is loaded.
#pragma once

#include <filesystem>
#include <optional>

#include "scenario_spec.hpp"

namespace cadmus::scenario {

std::optional<ScenarioSpec> parse_scenario(const std::filesystem::path& file,
                                           plantdef::Diagnostics& diagnostics);

// The same for text in memory that reads as if it were `as_file` (its folder
// is where relative paths are taken from, its name what messages say).
std::optional<ScenarioSpec> parse_scenario_text(const std::string& text, const std::filesystem::path& as_file,
                                                plantdef::Diagnostics& diagnostics);

// "omega > 800", "theta[1] <= -0.5", as a scenario's conditions are written.
std::optional<Condition> parse_condition(const std::string& text, const std::string& what,
                                         plantdef::Diagnostics& diagnostics);

// What `cadmus run FILE` was given: a mapping with a `plant:` field is a
// scenario, any other YAML a plant; a file that is missing or not YAML is
// neither until its reader says why (the YAML error at its line, or no such file).
enum class RunFileKind { scenario, plant, unreadable };
RunFileKind run_file_kind(const std::filesystem::path& file);

// True when the file's top level has a `plant:` field: a scenario, not a plant.
bool looks_like_scenario(const std::filesystem::path& file);


}  // namespace cadmus::scenario
