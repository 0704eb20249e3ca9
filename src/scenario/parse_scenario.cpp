// scenario.yaml -> ScenarioSpec, with the plant parser's YAML helpers.
#include "parse_scenario.hpp"

#include <cmath>
#include <fstream>

#include "cadmus/error.hpp"
#include "plantdef/yaml_reader.hpp"

namespace cadmus::scenario {
namespace {

using link::Direction;
using link::Encoding;
using plantdef::YamlReader;

const std::vector<std::string> top_fields = {
    "plant", "description", "parameters", "initial", "inputs", "clock", "link", "registers",
    "disturbances", "duration", "stop_when", "finish_when", "record", "seed", "events", "controller", "monitor",
    "solver", "score"};

class Parser : private YamlReader {
 public:
  Parser(std::vector<std::string> lines, plantdef::Diagnostics& d) : YamlReader(std::move(lines), d) {}
  void parse(const YAML::Node& root, ScenarioSpec& s);

 private:
  std::optional<VariableRef> variable(const YAML::Node& n, const std::string& what);
  void overrides(const YAML::Node& n, const std::string& what, std::vector<Override>& out);
  void clock(const YAML::Node& n, ClockSpec& c);
  void link(const YAML::Node& n, LinkSpec& l);
  void modbus_link(const YAML::Node& n, LinkSpec& l);
  void registers(const YAML::Node& n, LinkSpec& l);
  std::optional<RegisterBinding> register_binding(const YAML::Node& key, const YAML::Node& value);
  void pwm_line(const YAML::Node& n, const std::string& context, link::RegisterSpec& spec);
  void encoder(const YAML::Node& n, const std::string& context, RegisterBinding& r);
  void disturbances(const YAML::Node& n, std::vector<DisturbanceBinding>& out);
  void source_fields(const YAML::Node& v, DisturbanceBinding& d);
  void gcode_fields(const YAML::Node& v, DisturbanceBinding& d, const std::string& context);
  std::optional<Condition> condition(const YAML::Node& n, const std::string& what);
  void conditions(const YAML::Node& n, const std::string& what, std::vector<Condition>& out);
  void events(const YAML::Node& n, std::vector<Event>& out);
  void actions(const YAML::Node& e, Event& ev);
  void record(const YAML::Node& n, RecordSpec& r);
  void controller(const YAML::Node& n, ScenarioSpec& s);
  void monitor(const YAML::Node& n, MonitorSpec& m);
  void solver(const YAML::Node& n, SolverOverride& o);
  void score(const YAML::Node& n, std::vector<ScoreSpec>& out);
  std::optional<ScoreSpec> score_item(const YAML::Node& key, const YAML::Node& value);
  std::optional<std::int64_t> integer(const YAML::Node& n, const std::string& what);
  template <class T>
  void choose(const YAML::Node& n, const std::string& what,
              const std::vector<std::pair<std::string, T>>& options, T& out);
};

// "name" or "name[3]"; nullopt for anything else ("name[", "name[x]").
std::optional<VariableRef> variable_ref(const std::string& text, Location where) {
  VariableRef v{text, 0, where};
  const auto open = text.find('[');
  if (open == std::string::npos) return text.empty() ? std::nullopt : std::optional(v);
  const auto close = text.find(']', open);
  const std::string index = text.substr(open + 1, close == std::string::npos ? 0 : close - open - 1);
  if (open == 0 || close != text.size() - 1 || index.empty() ||
      index.find_first_not_of("0123456789") != std::string::npos) {
    return std::nullopt;
  }
  v.name = text.substr(0, open);
  v.element = std::stoul(index);
  v.indexed = true;
  return v;
}

std::optional<VariableRef> Parser::variable(const YAML::Node& n, const std::string& what) {
  const auto text = scalar(n, what);
  if (!text) return std::nullopt;
  auto v = variable_ref(*text, at(n));
  if (!v) error(n, what + " '" + *text + "' must be a name or name[index]");
  return v;
}

std::optional<std::int64_t> Parser::integer(const YAML::Node& n, const std::string& what) {
  const auto v = number(n, what);
  if (!v) return std::nullopt;
  if (*v != std::floor(*v) || std::abs(*v) > 9007199254740992.0) {
    error(n, what + " must be a whole number, got " + n.Scalar());
    return std::nullopt;
  }
  return static_cast<std::int64_t>(*v);
}

template <class T>
void Parser::choose(const YAML::Node& n, const std::string& what,
                    const std::vector<std::pair<std::string, T>>& options, T& out) {
  const auto text = scalar(n, what);
  if (!text) return;
  std::string names;
  for (const auto& [name, value] : options) {
    if (name == *text) {
      out = value;
      return;
    }
    names += (names.empty() ? "" : ", ") + name;
  }
  error(n, "unknown " + what + " '" + *text + "'; one of " + names);
}

void Parser::overrides(const YAML::Node& n, const std::string& what, std::vector<Override>& out) {
  if (!expect_map(n, what)) return;
  for (auto it = n.begin(); it != n.end(); ++it) {
    const auto v = variable(it->first, "a name in " + what);
    const auto value = number(it->second, what + " value for '" + it->first.Scalar() + "'");
    if (v && value) out.push_back({*v, *value});
  }
}

void Parser::clock(const YAML::Node& n, ClockSpec& c) {
  c.where = at(n);
  if (n.IsScalar()) {  // `clock: lockstep`
    choose<ClockMode>(n, "clock mode",
                      {{"offline", ClockMode::offline}, {"realtime", ClockMode::realtime},
                       {"scaled", ClockMode::scaled}, {"lockstep", ClockMode::lockstep}},
                      c.mode);
    return;
  }
  if (!expect_map(n, "clock")) return;
  check_fields(n, {"mode", "factor", "stall_timeout", "start_timeout", "pace", "priority", "cpu",
                   "overrun"},
               "clock");
  if (const auto m = n["mode"]) {
    choose<ClockMode>(m, "clock mode",
                      {{"offline", ClockMode::offline}, {"realtime", ClockMode::realtime},
                       {"scaled", ClockMode::scaled}, {"lockstep", ClockMode::lockstep}},
                      c.mode);
  } else {
    error(n, "clock needs 'mode': offline, realtime, scaled or lockstep");
  }
  if (const auto f = n["factor"]) {
    c.factor = number(f, "clock factor").value_or(1.0);
    if (!(c.factor > 0.0) || !std::isfinite(c.factor)) {
      error(f, "clock factor must be positive (simulated seconds per wall second)");
    }
  }
  if (const auto s = n["stall_timeout"]) {
    c.stall_timeout_s = number(s, "stall timeout").value_or(2.0);
    if (!(c.stall_timeout_s > 0.0)) error(s, "stall timeout must be a positive time in seconds");
  }
  if (const auto s = n["start_timeout"]) {
    c.start_timeout_s = number(s, "start timeout").value_or(0.0);
    if (!(c.start_timeout_s >= 0.0)) error(s, "start timeout must be 0 (no limit) or a time in seconds");
  }
  if (const auto p = n["pace"]) {
    c.pace = number(p, "clock pace").value_or(0.0);
    if (!(c.pace >= 0.0)) error(p, "clock pace must be 0 (no limit) or simulated seconds per wall second");
  }
  if (const auto p = n["priority"]) {
    c.priority = static_cast<int>(integer(p, "priority").value_or(0));
    if (c.priority < 0 || c.priority > 99) error(p, "priority must be 1 to 99 (SCHED_FIFO), or 0");
  }
  if (const auto cpu = n["cpu"]) c.cpu = static_cast<int>(integer(cpu, "cpu").value_or(-1));
  if (const auto o = n["overrun"]) {
    choose<OverrunPolicy>(o, "overrun policy",
                          {{"skip", OverrunPolicy::skip}, {"catch_up", OverrunPolicy::catch_up}},
                          c.overrun);
  }
}

void Parser::link(const YAML::Node& n, LinkSpec& l) {
  l.where = at(n);
  if (!expect_map(n, "link")) return;
  check_fields(n, {"transport", "device", "baud", "parity", "data_bits", "stop_bits", "bind",
                   "port", "inter_byte_timeout", "unit", "word_order", "max_masters"},
               "link");
  if (const auto t = n["transport"]) {
    choose<Transport>(t, "transport",
                      {{"serial", Transport::serial}, {"udp", Transport::udp},
                       {"modbus_tcp", Transport::modbus_tcp}, {"modbus_rtu", Transport::modbus_rtu},
                       {"none", Transport::none}},
                      l.transport);
  } else {
    error(n, "link needs 'transport': serial, udp, modbus_tcp, modbus_rtu or none");
  }
  modbus_link(n, l);
  if (const auto d = n["device"]) l.device = scalar(d, "serial device").value_or("");
  if (const auto b = n["baud"]) l.baud = static_cast<int>(integer(b, "baud").value_or(115200));
  if (const auto p = n["parity"]) {
    choose<char>(p, "parity", {{"none", 'N'}, {"even", 'E'}, {"odd", 'O'}, {"N", 'N'}, {"E", 'E'}, {"O", 'O'}},
                 l.parity);
  }
  if (const auto b = n["data_bits"]) l.data_bits = static_cast<int>(integer(b, "data bits").value_or(8));
  if (const auto s = n["stop_bits"]) l.stop_bits = static_cast<int>(integer(s, "stop bits").value_or(1));
  if (const auto b = n["bind"]) l.bind_address = scalar(b, "bind address").value_or("127.0.0.1");
  if (const auto p = n["port"]) {
    l.port = static_cast<int>(integer(p, "port").value_or(5600));
    if (l.port < 0 || l.port > 65535) error(p, "port must be 0 (any free port) to 65535");
  }
  if (const auto t = n["inter_byte_timeout"]) {
    l.inter_byte_timeout_s = number(t, "inter-byte timeout").value_or(0.05);
  }
  if ((l.transport == Transport::serial || l.transport == Transport::modbus_rtu) && l.device.empty()) {
    error(n, "a serial link needs 'device': a path such as /dev/ttyUSB0, or pty");
  }
}

// The Modbus keys (docs/scenario-format.md "link"): a server listens on 1502 unless told.
void Parser::modbus_link(const YAML::Node& n, LinkSpec& l) {
  const bool tcp = l.transport == Transport::modbus_tcp, rtu = l.transport == Transport::modbus_rtu;
  if (tcp && !n["port"]) l.port = 1502;
  if (const auto u = n["unit"]) {
    l.unit = static_cast<int>(integer(u, "unit").value_or(1));
    if (!rtu) error(u, "'unit' applies to transport modbus_rtu only (a TCP server answers any unit)");
    else if (l.unit < 1 || l.unit > 247) error(u, "unit must be a slave address 1 to 247");
  }
  if (const auto w = n["word_order"]) {
    choose<bool>(w, "word order", {{"high_first", false}, {"low_first", true}}, l.low_word_first);
    if (!tcp && !rtu) error(w, "'word_order' applies to the modbus transports only");
  }
  if (const auto m = n["max_masters"]) {
    l.max_masters = static_cast<int>(integer(m, "max_masters").value_or(4));
    if (!tcp) error(m, "'max_masters' applies to transport modbus_tcp only");
    else if (l.max_masters < 1 || l.max_masters > 32) error(m, "max_masters must be 1 to 32");
  }
}

std::optional<RegisterBinding> Parser::register_binding(const YAML::Node& key,
                                                        const YAML::Node& value) {
  RegisterBinding r;
  r.where = at(key);
  const auto id = integer(key, "register number");
  if (!id) return std::nullopt;
  r.spec.id = static_cast<int>(*id);
  const std::string context = "register " + key.Scalar();
  if (!value.IsMap()) {
    error(value, context + " must be a mapping with direction, encoding and variable");
    return std::nullopt;
  }
  check_fields(value, {"direction", "encoding", "offset", "scale", "variable", "encoder", "pwm",
                       "name"},
               context);
  if (const auto d = value["direction"]) {
    choose<Direction>(d, "direction", {{"command", Direction::command}, {"sensor", Direction::sensor}},
                      r.spec.direction);
  } else {
    error(key, context + " needs 'direction': command or sensor");
  }
  if (const auto e = value["encoding"]) {
    choose<Encoding>(e, "encoding",
                     {{"unsigned", Encoding::unsigned_offset}, {"signed", Encoding::signed_scaled},
                      {"counter", Encoding::counter}, {"float32", Encoding::float32},
                      {"pwm", Encoding::pwm}},
                     r.spec.encoding);
  } else {
    error(key, context + " needs 'encoding': unsigned, signed, counter, float32 or pwm");
  }
  if (const auto o = value["offset"]) r.spec.offset = number(o, "offset of " + context).value_or(0.0);
  if (const auto s = value["scale"]) r.spec.scale = number(s, "scale of " + context).value_or(1.0);
  if (const auto v = value["variable"]) {
    if (auto ref = variable(v, "variable of " + context)) r.variable = *ref;
  } else {
    error(key, context + " needs 'variable', the plant variable it carries");
  }
  if (const auto enc = value["encoder"]) encoder(enc, context, r);
  if (const auto p = value["pwm"]) {
    if (r.spec.encoding == Encoding::pwm) pwm_line(p, context, r.spec);
    else error(p, context + ": 'pwm' settings apply to encoding pwm only");
  } else if (r.spec.encoding == Encoding::pwm) {
    error(key, context + " needs 'pwm: {clock_hz: ..., frequency_hz: ...}', its PWM line");
  }
  r.spec.name = value["name"] ? value["name"].Scalar() : r.variable.text();
  return r;
}

// `encoder: {pulses_per_rev: P}`: on a counter, the encoder's count (the run quantises
// the angle); on a pwm sensor, its count difference per period (the register map runs
// the emulator and the decoder).
void Parser::encoder(const YAML::Node& enc, const std::string& context, RegisterBinding& r) {
  if (!expect_map(enc, "encoder of " + context)) return;
  check_fields(enc, {"pulses_per_rev"}, "encoder of " + context);
  const auto p = enc["pulses_per_rev"];
  if (!p) {
    error(enc, "encoder needs 'pulses_per_rev'");
    return;
  }
  const double pulses = number(p, "pulses per revolution").value_or(0.0);
  if (!(pulses > 0.0)) {
    error(p, "pulses per revolution must be positive");
    return;
  }
  if (r.spec.encoding != Encoding::pwm) {
    r.encoder_pulses_per_rev = pulses;
    return;
  }
  if (r.spec.direction == Direction::command) error(enc, context + ": an encoder is a sensor");
  if (pulses != std::floor(pulses) || pulses > 2147483648.0)
    error(p, "pulses per revolution must be a whole number up to 2^31, got " + p.Scalar());
  else
    r.spec.encoder_pulses_per_rev = static_cast<std::int64_t>(pulses);
}

// `pwm: {clock_hz: C, frequency_hz: F, phase: f}`: one PWM period is C / F clock ticks,
// which must be whole; the receiver's periods start f x period later (0 <= f < 1).
void Parser::pwm_line(const YAML::Node& n, const std::string& context, link::RegisterSpec& spec) {
  const std::string what = "pwm of " + context;
  if (!expect_map(n, what)) return;
  check_fields(n, {"clock_hz", "frequency_hz", "phase"}, what);
  const auto clock = n["clock_hz"];
  const auto frequency = n["frequency_hz"];
  if (!clock || !frequency) {
    error(n, what + " needs 'clock_hz' and 'frequency_hz'");
    return;
  }
  const auto c = number(clock, "PWM clock");
  const auto f = number(frequency, "PWM frequency");
  if (!c || !f) return;
  if (!(*c > 0.0) || !std::isfinite(*c)) return error(clock, "PWM clock must be a positive rate in Hz");
  if (!(*f > 0.0) || !std::isfinite(*f)) return error(frequency, "PWM frequency must be a positive rate in Hz");
  const double ticks = *c / *f;
  if (ticks < 1.0 || ticks != std::floor(ticks) || ticks > 4503599627370496.0) {
    error(frequency, "the PWM period clock_hz / frequency_hz = " + std::to_string(ticks) +
                         " must be a whole number of clock ticks, at least 1");
    return;
  }
  spec.pwm_period_ticks = static_cast<std::int64_t>(ticks);
  if (const auto ph = n["phase"]) {
    const double phase = number(ph, "PWM receiver phase").value_or(0.0);
    if (!(phase >= 0.0 && phase < 1.0)) return error(ph, "PWM receiver phase must be in [0, 1) of a period");
    spec.pwm_phase_ticks = static_cast<std::int64_t>(std::round(phase * ticks));
    if (spec.pwm_phase_ticks >= spec.pwm_period_ticks) spec.pwm_phase_ticks = spec.pwm_period_ticks - 1;
  }
}

void Parser::registers(const YAML::Node& n, LinkSpec& l) {
  if (!expect_map(n, "registers")) return;
  for (auto it = n.begin(); it != n.end(); ++it) {
    if (auto r = register_binding(it->first, it->second)) l.registers.push_back(*r);
  }
  // The register map's own checks (ids, overlaps, names, encodings), one register
  // more at a time, so that the first one it refuses is named where it was written.
  std::vector<link::RegisterSpec> specs;
  for (const auto& r : l.registers) {
    specs.push_back(r.spec);
    try {
      link::RegisterMap check(specs);
    } catch (const Error& e) {
      diagnostics().error(r.where, e.what());
      return;
    }
  }
}

void Parser::source_fields(const YAML::Node& v, DisturbanceBinding& d) {
  const std::string context = "disturbance '" + d.variable.text() + "'";
  auto num = [&](const char* field, double& out) {
    if (const auto f = v[field]) out = number(f, std::string(field) + " of " + context).value_or(out);
  };
  const auto source = v["source"];
  if (!source) {
    error(v, context + " needs 'source': constant, pulse, random, float32, csv or gcode");
    return;
  }
  choose<SourceKind>(source, "disturbance source",
                     {{"constant", SourceKind::constant}, {"pulse", SourceKind::pulse},
                      {"random", SourceKind::random}, {"float32", SourceKind::float32_file},
                      {"csv", SourceKind::csv_column}, {"gcode", SourceKind::gcode}},
                     d.kind);
  static const std::vector<std::string> common = {"source", "scale"};
  std::vector<std::string> allowed = common;
  switch (d.kind) {
    case SourceKind::constant: allowed.insert(allowed.end(), {"value"}); break;
    case SourceKind::pulse: allowed.insert(allowed.end(), {"amplitude", "period", "duty", "start"}); break;
    case SourceKind::random:
      allowed.insert(allowed.end(), {"distribution", "mean", "min", "max", "std", "stream"});
      break;
    case SourceKind::float32_file:
      allowed.insert(allowed.end(), {"file", "start_sample", "count", "end", "made_by"});
      break;
    case SourceKind::csv_column:
      allowed.insert(allowed.end(), {"file", "column", "header", "delimiter", "decimal",
                                     "start_sample", "count", "end", "made_by"});
      break;
    case SourceKind::gcode:
      allowed.insert(allowed.end(), {"file", "axis", "quantity", "travel_min", "travel_max",
                                     "acceleration", "rapid"});
      break;
  }
  check_fields(v, allowed, context);
  num("scale", d.scale);
  num("value", d.value);
  num("amplitude", d.amplitude);
  num("period", d.period_s);
  num("duty", d.duty);
  num("start", d.start_s);
  num("mean", d.mean);
  num("min", d.minimum);
  num("max", d.maximum);
  num("std", d.standard_deviation);
  if (const auto s = v["stream"]) d.stream = static_cast<std::uint64_t>(integer(s, "stream").value_or(0));
  if (const auto f = v["distribution"]) {
    choose<std::string>(f, "distribution",
                        {{"uniform", "uniform"}, {"normal", "normal"}, {"truncated_normal", "truncated_normal"}},
                        d.distribution);
  }
  if (const auto f = v["file"]) d.file = scalar(f, "file of " + context).value_or("");
  if (const auto m = v["made_by"]) d.made_by = scalar(m, "made_by of " + context).value_or("");
  if (d.kind == SourceKind::gcode) gcode_fields(v, d, context);
  if ((d.kind == SourceKind::float32_file || d.kind == SourceKind::csv_column ||
       d.kind == SourceKind::gcode) &&
      d.file.empty()) {
    error(v, context + " needs 'file'");
  }
  if (const auto c = v["column"]) d.column = scalar(c, "column of " + context).value_or("");
  if (d.kind == SourceKind::csv_column && d.column.empty()) error(v, context + " needs 'column'");
  if (const auto h = v["header"]) d.header = scalar(h, "header").value_or("true") != "false";
  if (const auto c = v["delimiter"]) d.delimiter = scalar(c, "delimiter").value_or(",").c_str()[0];
  if (const auto c = v["decimal"]) d.decimal = scalar(c, "decimal separator").value_or(".").c_str()[0];
  if (const auto s = v["start_sample"]) d.start_sample = integer(s, "start sample").value_or(0);
  if (const auto c = v["count"]) d.count = integer(c, "count").value_or(0);
  if (const auto e = v["end"]) {
    choose<bool>(e, "end of record", {{"repeat", false}, {"hold", true}}, d.hold_last);
  }
}

// `source: gcode`: which axis and quantity of the trajectory, its travel and feed settings.
void Parser::gcode_fields(const YAML::Node& v, DisturbanceBinding& d, const std::string& context) {
  if (const auto a = v["axis"]) {
    choose<std::string>(a, "axis of " + context, {{"x", "x"}, {"y", "y"}, {"z", "z"}}, d.axis);
  } else {
    error(v, context + " needs 'axis': x, y or z");
  }
  if (const auto q = v["quantity"]) {
    choose<std::string>(q, "quantity of " + context,
                        {{"position", "position"}, {"velocity", "velocity"}}, d.quantity);
  }
  auto positive = [&](const char* field, double& out) {
    if (const auto f = v[field]) {
      out = number(f, std::string(field) + " of " + context).value_or(out);
      if (!(out > 0.0) || !std::isfinite(out)) error(f, std::string(field) + " of " + context + " must be positive");
    }
  };
  positive("acceleration", d.acceleration);
  positive("rapid", d.rapid);
  if (const auto f = v["travel_min"]) d.travel_min = number(f, "travel_min of " + context).value_or(d.travel_min);
  if (const auto f = v["travel_max"]) d.travel_max = number(f, "travel_max of " + context).value_or(d.travel_max);
  if (!(d.travel_min < d.travel_max)) error(v, context + ": travel_min must be below travel_max");
}

void Parser::disturbances(const YAML::Node& n, std::vector<DisturbanceBinding>& out) {
  if (!expect_map(n, "disturbances")) return;
  for (auto it = n.begin(); it != n.end(); ++it) {
    DisturbanceBinding d;
    const auto v = variable(it->first, "a disturbance");
    if (!v) continue;
    d.variable = *v;
    if (it->second.IsScalar()) {  // `load_torque: 2.5`, a constant
      d.value = number(it->second, "disturbance value").value_or(0.0);
    } else if (expect_map(it->second, "disturbance '" + v->text() + "'")) {
      source_fields(it->second, d);
    }
    out.push_back(d);
  }
}

// "omega > 800", "theta[1] <= -0.5".
std::optional<Condition> Parser::condition(const YAML::Node& n, const std::string& what) {
  const auto text = scalar(n, what);
  if (!text) return std::nullopt;
  static const std::vector<std::pair<std::string, Comparison>> ops = {
      {"<=", Comparison::less_equal}, {">=", Comparison::greater_equal}, {"==", Comparison::equal},
      {"!=", Comparison::not_equal},  {"<", Comparison::less},           {">", Comparison::greater}};
  for (const auto& [op, comparison] : ops) {
    const auto pos = text->find(op);
    if (pos == std::string::npos) continue;
    auto trim = [](std::string s) {
      s.erase(0, s.find_first_not_of(' '));
      s.erase(s.find_last_not_of(' ') + 1);
      return s;
    };
    const auto name = variable_ref(trim(text->substr(0, pos)), at(n));
    const std::string value_text = trim(text->substr(pos + op.size()));
    char* end = nullptr;
    const double value = std::strtod(value_text.c_str(), &end);
    if (!name || value_text.empty() || *end != '\0' || !std::isfinite(value)) break;
    Condition c;
    c.variable = *name;
    c.comparison = comparison;
    c.value = value;
    c.text = *text;
    return c;
  }
  error(n, what + " '" + *text + "' must read 'name OP number' with OP one of < <= > >= == !=");
  return std::nullopt;
}

void Parser::actions(const YAML::Node& e, Event& ev) {
  auto each = [&](const char* field, ActionKind kind) {
    const auto m = e[field];
    if (!m || !expect_map(m, std::string(field) + " of an event")) return;
    for (auto it = m.begin(); it != m.end(); ++it) {
      const auto v = variable(it->first, std::string("a name to ") + field);
      const auto value = number(it->second, std::string(field) + " value");
      if (v && value) ev.actions.push_back({kind, *v, -1, SensorFault::none, *value});
    }
  };
  each("set", ActionKind::set);
  each("offset", ActionKind::offset);
  each("scale", ActionKind::scale_disturbance);
  if (const auto f = e["fault"]) {
    if (expect_map(f, "fault")) {
      check_fields(f, {"register", "kind", "value"}, "fault");
      Action a;
      a.kind = ActionKind::sensor_fault;
      if (const auto r = f["register"]) a.register_id = static_cast<int>(integer(r, "fault register").value_or(-1));
      else error(f, "a fault needs 'register', the sensor register it falsifies");
      if (const auto k = f["kind"]) {
        choose<SensorFault>(k, "fault kind",
                            {{"bias", SensorFault::bias}, {"gain", SensorFault::gain},
                             {"frozen", SensorFault::frozen}, {"noise", SensorFault::noise},
                             {"none", SensorFault::none}},
                            a.fault);
        if (a.fault == SensorFault::none) a.kind = ActionKind::clear_fault;
      } else {
        error(f, "a fault needs 'kind': bias, gain, frozen, noise or none");
      }
      if (const auto v = f["value"]) a.value = number(v, "fault value").value_or(0.0);
      ev.actions.push_back(a);
    }
  }
  if (ev.actions.empty()) error(e, "an event needs something to do: set, offset, scale or fault");
}

// One condition or a list of them.
void Parser::conditions(const YAML::Node& n, const std::string& what, std::vector<Condition>& out) {
  if (n.IsSequence()) {
    for (const auto& c : n) {
      if (auto cond = condition(c, what)) out.push_back(*cond);
    }
  } else if (auto cond = condition(n, what)) {
    out.push_back(*cond);
  }
}

void Parser::events(const YAML::Node& n, std::vector<Event>& out) {
  if (n.IsNull()) return;
  if (!n.IsSequence()) {
    error(n, "events must be a list of {at: time or when: condition, and set/offset/scale/fault}");
    return;
  }
  for (const auto& e : n) {
    Event ev;
    ev.where = at(e);
    if (!expect_map(e, "an event")) continue;
    check_fields(e, {"at", "when", "set", "offset", "scale", "fault", "note"}, "an event");
    if (const auto a = e["at"]) ev.at_s = number(a, "event time");
    if (const auto w = e["when"]) ev.when = condition(w, "event condition");
    if (!e["at"] && !e["when"]) error(e, "an event needs 'at' (a time in s) or 'when' (a condition)");
    actions(e, ev);
    ev.text = e["note"] ? e["note"].Scalar() : YAML::Dump(e);
    for (auto& c : ev.text) {
      if (c == '\n' || c == '"') c = ' ';
    }
    out.push_back(ev);
  }
}

void Parser::record(const YAML::Node& n, RecordSpec& r) {
  if (n.IsScalar()) {
    r.file = n.Scalar();
    return;
  }
  if (!expect_map(n, "record")) return;
  check_fields(n, {"file", "every", "variables"}, "record");
  if (const auto f = n["file"]) r.file = scalar(f, "record file").value_or("");
  if (const auto e = n["every"]) {
    r.every = static_cast<int>(integer(e, "record every").value_or(1));
    if (r.every < 1) error(e, "record every must be at least 1 (every step)");
  }
  if (const auto v = n["variables"]) {
    if (!v.IsSequence()) {
      error(v, "record variables must be a list of names");
    } else {
      for (const auto& item : v) {
        if (auto ref = variable(item, "a recorded variable")) r.variables.push_back(*ref);
      }
    }
  }
}

void Parser::controller(const YAML::Node& n, ScenarioSpec& s) {
  ControllerSpec c;
  c.where = at(n);
  if (!expect_map(n, "controller")) return;
  check_fields(n, {"command", "exit_timeout"}, "controller");
  const auto cmd = n["command"];
  if (!cmd || !cmd.IsSequence() || cmd.size() == 0) {
    error(cmd ? cmd : n, "controller needs 'command', a list: [program, arg, ...]");
    return;
  }
  for (const auto& a : cmd) c.command.push_back(scalar(a, "a controller argument").value_or(""));
  if (const auto t = n["exit_timeout"]) c.exit_timeout_s = number(t, "exit timeout").value_or(5.0);
  s.controller = c;
}

void Parser::monitor(const YAML::Node& n, MonitorSpec& m) {
  if (n.IsScalar()) {  // `monitor: true`
    m.enabled = scalar(n, "monitor").value_or("false") == "true";
    return;
  }
  if (!expect_map(n, "monitor")) return;
  check_fields(n, {"enabled", "bind", "port", "token", "rate", "start_paused", "linger", "plots"},
               "monitor");
  m.enabled = true;
  if (const auto e = n["enabled"]) m.enabled = scalar(e, "monitor enabled").value_or("true") == "true";
  if (const auto b = n["bind"]) m.bind_address = scalar(b, "monitor bind address").value_or("127.0.0.1");
  if (const auto p = n["port"]) {
    m.port = static_cast<int>(integer(p, "monitor port").value_or(0));
    if (m.port < 0 || m.port > 65535) error(p, "monitor port must be 0 (any free port) to 65535");
  }
  if (const auto t = n["token"]) m.token = scalar(t, "monitor token").value_or("");
  if (const auto r = n["rate"]) m.rate_hz = number(r, "monitor rate").value_or(30.0);
  if (const auto p = n["start_paused"]) m.start_paused = scalar(p, "start_paused").value_or("false") == "true";
  if (const auto l = n["linger"]) m.linger_s = number(l, "monitor linger").value_or(0.0);
  if (const auto p = n["plots"]) {
    if (!p.IsSequence() || p.size() == 0 || p.size() > 4) {
      error(p, "monitor plots must be a list of 1 to 4 plots, each a list of names: [[signal], [error_az, error_el]]");
      return;
    }
    for (const auto& plot : p) {
      if (!plot.IsSequence() || plot.size() == 0) {
        error(plot, "a monitor plot must be a list of names: [error_az, error_el]");
        continue;
      }
      m.plots.emplace_back();
      for (const auto& name : plot) {
        if (auto ref = variable(name, "a plotted variable")) m.plots.back().push_back(*ref);
      }
    }
  }
}

void Parser::solver(const YAML::Node& n, SolverOverride& o) {
  o.where = at(n);
  if (!expect_map(n, "solver")) return;
  check_fields(n, {"step", "substeps"}, "solver");
  if (const auto h = n["step"]) {
    o.step_s = number(h, "solver step");
    if (o.step_s && !(*o.step_s > 0.0)) error(h, "solver step must be a positive time in seconds");
  }
  if (const auto k = n["substeps"]) o.substeps = positive_integer(k, "solver substeps");
}

// `name: {rms: variable, from: s, until: s, threshold: x, unit: text}`.
std::optional<ScoreSpec> Parser::score_item(const YAML::Node& key, const YAML::Node& value) {
  static const std::vector<std::pair<std::string, ScoreKind>> kinds = {
      {"mean", ScoreKind::mean},         {"rms", ScoreKind::rms},
      {"max_abs", ScoreKind::max_abs},   {"max", ScoreKind::max},
      {"min", ScoreKind::min},           {"fraction_above", ScoreKind::fraction_above},
      {"fraction_below", ScoreKind::fraction_below}};
  ScoreSpec sc;
  sc.where = at(key);
  sc.name = scalar(key, "a score name").value_or("");
  if (!expect_map(value, "score '" + sc.name + "'")) return std::nullopt;
  check_fields(value, {"mean", "rms", "max_abs", "max", "min", "fraction_above", "fraction_below",
                       "threshold", "from", "until", "unit"},
               "score '" + sc.name + "'");
  int found = 0;
  for (const auto& [word, kind] : kinds) {
    if (const auto v = value[word]) {
      ++found;
      sc.kind = kind;
      if (auto ref = variable(v, "a scored variable")) sc.variable = *ref;
    }
  }
  if (found != 1) {
    error(value, "score '" + sc.name + "' needs exactly one of mean, rms, max_abs, max, min, "
                 "fraction_above, fraction_below: the variable it measures");
    return std::nullopt;
  }
  const bool fraction = sc.kind == ScoreKind::fraction_above || sc.kind == ScoreKind::fraction_below;
  if (const auto t = value["threshold"]) {
    sc.threshold = number(t, "score threshold").value_or(0.0);
    if (!fraction) error(t, "a threshold belongs to fraction_above or fraction_below only");
  } else if (fraction) {
    error(value, "score '" + sc.name + "' needs 'threshold', the level it counts against");
  }
  if (const auto f = value["from"]) sc.from_s = number(f, "score from").value_or(0.0);
  if (const auto u = value["until"]) {
    sc.until_s = number(u, "score until").value_or(sc.until_s);
    if (!(sc.until_s > sc.from_s)) error(u, "score until must be after from");
  }
  if (const auto u = value["unit"]) sc.unit = scalar(u, "score unit").value_or("");
  return sc;
}

void Parser::score(const YAML::Node& n, std::vector<ScoreSpec>& out) {
  if (!expect_map(n, "score")) return;
  for (const auto& item : n) {
    if (auto sc = score_item(item.first, item.second)) out.push_back(*sc);
  }
}

void Parser::parse(const YAML::Node& root, ScenarioSpec& s) {
  if (!root.IsMap()) {
    error(root, "a scenario file must be a mapping with plant, clock, link, ...");
    return;
  }
  check_fields(root, top_fields, "the scenario");
  if (const auto p = root["plant"]) {
    s.plant_at = at(p);
    s.plant_file = scalar(p, "plant").value_or("");
  } else {
    error(root, "the scenario needs 'plant', the plant file it runs");
  }
  if (const auto d = root["description"]) s.description = scalar(d, "description").value_or("");
  if (const auto n = root["parameters"]) overrides(n, "parameters", s.parameters);
  if (const auto n = root["initial"]) overrides(n, "initial", s.initial);
  if (const auto n = root["inputs"]) overrides(n, "inputs", s.inputs);
  if (const auto n = root["clock"]) clock(n, s.clock);
  if (const auto n = root["link"]) link(n, s.link);
  if (const auto n = root["registers"]) registers(n, s.link);
  if (const auto n = root["disturbances"]) disturbances(n, s.disturbances);
  if (const auto n = root["duration"]) {
    s.duration_at = at(n);
    s.duration_s = number(n, "duration").value_or(0.0);
    if (!(s.duration_s > 0.0) || !std::isfinite(s.duration_s)) {
      error(n, "duration must be a positive time in seconds");
    }
  }
  if (const auto n = root["stop_when"]) conditions(n, "stop condition", s.stop_when);
  if (const auto n = root["finish_when"]) conditions(n, "finish condition", s.finish_when);
  if (!root["duration"] && !root["stop_when"] && !root["finish_when"] &&
      s.clock.mode != ClockMode::lockstep) {
    error(root, "the scenario needs 'duration', 'finish_when' or 'stop_when' (only a lockstep run "
                "may end on its controller alone)");
  }
  if (const auto n = root["record"]) record(n, s.record);
  if (const auto n = root["seed"]) s.seed = static_cast<std::uint64_t>(integer(n, "seed").value_or(1));
  if (const auto n = root["events"]) events(n, s.events);
  if (const auto n = root["controller"]) controller(n, s);
  if (const auto n = root["monitor"]) monitor(n, s.monitor);
  if (const auto n = root["solver"]) solver(n, s.solver);
  if (const auto n = root["score"]) score(n, s.score);
  if (!s.link.registers.empty() && s.link.transport == Transport::none) {
    error(root["registers"], "registers need a link: add link: {transport: serial, udp, modbus_tcp or modbus_rtu, ...}");
  }
  if (s.clock.mode == ClockMode::lockstep && s.link.transport == Transport::none) {
    error(root["clock"] ? root["clock"] : root,
          "a lockstep clock needs a link: the controller is the timing master");
  }
}

}  // namespace

std::string VariableRef::text() const {
  return indexed ? name + "[" + std::to_string(element) + "]" : name;
}

std::optional<ScenarioSpec> parse_scenario(const std::filesystem::path& file,
                                           plantdef::Diagnostics& diagnostics) {
  auto document = plantdef::load_yaml(file, "scenario file", diagnostics);
  if (!document) return std::nullopt;
  ScenarioSpec s;
  s.file = file.string();
  s.folder = file.parent_path().string();
  Parser(std::move(document->lines), diagnostics).parse(document->root, s);
  return s;
}

bool looks_like_scenario(const std::filesystem::path& file) {
  try {
    const auto root = YAML::LoadFile(file.string());
    return root.IsMap() && root["plant"];
  } catch (const YAML::Exception&) {
    return false;
  }
}

}  // namespace cadmus::scenario
