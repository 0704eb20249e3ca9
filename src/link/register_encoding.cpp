// Raw bits <-> engineering values for the five register encodings (docs/protocols.md).
#include "cadmus/link/register_encoding.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <limits>

namespace cadmus::link {
namespace {

// Rounds to the nearest raw count and clamps to [low, high]. The comparisons are made in
// double before any integer conversion, which would be undefined out of range.
Encoded round_and_clamp(double x, double low, double high) noexcept {
  const double r = std::round(x);
  if (r < low)
    return {static_cast<std::uint32_t>(static_cast<std::int64_t>(low)), EncodeStatus::saturated};
  if (r > high)
    return {static_cast<std::uint32_t>(static_cast<std::int64_t>(high)), EncodeStatus::saturated};
  return {static_cast<std::uint32_t>(static_cast<std::int64_t>(r)), EncodeStatus::in_range};
}

Encoded encode_signed(double x) noexcept {
  Encoded e = round_and_clamp(x, -32768.0, 32767.0);
  // The clamped value is in int16 range; its two's complement pattern is the raw value.
  e.raw = static_cast<std::uint16_t>(static_cast<std::int16_t>(static_cast<std::int32_t>(e.raw)));
  return e;
}

// Counts wrap modulo 2^16 so the controller can take differences; fmod is exact for any
// finite double, so even a count far beyond 2^63 wraps correctly.
Encoded encode_counter(double value) noexcept {
  if (!std::isfinite(value)) return {0, EncodeStatus::not_finite};
  double r = std::fmod(std::round(value), 65536.0);
  if (r < 0) r += 65536.0;
  return {static_cast<std::uint32_t>(r), EncodeStatus::in_range};
}

// Beyond the largest finite single the conversion is undefined, so clamp first.
Encoded encode_float32(double value) noexcept {
  constexpr double max = std::numeric_limits<float>::max();
  if (value > max)
    return {std::bit_cast<std::uint32_t>(static_cast<float>(max)), EncodeStatus::saturated};
  if (value < -max)
    return {std::bit_cast<std::uint32_t>(static_cast<float>(-max)), EncodeStatus::saturated};
  return {std::bit_cast<std::uint32_t>(static_cast<float>(value)), EncodeStatus::in_range};
}

}  // namespace

Encoded encode(const RegisterSpec& spec, double value) noexcept {
  if (std::isnan(value)) return {0, EncodeStatus::not_finite};
  switch (spec.encoding) {
    case Encoding::unsigned_offset:
      return round_and_clamp(value / spec.scale + spec.offset, 0.0, 65535.0);
    case Encoding::signed_scaled:
      return encode_signed(value / spec.scale);
    case Encoding::counter:
      return encode_counter(value);
    case Encoding::float32:
      return encode_float32(value);
    case Encoding::pwm:
      return round_and_clamp(value / spec.scale + spec.offset, 0.0, 1023.0);
  }
  return {0, EncodeStatus::not_finite};
}

double decode(const RegisterSpec& spec, std::uint32_t raw) noexcept {
  switch (spec.encoding) {
    case Encoding::unsigned_offset:
      return (static_cast<double>(raw & 0xFFFFu) - spec.offset) * spec.scale;
    case Encoding::signed_scaled:
      return static_cast<double>(static_cast<std::int16_t>(static_cast<std::uint16_t>(raw))) *
             spec.scale;
    case Encoding::counter:
      return static_cast<double>(raw & 0xFFFFu);
    case Encoding::float32:
      return static_cast<double>(std::bit_cast<float>(raw));
    case Encoding::pwm:  // a duty cannot exceed 100 %: anything above 1023 is 1023
      return (static_cast<double>(std::min<std::uint32_t>(raw & 0xFFFFu, 1023u)) - spec.offset) *
             spec.scale;
  }
  return 0.0;
}

}  // namespace cadmus::link
