# The reference controller stops after 300 cycles and exits: the lockstep run
# must end at once as failed ("controller exited with 0"), not after its stall
# timeout of 60 s, with all 300 steps recorded. (A controller that hangs
# without exiting ends the run as stalled: tests/scenarios/spindle_modbus_silent_master.yaml.)
plant: ../../scenarios/spindle/spindle_ode.yaml
clock: {mode: lockstep, stall_timeout: 60}
link: {transport: serial, device: pty}
registers:
  0: {direction: command, encoding: unsigned, offset: 512, scale: 0.0625, variable: torque_command}
  1: {direction: sensor, encoding: signed, scale: 0.01, variable: omega}
record: {file: exited.csv}
controller:
  command: [cadmus_reference_controller, --config, ../../scenarios/spindle/spindle_pid.conf,
            --serial, "{device}", cycles=300]
