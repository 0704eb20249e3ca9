# expect: 4:17: monitor rate must be 1 to 60 frames per second, got 0
plant: ../../../scenarios/spindle/spindle_ode.yaml
duration: 1
monitor: {rate: 0}
