# The C example PLC master (firmware/examples/modbus_plc_master.c) over Modbus RTU on a pty.
plant: ../../scenarios/spindle/spindle_ode.yaml
description: Spindle speed ramp to 1200 rpm, a PLC-shaped C master over Modbus TCP in lockstep
seed: 1
clock: {mode: lockstep, stall_timeout: 5.0}
link: {transport: modbus_rtu, device: pty, unit: 3}
registers:
  0: {direction: command, encoding: unsigned, offset: 512, scale: 0.0625, variable: torque_command}
  1: {direction: sensor, encoding: signed, scale: 0.01, variable: omega}
  2: {direction: sensor, encoding: counter, variable: theta, encoder: {pulses_per_rev: 1024}}
disturbances:
  load_torque: {source: pulse, amplitude: 10, period: 0.25, duty: 0.4, start: 3}
duration: 5
record: {file: spindle_modbus_rtu_plc.csv}
controller:
  command: [cadmus_modbus_plc_master, -c, ../../scenarios/spindle/spindle_pid.conf, --rtu, "{device}", --unit, "3"]
