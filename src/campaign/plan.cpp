// The runs of a campaign and their seeds. A run's seed and draws depend only
// on the campaign seed and the run's index, never on which worker, node or
// array task runs it, so every backend gives every run the same values.
#include <fmt/core.h>

#include <cmath>
#include <cstdlib>
#include <numbers>

#include "cadmus/campaign/campaign.hpp"

namespace cadmus::campaign {
namespace {

constexpr std::uint64_t golden = 0x9E3779B97F4A7C15ULL;

// A number in [0, 1) from the top 53 bits of draw k of a run.
double unit_draw(std::uint64_t run, std::uint64_t k) noexcept {
  return static_cast<double>(splitmix64(run + (k + 1) * golden) >> 11) * 0x1.0p-53;
}

double draw(const Draw& d, std::uint64_t run, std::uint64_t k) {
  if (d.kind == Draw::Kind::uniform) return d.a + (d.b - d.a) * unit_draw(run, 2 * k);
  // Box-Muller; 1 - u keeps the logarithm's argument in (0, 1].
  const double u1 = 1.0 - unit_draw(run, 2 * k), u2 = unit_draw(run, 2 * k + 1);
  return d.a + d.b * std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
}

// Every combination of the grid, the first axis varying slowest.
std::vector<std::vector<std::string>> combinations(const std::vector<Axis>& axes) {
  std::vector<std::vector<std::string>> out{{}};
  for (const auto& a : axes) {
    std::vector<std::vector<std::string>> next;
    for (const auto& partial : out) {
      for (const auto& v : a.values) {
        next.push_back(partial);
        next.back().push_back(v);
      }
    }
    out = std::move(next);
  }
  return out;
}

}  // namespace

std::uint64_t splitmix64(std::uint64_t x) noexcept {
  x += golden;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ULL;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBULL;
  return x ^ (x >> 31);
}

std::uint64_t run_seed(std::uint64_t campaign_seed, std::uint64_t index) noexcept {
  return splitmix64(splitmix64(campaign_seed) + index);
}

std::vector<std::string> parameter_names(const Campaign& c) {
  std::vector<std::string> names;
  for (const auto& a : c.grid) names.push_back(a.name);
  for (const auto& d : c.random) names.push_back(d.name);
  return names;
}

std::vector<RunPlan> plan_runs(const Campaign& c) {
  std::vector<RunPlan> plans;
  for (const auto& combo : combinations(c.grid)) {
    for (int rep = 0; rep < c.repeat; ++rep) {
      RunPlan p;
      p.index = plans.size() + 1;
      if (c.seed) p.seed = run_seed(*c.seed, p.index);
      const std::uint64_t stream = p.seed.value_or(0);
      for (std::size_t a = 0; a < c.grid.size(); ++a) {
        p.values.emplace_back(c.grid[a].name, combo[a]);
        // A grid of seeds names each run's seed outright.
        if (c.grid[a].name == "seed") p.seed = std::strtoull(combo[a].c_str(), nullptr, 10);
      }
      for (std::size_t k = 0; k < c.random.size(); ++k) {
        p.values.emplace_back(c.random[k].name, fmt::format("{:.17g}", draw(c.random[k], stream, k)));
      }
      plans.push_back(std::move(p));
    }
  }
  return plans;
}

}  // namespace cadmus::campaign
