// A register's `emulator:` what runs its emulated PWM line and encoder: the C++
// classes (cpp, the default) or the FPGA cores Verilated from hw/rtl (verilated).
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "cadmus/verilated/cores.hpp"
#include "section_readers.hpp"

namespace cadmus::scenario {
namespace {

using link::Direction;
using link::Encoding;
using verilated::Core;

bool has_encoder(const link::RegisterSpec& s) {
  return s.encoding == Encoding::pwm && s.encoder_pulses_per_rev > 0;
}

// A core replaces a part the register has: a pwm register's receiver, a pwm sensor's encoder.
bool fits(SectionReader& r, const YAML::Node& n, Core core, const std::string& context,
          const link::RegisterSpec& spec) {
  if (core == Core::pwm_receiver && spec.encoding != Encoding::pwm) {
    r.error(n, context + ", emulator: the pwm_receiver core runs a PWM line, and this register's "
                         "encoding is not pwm");
    return false;
  }
  if (core == Core::encoder && !has_encoder(spec)) {
    r.error(n, context + ", emulator: the encoder core runs a pwm sensor's encoder, and this register "
                         "has none (a counter register's encoder is a quantiser, with no line to run)");
    return false;
  }
  return true;
}

void use(SectionReader& r, const YAML::Node& n, Core core, const std::string& context,
         link::RegisterSpec& spec) {
  if (!fits(r, n, core, context, spec)) return;
  // Refused here rather than run on the C++ classes: the scenario asked for the chip's logic.
  const std::string why = verilated::unavailable(core, spec.pwm_period_ticks);
  if (!why.empty()) return r.error(n, context + ", emulator: verilated: " + why);
  (core == Core::encoder ? spec.verilated_encoder : spec.verilated_pwm_receiver) = true;
}

void core(SectionReader& r, const YAML::Node& n, const std::string& context, link::RegisterSpec& spec) {
  std::optional<Core> picked;
  std::vector<std::pair<std::string, std::optional<Core>>> options;
  for (const auto& c : verilated::core_names) options.emplace_back(std::string(c.name), c.core);
  r.choose(n, "core in the emulator of " + context, options, picked);
  if (picked) use(r, n, *picked, context, spec);
}

// `emulator: verilated`: every part the register has; there must be one.
void all_parts(SectionReader& r, const YAML::Node& n, const std::string& context, link::RegisterSpec& spec) {
  if (spec.encoding != Encoding::pwm) {
    return r.error(n, context + ", emulator: verilated: the cores run a pwm register's PWM line and "
                                "a pwm sensor's encoder, and this register has neither");
  }
  use(r, n, Core::pwm_receiver, context, spec);
  if (has_encoder(spec)) use(r, n, Core::encoder, context, spec);
}

}  // namespace

// `emulator: cpp | verilated | {verilated: core or [cores]}`; after encoding, encoder and pwm.
void read_register_emulator(SectionReader& r, const YAML::Node& n, const std::string& context,
                            link::RegisterSpec& spec) {
  const std::string what = "emulator of " + context;
  if (n.IsScalar()) {
    bool verilated = false;
    r.choose<bool>(n, what, {{"cpp", false}, {"verilated", true}}, verilated);
    if (verilated) all_parts(r, n, context, spec);
    return;
  }
  if (!n.IsMap()) return r.error(n, what + " must be cpp, verilated or {verilated: core or list of cores}");
  r.check_keys(n, "emulator", what);
  const auto cores = n["verilated"];
  if (!cores) return r.error(n, what + " needs 'verilated': encoder, pwm_receiver or a list of them");
  if (!cores.IsSequence()) return core(r, cores, context, spec);
  for (const auto& c : cores) core(r, c, context, spec);
}

}  // namespace cadmus::scenario
