#include "plant_commands.hpp"

#include <fmt/core.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <thread>

#include "cadmus/error.hpp"
#include "cadmus/plant/plant.hpp"
#include "cadmus/record/plant_layout.hpp"
#include "cadmus/record/recording.hpp"
#include "plantdef/build_plant.hpp"
#include "plantdef/parse_plant.hpp"

namespace cadmus::app {
namespace {

using plant::Kind;

// Checks the file; prints its problems and returns nullopt if there are any.
std::optional<plantdef::PlantSpec> checked_spec(const std::string& file) {
  plantdef::Diagnostics diagnostics(file);
  plantdef::PlantSpec spec;
  if (!plantdef::check_plant(file, diagnostics, spec)) {
    fmt::print(stderr, "{}", diagnostics.format());
    const auto n = diagnostics.list().size();
    fmt::print(stderr, "{}: {} problem{}\n", file, n, n == 1 ? "" : "s");
    return std::nullopt;
  }
  return spec;
}

std::optional<plantdef::BuildResult> build(const std::string& file, bool say) {
  const auto spec = checked_spec(file);
  if (!spec) return std::nullopt;
  const auto result = plantdef::build_plant(*spec, plantdef::default_build_options());
  if (say) {
    fmt::print("{} plant '{}': {}\n", result.cached ? "cached" : "built", spec->name,
               result.shared_object.string());
  }
  return result;
}

// The run's recording (docs/recording.md): every recordable variable each
// step. The run owes no deadline, so it waits for the writer rather than
// lose a record.
class PlantRecording {
 public:
  PlantRecording(const plant::Plant& p, const std::string& path)
      : plant_(p), handles_(record::plant_layout_handles(p)), record_(handles_.size() + 1),
        recording_(std::filesystem::path(path), record::plant_layout(p), p.variables()) {}

  void record() {
    record_[0] = plant_.time_s();
    for (std::size_t i = 0; i < handles_.size(); ++i) record_[i + 1] = handles_[i].get();
    while (!recording_.ready()) std::this_thread::sleep_for(std::chrono::microseconds(50));
    recording_.push(record_);
  }
  record::RecordingSummary finish() { return recording_.finish(); }

 private:
  const plant::Plant& plant_;
  std::vector<plant::Handle> handles_;
  std::vector<double> record_;
  record::Recording recording_;
};

void show_progress(double t, double duration, bool final) {
  fmt::print(stderr, "\r  t = {:.3f} / {:.3f} s ({:3.0f} %){}", t, duration,
             100.0 * t / duration, final ? "\n" : "");
  std::fflush(stderr);
}

}  // namespace

ParsedSet parse_set(const plant::Plant& p, const std::string& assignment) {
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0) {
    throw Error(ErrorCode::invalid_argument,
                "--set '" + assignment + "': expected name=value or name[index]=value");
  }
  ParsedSet out;
  out.name = assignment.substr(0, eq);
  if (const auto bracket = out.name.find('['); bracket != std::string::npos && out.name.back() == ']') {
    out.element = std::stoul(out.name.substr(bracket + 1, out.name.size() - bracket - 2));
    out.name = out.name.substr(0, bracket);
  }
  const std::string text = assignment.substr(eq + 1);
  char* end = nullptr;
  out.value = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0' || !std::isfinite(out.value)) {
    throw Error(ErrorCode::invalid_argument, "--set " + out.name + ": '" + text + "' is not a finite number");
  }
  const auto& info = p.variables()[p.index_of(out.name)];
  if (info.kind == Kind::constant || info.kind == Kind::output) {
    throw Error(ErrorCode::invalid_argument,
                "--set " + out.name + ": a " + std::string(plant::to_string(info.kind)) +
                    " cannot be set" +
                    (info.kind == Kind::constant ? "; declare it as a parameter" : ""));
  }
  out.kind = info.kind;
  (void)p.handle(out.name, out.element);  // checks the element
  return out;
}

void apply_set(plant::Plant& p, const std::string& assignment) {
  const auto s = parse_set(p, assignment);
  p.handle(s.name, s.element).set(s.value);
}

int check_command(const std::string& file) {
  if (!checked_spec(file)) return 1;
  fmt::print("{}: ok\n", file);
  return 0;
}

int build_command(const std::string& file) { return build(file, true) ? 0 : 1; }

int run_offline_command(const OfflineRunOptions& options) {
  if (!(options.duration_s > 0.0) || !std::isfinite(options.duration_s)) {
    throw Error(ErrorCode::invalid_argument, "--duration must be a positive number of seconds");
  }
  const auto built = build(options.file, false);
  if (!built) return 1;
  auto p = plant::Plant::load(built->shared_object);
  // Parameters first and a reset, so models built from parameters see them;
  // then states, inputs and the rest, which a reset would undo.
  for (const auto& s : options.sets) apply_set(p, s);
  p.reset();
  for (const auto& s : options.sets) apply_set(p, s);
  p.refresh_outputs();  // the first row agrees with what was set

  const double h = p.sample_time_s();
  const auto steps = static_cast<std::int64_t>(std::llround(options.duration_s / h));
  std::optional<PlantRecording> recording;
  if (!options.record_csv.empty()) recording.emplace(p, options.record_csv);
  const bool progress = !options.quiet && isatty(STDERR_FILENO);
  const auto start = std::chrono::steady_clock::now();
  auto last_shown = start;
  try {
    if (recording) recording->record();
    for (std::int64_t k = 0; k < steps; ++k) {
      p.step_checked();
      if (recording) recording->record();
      if (progress && (k & 1023) == 0) {
        const auto now = std::chrono::steady_clock::now();
        if (now - last_shown > std::chrono::milliseconds(200)) {
          show_progress(p.time_s(), options.duration_s, false);
          last_shown = now;
        }
      }
    }
  } catch (...) {
    if (recording) (void)recording->finish();  // what was recorded before the failure stays
    throw;
  }
  const std::chrono::duration<double> wall = std::chrono::steady_clock::now() - start;
  if (progress) show_progress(p.time_s(), options.duration_s, true);
  fmt::print("plant '{}': {} steps of {} s ({} s simulated) in {:.3f} s wall: {:.0f} steps/s, "
             "{:.1f} x real time\n",
             p.name(), steps, h, p.time_s(), wall.count(),
             static_cast<double>(steps) / wall.count(), p.time_s() / wall.count());
  if (recording) {
    const auto summary = recording->finish();
    fmt::print("{}", summary.describe());
    if (!summary.failure.empty()) return 1;
  }
  return 0;
}

}  // namespace cadmus::app
