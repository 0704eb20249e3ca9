# The spindle loop over Modbus TCP with the C example master of firmware/examples/
# modbus_plc_master.c, a PLC's cyclic task on libmodbus: each scan reads the input image
# (input register 1), runs the reference controller's law of spindle_pid.conf and writes
# the output image (holding register 0), which steps the plant once (docs/wiring.md).
plant: spindle_ode.yaml
description: Spindle speed ramp to 1200 rpm, a PLC-shaped C master over Modbus TCP in lockstep
seed: 1
clock: {mode: lockstep, stall_timeout: 5.0}
link: {transport: modbus_tcp, bind: 127.0.0.1, port: 0}   # any free port; the master is told which
registers:
  0: {direction: command, encoding: unsigned, offset: 512, scale: 0.0625, variable: torque_command}
  1: {direction: sensor, encoding: signed, scale: 0.01, variable: omega}
  2: {direction: sensor, encoding: counter, variable: theta, encoder: {pulses_per_rev: 1024}}
disturbances:
  load_torque: {source: pulse, amplitude: 10, period: 0.25, duty: 0.4, start: 3}
duration: 5
record: {file: spindle_modbus_plc.csv}
controller:
  command: [cadmus_modbus_plc_master, -c, spindle_pid.conf, --tcp, "127.0.0.1:{port}"]
