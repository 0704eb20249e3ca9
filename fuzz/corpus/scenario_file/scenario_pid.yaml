# Spindle speed ramp to 1200 rpm against pulsed cutting torque from 8 s, closed by
# PI (reference controller) over a pty in lockstep, through the PWM and encoder emulators
# (README.md; thesis chapter 5). For a real board: set device to its serial port
# and drop `controller`.
plant: spindle_ode.yaml
description: "Spindle, PI (reference controller), PWM torque in, encoder counts out"
seed: 1
clock: {mode: lockstep, stall_timeout: 5.0}
link: {transport: serial, device: pty, baud: 115200}
registers:
  # The 10-bit duty the controller writes goes through a PWM generator and receiver
  # (50 MHz clock, 1 kHz PWM: 50000 ticks a period); (duty - 512) x 35/512 N m.
  0: {direction: command, encoding: pwm, offset: 512, scale: 0.068359375, variable: torque_command,
      pwm: {clock_hz: 50.0e6, frequency_hz: 1000}}
  # The encoder (1024 lines, 4096 counts a turn) on the spindle angle, its counts per
  # 1 ms period back as a 10-bit duty: raw = 512 + counts (1 count = 1.534 rad/s).
  1: {direction: sensor, encoding: pwm, offset: 512, variable: theta, name: speed_counts,
      encoder: {pulses_per_rev: 1024}, pwm: {clock_hz: 50.0e6, frequency_hz: 1000}}
disturbances:
  # Intermittent cut (thesis 5.2.1, Fig. 5.4): 10 N m for half of every 50 ms from 8 s,
  # one interruption per turn at 1200 rpm.
  load_torque: {source: pulse, amplitude: 10, period: 0.05, duty: 0.5, start: 8}
duration: 12
# Printed at the end (and by --score-json): the reference is constant 1200 rpm after
# 1.257 s, so the speed's extremes give the error there; the RMS figures of README.md's
# table need the ramp and come from the recording (compare_controllers.py).
score:
  speed_min_steady: {min: speed_rpm, from: 3, until: 8}
  speed_max_steady: {max: speed_rpm, from: 3, until: 8}
  speed_min_cutting: {min: speed_rpm, from: 8}
  speed_max_cutting: {max: speed_rpm, from: 8}
  peak_torque: {max_abs: motor_torque}
record: {file: spindle_pid.csv}
monitor:                           # served with --monitor; the page's first plots
  enabled: false
  plots: [[speed_rpm], [torque_command, motor_torque, load_torque]]
controller:
  command: [cadmus_reference_controller, --config, spindle_pid_pwm.conf, --serial, "{device}"]
