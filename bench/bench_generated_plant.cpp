// Cost of one step of the CNC plant generated from
// scenarios/cnc/cnc_3axis_backlash.yaml, the same equations as
// cnc_axes_rhs.hpp, loaded as a shared object and stepped through the plant
// interface: the figure to hold against BM_Rk4_Cadmus, the hand-written
// right-hand side under the same RK4, in the same run.
#include <benchmark/benchmark.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "cadmus/plant/plant.hpp"
#include "cnc_axes_rhs.hpp"
#include "plantdef/build_plant.hpp"
#include "plantdef/parse_plant.hpp"

namespace {

namespace fs = std::filesystem;
using cadmus::bench::CncAxesRhs;

cadmus::plant::Plant build_cnc_plant() {
  const fs::path file = fs::path(CADMUS_SOURCE_DIR) / "scenarios/cnc/cnc_3axis_backlash.yaml";
  cadmus::plantdef::Diagnostics d(file.string());
  cadmus::plantdef::PlantSpec spec;
  if (!cadmus::plantdef::check_plant(file, d, spec)) {
    std::fprintf(stderr, "%s", d.format().c_str());
    std::abort();
  }
  auto options = cadmus::plantdef::default_build_options();
  options.cache_dir = fs::path(CADMUS_BINARY_DIR) / "bench" / "plant-cache";
  return cadmus::plant::Plant::load(cadmus::plantdef::build_plant(spec, options).shared_object);
}

// The same loading and moving start as the stepper benchmarks use.
struct LoadedCnc {
  cadmus::plant::Plant plant = build_cnc_plant();
  std::vector<cadmus::plant::Handle> states;
  std::array<double, 12> start{};

  LoadedCnc() {
    const char* axes[] = {"x", "y", "z"};
    const char* names[] = {"theta_", "omega_", "pos_", "vel_"};
    const double torque[] = {5.0, 8.0, 12.0}, cut[] = {1000.0, 800.0, 100.0};
    for (int a = 0; a < 3; ++a) {
      plant.handle(std::string("torque_") + axes[a]).set(torque[a]);
      plant.handle(std::string("cut_") + axes[a]).set(cut[a]);
      const double theta = 1.0 + a, omega = 80.0 + 20.0 * a;
      const double s[] = {theta, omega, CncAxesRhs::lead_m_per_rad * theta,
                          0.9 * CncAxesRhs::lead_m_per_rad * omega};
      for (int i = 0; i < 4; ++i) {
        states.push_back(plant.handle(std::string(names[i]) + axes[a]));
        start[4 * a + i] = s[i];
      }
    }
  }

  void restart() {
    plant.reset();  // step index and RK4 scratch; inputs are kept
    for (std::size_t i = 0; i < states.size(); ++i) states[i].set(start[i]);
  }
};

void BM_Plant_GeneratedCnc(benchmark::State& bench) {
  static LoadedCnc cnc;  // built (or found in the cache) once, outside the timing
  cnc.restart();
  cnc.plant.step();  // one untimed step, as the stepper benchmarks take
  std::int64_t k = 0;
  for (auto _ : bench) {
    if (k == 1000) {  // replay 1 s of machine time, as the stepper benchmarks do
      cnc.restart();
      cnc.plant.step();
      k = 0;
    }
    benchmark::DoNotOptimize(cnc.plant.step());
    ++k;
  }
  bench.SetItemsProcessed(bench.iterations());
}

BENCHMARK(BM_Plant_GeneratedCnc);

}  // namespace
