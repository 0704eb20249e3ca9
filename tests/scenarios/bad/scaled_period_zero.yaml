# expect: 3:31: a scaled clock of factor 1e+07 runs a sampling period of 0.001 s in 0.1 ns of wall time, which rounds to 0 ns: at most factor 2e+06 for this plant
plant: ../../../scenarios/spindle/spindle_ode.yaml
clock: {mode: scaled, factor: 1e7}
duration: 1
