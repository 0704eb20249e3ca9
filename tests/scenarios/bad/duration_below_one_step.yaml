# expect: 4:11: duration 1 s is less than half a step of the plant (3 s)
plant: ../../../scenarios/spindle/spindle_ode.yaml
solver: {step: 3}
duration: 1
