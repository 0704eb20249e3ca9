# expect: 7:3: model 'motor' needs 'type'
name: lag
solver: {method: rk4, step: 0.001}
states:
  x: 0
models:
  motor: {init: "35.0, 100.0, 200.0"}
derivatives:
  x: -x
