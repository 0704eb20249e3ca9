# A plant with a constant and a state under ABM4: constants cannot be set,
# and a state set from outside starts ABM4's history again.
name: edited
solver: {method: abm4, step: 0.01, substeps: 5}
states:
  theta: {initial: 0.0}
  omega: {initial: 0.0}
constants:
  stiffness: {value: 40.0}
parameters:
  damping: {value: 0.6}
derivatives:
  theta: omega
  omega: -stiffness * std::sin(theta) - damping * omega
outputs:
  energy: 0.5 * omega * omega + stiffness * (1.0 - std::cos(theta))
