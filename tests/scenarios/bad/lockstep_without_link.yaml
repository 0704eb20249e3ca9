# expect: 3:8: a lockstep clock needs a link: the controller is the timing master
plant: ../../../scenarios/spindle/spindle_ode.yaml
clock: lockstep
duration: 1
