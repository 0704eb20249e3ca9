# expect: 6:10: score 'speed' needs exactly one of mean, rms, max_abs, max, min, fraction_above, fraction_below: the variable it measures
plant: ../../../scenarios/spindle/spindle_ode.yaml
clock: offline
duration: 1
score:
  speed: {of: omega, unit: rad/s}
