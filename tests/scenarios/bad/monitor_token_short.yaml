# expect: 4:18: monitor token is 3 characters long; it needs at least 8
plant: ../../../scenarios/spindle/spindle_ode.yaml
duration: 1
monitor: {token: abc}
