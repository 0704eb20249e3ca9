# A realtime run with a Modbus TCP master: the plant keeps its own clock and the master
# (pymodbus) polls at its own rate, as a PLC does a field device; nothing waits for it.
plant: ../../scenarios/spindle/spindle_ode.yaml
description: Spindle speed ramp, PI controller as a Modbus TCP master polling a realtime run
seed: 1
clock: {mode: realtime}
link: {transport: modbus_tcp, bind: 127.0.0.1, port: 0}   # any free port; the master is told which
registers:
  0: {direction: command, encoding: unsigned, offset: 512, scale: 0.0625, variable: torque_command}
  1: {direction: sensor, encoding: signed, scale: 0.01, variable: omega}
  2: {direction: sensor, encoding: counter, variable: theta, encoder: {pulses_per_rev: 1024}}
disturbances:
  load_torque: {source: pulse, amplitude: 10, period: 0.25, duty: 0.4, start: 3}
duration: 3   # long enough for the master to start on a busy machine
record: {file: spindle_modbus_tcp_realtime.csv}
controller:
  command: [/usr/bin/python3, ../../scenarios/spindle/modbus_pi_master.py, --master, pymodbus, --tcp, "127.0.0.1:{port}"]
