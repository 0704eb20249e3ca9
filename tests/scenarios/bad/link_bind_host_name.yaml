# expect: 4:30: bind address 'controller.local' is not a numeric IPv4 address
plant: ../../../scenarios/spindle/spindle_ode.yaml
clock: lockstep
link: {transport: udp, bind: controller.local, port: 0}
registers:
  0: {direction: command, encoding: unsigned, offset: 512, scale: 0.0625, variable: torque_command}
duration: 1
