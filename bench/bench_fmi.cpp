// The cost of one step of an imported FMU against the same plant generated
// natively by `cadmus build`, in the same run (BENCHMARKS.md "FMI"):
//  - the harmonic oscillator of tests/fmi/models/linear.c, RK4 at 1 ms, as a
//    Model Exchange FMU (FMI 2.0 and 3.0) and as bench/fmi/oscillator.yaml;
//  - a Co-Simulation FMU's step through the plant interface against the bare
//    doStep loop a host must run anyway (set input, doStep, get output),
//    called straight on the FMU's binary: the overhead Cadmus adds per call.
#include <benchmark/benchmark.h>
#include <dlfcn.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "cadmus/fmi/fmu_plant.hpp"
#include "fmi/fmi2_api.h"
#include "plantdef/build_plant.hpp"
#include "plantdef/parse_plant.hpp"

namespace {

namespace fs = std::filesystem;
using cadmus::plant::Plant;

const fs::path fmus = fs::path(CADMUS_BINARY_DIR) / "tests" / "fmus";

Plant native_oscillator() {
  const fs::path file = fs::path(CADMUS_SOURCE_DIR) / "bench/fmi/oscillator.yaml";
  cadmus::plantdef::Diagnostics d(file.string());
  cadmus::plantdef::PlantSpec spec;
  if (!cadmus::plantdef::check_plant(file, d, spec)) {
    std::fprintf(stderr, "%s", d.format().c_str());
    std::abort();
  }
  auto options = cadmus::plantdef::default_build_options();
  options.cache_dir = fs::path(CADMUS_BINARY_DIR) / "bench" / "plant-cache";
  return Plant::load(cadmus::plantdef::build_plant(spec, options).shared_object);
}

Plant fmu_oscillator(int version, const char* interface) {
  cadmus::fmi::FmuOptions o;
  o.interface = interface;
  o.step_s = 0.001;
  return cadmus::fmi::load_fmu(fmus / ("linear_fmi" + std::to_string(version) + ".fmu"), o);
}

// 1 s of the oscillator at 1 ms, replayed from its start.
void run_oscillator(benchmark::State& bench, Plant& p) {
  p.handle("u").set(0.5);
  p.reset();
  std::int64_t k = 0;
  for (auto _ : bench) {
    if (k == 1000) {
      p.reset();
      k = 0;
    }
    benchmark::DoNotOptimize(p.step());
    ++k;
  }
}

void BM_Oscillator_Native(benchmark::State& bench) {
  static Plant p = native_oscillator();
  run_oscillator(bench, p);
}
void BM_Oscillator_FmuMe_Fmi2(benchmark::State& bench) {
  static Plant p = fmu_oscillator(2, "model_exchange");
  run_oscillator(bench, p);
}
void BM_Oscillator_FmuMe_Fmi3(benchmark::State& bench) {
  static Plant p = fmu_oscillator(3, "model_exchange");
  run_oscillator(bench, p);
}

void BM_FirstOrder_FmuCs_Plant(benchmark::State& bench) {
  cadmus::fmi::FmuOptions o;
  o.step_s = 0.001;
  static Plant p = cadmus::fmi::load_fmu(fmus / "first_order_fmi2.fmu", o);
  auto u = p.handle("u");
  double t = 0.0;
  for (auto _ : bench) {
    u.set(t = t > 5 ? 0.0 : t + 0.001);
    benchmark::DoNotOptimize(p.step());
  }
}

// The same FMU binary driven by hand: what any host's doStep loop costs.
void BM_FirstOrder_FmuCs_Bare(benchmark::State& bench) {
  const fs::path so = fs::path(CADMUS_BINARY_DIR) / "tests/fmus/bin/first_order_fmi2/first_order.so";
  void* lib = dlopen(so.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!lib) {
    bench.SkipWithError(dlerror());
    return;
  }
  auto* instantiate = reinterpret_cast<fmi2InstantiateTYPE*>(dlsym(lib, "fmi2Instantiate"));
  auto* setup = reinterpret_cast<fmi2SetupExperimentTYPE*>(dlsym(lib, "fmi2SetupExperiment"));
  auto* enter = reinterpret_cast<fmi2EnterInitializationModeTYPE*>(dlsym(lib, "fmi2EnterInitializationMode"));
  auto* exit = reinterpret_cast<fmi2ExitInitializationModeTYPE*>(dlsym(lib, "fmi2ExitInitializationMode"));
  auto* set_real = reinterpret_cast<fmi2SetRealTYPE*>(dlsym(lib, "fmi2SetReal"));
  auto* get_real = reinterpret_cast<fmi2GetRealTYPE*>(dlsym(lib, "fmi2GetReal"));
  auto* get_integer = reinterpret_cast<fmi2GetIntegerTYPE*>(dlsym(lib, "fmi2GetInteger"));
  auto* do_step = reinterpret_cast<fmi2DoStepTYPE*>(dlsym(lib, "fmi2DoStep"));
  auto* free_instance = reinterpret_cast<fmi2FreeInstanceTYPE*>(dlsym(lib, "fmi2FreeInstance"));
  const fmi2CallbackFunctions callbacks{nullptr, std::calloc, std::free, nullptr, nullptr};
  fmi2Component c = instantiate("bare", fmi2CoSimulation, "{cadmus-test-first-order-1}", "file:///tmp", &callbacks,
                                fmi2False, fmi2False);
  setup(c, fmi2False, 0.0, 0.0, fmi2False, 0.0);
  enter(c);
  exit(c);
  const fmi2ValueReference u_ref = 2, y_ref = 1, steps_ref = 4;
  double t = 0.0, u = 0.0, y = 0.0;
  int steps = 0;
  for (auto _ : bench) {
    u = u > 5 ? 0.0 : u + 0.001;
    set_real(c, &u_ref, 1, &u);
    do_step(c, t, 0.001, fmi2True);
    t += 0.001;
    get_real(c, &y_ref, 1, &y);
    get_integer(c, &steps_ref, 1, &steps);
    benchmark::DoNotOptimize(y);
  }
  free_instance(c);
  dlclose(lib);
}

BENCHMARK(BM_Oscillator_Native);
BENCHMARK(BM_Oscillator_FmuMe_Fmi2);
BENCHMARK(BM_Oscillator_FmuMe_Fmi3);
BENCHMARK(BM_FirstOrder_FmuCs_Plant);
BENCHMARK(BM_FirstOrder_FmuCs_Bare);

}  // namespace

BENCHMARK_MAIN();
