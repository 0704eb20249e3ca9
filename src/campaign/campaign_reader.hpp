// The campaign file's sections, each read by its own file on the scenario
// reader's helpers (src/scenario/section_reader.hpp).
#pragma once

#include "cadmus/campaign/campaign.hpp"
#include "cadmus/error.hpp"
#include "scenario/section_reader.hpp"

namespace cadmus::campaign {

inline Place place(const YAML::Node& n) {
  const auto at = scenario::SectionReader::at(n);
  return {at.line, at.column};
}

// read_grid.cpp: `grid:` and `random:`.
void read_grid(scenario::SectionReader& r, const YAML::Node& n, Campaign& c);
void read_random(scenario::SectionReader& r, const YAML::Node& n, Campaign& c);
// read_metrics.cpp: `metrics:` and `pass:`.
void read_metrics(scenario::SectionReader& r, const YAML::Node& n, Campaign& c);
void read_rules(scenario::SectionReader& r, const YAML::Node& n, Campaign& c);
// check_names.cpp: every parameter, value and metric against the scenario
// and its plant (the scenario opened once, nothing started).
void check_against_scenario(scenario::SectionReader& r, const YAML::Node& root, Campaign& c, bool check_values);

}  // namespace cadmus::campaign
