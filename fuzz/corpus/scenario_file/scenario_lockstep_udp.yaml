# The same spindle loop as scenario_lockstep_pty.yaml over UDP on the loopback
# interface (docs/protocols.md "UDP framing"): one datagram per controller cycle.
plant: spindle_ode.yaml
description: Spindle speed ramp to 1200 rpm, PI controller over UDP in lockstep
seed: 1
clock: {mode: lockstep, stall_timeout: 2.0}
link:
  transport: udp
  bind: 127.0.0.1
  port: 0            # any free port; the controller is told which
registers:
  0: {direction: command, encoding: unsigned, offset: 512, scale: 0.0625, variable: torque_command}
  1: {direction: sensor, encoding: signed, scale: 0.01, variable: omega}
  2: {direction: sensor, encoding: counter, variable: theta, encoder: {pulses_per_rev: 1024}}
disturbances:
  load_torque: {source: pulse, amplitude: 10, period: 0.25, duty: 0.4, start: 3}
duration: 5
record: {file: spindle_lockstep_udp.csv}
controller:
  command: [cadmus_reference_controller, --config, spindle_pid.conf, --udp, "127.0.0.1:{port}"]
