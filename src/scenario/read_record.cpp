// `record:` a file name, or {file, every, variables}.
#include "section_readers.hpp"

namespace cadmus::scenario {

void read_record(SectionReader& r, const YAML::Node& n, RecordSpec& out) {
  if (n.IsScalar()) {
    out.file = n.Scalar();
    return;
  }
  if (!r.expect_map(n, "record")) return;
  r.check_keys(n, "record", "record");
  if (const auto f = n["file"]) out.file = r.scalar(f, "record file").value_or("");
  if (const auto e = n["every"]) {
    out.every = static_cast<int>(r.integer(e, "record every").value_or(1));
    if (out.every < 1) r.error(e, "record every must be at least 1 (every step)");
  }
  const auto v = n["variables"];
  if (!v) return;
  if (!v.IsSequence()) return r.error(v, "record variables must be a list of names");
  for (const auto& item : v) {
    if (auto ref = r.variable(item, "a recorded variable")) out.variables.push_back(*ref);
  }
}

}  // namespace cadmus::scenario
