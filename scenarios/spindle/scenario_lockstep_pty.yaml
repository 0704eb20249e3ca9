# The spindle speed loop closed by the reference PI controller over a pty
# pair, the controller as timing master (thesis sections 5.2 and 6.3.3). The
# controller stands in for a board on a USB-serial adapter: replace
# `device: pty` by the adapter's path and drop `controller` to use a real one.
plant: spindle_ode.yaml
description: Spindle speed ramp to 1200 rpm, PI controller over Protoc16 in lockstep
seed: 1
clock: {mode: lockstep, stall_timeout: 2.0}
link:
  transport: serial
  device: pty
  baud: 115200
registers:
  0: {direction: command, encoding: unsigned, offset: 512, scale: 0.0625, variable: torque_command}
  1: {direction: sensor, encoding: signed, scale: 0.01, variable: omega}
  2: {direction: sensor, encoding: counter, variable: theta, encoder: {pulses_per_rev: 1024}}
disturbances:
  load_torque: {source: pulse, amplitude: 10, period: 0.25, duty: 0.4, start: 3}
duration: 5
record: {file: spindle_lockstep_pty.csv}
controller:
  command: [cadmus_reference_controller, --config, spindle_pid.conf, --serial, "{device}"]
