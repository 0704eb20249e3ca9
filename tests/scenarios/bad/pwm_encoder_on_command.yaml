# expect: 8:16: register 0: an encoder is a sensor
plant: ../../../scenarios/spindle/spindle_ode.yaml
clock: lockstep
link: {transport: udp, port: 0}
duration: 1
registers:
  0: {direction: command, encoding: pwm, offset: 512, variable: torque_command,
      encoder: {pulses_per_rev: 1024}, pwm: {clock_hz: 50.0e6, frequency_hz: 1000}}
