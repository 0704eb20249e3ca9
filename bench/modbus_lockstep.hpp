// The lockstep side of the Modbus benchmark: a scenario's real executive, plant, register map
// and Modbus link (TCP on loopback, or RTU on a pty), driven by a libmodbus master thread
// running the reference controller's law.
#pragma once

#include <filesystem>

#include "link_bench.hpp"
#include "modbus_master.hpp"

namespace cadmus::bench {

struct ModbusLockstepSetup {
  std::filesystem::path scenario;           // a lockstep scenario with a modbus_tcp or modbus_rtu link
  std::filesystem::path controller_config;  // the control law
  std::filesystem::path plant_cache;
};

// The cycle the scenario's register map calls for (its sensor block and its command block;
// each must be contiguous). Throws cadmus::Error when it is not.
ModbusCycle modbus_cycle_of(const ModbusLockstepSetup& setup);

Measurement modbus_lockstep_run(const ModbusLockstepSetup& setup, RunPlan plan);

}  // namespace cadmus::bench
