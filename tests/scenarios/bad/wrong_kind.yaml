# expect: 7:70: register 0: 'omega' is a state; it must be one of: input, parameter or disturbance
plant: ../../../scenarios/spindle/spindle_ode.yaml
clock: lockstep
link: {transport: udp, port: 0}
duration: 1
registers:
  0: {direction: command, encoding: unsigned, offset: 512, variable: omega}
