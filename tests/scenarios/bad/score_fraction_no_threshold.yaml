# expect: 6:18: score 'fast' needs 'threshold', the level it counts against
plant: ../../../scenarios/spindle/spindle_ode.yaml
clock: offline
duration: 1
score:
  fast:          {fraction_above: omega}
