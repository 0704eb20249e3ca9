# Scripted events on the spindle loop: a speed-sensor bias at 1 s (only the
# controller's reading changes) and a kick to the spindle speed at 2 s (the
# plant's state changes).
plant: ../../scenarios/spindle/spindle_ode.yaml
clock: {mode: lockstep, stall_timeout: 2.0}
link: {transport: serial, device: pty}
registers:
  0: {direction: command, encoding: unsigned, offset: 512, scale: 0.0625, variable: torque_command}
  1: {direction: sensor, encoding: signed, scale: 0.01, variable: omega}
duration: 3
events:
  - {at: 1.0, fault: {register: 1, kind: bias, value: 5.0}, note: speed sensor reads 5 rad/s high}
  - {at: 2.0, offset: {omega: 10.0}, note: spindle kicked by 10 rad/s}
record: {file: fault.csv}
controller:
  command: [cadmus_reference_controller, --config, ../../scenarios/spindle/spindle_pid.conf,
            --serial, "{device}"]
