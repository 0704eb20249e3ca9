# spindle_fault_events.yaml without its events: the baseline it is compared with.
plant: ../../scenarios/spindle/spindle_ode.yaml
clock: {mode: lockstep, stall_timeout: 2.0}
link: {transport: serial, device: pty}
registers:
  0: {direction: command, encoding: unsigned, offset: 512, scale: 0.0625, variable: torque_command}
  1: {direction: sensor, encoding: signed, scale: 0.01, variable: omega}
duration: 3
record: {file: no_events.csv}
controller:
  command: [cadmus_reference_controller, --config, ../../scenarios/spindle/spindle_pid.conf,
            --serial, "{device}"]
