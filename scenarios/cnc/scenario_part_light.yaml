# The sample part (sample_part.ngc) cut on the 3-axis CNC plant (thesis chapter 6,
# thesis section 6.4) under the light cutting load, 1 kN peak resultant, with
# the per-axis controller firmware/examples/cnc_axis_controller.c over a pty,
# the controller the timing master. Backlash is on (20 um); `--set backlash=0`
# turns it off. README.md gives the register map and the expected errors.
plant: cnc_3axis.yaml
description: "CNC sample part, light cutting load (1 kN), G-code references, per-axis PID over a pty"
seed: 1

clock: {mode: lockstep, stall_timeout: 5.0}

link:
  transport: serial
  device: pty
  baud: 115200

registers:
  0: {direction: command, encoding: unsigned, offset: 512, scale: 0.0625, variable: torque_x}
  1: {direction: command, encoding: unsigned, offset: 512, scale: 0.0625, variable: torque_y}
  2: {direction: command, encoding: unsigned, offset: 512, scale: 0.0625, variable: torque_z}
  3: {direction: sensor, encoding: counter, variable: theta_x, encoder: {pulses_per_rev: 10000}}
  4: {direction: sensor, encoding: counter, variable: theta_y, encoder: {pulses_per_rev: 10000}}
  5: {direction: sensor, encoding: counter, variable: theta_z, encoder: {pulses_per_rev: 10000}}
  6: {direction: sensor, encoding: counter, variable: theta_ref_x, encoder: {pulses_per_rev: 10000}}
  7: {direction: sensor, encoding: counter, variable: theta_ref_y, encoder: {pulses_per_rev: 10000}}
  8: {direction: sensor, encoding: counter, variable: theta_ref_z, encoder: {pulses_per_rev: 10000}}
  9: {direction: sensor, encoding: signed, scale: 0.01, variable: omega_ref_x}
  10: {direction: sensor, encoding: signed, scale: 0.01, variable: omega_ref_y}
  11: {direction: sensor, encoding: signed, scale: 0.01, variable: omega_ref_z}

disturbances:
  # The cutting force's magnitude per axis, 30 s at 1 ms, repeated.
  fcut_x: {source: float32, file: forces/light_Fx.dat, end: repeat,
           made_by: "cadmus cutting-forces --load light --out-dir forces"}
  fcut_y: {source: float32, file: forces/light_Fy.dat, end: repeat,
           made_by: "cadmus cutting-forces --load light --out-dir forces"}
  fcut_z: {source: float32, file: forces/light_Fz.dat, end: repeat,
           made_by: "cadmus cutting-forces --load light --out-dir forces"}
  # The tool path: positions and speeds, trapezoidal feed at 0.5 m/s^2, G0 at 0.1 m/s.
  x_ref: {source: gcode, file: sample_part.ngc, axis: x, quantity: position, travel_min: -0.5, travel_max: 0.5}
  y_ref: {source: gcode, file: sample_part.ngc, axis: y, quantity: position, travel_min: -0.25, travel_max: 0.25}
  z_ref: {source: gcode, file: sample_part.ngc, axis: z, quantity: position, travel_min: -0.3, travel_max: 0.05}
  vref_x: {source: gcode, file: sample_part.ngc, axis: x, quantity: velocity}
  vref_y: {source: gcode, file: sample_part.ngc, axis: y, quantity: velocity}
  vref_z: {source: gcode, file: sample_part.ngc, axis: z, quantity: velocity}

duration: 13.5      # the program takes 12.96 s; then 0.54 s at rest
record:
  file: cnc_part_light.csv
  variables: [x_ref, y_ref, z_ref, pos_x, pos_y, pos_z, error_x, error_y, error_z,
              motor_error_x, motor_error_y, motor_error_z, torque_x, torque_y, torque_z,
              cut_x, cut_y, cut_z]

score:              # table (cart) and motor position errors over the whole run
  rms_error_x: {rms: error_x, unit: m}
  max_error_x: {max_abs: error_x, unit: m}
  rms_motor_error_x: {rms: motor_error_x, unit: m}
  rms_error_y: {rms: error_y, unit: m}
  max_error_y: {max_abs: error_y, unit: m}
  rms_motor_error_y: {rms: motor_error_y, unit: m}
  rms_error_z: {rms: error_z, unit: m}
  max_error_z: {max_abs: error_z, unit: m}
  rms_motor_error_z: {rms: motor_error_z, unit: m}

monitor:                           # served with --monitor; the page's first plots
  enabled: false
  view: cnc                        # the 3D view: the machine and its tool path
  plots: [[x_ref, pos_x, y_ref, pos_y], [error_x, error_y, error_z], [torque_x, torque_y, torque_z]]
controller:
  command: [cadmus_cnc_axis_controller, --serial, "{device}"]
  exit_timeout: 5
