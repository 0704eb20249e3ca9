# expect: 5:3: disturbance 'load_torque': float32 file 'no_such_forces.dat': cannot read (No such file or directory), found 0 samples
plant: ../../../scenarios/spindle/spindle_ode.yaml
duration: 1
disturbances:
  load_torque: {source: float32, file: no_such_forces.dat}
