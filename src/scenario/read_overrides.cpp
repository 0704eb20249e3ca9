// `parameters:`, `initial:` and `inputs:` values set before the first step, `name: value`.
#include "section_readers.hpp"

namespace cadmus::scenario {

void read_overrides(SectionReader& r, const YAML::Node& n, const std::string& what,
                    std::vector<Override>& out) {
  if (!r.expect_map(n, what)) return;
  for (auto it = n.begin(); it != n.end(); ++it) {
    const auto v = r.variable(it->first, "a name in " + what);
    const auto value = r.number(it->second, what + " value for '" + it->first.Scalar() + "'");
    if (v && value) out.push_back({*v, *value});
  }
}

}  // namespace cadmus::scenario
