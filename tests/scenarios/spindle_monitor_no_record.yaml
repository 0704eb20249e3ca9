# A run with the monitor and no recording: the monitor streams the record's
# columns, which must exist without a file (tests/integration/monitor_no_record.py).
plant: ../../scenarios/spindle/spindle_ode.yaml
inputs: {torque_command: 10}
clock: {mode: scaled, factor: 1}
duration: 3
monitor: {plots: [[omega]]}
