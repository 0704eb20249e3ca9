# scenarios/spindle/scenario_pid.yaml's PWM torque and encoder lines with the C++
# emulators, over the ramp to 1200 rpm and into the cut: the run spindle_verilated.yaml
# repeats with the FPGA cores, which must record the same values at every step.
plant: ../../scenarios/spindle/spindle_ode.yaml
seed: 1
clock: {mode: lockstep, stall_timeout: 5.0}
link: {transport: serial, device: pty, baud: 115200}
registers:
  0: {direction: command, encoding: pwm, offset: 512, scale: 0.068359375, variable: torque_command,
      pwm: {clock_hz: 50.0e6, frequency_hz: 1000}}
  1: {direction: sensor, encoding: pwm, offset: 512, variable: theta, name: speed_counts,
      encoder: {pulses_per_rev: 1024}, pwm: {clock_hz: 50.0e6, frequency_hz: 1000, phase: 0.25}}
disturbances:
  load_torque: {source: pulse, amplitude: 10, period: 0.05, duty: 0.5, start: 1.6}
duration: 2
controller:
  command: [cadmus_reference_controller, --config, ../../scenarios/spindle/spindle_pid_pwm.conf,
            --serial, "{device}"]
