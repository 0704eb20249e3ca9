// The controller's view of the plant: 26 sixteen-bit registers, each a command the controller
// writes or a sensor it reads, with an encoding (thesis 4.3.5; docs/protocols.md "Registers").
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "cadmus/emulate/encoder_channel.hpp"
#include "cadmus/emulate/input_signaller.hpp"
#include "cadmus/emulate/pwm_channel.hpp"

namespace cadmus::link {

// Registers are numbered 0 .. register_count - 1 (Protoc16 addresses them as 'a' .. 'z').
inline constexpr int register_count = 26;

enum class Direction { command, sensor };

// docs/protocols.md, "Encodings": unsigned_offset is value = (raw - offset) x scale,
// signed_scaled is value = int16(raw) x scale, counter is raw modulo 2^16 (sensors only),
// float32 is an IEEE single over two registers, the high half in id, the low half in id + 1,
// pwm is a 10-bit value 0..1023 carried over a PWM line (value = (raw - offset) x scale).
enum class Encoding { unsigned_offset, signed_scaled, counter, float32, pwm };

struct RegisterSpec {
  int id = 0;  // 0..25; a float32 occupies id and id + 1
  std::string name;
  Direction direction = Direction::command;
  Encoding encoding = Encoding::unsigned_offset;
  double offset = 0;  // unsigned_offset only: the raw value (may be fractional) that means zero
  double scale = 1;   // unsigned_offset, signed_scaled, pwm: engineering units per raw count
  // pwm only: each command written, and each sensor value set, is one period of this many
  // clock ticks through a PWM generator and receiver (emulate::PwmLine); the receiver's
  // periods start phase ticks after the generator's.
  std::int64_t pwm_period_ticks = 0;
  std::int64_t pwm_phase_ticks = 0;
  // pwm sensors only, > 0: the value set is a shaft angle [rad] and the register carries
  // the counts an encoder of this many lines gives per period (emulate::EncoderDifference).
  std::int64_t encoder_pulses_per_rev = 0;
  // pwm only: run the line's receiver, and a sensor's encoder, through the FPGA core
  // Verilated from hw/rtl instead of the C++ class (cadmus/verilated/cores.hpp).
  bool verilated_pwm_receiver = false;
  bool verilated_encoder = false;
};

// Raw register values and their meaning. Single-threaded: the link and the executive share one
// thread, so nothing here locks; everything a protocol or a step calls is noexcept and
// allocation-free.
class RegisterMap {
 public:
  struct Counters {
    std::uint64_t reads = 0;               // reads of a mapped register by the controller
    std::uint64_t unmapped_reads = 0;      // reads of an unmapped or out-of-range id, answered 0
    std::uint64_t writes = 0;              // accepted writes to a command register
    std::uint64_t refused_writes = 0;      // writes to a sensor, unmapped or out-of-range id
    std::uint64_t saturated_sensors = 0;   // set_sensor values beyond the encoding, clamped
    std::uint64_t nonfinite_sensors = 0;   // NaN (or infinity for a counter): register kept
    std::uint64_t nonfinite_commands = 0;  // float32 commands written as NaN or infinity
    std::uint64_t misdirected_sets = 0;    // set_sensor on an id that does not start a sensor
  };

  // Throws cadmus::Error (invalid_argument) naming the register: id outside 0..25, a register
  // used twice (a float32 uses id and id + 1), an empty or repeated name, an encoding or
  // direction that is not one of the enumerators, a counter used as a command, a scale that
  // is zero or not finite, an offset that is not finite, or an offset or scale on an encoding
  // that takes none (offset belongs to unsigned_offset and pwm; counter and float32 take
  // neither), a pwm register without a positive period or with a phase outside
  // 0 .. period - 1, PWM or encoder settings on another encoding, an encoder on a command,
  // a Verilated core for a part the register does not have, or one this build lacks.
  explicit RegisterMap(std::vector<RegisterSpec> specs);

  // --- used by the protocols (the controller's side) ---

  // A read by the controller: the raw value; 0 for an unmapped id, counted.
  std::uint16_t read_raw(int id) noexcept;
  // A write by the controller: false for a sensor, unmapped or out-of-range id (counted);
  // otherwise stores the value and marks the register written.
  bool write_raw(int id, std::uint16_t raw) noexcept;
  // The lockstep trigger: every command register in use (both halves of a float32) written
  // since the last clear_written(). Always false for a map without command registers.
  [[nodiscard]] bool commands_complete() const noexcept;
  // True once the controller has written register id at least once: until then
  // the executive leaves the input it drives at its initial value.
  [[nodiscard]] bool ever_written(int id) const noexcept {
    return id >= 0 && id < register_count && (ever_written_mask_ >> id & 1u) != 0;
  }
  void clear_written() noexcept;
  [[nodiscard]] bool is_mapped(int id) const noexcept;   // any direction, either half
  [[nodiscard]] bool is_command(int id) const noexcept;  // a write would be accepted

  // --- used by the executive (the plant's side) ---

  // The decoded engineering value of a command register given by its spec id (for pwm,
  // of the value the PWM receiver measured). Before the first write a command holds the
  // encoding of 0. A float32 written as NaN or infinity keeps
  // its last finite value. 0 for an id that does not start a command register.
  [[nodiscard]] double command_value(int id) const noexcept;
  // Encodes a sensor value into the register(s) of the sensor whose spec id this is (a pwm
  // sensor: through its PWM line; with an encoder, `value` is the angle and the count
  // difference since the previous call is what is encoded). Values
  // beyond the encoding's range are clamped to the nearest end and counted; NaN leaves the
  // register unchanged and is counted; an id that does not start a sensor is counted.
  void set_sensor(int id, double value) noexcept;
  // The engineering value a register currently holds, decoded as the controller would
  // (a sensor after quantisation and saturation); 0 for an id that starts no register.
  [[nodiscard]] double value(int id) const noexcept;
  // The raw value without counting a read (for telemetry and tests).
  [[nodiscard]] std::uint16_t peek_raw(int id) const noexcept;

  [[nodiscard]] const std::vector<RegisterSpec>& specs() const noexcept { return specs_; }
  // The spec with this name, or nullptr.
  [[nodiscard]] const RegisterSpec* find(std::string_view name) const noexcept;
  [[nodiscard]] int command_register_count() const noexcept;
  [[nodiscard]] const Counters& counters() const noexcept { return counters_; }

 private:
  struct Slot {
    std::int16_t spec = -1;  // index into specs_, -1 when unmapped
    bool low_half = false;   // the second register of a float32
  };

  [[nodiscard]] const RegisterSpec* spec_starting_at(int id) const noexcept;
  [[nodiscard]] std::uint32_t raw_of(const RegisterSpec& spec) const noexcept;
  void store_raw(const RegisterSpec& spec, std::uint32_t raw) noexcept;
  void refresh_command(const RegisterSpec& spec) noexcept;
  [[nodiscard]] std::uint32_t through_pwm_line(const RegisterSpec& spec, std::uint32_t raw) noexcept;

  std::vector<RegisterSpec> specs_;
  std::array<Slot, register_count> slots_{};
  std::array<std::uint16_t, register_count> raw_{};
  std::array<double, register_count> command_value_{};  // by spec id: last finite decoded value
  std::uint32_t command_mask_ = 0;                      // bit id set: a command register
  // By spec id, built with the map so that nothing allocates per step: the C++
  // emulators, or the Verilated cores where the spec asks for them.
  std::array<std::unique_ptr<emulate::PwmChannel>, register_count> pwm_lines_{};
  std::array<std::unique_ptr<emulate::EncoderChannel>, register_count> encoders_{};
  // The lockstep trigger: the input signaller of thesis section 6.3.3 over the command registers.
  std::optional<emulate::InputSignaller> signaller_;
  std::uint32_t ever_written_mask_ = 0;
  Counters counters_;
};

}  // namespace cadmus::link
