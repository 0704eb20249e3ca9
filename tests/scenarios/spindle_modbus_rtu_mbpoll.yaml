# The spindle PI loop with mbpoll as the Modbus master: one mbpoll process per request,
# so every read and write is a new open of the pty (a hang-up between requests).
# Short: a process per request is slow. Checked against the in-process loop.
plant: ../../scenarios/spindle/spindle_ode.yaml
seed: 1
clock: {mode: lockstep, stall_timeout: 10.0}
link: {transport: modbus_rtu, device: pty, unit: 7}
registers:
  0: {direction: command, encoding: unsigned, offset: 512, scale: 0.0625, variable: torque_command}
  1: {direction: sensor, encoding: signed, scale: 0.01, variable: omega}
  2: {direction: sensor, encoding: counter, variable: theta, encoder: {pulses_per_rev: 1024}}
disturbances:
  load_torque: {source: pulse, amplitude: 10, period: 0.25, duty: 0.4, start: 3}
duration: 0.2
record: {file: spindle_modbus_rtu_mbpoll.csv}
controller:
  command: [/usr/bin/python3, ../../scenarios/spindle/modbus_pi_master.py, --master, mbpoll, --rtu, "{device}", --unit, "7"]
