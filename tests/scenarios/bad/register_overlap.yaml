# expect: 8:3: register 'speed' (id 1): register 1 is already used by 'angle'
plant: ../../../scenarios/spindle/spindle_ode.yaml
clock: lockstep
link: {transport: udp, port: 0}
duration: 1
registers:
  0: {direction: sensor, encoding: float32, variable: theta, name: angle}
  1: {direction: sensor, encoding: signed, scale: 0.01, variable: omega, name: speed}
