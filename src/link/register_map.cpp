// Validation of a register map and the raw/engineering bookkeeping behind it.
#include "cadmus/link/register_map.hpp"

#include <bit>
#include <cmath>

#include "cadmus/emulate/encoder_difference.hpp"
#include "cadmus/emulate/pwm_line.hpp"
#include "cadmus/error.hpp"
#include "cadmus/link/register_encoding.hpp"
#include "cadmus/verilated/cores.hpp"

namespace cadmus::link {
namespace {

[[noreturn]] void reject(const RegisterSpec& s, const std::string& why) {
  throw Error(ErrorCode::invalid_argument,
              "register '" + s.name + "' (id " + std::to_string(s.id) + "): " + why);
}

bool valid_id(int id) noexcept { return id >= 0 && id < register_count; }

void check_kind(const RegisterSpec& s) {
  if (s.direction != Direction::command && s.direction != Direction::sensor)
    reject(s, "direction " + std::to_string(static_cast<int>(s.direction)) +
                  " is neither command nor sensor");
  switch (s.encoding) {
    case Encoding::unsigned_offset:
    case Encoding::signed_scaled:
    case Encoding::counter:
    case Encoding::float32:
    case Encoding::pwm:
      break;
    default:
      reject(s, "encoding " + std::to_string(static_cast<int>(s.encoding)) +
                    " is not one of unsigned, signed, counter, float32, pwm");
  }
  // A wrapping count has no meaning as an actuator command: a controller writes levels.
  if (s.encoding == Encoding::counter && s.direction == Direction::command)
    reject(s, "the counter encoding is for sensors only");
}

void check_numbers(const RegisterSpec& s) {
  if (!std::isfinite(s.offset)) reject(s, "offset " + std::to_string(s.offset) + " is not finite");
  if (!std::isfinite(s.scale) || s.scale == 0.0)
    reject(s, "scale " + std::to_string(s.scale) + " must be finite and non-zero");
  const bool takes_offset = s.encoding == Encoding::unsigned_offset || s.encoding == Encoding::pwm;
  if (s.offset != 0.0 && !takes_offset)
    reject(s, "offset " + std::to_string(s.offset) +
                  " applies to the unsigned and pwm encodings only");
  const bool takes_scale = takes_offset || s.encoding == Encoding::signed_scaled;
  if (s.scale != 1.0 && !takes_scale)
    reject(s, "scale " + std::to_string(s.scale) +
                  " applies to the unsigned, signed and pwm encodings only");
}

void check_pwm(const RegisterSpec& s) {
  if (s.encoding != Encoding::pwm) {
    if (s.pwm_period_ticks != 0 || s.pwm_phase_ticks != 0)
      reject(s, "a PWM period or phase applies to the pwm encoding only");
    if (s.encoder_pulses_per_rev != 0)
      reject(s, "an encoder's count difference needs the pwm encoding (a counter register "
                "takes its encoder in the scenario)");
    return;
  }
  if (s.pwm_period_ticks <= 0)
    reject(s, "a pwm register needs a PWM period of at least 1 clock tick, got " +
                  std::to_string(s.pwm_period_ticks));
  if (s.pwm_phase_ticks < 0 || s.pwm_phase_ticks >= s.pwm_period_ticks)
    reject(s, "the PWM receiver's phase must be 0.." + std::to_string(s.pwm_period_ticks - 1) +
                  " ticks, got " + std::to_string(s.pwm_phase_ticks));
  if (s.encoder_pulses_per_rev < 0 || s.encoder_pulses_per_rev > (std::int64_t{1} << 31))
    reject(s, "encoder pulses per revolution must be 1..2^31, got " +
                  std::to_string(s.encoder_pulses_per_rev));
  if (s.encoder_pulses_per_rev > 0 && s.direction == Direction::command)
    reject(s, "an encoder is a sensor, not a command");
}

// A Verilated core replaces a part the register has, and only in a build that has it.
void check_cores(const RegisterSpec& s) {
  if (s.verilated_pwm_receiver && s.encoding != Encoding::pwm)
    reject(s, "the Verilated pwm_receiver core needs the pwm encoding");
  if (s.verilated_encoder && (s.encoding != Encoding::pwm || s.encoder_pulses_per_rev <= 0))
    reject(s, "the Verilated encoder core needs a pwm sensor with an encoder");
  if (s.verilated_pwm_receiver) {
    const std::string why = verilated::unavailable(verilated::Core::pwm_receiver, s.pwm_period_ticks);
    if (!why.empty()) reject(s, why);
  }
  if (s.verilated_encoder) {
    const std::string why = verilated::unavailable(verilated::Core::encoder, 0);
    if (!why.empty()) reject(s, why);
  }
}

std::unique_ptr<emulate::PwmChannel> make_pwm_line(const RegisterSpec& s) {
  if (s.verilated_pwm_receiver) return verilated::pwm_line(s.pwm_period_ticks, s.pwm_phase_ticks);
  return std::make_unique<emulate::PwmLine>(s.pwm_period_ticks, s.pwm_phase_ticks);
}

std::unique_ptr<emulate::EncoderChannel> make_encoder(const RegisterSpec& s) {
  if (s.verilated_encoder) return verilated::encoder(s.encoder_pulses_per_rev);
  return std::make_unique<emulate::EncoderDifference>(s.encoder_pulses_per_rev);
}

}  // namespace

RegisterMap::RegisterMap(std::vector<RegisterSpec> specs) : specs_(std::move(specs)) {
  for (std::size_t i = 0; i < specs_.size(); ++i) {
    const RegisterSpec& s = specs_[i];
    if (s.name.empty())
      throw Error(ErrorCode::invalid_argument,
                  "register id " + std::to_string(s.id) + " has an empty name");
    for (std::size_t j = 0; j < i; ++j)
      if (specs_[j].name == s.name)
        reject(s, "name already used by register id " + std::to_string(specs_[j].id));
    if (!valid_id(s.id)) reject(s, "id outside 0.." + std::to_string(register_count - 1));
    check_kind(s);
    check_numbers(s);
    check_pwm(s);
    check_cores(s);
    const int n = width(s.encoding);
    if (!valid_id(s.id + n - 1))
      reject(s, "a float32 needs registers " + std::to_string(s.id) + " and " +
                    std::to_string(s.id + 1) + "; " + std::to_string(s.id + 1) + " is outside 0.." +
                    std::to_string(register_count - 1));
    for (int k = 0; k < n; ++k) {
      const Slot& taken = slots_[static_cast<std::size_t>(s.id + k)];
      if (taken.spec >= 0)
        reject(s, "register " + std::to_string(s.id + k) + " is already used by '" +
                      specs_[static_cast<std::size_t>(taken.spec)].name + "'");
      slots_[static_cast<std::size_t>(s.id + k)] = {static_cast<std::int16_t>(i), k == 1};
      if (s.direction == Direction::command) command_mask_ |= 1u << (s.id + k);
    }
    // Every register starts at the encoding of 0, so an unwritten command is no torque
    // rather than whatever raw 0 happens to mean (-32 N m for the thesis's encoding, listing B.11).
    store_raw(s, encode(s, 0.0).raw);
    if (s.direction == Direction::command) refresh_command(s);
    if (s.encoding == Encoding::pwm) {
      const auto i = static_cast<std::size_t>(s.id);
      pwm_lines_[i] = make_pwm_line(s);
      if (s.encoder_pulses_per_rev > 0) encoders_[i] = make_encoder(s);
    }
  }
  std::vector<std::uint16_t> commands;
  for (int id = 0; id < register_count; ++id) {
    if ((command_mask_ >> id & 1u) != 0) commands.push_back(static_cast<std::uint16_t>(id));
  }
  if (!commands.empty()) signaller_.emplace(commands);
}

std::uint16_t RegisterMap::read_raw(int id) noexcept {
  if (!is_mapped(id)) {
    ++counters_.unmapped_reads;
    return 0;
  }
  ++counters_.reads;
  return raw_[static_cast<std::size_t>(id)];
}

bool RegisterMap::write_raw(int id, std::uint16_t raw) noexcept {
  if (!is_command(id)) {
    ++counters_.refused_writes;
    return false;
  }
  const Slot slot = slots_[static_cast<std::size_t>(id)];
  const RegisterSpec& spec = specs_[static_cast<std::size_t>(slot.spec)];
  raw_[static_cast<std::size_t>(id)] = raw;
  signaller_->received(static_cast<std::uint16_t>(id));  // a command register: one exists
  ever_written_mask_ |= 1u << id;
  ++counters_.writes;
  // The exponent of a single lies wholly in its high half, so whether the value is finite
  // is known, and counted once, when the high half arrives.
  if (spec.encoding == Encoding::float32 && !slot.low_half && (raw & 0x7F80u) == 0x7F80u)
    ++counters_.nonfinite_commands;
  if (spec.encoding == Encoding::pwm) {
    // The plant gets what the receiver measured, not what the controller meant to send.
    command_value_[static_cast<std::size_t>(id)] = decode(spec, through_pwm_line(spec, raw));
    return true;
  }
  refresh_command(spec);
  return true;
}

bool RegisterMap::commands_complete() const noexcept {
  return signaller_ && signaller_->complete();
}

void RegisterMap::clear_written() noexcept {
  if (signaller_) signaller_->reset();
}

bool RegisterMap::is_mapped(int id) const noexcept {
  return valid_id(id) && slots_[static_cast<std::size_t>(id)].spec >= 0;
}

bool RegisterMap::is_command(int id) const noexcept {
  return valid_id(id) && (command_mask_ >> id & 1u) != 0;
}

double RegisterMap::command_value(int id) const noexcept {
  const RegisterSpec* s = spec_starting_at(id);
  if (s == nullptr || s->direction != Direction::command) return 0.0;
  return command_value_[static_cast<std::size_t>(id)];
}

void RegisterMap::set_sensor(int id, double value) noexcept {
  const RegisterSpec* s = spec_starting_at(id);
  if (s == nullptr || s->direction != Direction::sensor) {
    ++counters_.misdirected_sets;
    return;
  }
  const auto& encoder = encoders_[static_cast<std::size_t>(id)];
  if (encoder) {
    // The value is the shaft angle; the register carries its counts over the period.
    const auto counts = encoder->period(value);
    if (!counts) {
      ++counters_.nonfinite_sensors;
      return;
    }
    value = static_cast<double>(*counts) * s->scale;
  }
  const Encoded e = encode(*s, value);
  if (e.status == EncodeStatus::not_finite) {
    ++counters_.nonfinite_sensors;
    return;
  }
  if (e.status == EncodeStatus::saturated) ++counters_.saturated_sensors;
  store_raw(*s, s->encoding == Encoding::pwm ? through_pwm_line(*s, e.raw) : e.raw);
}

double RegisterMap::value(int id) const noexcept {
  const RegisterSpec* s = spec_starting_at(id);
  if (s == nullptr) return 0.0;
  if (s->direction == Direction::command) return command_value(id);
  return decode(*s, raw_of(*s));
}

std::uint16_t RegisterMap::peek_raw(int id) const noexcept {
  return is_mapped(id) ? raw_[static_cast<std::size_t>(id)] : std::uint16_t{0};
}

const RegisterSpec* RegisterMap::find(std::string_view name) const noexcept {
  for (const RegisterSpec& s : specs_)
    if (s.name == name) return &s;
  return nullptr;
}

int RegisterMap::command_register_count() const noexcept { return std::popcount(command_mask_); }

const RegisterSpec* RegisterMap::spec_starting_at(int id) const noexcept {
  if (!is_mapped(id)) return nullptr;
  const Slot slot = slots_[static_cast<std::size_t>(id)];
  return slot.low_half ? nullptr : &specs_[static_cast<std::size_t>(slot.spec)];
}

std::uint32_t RegisterMap::raw_of(const RegisterSpec& spec) const noexcept {
  const auto i = static_cast<std::size_t>(spec.id);
  if (spec.encoding != Encoding::float32) return raw_[i];
  return static_cast<std::uint32_t>(raw_[i]) << 16 | raw_[i + 1];
}

void RegisterMap::store_raw(const RegisterSpec& spec, std::uint32_t raw) noexcept {
  const auto i = static_cast<std::size_t>(spec.id);
  if (spec.encoding != Encoding::float32) {
    raw_[i] = static_cast<std::uint16_t>(raw);
    return;
  }
  raw_[i] = static_cast<std::uint16_t>(raw >> 16);
  raw_[i + 1] = static_cast<std::uint16_t>(raw & 0xFFFFu);
}

std::uint32_t RegisterMap::through_pwm_line(const RegisterSpec& spec, std::uint32_t raw) noexcept {
  const std::uint16_t value = raw > 1023u ? std::uint16_t{1023} : static_cast<std::uint16_t>(raw);
  return pwm_lines_[static_cast<std::size_t>(spec.id)]->transmit(value);  // built with the map
}

// A float32 is decoded after either half arrives; the value the executive sees is only
// consistent once both are written, which commands_complete() guarantees in lockstep.
void RegisterMap::refresh_command(const RegisterSpec& spec) noexcept {
  const double v = decode(spec, raw_of(spec));
  if (std::isfinite(v)) command_value_[static_cast<std::size_t>(spec.id)] = v;
}

}  // namespace cadmus::link
