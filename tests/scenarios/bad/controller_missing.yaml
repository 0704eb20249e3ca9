# expect: 9:13: cannot start controller 'no_such_controller_program': not found on PATH nor among this build's controllers
plant: ../../../scenarios/spindle/spindle_ode.yaml
clock: lockstep
link: {transport: serial, device: pty}
registers:
  0: {direction: command, encoding: unsigned, offset: 512, scale: 0.0625, variable: torque_command}
duration: 1
controller:
  command: [no_such_controller_program, --serial, "{device}"]
