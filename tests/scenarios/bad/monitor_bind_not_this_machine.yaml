# expect: 4:17: monitor bind address '192.0.2.1' is not an address of this machine
plant: ../../../scenarios/spindle/spindle_ode.yaml
duration: 1
monitor: {bind: 192.0.2.1}
