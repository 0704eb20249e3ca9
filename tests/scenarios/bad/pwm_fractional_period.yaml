# expect: 8:45: the PWM period clock_hz / frequency_hz = 1666.666667 must be a whole number of clock ticks, at least 1
plant: ../../../scenarios/spindle/spindle_ode.yaml
clock: lockstep
link: {transport: udp, port: 0}
duration: 1
registers:
  0: {direction: command, encoding: pwm, offset: 512, scale: 0.068359375, variable: torque_command,
      pwm: {clock_hz: 50.0e6, frequency_hz: 30000}}
