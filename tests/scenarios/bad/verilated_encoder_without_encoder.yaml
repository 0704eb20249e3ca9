# expect: 10:74: register 1, emulator: the encoder core runs a pwm sensor's encoder, and this register has none (a counter register's encoder is a quantiser, with no line to run)
plant: ../../../scenarios/spindle/spindle_ode.yaml
clock: lockstep
link: {transport: udp, port: 0}
duration: 1
registers:
  0: {direction: command, encoding: pwm, offset: 512, variable: torque_command,
      pwm: {clock_hz: 50.0e6, frequency_hz: 1000}}
  1: {direction: sensor, encoding: pwm, offset: 512, variable: omega,
      pwm: {clock_hz: 50.0e6, frequency_hz: 1000}, emulator: {verilated: encoder}}
