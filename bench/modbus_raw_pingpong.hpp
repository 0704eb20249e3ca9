// The raw peer of the Modbus benchmark: the same master requests answered by a bare libmodbus
// slave (modbus_receive, modbus_reply on a plain mapping) on the same transport: no register
// map, no executive, no plant.
#pragma once

#include "link_bench.hpp"
#include "modbus_master.hpp"

namespace cadmus::bench {

Measurement modbus_raw_pingpong(ModbusTransport transport, const ModbusCycle& cycle, RunPlan plan);

}  // namespace cadmus::bench
