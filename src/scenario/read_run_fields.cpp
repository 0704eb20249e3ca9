// The top level's single values: the plant file, the description, the duration and the seed.
#include <cmath>

#include "section_readers.hpp"

namespace cadmus::scenario {

void read_plant(SectionReader& r, const YAML::Node& n, ScenarioSpec& s) {
  s.plant_at = SectionReader::at(n);
  s.plant_file = r.scalar(n, "plant").value_or("");
}

void read_description(SectionReader& r, const YAML::Node& n, ScenarioSpec& s) {
  s.description = r.scalar(n, "description").value_or("");
}

void read_duration(SectionReader& r, const YAML::Node& n, ScenarioSpec& s) {
  s.duration_at = SectionReader::at(n);
  s.duration_s = r.number(n, "duration").value_or(0.0);
  if (!(s.duration_s > 0.0) || !std::isfinite(s.duration_s)) {
    r.error(n, "duration must be a positive time in seconds");
  } else {
    r.seconds_in_range(n, "duration", s.duration_s);
  }
}

void read_seed(SectionReader& r, const YAML::Node& n, ScenarioSpec& s) {
  s.seed = r.count(n, "seed").value_or(1);
}

}  // namespace cadmus::scenario
