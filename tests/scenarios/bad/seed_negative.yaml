# expect: 3:7: seed must be a whole number from 0 to 2^53, got -1
plant: ../../../scenarios/spindle/spindle_ode.yaml
seed: -1
duration: 1
