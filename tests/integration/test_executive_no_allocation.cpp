// The executive's step path must not allocate (docs/architecture.md): a run of 11,000
// steps makes exactly as many heap allocations as a run of 1,000 of the same
// scenario, every part of the step in use (link, registers, encoder, sources,
// events, faults, stop condition, recording). This binary counts every new;
// only the executive's thread is counted, since the recorder's own thread may
// allocate as it likes, and does so depending on timing.
#include <gtest/gtest.h>

#include "support/allocation_counter.hpp"

#include <filesystem>

#include "cadmus/link/register_map.hpp"
#include "cadmus/link/udp_link.hpp"
#include "plantdef/build_plant.hpp"
#include "plantdef/parse_plant.hpp"
#include "cadmus/record/recording.hpp"
#include "run/executive.hpp"
#include "run/resolved_scenario.hpp"
#include "scenario/parse_scenario.hpp"

namespace fs = std::filesystem;

namespace {

// Allocations made by Executive::run() alone, for a run of `duration_s`.
long allocations_in_run(double duration_s) {
  const fs::path file = fs::path(CADMUS_SOURCE_DIR) / "tests/scenarios/spindle_offline_everything.yaml";
  cadmus::plantdef::Diagnostics d(file.string());
  auto spec = cadmus::scenario::parse_scenario(file, d);
  EXPECT_TRUE(spec && d.empty()) << d.format();
  spec->duration_s = duration_s;
  const fs::path plant_file = fs::path(spec->folder) / spec->plant_file;
  cadmus::plantdef::PlantSpec plant_spec;
  EXPECT_TRUE(cadmus::plantdef::check_plant(plant_file, d, plant_spec)) << d.format();
  auto options = cadmus::plantdef::default_build_options();
  options.cache_dir = fs::path(CADMUS_BINARY_DIR) / "tests" / "plant-cache";
  auto plant = cadmus::plant::Plant::load(cadmus::plantdef::build_plant(plant_spec, options).shared_object);
  auto resolved = cadmus::run::resolve_scenario(*spec, plant, d);
  EXPECT_TRUE(resolved) << d.format();
  std::vector<cadmus::link::RegisterSpec> specs;
  for (const auto& r : spec->link.registers) specs.push_back(r.spec);
  cadmus::link::RegisterMap map(specs);
  auto link = cadmus::link::open_udp({"127.0.0.1", 0}, map, false);
  cadmus::record::Recording recorder(fs::path(CADMUS_BINARY_DIR) / "tests" / "everything.csv",
                                     cadmus::run::record_layout(*spec, plant, *resolved),
                                     plant.variables());
  cadmus::run::CommandQueue commands;  // empty, but polled every step
  cadmus::run::LiveStatus live;
  cadmus::run::ExecutiveOptions eo;
  eo.clock = spec->clock;
  eo.commands = &commands;
  eo.live = &live;
  cadmus::run::Executive executive(plant, *resolved, link.get(), &map, {&recorder}, eo);
  const long before = cadmus::test::thread_allocations;
  const auto result = executive.run();
  const long made = cadmus::test::thread_allocations - before;
  EXPECT_EQ(result.status, cadmus::run::RunStatus::finished) << result.reason;
  EXPECT_EQ(result.events.size(), 4u);
  EXPECT_EQ(result.lost_records, 0u);
  return made;
}

TEST(ExecutiveNoAllocation, AllocationsDoNotGrowWithTheNumberOfSteps) {
  const long short_run = allocations_in_run(1.0);
  const long long_run = allocations_in_run(11.0);
  EXPECT_EQ(long_run, short_run) << "10,000 more steps made " << long_run - short_run
                                 << " more allocations";
}

}  // namespace
