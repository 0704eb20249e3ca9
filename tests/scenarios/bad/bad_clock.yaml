# expect: 3:15: unknown clock mode 'lock-step'; one of offline, realtime, scaled, lockstep
plant: ../../../scenarios/spindle/spindle_ode.yaml
clock: {mode: lock-step}
duration: 1
