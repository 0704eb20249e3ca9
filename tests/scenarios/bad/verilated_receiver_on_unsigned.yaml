# expect: 10:29: register 1, emulator: the pwm_receiver core runs a PWM line, and this register's encoding is not pwm
plant: ../../../scenarios/spindle/spindle_ode.yaml
clock: lockstep
link: {transport: udp, port: 0}
duration: 1
registers:
  0: {direction: command, encoding: pwm, offset: 512, variable: torque_command,
      pwm: {clock_hz: 50.0e6, frequency_hz: 1000}}
  1: {direction: sensor, encoding: unsigned, offset: 512, variable: omega,
      emulator: {verilated: pwm_receiver}}
