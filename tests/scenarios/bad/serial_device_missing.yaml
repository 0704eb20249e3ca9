# expect: 4:35: serial device '/dev/no-such-adapter' does not exist (is the adapter plugged in? `device: pty` makes a pty pair)
plant: ../../../scenarios/spindle/spindle_ode.yaml
clock: lockstep
link: {transport: serial, device: /dev/no-such-adapter}
registers:
  0: {direction: command, encoding: unsigned, offset: 512, scale: 0.0625, variable: torque_command}
duration: 1
