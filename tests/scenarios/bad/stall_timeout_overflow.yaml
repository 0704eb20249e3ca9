# expect: 6:18: stall_timeout must be a time from 0 to 1e7 s (about 116 days), got 1e10
plant: ../../../scenarios/spindle/spindle_ode.yaml
link: {transport: udp, port: 0}
clock:
  mode: lockstep
  stall_timeout: 1e10
