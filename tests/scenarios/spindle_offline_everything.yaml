# Offline, but with every part of the step in use: a UDP link (no peer), a
# register map with an encoder, two disturbance sources, events of each kind,
# a stop condition that does not hold and a recording.
plant: ../../scenarios/spindle/spindle_ode.yaml
clock: offline
link: {transport: udp, port: 0}
registers:
  0: {direction: command, encoding: unsigned, offset: 512, scale: 0.0625, variable: torque_command}
  1: {direction: sensor, encoding: signed, scale: 0.01, variable: omega}
  2: {direction: sensor, encoding: counter, variable: theta, encoder: {pulses_per_rev: 1024}}
inputs: {torque_command: 5.0}
disturbances:
  load_torque: {source: pulse, amplitude: 2, period: 0.05, duty: 0.5, start: 0.1}
duration: 1
stop_when: "omega > 1e9"
events:
  - {at: 0.2, fault: {register: 1, kind: noise, value: 0.5}}
  - {at: 0.3, scale: {load_torque: 2.0}}
  - {at: 0.4, offset: {omega: 1.0}}
  - {when: "theta > 0.5", fault: {register: 1, kind: frozen}}
record: {file: everything.csv}
