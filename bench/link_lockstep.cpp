#include "link_lockstep.hpp"

#include <algorithm>
#include <atomic>
#include <cctype>
#include <fstream>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "cadmus/error.hpp"
#include "cadmus/link/link.hpp"
#include "cadmus/link/register_map.hpp"
#include "cadmus/link/serial_link.hpp"
#include "cadmus/link/udp_link.hpp"
#include "cadmus/plant/plant.hpp"
#include "cadmus_fw/ctl_file.h"
#include "cadmus_fw/ctl_run.h"
#include "cadmus_fw/linux_serial.h"
#include "cadmus_fw/linux_udp.h"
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

constexpr std::uint32_t udp_attempt_ms = 500;  // the reference controller's defaults
constexpr std::uint8_t udp_resends = 3;
constexpr std::uint32_t serial_reply_ms = 2000;

[[noreturn]] void fail(const std::string& message) {
  throw Error(ErrorCode::invalid_argument, message);
}

// ---- the scenario ---------------------------------------------------------------------------

ScenarioSpec parse(const fs::path& file) {
  plantdef::Diagnostics d(file.string());
  auto spec = scenario::parse_scenario(file, d);
  if (!spec || !d.empty()) fail(d.format());
  if (spec->clock.mode != scenario::ClockMode::lockstep)
    fail(file.string() + ": not a lockstep scenario");
  if (spec->link.transport == Transport::none) fail(file.string() + ": the scenario has no link");
  return *spec;
}

plant::Plant load_plant(const ScenarioSpec& s, const fs::path& cache) {
  const fs::path file = fs::path(s.folder) / s.plant_file;
  plantdef::Diagnostics d(file.string());
  plantdef::PlantSpec spec;
  if (!plantdef::check_plant(file, d, spec)) fail(d.format());
  auto options = plantdef::default_build_options();
  options.cache_dir = cache;
  return plant::Plant::load(plantdef::build_plant(spec, options).shared_object);
}

std::vector<link::RegisterSpec> register_specs(const ScenarioSpec& s) {
  std::vector<link::RegisterSpec> specs;
  for (const auto& r : s.link.registers) specs.push_back(r.spec);
  return specs;
}

// Everything the executive refers to, at fixed addresses (the link keeps a reference to the
// register map, the resolved scenario handles into the plant).
struct Loaded {
  ScenarioSpec spec;
  plant::Plant plant;
  run::ResolvedScenario resolved;
  link::RegisterMap registers;
};

std::unique_ptr<Loaded> load(const LockstepSetup& setup) {
  ScenarioSpec spec = parse(setup.scenario);
  plant::Plant plant = load_plant(spec, setup.plant_cache);
  plantdef::Diagnostics d(setup.scenario.string());
  auto resolved = run::resolve_scenario(spec, plant, d);
  if (!resolved) fail(d.format());
  resolved->duration_steps = 0;  // no end by duration: the controller thread ends the run
  link::RegisterMap registers(register_specs(spec));
  return std::make_unique<Loaded>(
      Loaded{std::move(spec), std::move(plant), std::move(*resolved), std::move(registers)});
}

// ---- the control law and the cycle's registers ---------------------------------------------

std::string read_text(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) fail("cannot read the controller configuration '" + file.string() + "'");
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// The file's control law. Its link keys are not used (the controller thread opens its own
// link), so the transport is set here only to make the configuration complete.
cadmus_ctl load_law(const fs::path& file) {
  const std::string text = read_text(file), source = file.string();
  cadmus_ctl_file f;
  cadmus_ctl_file_init(&f);
  char message[256] = "";
  const bool ok =
      cadmus_ctl_file_parse(&f, source.c_str(), text.data(), text.size(), message,
                            sizeof message) == CADMUS_OK &&
      cadmus_ctl_file_set(&f, "benchmark", 1, "transport=udp", message, sizeof message) ==
          CADMUS_OK &&
      cadmus_ctl_file_set(&f, "benchmark", 2, "port=9", message, sizeof message) == CADMUS_OK &&
      cadmus_ctl_file_finish(&f, message, sizeof message) == CADMUS_OK;
  cadmus_ctl ctl;
  if (!ok || cadmus_ctl_init(&ctl, &f.control, message, sizeof message) != CADMUS_OK) fail(message);
  return ctl;
}

void add_registers(const link::RegisterSpec& r, std::vector<int>& out) {
  out.push_back(r.id);
  if (r.encoding == link::Encoding::float32) out.push_back(r.id + 1);
}

std::string list(const std::vector<int>& ids) {
  std::string s;
  for (int id : ids) s += (s.empty() ? "" : ", ") + std::to_string(id);
  return s.empty() ? "none" : s;
}

// The scenario's sensor registers, read in id order, and its command registers, written in the
// law's order; the law must write exactly those, or the simulator would never step.
CycleShape shape_of(const ScenarioSpec& s, const cadmus_ctl& ctl) {
  CycleShape shape;
  for (const auto& r : s.link.registers) {
    add_registers(r.spec,
                  r.spec.direction == link::Direction::command ? shape.writes : shape.reads);
  }
  std::sort(shape.writes.begin(), shape.writes.end());
  std::sort(shape.reads.begin(), shape.reads.end());
  std::vector<int> law(ctl.writes, ctl.writes + ctl.n_writes);
  std::sort(law.begin(), law.end());
  if (law != shape.writes) {
    fail(s.file + ": its command registers are " + list(shape.writes) +
         ", but the control law writes " + list(law));
  }
  if (shape.reads.empty()) fail(s.file + ": no sensor register to read");
  shape.writes.assign(ctl.writes, ctl.writes + ctl.n_writes);
  return shape;
}

// ---- the link --------------------------------------------------------------------------------

struct OpenedLink {
  std::optional<PtyPair> pty;  // declared first: outlives the link that borrows its master
  std::unique_ptr<link::Link> link;
};

OpenedLink open_link(const ScenarioSpec& s, link::RegisterMap& registers) {
  OpenedLink out;
  if (s.link.transport == Transport::udp) {
    out.link = link::open_udp({.bind_address = "127.0.0.1", .port = 0}, registers, true);
    return out;
  }
  out.pty = open_pty_pair();
  link::SerialSettings serial;
  serial.device = out.pty->slave_path;
  serial.baud = s.link.baud;
  serial.parity = s.link.parity;
  serial.data_bits = s.link.data_bits;
  serial.stop_bits = s.link.stop_bits;
  serial.inter_byte_timeout = std::chrono::duration_cast<std::chrono::nanoseconds>(
      std::chrono::duration<double>(s.link.inter_byte_timeout_s));
  out.link = link::open_serial_protoc16_fd(out.pty->master.get(), serial, registers, true);
  return out;
}

// ---- the controller threads -----------------------------------------------------------------

void note(Measurement& m, const std::string& problem) {
  m.problem += (m.problem.empty() ? "" : "; ") + problem;
}

// One datagram per cycle: u_k's writes and the sensor reads, answered after step k -> k + 1.
void udp_controller(int port, cadmus_ctl ctl, const CycleShape& shape, RunPlan plan,
                    Measurement& m) {
  cadmus_linux_udp sock;
  if (cadmus_linux_udp_open(&sock, "127.0.0.1", static_cast<std::uint16_t>(port)) != 0) {
    return note(m, "controller: cannot open UDP to port " + std::to_string(port));
  }
  cadmus_udp_client client;
  cadmus_udp_client_init(&client, cadmus_linux_udp_hal(&sock), udp_attempt_ms, udp_resends, 1);
  cadmus_udp_request req{};
  cadmus_udp_reply reply{};
  std::uint16_t regs[CADMUS_REGISTER_COUNT] = {};
  req.n_reads = static_cast<std::uint8_t>(shape.reads.size());
  for (std::size_t i = 0; i < shape.reads.size(); ++i)
    req.reads[i] = static_cast<std::uint8_t>(shape.reads[i]);
  std::uint32_t mismatches = 0, expected_step = 0;
  auto exchange = [&] {
    const int rc = cadmus_udp_exchange(&client, &req, &reply);
    if (rc != CADMUS_OK)
      note(m, std::string("controller: exchange failed: ") + cadmus_status_text(rc));
    if (rc == CADMUS_OK) cadmus_ctl_udp_sensors(&reply, regs);
    return rc == CADMUS_OK;
  };
  auto cycle = [&] {
    cadmus_ctl_cycle(&ctl, regs, regs);
    req.n_writes = ctl.n_writes;
    for (std::uint8_t i = 0; i < ctl.n_writes; ++i)
      req.writes[i] = {ctl.writes[i], regs[ctl.writes[i]]};
    if (!exchange()) return false;
    if (reply.step_index != ++expected_step) ++mismatches;
    return true;
  };
  if (exchange()) {  // y_0: reads only, no step
    expected_step = reply.step_index;
    run_timed(plan, cycle, m);
  }
  if (mismatches > 0)
    note(m, std::to_string(mismatches) + " replies with an unexpected step index");
  if (client.resends > 0) note(m, std::to_string(client.resends) + " requests resent");
  cadmus_linux_udp_close(&sock);
}

// Protoc16: write u_k (the last low byte triggers step k -> k + 1), then read the sensors.
void serial_controller(const std::string& device, const scenario::LinkSpec& line, cadmus_ctl ctl,
                       const CycleShape& shape, RunPlan plan, Measurement& m) {
  cadmus_linux_serial port;
  const char parity = static_cast<char>(std::tolower(static_cast<unsigned char>(line.parity)));
  if (cadmus_linux_serial_open(&port, device.c_str(), static_cast<std::uint32_t>(line.baud), parity,
                               static_cast<std::uint8_t>(line.stop_bits)) != 0) {
    return note(m, "controller: cannot open " + device);
  }
  const cadmus_p16 p16{cadmus_linux_serial_hal(&port), serial_reply_ms};
  std::uint16_t regs[CADMUS_REGISTER_COUNT] = {};
  auto read_sensors = [&] {
    for (int r : shape.reads) {
      const int rc = cadmus_p16_read(&p16, static_cast<std::uint8_t>(r), &regs[r]);
      if (rc != CADMUS_OK) {
        note(m,
             "controller: read of register " + std::to_string(r) + ": " + cadmus_status_text(rc));
        return false;
      }
    }
    return true;
  };
  auto cycle = [&] {
    cadmus_ctl_cycle(&ctl, regs, regs);
    const int rc = cadmus_ctl_serial_write(&ctl, &p16, regs);
    if (rc != CADMUS_OK)
      note(m, std::string("controller: write failed: ") + cadmus_status_text(rc));
    return rc == CADMUS_OK && read_sensors();
  };
  if (read_sensors()) run_timed(plan, cycle, m);  // y_0 first, no step
  cadmus_linux_serial_close(&port);
}

// ---- checks after the run ------------------------------------------------------------------

void check(const run::RunResult& result, const link::Link& link, RunPlan plan, Measurement& m) {
  if (result.status != run::RunStatus::interrupted) {
    note(m, std::string("executive ended ") + std::string(run::to_string(result.status)) + ": " +
                result.reason);
  }
  if (result.steps != plan.warmup + m.steps) {
    note(m, "executive took " + std::to_string(result.steps) + " steps for " +
                std::to_string(plan.warmup + m.steps) + " controller cycles");
  }
  const auto c = link.counters();
  const auto anomalies = c.garbage_bytes + c.truncated_writes + c.malformed_datagrams +
                         c.retries_answered + c.output_stalls + c.send_failures + c.receive_errors;
  if (anomalies > 0) note(m, "link counted " + std::to_string(anomalies) + " anomalies");
  m.compute_p50_us = static_cast<double>(result.compute.quantile_ns(0.5)) / 1e3;
  m.compute_p99_us = static_cast<double>(result.compute.quantile_ns(0.99)) / 1e3;
}

// Ends the controller thread whatever happens in this one: the flag stops the executive, a
// controller without answers gives up on its own timeouts.
struct JoinOnExit {
  std::thread& thread;
  std::atomic<bool>& stop;
  ~JoinOnExit() {
    stop.store(true);
    if (thread.joinable()) thread.join();
  }
};

}  // namespace

CycleShape lockstep_cycle_shape(const LockstepSetup& setup) {
  return shape_of(parse(setup.scenario), load_law(setup.controller_config));
}

Measurement lockstep_run(const LockstepSetup& setup, RunPlan plan) {
  auto loaded = load(setup);
  const cadmus_ctl ctl = load_law(setup.controller_config);
  const CycleShape shape = shape_of(loaded->spec, ctl);
  OpenedLink opened = open_link(loaded->spec, loaded->registers);
  std::atomic<bool> stop{false};
  run::ExecutiveOptions options;
  options.clock = loaded->spec.clock;
  options.interrupt = &stop;
  run::Executive executive(loaded->plant, loaded->resolved, opened.link.get(), &loaded->registers,
                           {}, options);
  Measurement m;
  const int port = opened.link->port();
  const std::string device = opened.pty ? opened.pty->slave_path : std::string();
  std::thread controller([&] {
    pin_to_cpu(plan.controller_cpu);
    if (opened.pty) {
      serial_controller(device, loaded->spec.link, ctl, shape, plan, m);
    } else {
      udp_controller(port, ctl, shape, plan, m);
    }
    stop.store(true);  // the executive sees it within its 100 ms poll
  });
  run::RunResult result;
  {
    JoinOnExit join{controller, stop};
    result = executive.run();
  }
  check(result, *opened.link, plan, m);
  return m;
}

}  // namespace cadmus::bench
