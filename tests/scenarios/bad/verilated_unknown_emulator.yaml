# expect: 10:95: unknown emulator of register 1 'fpga'; one of cpp, verilated
plant: ../../../scenarios/spindle/spindle_ode.yaml
clock: lockstep
link: {transport: udp, port: 0}
duration: 1
registers:
  0: {direction: command, encoding: pwm, offset: 512, variable: torque_command,
      pwm: {clock_hz: 50.0e6, frequency_hz: 1000}}
  1: {direction: sensor, encoding: pwm, offset: 512, variable: theta,
      encoder: {pulses_per_rev: 1024}, pwm: {clock_hz: 50.0e6, frequency_hz: 1000}, emulator: fpga}
