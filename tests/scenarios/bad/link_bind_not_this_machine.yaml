# expect: 4:30: link bind address '192.0.2.1' is not an address of this machine
plant: ../../../scenarios/spindle/spindle_ode.yaml
clock: lockstep
link: {transport: udp, bind: 192.0.2.1, port: 0}
registers:
  0: {direction: command, encoding: unsigned, offset: 512, scale: 0.0625, variable: torque_command}
duration: 1
