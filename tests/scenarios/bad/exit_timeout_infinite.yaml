# expect: 6:58: exit_timeout must be a time from 0 to 1e7 s (about 116 days), got .inf
plant: ../../../scenarios/spindle/spindle_ode.yaml
link: {transport: udp, port: 0}
clock: lockstep
controller:
  {command: [cadmus_reference_controller], exit_timeout: .inf}
