# Malformed and refused requests first (tests/controllers/modbus_fault_master.py checks each
# answer), then pymodbus closes the spindle PI loop on the same link: the run must go on
# unharmed, equal to the in-process loop, with every fault counted in the summary.
plant: ../../scenarios/spindle/spindle_ode.yaml
seed: 1
clock: {mode: lockstep, stall_timeout: 10.0}
link: {transport: modbus_rtu, device: pty, unit: 1}
registers:
  0: {direction: command, encoding: unsigned, offset: 512, scale: 0.0625, variable: torque_command}
  1: {direction: sensor, encoding: signed, scale: 0.01, variable: omega}
  2: {direction: sensor, encoding: counter, variable: theta, encoder: {pulses_per_rev: 1024}}
disturbances:
  load_torque: {source: pulse, amplitude: 10, period: 0.25, duty: 0.4, start: 3}
duration: 0.5
record: {file: spindle_modbus_rtu_faults.csv}
controller:
  command: [/bin/sh, -c, "/usr/bin/python3 ../controllers/modbus_fault_master.py --rtu {device} &&
            exec /usr/bin/python3 ../../scenarios/spindle/modbus_pi_master.py --rtu {device}"]
