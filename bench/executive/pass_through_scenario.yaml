# Every part of a step the executive does for a plant, on a plant that does
# nothing: two command registers in, a disturbance, two sensor registers out
# (one with a fault), every variable recorded.
plant: pass_through.yaml
clock: offline
link: {transport: udp, port: 0}   # the benchmark drives the registers itself; no socket is opened
registers:
  0: {direction: command, encoding: unsigned, offset: 512, scale: 0.0625, variable: u1}
  1: {direction: command, encoding: signed, scale: 0.01, variable: u2}
  2: {direction: sensor, encoding: signed, scale: 0.01, variable: y1}
  3: {direction: sensor, encoding: unsigned, offset: 512, scale: 0.0625, variable: y2}
disturbances:
  d: {source: pulse, amplitude: 1, period: 0.01, duty: 0.5}
events:
  - {at: 0, fault: {register: 2, kind: bias, value: 0.5}}
duration: 1e6
record: {file: unused.csv}
