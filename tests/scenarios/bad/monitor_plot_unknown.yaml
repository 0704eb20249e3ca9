# expect: 7:21: monitor plots: 'omgea' is not among the recorded variables
plant: ../../../scenarios/spindle/spindle_ode.yaml
clock: offline
duration: 1
record: {file: x.csv}
monitor:
  plots: [[omega], [omgea]]
  enabled: false
