# A Verilated pwm_receiver for a period the build has no model of (40,000 ticks: 1.25 kHz
# at 50 MHz): refused at the key, never run on the C++ receiver. In a build without
# Verilator, refused there for that (tests/integration/verilated.cmake).
plant: ../../scenarios/spindle/spindle_ode.yaml
clock: lockstep
link: {transport: udp, port: 0}
duration: 1
registers:
  0: {direction: command, encoding: pwm, offset: 512, variable: torque_command,
      pwm: {clock_hz: 50.0e6, frequency_hz: 1250}, emulator: {verilated: pwm_receiver}}
  1: {direction: sensor, encoding: signed, variable: omega}
