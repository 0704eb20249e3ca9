# expect: 10:17: register 1, emulator: verilated: the cores run a pwm register's PWM line and a pwm sensor's encoder, and this register has neither
plant: ../../../scenarios/spindle/spindle_ode.yaml
clock: lockstep
link: {transport: udp, port: 0}
duration: 1
registers:
  0: {direction: command, encoding: pwm, offset: 512, variable: torque_command,
      pwm: {clock_hz: 50.0e6, frequency_hz: 1000}}
  1: {direction: sensor, encoding: counter, variable: theta, encoder: {pulses_per_rev: 1024},
      emulator: verilated}
