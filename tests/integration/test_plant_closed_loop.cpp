// A compiled plant under a sampled-data controller keeps its solver's order.
// The controller (here, in the test) reads the state at each sampling instant
// and writes a new held input; the plant integrates the period in N substeps.
// Halving h must divide the error by 16 for RK4 and ABM4 alike: the generated
// ABM4 plant starts its history again when a held input changes, instead of
// extrapolating slopes of the previous period's right-hand side (which made
// it first order, its error under a controller that of Euler).
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>

#include "cadmus/plant/plant.hpp"
#include "plantdef/build_plant.hpp"
#include "plantdef/parse_plant.hpp"

namespace fs = std::filesystem;
using cadmus::plant::Plant;

namespace {

constexpr int periods = 100;  // of 20 ms: 2 s

// The pendulum of tests/unit/test_abm4_closed_loop.cpp, as a plant.yaml.
Plant pendulum(const std::string& method, int substeps) {
  const std::string name = "pendulum_" + method + "_" + std::to_string(substeps);
  const fs::path dir = fs::path(CADMUS_BINARY_DIR) / "tests" / "closed-loop";
  fs::create_directories(dir);
  const fs::path file = dir / (name + ".yaml");
  std::ofstream(file) << "name: " << name << "\n"
                      << "solver: {method: " << method << ", step: 0.02, substeps: " << substeps
                      << "}\n"
                         "states:\n  theta: {initial: 0.0}\n  omega: {initial: 0.0}\n"
                         "inputs:\n  torque: {initial: 0.0}\n"
                         "derivatives:\n  theta: omega\n"
                         "  omega: torque - 0.8 * omega - 50.0 * std::sin(theta)\n";
  cadmus::plantdef::Diagnostics d(file.string());
  cadmus::plantdef::PlantSpec spec;
  if (!cadmus::plantdef::check_plant(file, d, spec)) throw std::runtime_error(d.format());
  auto options = cadmus::plantdef::default_build_options();
  options.cache_dir = fs::path(CADMUS_BINARY_DIR) / "tests" / "plant-cache";
  return Plant::load(cadmus::plantdef::build_plant(spec, options).shared_object);
}

using Trajectory = std::array<double, periods + 1>;

// The loop: a discrete PD controller on theta, its command held over the period.
Trajectory closed_loop(const std::string& method, int substeps) {
  Plant p = pendulum(method, substeps);
  auto theta = p.handle("theta");
  auto omega = p.handle("omega");
  auto torque = p.handle("torque");
  Trajectory out{};
  for (int k = 0; k < periods; ++k) {
    out[k] = theta.get();
    torque.set(90.0 * (1.0 - theta.get()) - 6.0 * omega.get());
    p.step_checked();
  }
  out[periods] = theta.get();
  return out;
}

const Trajectory& reference() {
  static const Trajectory r = closed_loop("rk4", 2048);
  return r;
}

// Errors at 4 to 64 substeps per period, printed with their ratios.
std::array<double, 5> errors(const std::string& method) {
  std::array<double, 5> e{};
  for (int j = 0; j < 5; ++j) {
    const Trajectory run = closed_loop(method, 4 << j);
    for (int k = 0; k <= periods; ++k) e[j] = std::max(e[j], std::abs(run[k] - reference()[k]));
    std::printf("%s substeps %2d: max error %.3e%s", method.c_str(), 4 << j, e[j], j ? "" : "\n");
    if (j) std::printf(", ratio %.2f\n", e[j - 1] / e[j]);
  }
  return e;
}

TEST(PlantClosedLoop, Rk4KeepsItsOrder) {
  const auto e = errors("rk4");
  for (int j = 2; j < 5; ++j) EXPECT_NEAR(e[j - 1] / e[j], 16.0, 3.0) << "halving " << j;
}

// The first three substeps of each period are RK4 start-up steps, so the
// ratio approaches 16 as the Adams steps come to dominate the period.
TEST(PlantClosedLoop, Abm4KeepsItsOrder) {
  const auto e = errors("abm4");
  for (int j = 3; j < 5; ++j) EXPECT_NEAR(e[j - 1] / e[j], 16.0, 3.0) << "halving " << j;
  EXPECT_LT(e[4], 1e-11) << "fourth order, not Euler's first";
}

}  // namespace
