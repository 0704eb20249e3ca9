# expect: 3:9: solver step 0.0015 s is not a whole number of the plant's solver steps of 0.001 s: give 'substeps' too
plant: ../../../scenarios/spindle/spindle_ode.yaml
solver: {step: 0.0015}
clock: offline
duration: 1
