// The C++ side of the export checks (tests/integration/record.cmake):
//   record_tool write LOG     records known values through LogRecorder from a
//                             producer thread (the values are defined in
//                             tests/reference/record_known_values.py too);
//   record_tool export ...    the `cadmus export` subcommand, as main.cpp adds it.
#include <fmt/core.h>

#include <CLI/CLI.hpp>
#include <bit>
#include <cmath>
#include <filesystem>
#include <limits>
#include <thread>

#include "cadmus/record/log_recorder.hpp"
#include "export_command.hpp"

namespace {

using cadmus::plant::Kind;
using cadmus::plant::Type;

constexpr std::uint64_t records = 5000;

std::uint64_t splitmix64(std::uint64_t x) {
  std::uint64_t z = x + 0x9E3779B97F4A7C15ull;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

double bits(std::uint64_t k) {
  const double v = std::bit_cast<double>(splitmix64(k));
  return std::isfinite(v) ? v : -static_cast<double>(k);
}

double tiny(std::uint64_t k) {  // a subnormal (or zero) of either sign
  const std::uint64_t s = splitmix64(k + 1000003);
  return std::bit_cast<double>((s & ((1ull << 52) - 1)) | (s & (1ull << 63)));
}

double big(std::uint64_t k) {  // the edges of float32 rounding
  constexpr double fmax = std::numeric_limits<float>::max();
  constexpr double table[10] = {fmax,        fmax + 0x1p103,  fmax + 0x1p102, -1e300, 1e-50,
                                1 + 0x1p-24, 1 + 3 * 0x1p-24, 16777217.0,     -0.0,   0.1};
  return table[k % 10];
}

cadmus::run::RecordLayout known_layout() {
  cadmus::run::RecordLayout l;
  l.plant_name = "export check";
  l.scenario_file = "tests/integration/record.cmake";
  l.seed = 20100901;
  l.step_s = 1e-3;
  l.scenario_events = {"load step on"};
  l.columns = {{"ramp", "m", Kind::state, Type::f64},
               {"bits", "1", Kind::variable, Type::f64},
               {"tiny", "N", Kind::disturbance, Type::f64},
               {"big", "N m", Kind::input, Type::f64},
               {"taps[0]", "rad", Kind::parameter, Type::f64},
               {"taps[1]", "rad", Kind::parameter, Type::f64},
               {"taps[2]", "rad", Kind::parameter, Type::f64},
               {"end", "", Kind::output, Type::i64},
               {"2nd-order", "1/s", Kind::state, Type::f64},
               {"time_s", "s", Kind::variable, Type::f64}};
  return l;
}

std::vector<double> known_record(std::uint64_t k) {
  const double kd = static_cast<double>(k);
  return {kd * 1e-3,
          kd * 0.25,
          bits(k),
          tiny(k),
          big(k),
          (3 * kd + 0) / 7.0,
          (3 * kd + 1) / 7.0,
          (3 * kd + 2) / 7.0,
          k % 2 ? -kd : kd,
          kd * -1e-7,
          kd * 0.5};
}

// Events at known steps, for the exports' event column and cadmus_info.
std::vector<cadmus::run::EventRecord> known_events() {
  using cadmus::run::EventKind;
  const auto at = [](std::int64_t step, EventKind kind) {
    cadmus::run::EventRecord e;
    e.step = step;
    e.time_s = static_cast<double>(step) * 1e-3;
    e.kind = kind;
    return e;
  };
  auto load = at(10, EventKind::scenario_event);
  auto set = at(10, EventKind::set_variable);
  set.index = 1;
  set.element = 2;
  set.value = 0.5;
  auto fault = at(2500, EventKind::sensor_fault);
  fault.register_id = 3;
  fault.fault = 1;
  fault.value = 0.25;
  return {load, set, fault, at(4998, EventKind::pause)};
}

int write_known(const std::string& file) {
  const std::filesystem::path parent = std::filesystem::path(file).parent_path();
  if (!parent.empty()) std::filesystem::create_directories(parent);
  cadmus::record::LogRecorderOptions o;
  o.max_chunk_bytes = 4096;
  o.capacity = records;  // the whole run fits: nothing may be lost
  const std::vector<cadmus::plant::VariableInfo> variables{
      {"omega", "rad/s", Kind::state, Type::f64, 1, -1e300, 1e300},
      {"taps", "rad", Kind::parameter, Type::f64, 3, -1e300, 1e300}};
  cadmus::record::LogRecorder recorder(file, known_layout(), variables, o);
  const auto events = known_events();
  std::thread producer([&] {
    std::size_t next = 0;
    for (std::uint64_t k = 0; k < records; ++k) {
      for (; next < events.size() && events[next].step == static_cast<std::int64_t>(k); ++next)
        recorder.push_event(events[next]);
      recorder.push(known_record(k));
    }
  });
  producer.join();
  recorder.close();
  fmt::print("wrote {} records to {} ({} lost)\n", recorder.written(), file, recorder.lost());
  const bool all = recorder.written() == records && recorder.lost() == 0 &&
                   recorder.written_events() == events.size() && !recorder.failed();
  return all ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"record_tool: the C++ side of the recording's export checks"};
  app.require_subcommand(1);
  std::string log;
  auto* write = app.add_subcommand("write", "record the known values");
  write->add_option("LOG", log)->required();
  cadmus::app::ExportOptions export_options;
  auto* exporting = cadmus::app::add_export_subcommand(app, export_options);
  CLI11_PARSE(app, argc, argv);
  try {
    if (write->parsed()) return write_known(log);
    if (exporting->parsed()) return cadmus::app::export_command(export_options);
  } catch (const std::exception& e) {
    fmt::print(stderr, "record_tool: error: {}\n", e.what());
    return 1;
  }
  return 0;
}
