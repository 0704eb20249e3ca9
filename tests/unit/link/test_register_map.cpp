// The register map: encodings round-trip within half a raw count and saturate (counted),
// float32 spans two registers, protocol-side reads and writes are counted, and every bad
// map is refused before a run with a message naming the register.
#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "cadmus/error.hpp"
#include "cadmus/link/register_encoding.hpp"
#include "cadmus/link/register_map.hpp"
#include "cadmus/verilated/cores.hpp"

namespace {

using namespace cadmus::link;

RegisterSpec command(int id, std::string name, Encoding e, double offset = 0, double scale = 1) {
  return {id, std::move(name), Direction::command, e, offset, scale};
}
RegisterSpec sensor(int id, std::string name, Encoding e, double offset = 0, double scale = 1) {
  return {id, std::move(name), Direction::sensor, e, offset, scale};
}

std::uint32_t float_bits(float f) { return std::bit_cast<std::uint32_t>(f); }

TEST(RegisterMap, ThesisTorqueEncodingDecodesWrites) {
  RegisterMap map({command(0, "torque", Encoding::unsigned_offset, 512, 0.0625)});
  EXPECT_EQ(map.peek_raw(0), 512) << "an unwritten command holds the encoding of 0";
  EXPECT_EQ(map.command_value(0), 0.0);
  EXPECT_TRUE(map.write_raw(0, 0x0230));
  EXPECT_EQ(map.command_value(0), 3.0);  // (560 - 512) x 0.0625, exact in binary
  EXPECT_TRUE(map.write_raw(0, 0));
  EXPECT_EQ(map.command_value(0), -32.0);
  EXPECT_TRUE(map.write_raw(0, 65535));
  EXPECT_EQ(map.command_value(0), (65535.0 - 512.0) * 0.0625);
  EXPECT_EQ(map.counters().writes, 3u);
}

// Quantisation to the nearest raw count: the round trip is off by at most half a count.
TEST(RegisterMap, UnsignedSensorRoundTripsAndSaturates) {
  const double scale = 0.01;
  RegisterMap map({sensor(3, "angle", Encoding::unsigned_offset, 1000.5, scale)});
  for (double v = -10.0; v <= 600.0; v += 0.37) {
    map.set_sensor(3, v);
    EXPECT_NEAR(map.value(3), v, scale / 2 * (1 + 1e-9)) << v;
  }
  EXPECT_EQ(map.counters().saturated_sensors, 0u);
  map.set_sensor(3, 1e9);
  EXPECT_EQ(map.peek_raw(3), 65535);
  map.set_sensor(3, -1e9);
  EXPECT_EQ(map.peek_raw(3), 0);
  map.set_sensor(3, std::numeric_limits<double>::infinity());
  EXPECT_EQ(map.peek_raw(3), 65535);
  EXPECT_EQ(map.counters().saturated_sensors, 3u);
}

TEST(RegisterMap, SignedSensorIsTwosComplementAndSaturates) {
  const double scale = 0.001;
  RegisterMap map({sensor(1, "speed", Encoding::signed_scaled, 0, scale),
                   sensor(2, "inverted", Encoding::signed_scaled, 0, -2.0)});
  map.set_sensor(1, -1.5);
  EXPECT_EQ(map.peek_raw(1), 0xFA24);  // -1500
  EXPECT_NEAR(map.value(1), -1.5, scale / 2);
  for (double v = -32.0; v <= 32.0; v += 0.0173) {
    map.set_sensor(1, v);
    EXPECT_NEAR(map.value(1), v, scale / 2 * (1 + 1e-9)) << v;
  }
  map.set_sensor(1, 40.0);
  EXPECT_EQ(map.peek_raw(1), 0x7FFF);
  map.set_sensor(1, -40.0);
  EXPECT_EQ(map.peek_raw(1), 0x8000);
  EXPECT_EQ(map.counters().saturated_sensors, 2u);
  map.set_sensor(2, 10.0);  // a negative scale flips the sign of the raw value
  EXPECT_EQ(map.peek_raw(2), static_cast<std::uint16_t>(-5));
  EXPECT_EQ(map.value(2), 10.0);
}

TEST(RegisterMap, CounterWrapsModulo65536) {
  RegisterMap map({sensor(7, "encoder", Encoding::counter)});
  map.set_sensor(7, 70000);
  EXPECT_EQ(map.peek_raw(7), 70000 - 65536);
  map.set_sensor(7, -1);
  EXPECT_EQ(map.peek_raw(7), 65535);
  map.set_sensor(7, 4503599627370496.0 + 5.0);  // 2^52 + 5: exact, a multiple of 2^16 plus 5
  EXPECT_EQ(map.peek_raw(7), 5);
  map.set_sensor(7, 1e300);  // an integer with hundreds of trailing zero bits
  EXPECT_EQ(map.peek_raw(7), 0);
  // The controller's difference modulo 2^16 is the true change across the wrap.
  map.set_sensor(7, 65535);
  const std::uint16_t before = map.read_raw(7);
  map.set_sensor(7, 65537);
  const std::uint16_t after = map.read_raw(7);
  EXPECT_EQ(static_cast<std::uint16_t>(after - before), 2);
  EXPECT_EQ(map.counters().saturated_sensors, 0u);
  map.set_sensor(7, std::numeric_limits<double>::infinity());  // no end to saturate to
  EXPECT_EQ(map.peek_raw(7), 65537 - 65536);
  EXPECT_EQ(map.counters().nonfinite_sensors, 1u);
}

TEST(RegisterMap, Float32SensorSpansTwoRegistersHighHalfFirst) {
  RegisterMap map({sensor(4, "strength", Encoding::float32)});
  const float v = 3.14159f;
  map.set_sensor(4, v);
  EXPECT_EQ(map.read_raw(4), float_bits(v) >> 16);
  EXPECT_EQ(map.read_raw(5), float_bits(v) & 0xFFFFu);
  EXPECT_EQ(map.value(4), static_cast<double>(v));
  EXPECT_EQ(map.counters().unmapped_reads, 0u) << "both halves are mapped";
  map.set_sensor(4, 1e39);
  EXPECT_EQ(map.value(4), static_cast<double>(std::numeric_limits<float>::max()));
  map.set_sensor(4, -1e39);
  EXPECT_EQ(map.value(4), -static_cast<double>(std::numeric_limits<float>::max()));
  EXPECT_EQ(map.counters().saturated_sensors, 2u);
  map.set_sensor(5, 1.0);  // the low half does not start a register
  EXPECT_EQ(map.counters().misdirected_sets, 1u);
}

TEST(RegisterMap, Float32CommandNeedsBothHalvesAndKeepsLastFiniteValue) {
  RegisterMap map({command(10, "force", Encoding::float32)});
  EXPECT_EQ(map.command_register_count(), 2);
  const std::uint32_t bits = float_bits(-1234.5f);
  EXPECT_TRUE(map.write_raw(10, static_cast<std::uint16_t>(bits >> 16)));
  EXPECT_FALSE(map.commands_complete());
  EXPECT_TRUE(map.write_raw(11, static_cast<std::uint16_t>(bits & 0xFFFFu)));
  EXPECT_TRUE(map.commands_complete());
  EXPECT_EQ(map.command_value(10), -1234.5);
  EXPECT_TRUE(map.write_raw(10, 0x7FC0));  // a quiet NaN's high half
  EXPECT_TRUE(map.write_raw(11, 0x0000));
  EXPECT_EQ(map.command_value(10), -1234.5);
  EXPECT_TRUE(map.write_raw(10, 0x7F80));  // +infinity
  EXPECT_EQ(map.command_value(10), -1234.5);
  EXPECT_EQ(map.counters().nonfinite_commands, 2u);
  EXPECT_EQ(map.command_value(11), 0.0) << "the low half is no register of its own";
}

TEST(RegisterMap, NanSensorLeavesTheRegisterAndIsCounted) {
  RegisterMap map(
      {sensor(0, "a", Encoding::unsigned_offset, 0, 1), sensor(2, "f", Encoding::float32)});
  map.set_sensor(0, 42);
  map.set_sensor(2, 2.5);
  map.set_sensor(0, std::nan(""));
  map.set_sensor(2, std::nan(""));
  EXPECT_EQ(map.value(0), 42.0);
  EXPECT_EQ(map.value(2), 2.5);
  EXPECT_EQ(map.counters().nonfinite_sensors, 2u);
}

TEST(RegisterMap, ProtocolSideRefusalsAreCounted) {
  RegisterMap map(
      {command(0, "u", Encoding::unsigned_offset, 512, 0.0625), sensor(1, "y", Encoding::counter)});
  map.set_sensor(1, 77);
  EXPECT_EQ(map.read_raw(1), 77);
  EXPECT_EQ(map.read_raw(0), 512) << "a command reads back what it holds";
  EXPECT_EQ(map.read_raw(2), 0);
  EXPECT_EQ(map.read_raw(-1), 0);
  EXPECT_EQ(map.read_raw(26), 0);
  EXPECT_EQ(map.read_raw(255), 0);
  EXPECT_FALSE(map.write_raw(1, 5));
  EXPECT_FALSE(map.write_raw(2, 5));
  EXPECT_FALSE(map.write_raw(26, 5));
  EXPECT_FALSE(map.write_raw(-3, 5));
  EXPECT_EQ(map.read_raw(1), 77) << "a refused write changes nothing";
  const auto& c = map.counters();
  EXPECT_EQ(c.reads, 3u);
  EXPECT_EQ(c.unmapped_reads, 4u);
  EXPECT_EQ(c.refused_writes, 4u);
  EXPECT_EQ(c.writes, 0u);
  EXPECT_FALSE(map.commands_complete());
  map.set_sensor(0, 1.0);
  map.set_sensor(9, 1.0);
  EXPECT_EQ(c.misdirected_sets, 2u);
  EXPECT_EQ(map.command_value(1), 0.0);
}

TEST(RegisterMap, CommandSetIsCompleteWhenEveryCommandRegisterIsWritten) {
  RegisterMap map({command(0, "az", Encoding::unsigned_offset, 512, 0.0625),
                   command(1, "el", Encoding::signed_scaled, 0, 0.01),
                   command(2, "f", Encoding::float32), sensor(5, "s", Encoding::counter)});
  EXPECT_EQ(map.command_register_count(), 4);
  for (int round = 0; round < 3; ++round) {
    EXPECT_TRUE(map.write_raw(0, 1));
    EXPECT_TRUE(map.write_raw(0, 2));
    EXPECT_TRUE(map.write_raw(2, 0));
    EXPECT_TRUE(map.write_raw(1, 3));
    EXPECT_FALSE(map.write_raw(5, 3));
    EXPECT_FALSE(map.commands_complete()) << "register 3 (the low half) is still unwritten";
    EXPECT_TRUE(map.write_raw(3, 0));
    EXPECT_TRUE(map.commands_complete());
    map.clear_written();
    EXPECT_FALSE(map.commands_complete());
  }
  RegisterMap sensors_only({sensor(0, "s", Encoding::counter)});
  EXPECT_FALSE(sensors_only.commands_complete()) << "nothing can complete an empty command set";
}

TEST(RegisterMap, FindsSpecsByName) {
  RegisterMap map(
      {command(3, "torque", Encoding::signed_scaled), sensor(8, "angle", Encoding::counter)});
  ASSERT_NE(map.find("angle"), nullptr);
  EXPECT_EQ(map.find("angle")->id, 8);
  EXPECT_EQ(map.find("speed"), nullptr);
  EXPECT_EQ(map.specs().size(), 2u);
}

void expect_rejected(std::vector<RegisterSpec> specs, const std::string& fragment) {
  try {
    RegisterMap map(std::move(specs));
    ADD_FAILURE() << "accepted a map that should fail with: " << fragment;
  } catch (const cadmus::Error& e) {
    EXPECT_EQ(e.code(), cadmus::ErrorCode::invalid_argument);
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
  }
}

TEST(RegisterMap, RefusesBadMapsNamingTheRegister) {
  const double nan = std::nan("");
  const double inf = std::numeric_limits<double>::infinity();
  expect_rejected({command(26, "far", Encoding::unsigned_offset)},
                  "'far' (id 26): id outside 0..25");
  expect_rejected({command(-1, "neg", Encoding::unsigned_offset)}, "'neg' (id -1): id outside");
  expect_rejected({command(2, "a", Encoding::unsigned_offset), sensor(2, "b", Encoding::counter)},
                  "'b' (id 2): register 2 is already used by 'a'");
  expect_rejected({sensor(4, "f", Encoding::float32), sensor(5, "g", Encoding::counter)},
                  "'g' (id 5): register 5 is already used by 'f'");
  expect_rejected({sensor(6, "g", Encoding::counter), sensor(5, "f", Encoding::float32)},
                  "'f' (id 5): register 6 is already used by 'g'");
  expect_rejected({sensor(25, "f", Encoding::float32)}, "'f' (id 25): a float32 needs registers");
  expect_rejected(
      {command(0, "a", Encoding::signed_scaled), command(1, "a", Encoding::signed_scaled)},
      "'a' (id 1): name already used by register id 0");
  expect_rejected({command(0, "", Encoding::signed_scaled)}, "register id 0 has an empty name");
  expect_rejected({command(0, "z", Encoding::unsigned_offset, 512, 0)}, "'z' (id 0): scale 0");
  expect_rejected({command(0, "n", Encoding::unsigned_offset, 512, nan)}, "'n' (id 0): scale");
  expect_rejected({command(0, "i", Encoding::signed_scaled, 0, inf)}, "'i' (id 0): scale");
  expect_rejected({command(0, "o", Encoding::unsigned_offset, inf, 1)}, "'o' (id 0): offset");
  expect_rejected({command(0, "s", Encoding::signed_scaled, 3, 1)},
                  "'s' (id 0): offset 3.000000 applies to the unsigned and pwm encodings only");
  expect_rejected({sensor(0, "c", Encoding::counter, 0, 2)},
                  "'c' (id 0): scale 2.000000 applies to the unsigned, signed and pwm encodings only");
  expect_rejected({sensor(0, "f", Encoding::float32, 0, 0.5)}, "'f' (id 0): scale 0.5");
  expect_rejected({command(0, "enc", Encoding::counter)},
                  "'enc' (id 0): the counter encoding is for sensors only");
  expect_rejected({command(0, "e", static_cast<Encoding>(7))},
                  "'e' (id 0): encoding 7 is not one of");
  expect_rejected({{0, "d", static_cast<Direction>(5), Encoding::counter, 0, 1}},
                  "'d' (id 0): direction 5 is neither command nor sensor");
}

// A Verilated core only where the register has the part and the build has the core;
// never the C++ class in its place (cadmus/verilated/cores.hpp).
TEST(RegisterMap, RefusesAVerilatedCoreTheRegisterOrTheBuildCannotRun) {
  RegisterSpec counter = sensor(0, "count", Encoding::counter);
  counter.verilated_encoder = true;
  expect_rejected({counter}, "'count' (id 0): the Verilated encoder core needs a pwm sensor with an encoder");
  RegisterSpec level = command(0, "level", Encoding::unsigned_offset);
  level.verilated_pwm_receiver = true;
  expect_rejected({level}, "'level' (id 0): the Verilated pwm_receiver core needs the pwm encoding");
  // A period the build has no receiver model for (in a build without Verilator: any).
  const auto built = cadmus::verilated::pwm_periods();
  std::int64_t missing = 1023;
  while (std::find(built.begin(), built.end(), missing) != built.end()) ++missing;
  RegisterSpec line = command(0, "torque", Encoding::pwm, 512);
  line.pwm_period_ticks = missing;
  line.verilated_pwm_receiver = true;
  expect_rejected({line}, cadmus::verilated::built()
                              ? "'torque' (id 0): this build's Verilated pwm_receiver has PWM periods of"
                              : "'torque' (id 0): this build has no Verilated cores: configure with");
}

TEST(RegisterEncoding, FreeFunctionsAgreeWithTheMap) {
  const RegisterSpec s = sensor(0, "x", Encoding::unsigned_offset, 512, 0.0625);
  EXPECT_EQ(encode(s, 3.0).raw, 560u);
  EXPECT_EQ(encode(s, 3.0).status, EncodeStatus::in_range);
  EXPECT_EQ(encode(s, 1e6).status, EncodeStatus::saturated);
  EXPECT_EQ(encode(s, std::nan("")).status, EncodeStatus::not_finite);
  EXPECT_EQ(decode(s, 560u), 3.0);
  EXPECT_EQ(width(Encoding::float32), 2);
  EXPECT_EQ(width(Encoding::counter), 1);
}

}  // namespace
