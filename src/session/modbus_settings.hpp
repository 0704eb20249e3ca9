// A scenario's Modbus link keys as the Modbus links' settings (docs/scenario-format.md "link").
#pragma once

#include "cadmus/link/modbus_link.hpp"
#include "scenario/scenario_spec.hpp"

namespace cadmus {

// time_scale: wall seconds per simulated second (a scaled run's byte timeout shrinks with it).
link::ModbusTcpSettings modbus_tcp_settings(const scenario::LinkSpec& l, double time_scale);
link::ModbusRtuSettings modbus_rtu_settings(const scenario::LinkSpec& l, double time_scale);

}  // namespace cadmus
