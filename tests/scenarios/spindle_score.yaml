# The end-of-run score against the analytic spindle solution: a constant 30 N m
# below the rated speed gives omega(t) = (T/b)(1 - exp(-b t / J)) exactly (the
# envelope passes the command unchanged there); tests/integration/score_check.py
# computes every figure from that formula at the step times and compares.
plant: ../../scenarios/spindle/spindle_ode.yaml
inputs: {torque_command: 30}
clock: offline
duration: 0.3
score:
  mean_omega: {mean: omega}
  rms_omega_window: {rms: omega, from: 0.1, until: 0.2}
  max_omega: {max: omega}
  min_omega_late: {min: omega, from: 0.25}
  peak_torque: {max_abs: load_torque}
  above_100: {fraction_above: omega, threshold: 100}
  below_50: {fraction_below: omega, threshold: 50, from: 0.05}
