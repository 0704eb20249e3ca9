# expect: 4:46: baud rate 123 is not supported
plant: ../../../scenarios/spindle/spindle_ode.yaml
clock: lockstep
link: {transport: serial, device: pty, baud: 123}
registers:
  0: {direction: command, encoding: unsigned, offset: 512, scale: 0.0625, variable: torque_command}
duration: 1
