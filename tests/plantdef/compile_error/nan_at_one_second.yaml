# A plant that divides by zero once t reaches 1 s: the run must stop there,
# name the state and give the last finite values.
name: blows_up
solver: {method: euler, step: 0.01}
states:
  y: {initial: 1.0}
derivatives:
  y: "t < 1.0 ? -y : y / 0.0"
