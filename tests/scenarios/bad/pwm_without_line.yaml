# expect: 7:3: register 0 needs 'pwm: {clock_hz: ..., frequency_hz: ...}', its PWM line
plant: ../../../scenarios/spindle/spindle_ode.yaml
clock: lockstep
link: {transport: udp, port: 0}
duration: 1
registers:
  0: {direction: command, encoding: pwm, offset: 512, scale: 0.068359375, variable: torque_command}
