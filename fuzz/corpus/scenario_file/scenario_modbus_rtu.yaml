# The spindle loop of scenario_lockstep_pty.yaml over Modbus RTU on a pty pair (a USB-RS485 adapter's path in its place drives a real line), the PI controller
# played by a Modbus master (modbus_pi_master.py on pymodbus) as a PLC's cyclic task:
# read input register 1, write holding register 0, which steps the plant once
# (docs/protocols.md "Modbus"; docs/wiring.md for a real PLC).
plant: spindle_ode.yaml
description: Spindle speed ramp to 1200 rpm, PI controller as a Modbus rtu master in lockstep
seed: 1
clock: {mode: lockstep, stall_timeout: 5.0}
link: {transport: modbus_rtu, device: pty, baud: 115200, unit: 1}
registers:
  0: {direction: command, encoding: unsigned, offset: 512, scale: 0.0625, variable: torque_command}
  1: {direction: sensor, encoding: signed, scale: 0.01, variable: omega}
  2: {direction: sensor, encoding: counter, variable: theta, encoder: {pulses_per_rev: 1024}}
disturbances:
  load_torque: {source: pulse, amplitude: 10, period: 0.25, duty: 0.4, start: 3}
duration: 5
record: {file: spindle_modbus_rtu.csv}
controller:
  command: [/usr/bin/python3, modbus_pi_master.py, --master, pymodbus, --rtu, "{device}", --unit, "1"]
