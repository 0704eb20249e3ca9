# expect: 4:12: stop condition 'omega[x] > 1' must read 'name OP number'
plant: ../../../scenarios/spindle/spindle_ode.yaml
duration: 1
stop_when: omega[x] > 1
