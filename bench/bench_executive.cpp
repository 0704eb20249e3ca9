// The executive's own step, apart from any plant (BENCHMARKS.md "Executive"): the
// scenario bench/executive/pass_through_scenario.yaml (two command registers in, a
// pulse disturbance, two sensor registers out, one with a bias fault, every variable
// recorded to a sink) on a plant that computes nothing. Each step the benchmark writes
// both command registers, as a controller would, then the executive applies them,
// samples the disturbance, steps the plant, publishes the sensors and pushes the record.
// Beside it, in the same run, the same plant's step alone through the plant interface:
// the difference is what the executive adds to every step of every plant.
#include <benchmark/benchmark.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "cadmus/link/register_map.hpp"
#include "cadmus/plant/plant.hpp"
#include "cadmus/run/record_sink.hpp"
#include "plantdef/build_plant.hpp"
#include "plantdef/parse_plant.hpp"
#include "run/executive.hpp"
#include "run/resolved_scenario.hpp"
#include "scenario/parse_scenario.hpp"

namespace {

namespace fs = std::filesystem;
using namespace cadmus;

const fs::path folder = fs::path(CADMUS_SOURCE_DIR) / "bench" / "executive";

[[noreturn]] void die(const std::string& what) {
  std::fprintf(stderr, "bench_executive: %s\n", what.c_str());
  std::abort();
}

plant::Plant load_plant() {
  const fs::path file = folder / "pass_through.yaml";
  plantdef::Diagnostics d(file.string());
  plantdef::PlantSpec spec;
  if (!plantdef::check_plant(file, d, spec)) die(d.format());
  auto options = plantdef::default_build_options();
  options.cache_dir = fs::path(CADMUS_BINARY_DIR) / "bench" / "plant-cache";
  return plant::Plant::load(plantdef::build_plant(spec, options).shared_object);
}

// Takes every record and keeps the last, as a recorder's ring would take it.
class KeepingSink final : public run::RecordSink {
 public:
  bool push(std::span<const double> record) noexcept override {
    last_ = record.empty() ? 0.0 : record.back();
    ++written_;
    return true;
  }
  bool push_event(const run::EventRecord&) noexcept override { return true; }
  void close() override {}
  [[nodiscard]] std::uint64_t lost() const noexcept override { return 0; }
  [[nodiscard]] std::uint64_t written() const noexcept override { return written_; }
  [[nodiscard]] double last() const noexcept { return last_; }

 private:
  std::uint64_t written_ = 0;
  double last_ = 0.0;
};

struct Loaded {
  scenario::ScenarioSpec spec;
  plant::Plant plant = load_plant();
  std::optional<run::ResolvedScenario> resolved;
  std::optional<link::RegisterMap> registers;

  Loaded() {
    const fs::path file = folder / "pass_through_scenario.yaml";
    plantdef::Diagnostics d(file.string());
    auto parsed = scenario::parse_scenario(file, d);
    if (!parsed || !d.empty()) die(d.format());
    spec = *parsed;
    resolved = run::resolve_scenario(spec, plant, d);
    if (!resolved || !d.empty()) die(d.format());
    std::vector<link::RegisterSpec> specs;
    for (const auto& r : spec.link.registers) specs.push_back(r.spec);
    registers.emplace(specs);
  }
};

void BM_ExecutiveStep(benchmark::State& state) {
  Loaded l;
  KeepingSink sink;
  run::ExecutiveOptions options;
  options.clock = l.spec.clock;
  run::Executive executive(l.plant, *l.resolved, nullptr, &*l.registers, {&sink}, options);
  executive.begin();
  std::uint16_t raw = 0;
  for (auto _ : state) {
    // The controller's writes of this period, then one step to the hold.
    l.registers->write_raw(0, static_cast<std::uint16_t>(500 + (raw & 31)));
    l.registers->write_raw(1, raw++);
    const run::Hold one{l.plant.step_index() + 1, nullptr, nullptr};
    if (executive.advance(one)) die("the run ended: " + executive.result().reason);
  }
  benchmark::DoNotOptimize(sink.last());
  if (sink.written() < static_cast<std::uint64_t>(state.iterations())) die("records were not pushed");
}
BENCHMARK(BM_ExecutiveStep);

void BM_PlantStepAlone(benchmark::State& state) {
  auto plant = load_plant();
  auto u1 = plant.handle("u1"), u2 = plant.handle("u2"), y1 = plant.handle("y1");
  double u = 0.0;
  for (auto _ : state) {
    u1.set(u);
    u2.set(-u);
    u += 1.0;
    plant.step_checked();  // as the executive steps it
    benchmark::DoNotOptimize(y1.get());
  }
}
BENCHMARK(BM_PlantStepAlone);

}  // namespace

BENCHMARK_MAIN();
