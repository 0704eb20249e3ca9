# spindle_pwm_lines.yaml with its PWM lines and encoder run through the FPGA cores
# Verilated from hw/rtl (hw/README.md "In a scenario"): the recording must be that
# run's, value for value.
plant: ../../scenarios/spindle/spindle_ode.yaml
seed: 1
clock: {mode: lockstep, stall_timeout: 5.0}
link: {transport: serial, device: pty, baud: 115200}
registers:
  0: {direction: command, encoding: pwm, offset: 512, scale: 0.068359375, variable: torque_command,
      pwm: {clock_hz: 50.0e6, frequency_hz: 1000}, emulator: verilated}
  1: {direction: sensor, encoding: pwm, offset: 512, variable: theta, name: speed_counts,
      encoder: {pulses_per_rev: 1024}, pwm: {clock_hz: 50.0e6, frequency_hz: 1000, phase: 0.25},
      emulator: {verilated: [encoder, pwm_receiver]}}
disturbances:
  load_torque: {source: pulse, amplitude: 10, period: 0.05, duty: 0.5, start: 1.6}
duration: 2
controller:
  command: [cadmus_reference_controller, --config, ../../scenarios/spindle/spindle_pid_pwm.conf,
            --serial, "{device}"]
