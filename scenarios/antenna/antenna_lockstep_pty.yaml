# The satellite-tracking antenna of the control course (thesis section 4.3): the
# controller reads the antenna's encoders, the navigation computer's reference
# angles and the receiver's signal strength, and writes one torque per motor;
# each pair of torque writes advances the simulation by one sampling period
# (lockstep, the controller as timing master). The controller here is the
# reference one in firmware/examples/antenna_controller.c over a pty pair; to
# test a board, set `device:` to its USB-serial adapter and drop `controller:`
# (README.md, "Connecting a board").
plant: antenna.yaml
description: Satellite pass, rise to set, under wind up to 30 m/s; torque commands over Protoc16 in lockstep
seed: 1
parameters: {wind_strength: 30, wind_seed: 1, backlash: 70e-6, axis_mode: 0}
solver: {step: 0.005}              # the sampling period: 1 to 10 ms; the internal step stays 0.1 ms
clock: {mode: lockstep, stall_timeout: 5.0}
link: {transport: serial, device: pty, baud: 115200}
registers:
  0: {direction: sensor, encoding: counter, variable: psi, encoder: {pulses_per_rev: 10000}, name: azimuth encoder}
  1: {direction: sensor, encoding: counter, variable: theta, encoder: {pulses_per_rev: 10000}, name: elevation encoder}
  2: {direction: sensor, encoding: signed, scale: 1e-4, variable: psi_ref, name: azimuth reference}
  3: {direction: sensor, encoding: signed, scale: 1e-4, variable: theta_ref, name: elevation reference}
  4: {direction: sensor, encoding: unsigned, scale: 1e-3, variable: signal, name: signal strength}
  10: {direction: command, encoding: signed, scale: 1e-3, variable: torque_az, name: azimuth torque}
  11: {direction: command, encoding: signed, scale: 1e-3, variable: torque_el, name: elevation torque}
finish_when: "satellite_set > 0"   # the pass, rise (t = 0) to set: 155.2 s for the default orbit
record: {file: antenna_pass.csv, every: 2}
score:
  mean_signal: {mean: signal, unit: V}
  above_5V: {fraction_above: signal, threshold: 5}
  rms_error_az: {rms: error_az, from: 5, unit: rad}   # once acquired: the antenna starts facing east
  rms_error_el: {rms: error_el, from: 5, unit: rad}
  peak_torque_az: {max_abs: motor_torque_az, unit: N m}
  peak_torque_el: {max_abs: motor_torque_el, unit: N m}
  mean_wind: {mean: wind_speed, unit: m/s}
monitor:                           # served with --monitor (make run); the page's first plots
  enabled: false
  linger: 15                       # the page shows the score for 15 s after the set
  view: antenna                    # the 3D view: the dish following the satellite
  plots: [[signal], [error_az, error_el], [motor_torque_az, motor_torque_el, wind_torque_az]]
controller:
  command: [cadmus_antenna_controller, --serial, "{device}", --period, "0.005"]
