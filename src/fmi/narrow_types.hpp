// FMI 3's numeric types besides Float64, Int32 and Int64 (Float32, Int8,
// UInt8, Int16, UInt16, UInt32, UInt64): each is held in a Cadmus variable of
// the same storage type, so the plant's own storage range (plant.hpp
// storage_range, range_problem) is the type's, and a value set from a
// register, --set or the monitor is refused outside it as for any plant.
// Each value lives in an 8-byte slot, written as its own type at its start.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstring>

#include "cadmus/plant/plant.hpp"
#include "model_description.hpp"

namespace cadmus::fmi {

// The plant storage type a value of type `t` is held in.
inline plant::Type plant_type(ValueType t) {
  switch (t) {
    case ValueType::real:
    case ValueType::int64: return plant::Type::f64;
    case ValueType::integer:
    case ValueType::boolean: return plant::Type::i32;
    case ValueType::float32: return plant::Type::f32;
    case ValueType::int8: return plant::Type::i8;
    case ValueType::uint8: return plant::Type::u8;
    case ValueType::int16: return plant::Type::i16;
    case ValueType::uint16: return plant::Type::u16;
    case ValueType::uint32: return plant::Type::u32;
    case ValueType::uint64: break;
  }
  return plant::Type::u64;
}

inline std::size_t size_of(ValueType t) {
  switch (t) {
    case ValueType::int8:
    case ValueType::uint8: return 1;
    case ValueType::int16:
    case ValueType::uint16: return 2;
    case ValueType::float32:
    case ValueType::integer:
    case ValueType::boolean:
    case ValueType::uint32: return 4;
    default: return 8;
  }
}

// The FMI 3 element name, for messages.
inline const char* fmi3_name(ValueType t) {
  static const char* const names[] = {"Float64", "Int32", "Boolean", "Int64", "Float32", "Int8",
                                      "UInt8",   "Int16", "UInt16",  "UInt32", "UInt64"};
  return names[static_cast<int>(t)];
}

// A start value (already checked against the storage range) into its slot.
inline std::uint64_t narrow_slot(ValueType t, double v) {
  std::uint64_t slot = 0;
  auto put = [&](auto x) { std::memcpy(&slot, &x, sizeof x); };
  switch (t) {
    case ValueType::float32: put(static_cast<float>(v)); break;
    case ValueType::int8: put(static_cast<std::int8_t>(v)); break;
    case ValueType::uint8: put(static_cast<std::uint8_t>(v)); break;
    case ValueType::int16: put(static_cast<std::int16_t>(v)); break;
    case ValueType::uint16: put(static_cast<std::uint16_t>(v)); break;
    case ValueType::uint32: put(static_cast<std::uint32_t>(v)); break;
    default: put(static_cast<std::uint64_t>(v)); break;
  }
  return slot;
}

}  // namespace cadmus::fmi
