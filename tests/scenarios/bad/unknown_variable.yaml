# expect: 7:70: register 0: plant 'spindle_ode' has no variable 'torque'
plant: ../../../scenarios/spindle/spindle_ode.yaml
clock: lockstep
link: {transport: udp, port: 0}
duration: 1
registers:
  0: {direction: command, encoding: unsigned, offset: 512, variable: torque}
