# expect: 6:17: score 'speed': plant 'spindle_ode' has no variable 'omgea' (did you mean 'omega'?)
plant: ../../../scenarios/spindle/spindle_ode.yaml
clock: offline
duration: 1
score:
  speed: {mean: omgea}
