# The reference controller stops after 300 cycles, as a board that hangs
# would: the lockstep run must end as stalled with all 300 steps recorded.
plant: ../../scenarios/spindle/spindle_ode.yaml
clock: {mode: lockstep, stall_timeout: 1.5}
link: {transport: serial, device: pty}
registers:
  0: {direction: command, encoding: unsigned, offset: 512, scale: 0.0625, variable: torque_command}
  1: {direction: sensor, encoding: signed, scale: 0.01, variable: omega}
record: {file: silent.csv}
controller:
  command: [cadmus_reference_controller, --config, ../../scenarios/spindle/spindle_pid.conf,
            --serial, "{device}", cycles=300]
