// `registers:` the register map, `N: {direction, encoding, variable, ...}` per register.
#include "cadmus/error.hpp"
#include "section_readers.hpp"

namespace cadmus::scenario {
namespace {

using link::Direction;
using link::Encoding;

void kind(SectionReader& r, const YAML::Node& key, const YAML::Node& value, const std::string& context,
          link::RegisterSpec& spec) {
  if (const auto d = value["direction"]) {
    r.choose<Direction>(d, "direction", {{"command", Direction::command}, {"sensor", Direction::sensor}},
                        spec.direction);
  } else {
    r.error(key, context + " needs 'direction': command or sensor");
  }
  if (const auto e = value["encoding"]) {
    r.choose<Encoding>(e, "encoding",
                       {{"unsigned", Encoding::unsigned_offset}, {"signed", Encoding::signed_scaled},
                        {"counter", Encoding::counter}, {"float32", Encoding::float32},
                        {"pwm", Encoding::pwm}},
                       spec.encoding);
  } else {
    r.error(key, context + " needs 'encoding': unsigned, signed, counter, float32 or pwm");
  }
}

void carried(SectionReader& r, const YAML::Node& key, const YAML::Node& value, const std::string& context,
             RegisterBinding& b) {
  if (const auto o = value["offset"]) b.spec.offset = r.number(o, "offset of " + context).value_or(0.0);
  if (const auto s = value["scale"]) b.spec.scale = r.number(s, "scale of " + context).value_or(1.0);
  if (const auto v = value["variable"]) {
    if (auto ref = r.variable(v, "variable of " + context)) b.variable = *ref;
  } else {
    r.error(key, context + " needs 'variable', the plant variable it carries");
  }
}

void line(SectionReader& r, const YAML::Node& key, const YAML::Node& value, const std::string& context,
          RegisterBinding& b) {
  if (const auto enc = value["encoder"]) read_encoder(r, enc, context, b);
  if (const auto p = value["pwm"]) {
    if (b.spec.encoding == Encoding::pwm) read_pwm_line(r, p, context, b.spec);
    else r.error(p, context + ": 'pwm' settings apply to encoding pwm only");
  } else if (b.spec.encoding == Encoding::pwm) {
    r.error(key, context + " needs 'pwm: {clock_hz: ..., frequency_hz: ...}', its PWM line");
  }
}

std::optional<RegisterBinding> binding(SectionReader& r, const YAML::Node& key, const YAML::Node& value) {
  RegisterBinding b;
  b.where = SectionReader::at(key);
  const auto id = r.integer(key, "register number");
  if (!id) return std::nullopt;
  b.spec.id = static_cast<int>(*id);
  const std::string context = "register " + key.Scalar();
  if (!value.IsMap()) {
    r.error(value, context + " must be a mapping with direction, encoding and variable");
    return std::nullopt;
  }
  r.check_keys(value, "register", context);
  kind(r, key, value, context, b.spec);
  carried(r, key, value, context, b);
  line(r, key, value, context, b);
  if (const auto e = value["emulator"]) read_register_emulator(r, e, context, b.spec);
  b.spec.name = value["name"] ? value["name"].Scalar() : b.variable.text();
  return b;
}

// The register map's own checks (ids, overlaps, names, encodings), one register
// more at a time, so that the first one it refuses is named where it was written.
void check_map(SectionReader& r, const LinkSpec& l) {
  std::vector<link::RegisterSpec> specs;
  for (const auto& b : l.registers) {
    specs.push_back(b.spec);
    try {
      link::RegisterMap check(specs);
    } catch (const Error& e) {
      r.diagnostics().error(b.where, e.what());
      return;
    }
  }
}

}  // namespace

void read_registers(SectionReader& r, const YAML::Node& n, LinkSpec& l) {
  if (!r.expect_map(n, "registers")) return;
  for (auto it = n.begin(); it != n.end(); ++it) {
    if (auto b = binding(r, it->first, it->second)) l.registers.push_back(*b);
  }
  check_map(r, l);
}

}  // namespace cadmus::scenario
