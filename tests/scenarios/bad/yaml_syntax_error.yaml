# expect: 4:9: not valid YAML: end of map flow not found
plant: ../../../scenarios/spindle/spindle_ode.yaml
clock: {mode: offline
duration: 1
