# The spindle speed loop (PI, reference controller over a pty, lockstep) served to the
# monitor for its scope test (tests/browser/scope_fault.test.mjs): the page arms a
# trigger on the speed, then injects a bias on the speed sensor (register 1) from its
# fault controls; the controller, reading the speed high, slows the spindle, and the
# trigger must catch the speed falling through its level. Recorded at every step, so
# that the test can find where the speed crossed at full rate.
plant: ../../scenarios/spindle/spindle_ode.yaml
clock: {mode: lockstep, stall_timeout: 5.0}
link: {transport: serial, device: pty}
registers:
  0: {direction: command, encoding: unsigned, offset: 512, scale: 0.0625, variable: torque_command}
  1: {direction: sensor, encoding: signed, scale: 0.01, variable: omega, name: speed}
duration: 60
monitor:
  enabled: false
  plots: [[omega], [torque_command, motor_torque]]
controller:
  command: [cadmus_reference_controller, --config, ../../scenarios/spindle/spindle_pid.conf,
            --serial, "{device}"]
