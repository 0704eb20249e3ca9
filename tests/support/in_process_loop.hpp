// The spindle loop with no transport: the reference controller's law (cadmus_ctl) called on
// the register map itself once per lockstep step, run by the library's executive and
// recorded as CSV: the yardstick a run over a real link must equal sample for sample.
#pragma once

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "cadmus/link/link.hpp"
#include "cadmus/link/register_map.hpp"
#include "cadmus_fw/controller.h"
#include "cadmus_fw/ctl_file.h"
#include "plantdef/build_plant.hpp"
#include "plantdef/parse_plant.hpp"
#include "cadmus/record/recording.hpp"
#include "run/executive.hpp"
#include "run/resolved_scenario.hpp"
#include "scenario/parse_scenario.hpp"

namespace cadmus::test {

// Each poll is one controller cycle on the register map, what the program does over a link.
class InProcessController final : public link::Link {
 public:
  InProcessController(link::RegisterMap& map, const cadmus_ctl_config& config) : map_(map) {
    char message[256];
    if (cadmus_ctl_init(&ctl_, &config, message, sizeof message) != 0) throw std::runtime_error(message);
  }
  link::PollResult poll(std::chrono::nanoseconds) noexcept override {
    if (!pending_) {
      std::uint16_t sensors[link::register_count] = {}, commands[link::register_count] = {};
      for (int r = 0; r < link::register_count; ++r) sensors[r] = map_.peek_raw(r);
      cadmus_ctl_cycle(&ctl_, sensors, commands);
      for (std::uint8_t i = 0; i < ctl_.n_writes; ++i) map_.write_raw(ctl_.writes[i], commands[ctl_.writes[i]]);
      pending_ = map_.commands_complete();
    }
    return pending_ ? link::PollResult::step_requested : link::PollResult::idle;
  }
  void stepped(std::uint64_t) noexcept override {
    map_.clear_written();
    pending_ = false;
  }
  void finish(int) noexcept override {}
  [[nodiscard]] Counters counters() const noexcept override { return {}; }
  [[nodiscard]] std::string describe() const override { return "in-process"; }

 private:
  link::RegisterMap& map_;
  cadmus_ctl ctl_{};
  bool pending_ = false;
};

inline cadmus_ctl_config controller_config(const std::filesystem::path& conf) {
  std::ifstream in(conf);
  std::stringstream text;
  text << in.rdbuf();
  const std::string body = text.str();
  static cadmus_ctl_file file;  // sources are kept by pointer: keep the names alive
  static std::string name;
  name = conf.string();
  char message[256];
  cadmus_ctl_file_init(&file);
  if (cadmus_ctl_file_parse(&file, name.c_str(), body.data(), body.size(), message, sizeof message) != 0 ||
      cadmus_ctl_file_set(&file, "test", 1, "device=in-process", message, sizeof message) != 0 ||
      cadmus_ctl_file_finish(&file, message, sizeof message) != 0) {
    throw std::runtime_error(message);
  }
  return file.control;
}

// The scenario (its duration replaced when duration_s > 0) run with the in-process
// controller of `conf`, recorded to `out`.
inline void run_in_process(const std::filesystem::path& scenario_file, const std::filesystem::path& conf,
                           const std::filesystem::path& out, const std::filesystem::path& cache_dir,
                           double duration_s = 0.0) {
  plantdef::Diagnostics d(scenario_file.string());
  auto spec = scenario::parse_scenario(scenario_file, d);
  ASSERT_TRUE(spec && d.empty()) << d.format();
  if (duration_s > 0.0) spec->duration_s = duration_s;
  const std::filesystem::path plant_file = std::filesystem::path(spec->folder) / spec->plant_file;
  plantdef::PlantSpec plant_spec;
  ASSERT_TRUE(plantdef::check_plant(plant_file, d, plant_spec)) << d.format();
  auto options = plantdef::default_build_options();
  options.cache_dir = cache_dir;
  auto plant = plant::Plant::load(plantdef::build_plant(plant_spec, options).shared_object);
  auto resolved = run::resolve_scenario(*spec, plant, d);
  ASSERT_TRUE(resolved) << d.format();
  std::vector<link::RegisterSpec> specs;
  for (const auto& r : spec->link.registers) specs.push_back(r.spec);
  link::RegisterMap map(specs);
  InProcessController controller(map, controller_config(conf));
  record::Recording recorder(out, run::record_layout(*spec, plant, *resolved), plant.variables());
  run::ExecutiveOptions eo;
  eo.clock = spec->clock;
  run::Executive executive(plant, *resolved, &controller, &map, {&recorder}, eo);
  const auto result = executive.run();
  EXPECT_EQ(result.status, run::RunStatus::finished) << result.reason;
}

}  // namespace cadmus::test
