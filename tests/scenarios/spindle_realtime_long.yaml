# A realtime run long enough to be killed in the middle of (record_sigkill.sh).
plant: ../../scenarios/spindle/spindle_ode.yaml
clock: realtime
inputs: {torque_command: 10}
duration: 30
