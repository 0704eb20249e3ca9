// `disturbances:` the source feeding each disturbance, `name: {source: ..., ...}`
// or `name: value` for a constant.
#include "section_readers.hpp"

namespace cadmus::scenario {

void read_disturbances(SectionReader& r, const YAML::Node& n, std::vector<DisturbanceBinding>& out) {
  if (!r.expect_map(n, "disturbances")) return;
  for (auto it = n.begin(); it != n.end(); ++it) {
    DisturbanceBinding d;
    const auto v = r.variable(it->first, "a disturbance");
    if (!v) continue;
    d.variable = *v;
    if (it->second.IsScalar()) {  // `load_torque: 2.5`, a constant
      d.value = r.number(it->second, "disturbance value").value_or(0.0);
    } else if (r.expect_map(it->second, "disturbance '" + v->text() + "'")) {
      read_source(r, it->second, d);
    }
    out.push_back(d);
  }
}

}  // namespace cadmus::scenario
