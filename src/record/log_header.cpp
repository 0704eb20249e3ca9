#include "log_header.hpp"

#include <cmath>
#include <cstring>

#include "byte_codec.hpp"
#include "cadmus/record/log_format.hpp"

namespace cadmus::record::detail {

namespace {

// Kind and Type are stored as their position in plant.hpp's enums; the reader
// refuses anything past the last one.
constexpr std::uint8_t kind_count = 7;   // state .. output
constexpr std::uint8_t type_count = 10;  // f32 .. u64

// name, unit, kind, type: how a column and a plant variable both begin.
struct Named {
  std::string name, unit;
  plant::Kind kind;
  plant::Type type;
};

void put_named(ByteWriter& w, const std::string& name, const std::string& unit, plant::Kind kind,
               plant::Type type) {
  w.str(name);
  w.str(unit);
  w.u8(static_cast<std::uint8_t>(kind));
  w.u8(static_cast<std::uint8_t>(type));
}

Named get_named(ByteCursor& c, const std::string& who) {
  Named n;
  n.name = c.str("name of " + who);
  n.unit = c.str("unit of " + who);
  const std::string named = who + " ('" + n.name + "')";
  const std::uint64_t at = c.offset();
  const std::uint8_t k = c.u8("kind of " + named);
  if (k >= kind_count) c.fail(named + ": kind " + std::to_string(k) + " is not one of 0..6", at);
  const std::uint8_t t = c.u8("type of " + named);
  if (t >= type_count)
    c.fail(named + ": type " + std::to_string(t) + " is not one of 0..9", at + 1);
  n.kind = static_cast<plant::Kind>(k);
  n.type = static_cast<plant::Type>(t);
  return n;
}

void encode_body(ByteWriter& w, const LogHeader& h) {
  const run::RecordLayout& l = h.layout;
  w.f64(l.step_s);
  w.u64(l.seed);
  w.i64(h.start_unix_ns);
  w.u64(h.record_every);
  w.str(l.plant_name);
  w.str(l.scenario_file);
  w.u32(static_cast<std::uint32_t>(l.columns.size()));
  for (const auto& c : l.columns) put_named(w, c.name, c.unit, c.kind, c.type);
  w.u32(static_cast<std::uint32_t>(h.variables.size()));
  for (const auto& v : h.variables) {
    put_named(w, v.name, v.unit, v.kind, v.type);
    w.u64(v.length);
    w.f64(v.min);
    w.f64(v.max);
  }
  w.u32(static_cast<std::uint32_t>(l.scenario_events.size()));
  for (const auto& e : l.scenario_events) w.str(e);
}

}  // namespace

std::vector<unsigned char> encode_header(const LogHeader& header) {
  std::vector<unsigned char> block(log_preamble_bytes);
  ByteWriter w(block);
  encode_body(w, header);
  const std::size_t body = block.size() - log_preamble_bytes;
  std::memcpy(block.data(), log_magic, sizeof log_magic);
  put_le(block.data() + 8, log_format_version, 2);
  put_le(block.data() + 10, 0, 2);  // flags, none defined
  put_le(block.data() + 12, body, 4);
  w.u32(crc32(block));
  return block;
}

LogHeader decode_header_body(const unsigned char* body, std::size_t size,
                             const std::string& context) {
  ByteCursor c(body, size, log_preamble_bytes, context);
  LogHeader h;
  run::RecordLayout& l = h.layout;
  l.step_s = c.f64("step_s");
  // Every row's step is its time over this period: a crafted zero, negative
  // or non-finite period would make each of them meaningless.
  if (!(std::isfinite(l.step_s) && l.step_s > 0.0))
    c.fail("step_s is " + std::to_string(l.step_s) + ", not a positive finite period",
           log_preamble_bytes);
  l.seed = c.u64("seed");
  h.start_unix_ns = c.i64("start time");
  h.record_every = c.u64("record_every");
  l.plant_name = c.str("plant name");
  l.scenario_file = c.str("scenario file");
  const std::uint32_t columns = c.u32("column count");
  for (std::uint32_t i = 0; i < columns; ++i) {
    Named n = get_named(c, "column " + std::to_string(i));
    l.columns.push_back({std::move(n.name), std::move(n.unit), n.kind, n.type});
  }
  const std::uint32_t variables = c.u32("variable count");
  for (std::uint32_t i = 0; i < variables; ++i) {
    const std::string who = "variable " + std::to_string(i);
    Named n = get_named(c, who);
    plant::VariableInfo v{std::move(n.name), std::move(n.unit), n.kind, n.type, 0, 0, 0};
    v.length = c.u64("length of " + who);
    v.min = c.f64("min of " + who);
    v.max = c.f64("max of " + who);
    h.variables.push_back(std::move(v));
  }
  const std::uint32_t events = c.u32("scenario event count");
  for (std::uint32_t i = 0; i < events; ++i)
    l.scenario_events.push_back(c.str("text of scenario event " + std::to_string(i)));
  if (c.left() != 0) {
    c.fail("header has " + std::to_string(c.left()) + " bytes after its last field", c.offset());
  }
  return h;
}

}  // namespace cadmus::record::detail
