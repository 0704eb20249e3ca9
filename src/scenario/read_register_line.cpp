// A register's `encoder:` and `pwm:` settings: an encoder emulator on an angle,
// and the emulated PWM line a pwm register is carried over.
#include <cmath>

#include "section_readers.hpp"

namespace cadmus::scenario {
namespace {

using link::Direction;
using link::Encoding;

// On a pwm sensor the register map runs the encoder and the decoder, which count whole lines.
void pwm_encoder(SectionReader& r, const YAML::Node& enc, const YAML::Node& p, double pulses,
                 const std::string& context, RegisterBinding& b) {
  if (b.spec.direction == Direction::command) r.error(enc, context + ": an encoder is a sensor");
  if (pulses != std::floor(pulses) || pulses > 2147483648.0)
    r.error(p, "pulses per revolution must be a whole number up to 2^31, got " + p.Scalar());
  else
    b.spec.encoder_pulses_per_rev = static_cast<std::int64_t>(pulses);
}

// The receiver's periods start `phase` x period later (0 <= phase < 1), rounded to a tick.
void phase(SectionReader& r, const YAML::Node& ph, double ticks, link::RegisterSpec& spec) {
  const double phase = r.number(ph, "PWM receiver phase").value_or(0.0);
  if (!(phase >= 0.0 && phase < 1.0)) return r.error(ph, "PWM receiver phase must be in [0, 1) of a period");
  spec.pwm_phase_ticks = static_cast<std::int64_t>(std::round(phase * ticks));
  if (spec.pwm_phase_ticks >= spec.pwm_period_ticks) spec.pwm_phase_ticks = spec.pwm_period_ticks - 1;
}

}  // namespace

// `encoder: {pulses_per_rev: P}`: on a counter, the encoder's count (the run quantises
// the angle); on a pwm sensor, its count difference per period.
void read_encoder(SectionReader& r, const YAML::Node& enc, const std::string& context, RegisterBinding& b) {
  if (!r.expect_map(enc, "encoder of " + context)) return;
  r.check_keys(enc, "encoder", "encoder of " + context);
  const auto p = enc["pulses_per_rev"];
  if (!p) return r.error(enc, "encoder needs 'pulses_per_rev'");
  const double pulses = r.number(p, "pulses per revolution").value_or(0.0);
  if (!(pulses > 0.0)) return r.error(p, "pulses per revolution must be positive");
  if (b.spec.encoding != Encoding::pwm) {
    b.encoder_pulses_per_rev = pulses;
    return;
  }
  pwm_encoder(r, enc, p, pulses, context, b);
}

// `pwm: {clock_hz: C, frequency_hz: F, phase: f}`: one PWM period is C / F clock ticks,
// which must be whole.
void read_pwm_line(SectionReader& r, const YAML::Node& n, const std::string& context,
                   link::RegisterSpec& spec) {
  const std::string what = "pwm of " + context;
  if (!r.expect_map(n, what)) return;
  r.check_keys(n, "pwm", what);
  const auto clock = n["clock_hz"];
  const auto frequency = n["frequency_hz"];
  if (!clock || !frequency) return r.error(n, what + " needs 'clock_hz' and 'frequency_hz'");
  const auto c = r.number(clock, "PWM clock");
  const auto f = r.number(frequency, "PWM frequency");
  if (!c || !f) return;
  if (!(*c > 0.0) || !std::isfinite(*c)) return r.error(clock, "PWM clock must be a positive rate in Hz");
  if (!(*f > 0.0) || !std::isfinite(*f)) return r.error(frequency, "PWM frequency must be a positive rate in Hz");
  const double ticks = *c / *f;
  if (ticks < 1.0 || ticks != std::floor(ticks) || ticks > 4503599627370496.0) {
    return r.error(frequency, "the PWM period clock_hz / frequency_hz = " + std::to_string(ticks) +
                                  " must be a whole number of clock ticks, at least 1");
  }
  spec.pwm_period_ticks = static_cast<std::int64_t>(ticks);
  if (const auto ph = n["phase"]) phase(r, ph, ticks, spec);
}

}  // namespace cadmus::scenario
