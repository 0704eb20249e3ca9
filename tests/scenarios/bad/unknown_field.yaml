# expect: 4:1: unknown field 'duraton' in the scenario (did you mean 'duration'?)
plant: ../../../scenarios/spindle/spindle_ode.yaml
duration: 1
duraton: 2
