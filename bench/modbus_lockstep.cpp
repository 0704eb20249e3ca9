#include "modbus_lockstep.hpp"

#include <algorithm>
#include <atomic>
#include <fstream>
#include <optional>
#include <sstream>
#include <thread>
#include <vector>

#include "cadmus/error.hpp"
#include "cadmus/link/modbus_link.hpp"
#include "cadmus/link/register_map.hpp"
#include "cadmus/plant/plant.hpp"
#include "cadmus_fw/controller.h"
#include "cadmus_fw/ctl_file.h"
#include "link_pty.hpp"
#include "plantdef/build_plant.hpp"
#include "plantdef/parse_plant.hpp"
#include "run/executive.hpp"
#include "run/resolved_scenario.hpp"
#include "scenario/parse_scenario.hpp"

namespace cadmus::bench {
namespace {

namespace fs = std::filesystem;
using scenario::ScenarioSpec;
using scenario::Transport;

[[noreturn]] void fail(const std::string& message) { throw Error(ErrorCode::invalid_argument, message); }

ScenarioSpec parse(const fs::path& file) {
  plantdef::Diagnostics d(file.string());
  auto spec = scenario::parse_scenario(file, d);
  if (!spec || !d.empty()) fail(d.format());
  if (spec->clock.mode != scenario::ClockMode::lockstep) fail(file.string() + ": not a lockstep scenario");
  if (spec->link.transport != Transport::modbus_tcp && spec->link.transport != Transport::modbus_rtu)
    fail(file.string() + ": not a Modbus link");
  return *spec;
}

// Everything the executive refers to, at fixed addresses.
struct Loaded {
  ScenarioSpec spec;
  plant::Plant plant;
  run::ResolvedScenario resolved;
  link::RegisterMap registers;
};

std::unique_ptr<Loaded> load(const ModbusLockstepSetup& setup) {
  ScenarioSpec spec = parse(setup.scenario);
  const fs::path file = fs::path(spec.folder) / spec.plant_file;
  plantdef::Diagnostics d(file.string());
  plantdef::PlantSpec plant_spec;
  if (!plantdef::check_plant(file, d, plant_spec)) fail(d.format());
  auto options = plantdef::default_build_options();
  options.cache_dir = setup.plant_cache;
  plant::Plant plant = plant::Plant::load(plantdef::build_plant(plant_spec, options).shared_object);
  auto resolved = run::resolve_scenario(spec, plant, d);
  if (!resolved) fail(d.format());
  resolved->duration_steps = 0;  // no end by duration: the master thread ends the run
  std::vector<link::RegisterSpec> specs;
  for (const auto& r : spec.link.registers) specs.push_back(r.spec);
  link::RegisterMap registers(specs);
  return std::make_unique<Loaded>(
      Loaded{std::move(spec), std::move(plant), std::move(*resolved), std::move(registers)});
}

// The law of the file; its link keys are not used, so a transport is named only to complete it.
cadmus_ctl load_law(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  const std::string body = text.str(), source = file.string();
  cadmus_ctl_file f;
  cadmus_ctl_file_init(&f);
  char message[256] = "cannot read the law";
  const bool ok = in && cadmus_ctl_file_parse(&f, source.c_str(), body.data(), body.size(), message, sizeof message) == CADMUS_OK &&
                  cadmus_ctl_file_set(&f, "benchmark", 1, "device=modbus", message, sizeof message) == CADMUS_OK &&
                  cadmus_ctl_file_finish(&f, message, sizeof message) == CADMUS_OK;
  cadmus_ctl ctl;
  if (!ok || cadmus_ctl_init(&ctl, &f.control, message, sizeof message) != CADMUS_OK) fail(message);
  return ctl;
}

// [first, count] of the ids, which must be contiguous.
std::pair<int, int> block(std::vector<int> ids, const std::string& what, const ScenarioSpec& s) {
  std::sort(ids.begin(), ids.end());
  if (ids.empty() || ids.back() - ids.front() + 1 != static_cast<int>(ids.size()))
    fail(s.file + ": the " + what + " registers must be one contiguous block");
  return {ids.front(), static_cast<int>(ids.size())};
}

ModbusCycle cycle_of(const ScenarioSpec& s) {
  std::vector<int> commands, sensors;
  for (const auto& r : s.link.registers) {
    auto& ids = r.spec.direction == link::Direction::command ? commands : sensors;
    ids.push_back(r.spec.id);
    if (r.spec.encoding == link::Encoding::float32) ids.push_back(r.spec.id + 1);
  }
  ModbusCycle c;
  std::tie(c.read_first, c.reads) = block(sensors, "sensor", s);
  std::tie(c.write_first, c.writes) = block(commands, "command", s);
  return c;
}

struct OpenedLink {
  std::optional<PtyPair> pty;  // declared first: outlives the link that borrows its master
  std::unique_ptr<link::ModbusLink> link;
};

OpenedLink open_link(const ScenarioSpec& s, link::RegisterMap& registers) {
  OpenedLink out;
  if (s.link.transport == Transport::modbus_tcp) {
    link::ModbusTcpSettings tcp;
    tcp.port = 0;
    out.link = link::open_modbus_tcp(tcp, registers, true);
    return out;
  }
  out.pty = open_pty_pair();
  link::ModbusRtuSettings rtu;
  rtu.device = out.pty->slave_path;
  out.link = link::open_modbus_rtu_fd(out.pty->master.get(), rtu, registers, true);
  return out;
}

void note(Measurement& m, const std::string& problem) { m.problem += (m.problem.empty() ? "" : "; ") + problem; }

// Read y_0; then each cycle: u_k from the law, its write (the plant steps k -> k + 1 before
// the reply), the read of y_{k+1}.
void master_thread(ModbusTransport t, int port, const std::string& device, cadmus_ctl ctl,
                   const ModbusCycle& c, RunPlan plan, Measurement& m) {
  ModbusMaster master = connect_master(t, port, device, m);
  if (!master) return;
  std::uint16_t regs[CADMUS_REGISTER_COUNT] = {};
  auto read = [&] {
    if (modbus_read_input_registers(master.get(), c.read_first, c.reads, &regs[c.read_first]) == c.reads) return true;
    note(m, std::string("master: read failed: ") + modbus_strerror(errno));
    return false;
  };
  auto cycle = [&] {
    cadmus_ctl_cycle(&ctl, regs, regs);
    if (modbus_write_registers(master.get(), c.write_first, c.writes, &regs[c.write_first]) != c.writes) {
      note(m, std::string("master: write failed: ") + modbus_strerror(errno));
      return false;
    }
    return read();
  };
  if (read()) run_timed(plan, cycle, m);
}

void check(const run::RunResult& result, const link::ModbusLink& link, RunPlan plan, Measurement& m) {
  if (result.status != run::RunStatus::interrupted)
    note(m, std::string("executive ended ") + std::string(run::to_string(result.status)) + ": " + result.reason);
  if (result.steps != plan.warmup + m.steps)
    note(m, "executive took " + std::to_string(result.steps) + " steps for " +
                std::to_string(plan.warmup + m.steps) + " master cycles");
  const auto k = link.modbus_counters();
  const auto anomalies = k.illegal_function + k.illegal_address + k.illegal_value + k.device_failure +
                         k.bad_crc + k.malformed_frames + k.other_unit + link.counters().send_failures;
  if (anomalies > 0) note(m, "link counted " + std::to_string(anomalies) + " anomalies");
  m.compute_p50_us = static_cast<double>(result.compute.quantile_ns(0.5)) / 1e3;
  m.compute_p99_us = static_cast<double>(result.compute.quantile_ns(0.99)) / 1e3;
}

}  // namespace

ModbusCycle modbus_cycle_of(const ModbusLockstepSetup& setup) { return cycle_of(parse(setup.scenario)); }

Measurement modbus_lockstep_run(const ModbusLockstepSetup& setup, RunPlan plan) {
  auto loaded = load(setup);
  const cadmus_ctl ctl = load_law(setup.controller_config);
  const ModbusCycle c = cycle_of(loaded->spec);
  OpenedLink opened = open_link(loaded->spec, loaded->registers);
  std::atomic<bool> stop{false};
  run::ExecutiveOptions options;
  options.clock = loaded->spec.clock;
  options.interrupt = &stop;
  run::Executive executive(loaded->plant, loaded->resolved, opened.link.get(), &loaded->registers, {}, options);
  Measurement m;
  const ModbusTransport t = opened.pty ? ModbusTransport::rtu : ModbusTransport::tcp;
  const int port = opened.link->port();
  const std::string device = opened.pty ? opened.pty->slave_path : std::string();
  std::thread master([&] {
    pin_to_cpu(plan.controller_cpu);
    master_thread(t, port, device, ctl, c, plan, m);
    stop.store(true);  // the executive sees it within its 100 ms poll
  });
  run::RunResult result = executive.run();
  stop.store(true);
  master.join();
  check(result, *opened.link, plan, m);
  return m;
}

}  // namespace cadmus::bench
