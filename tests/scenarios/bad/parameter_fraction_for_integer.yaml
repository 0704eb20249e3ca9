# expect: 4:14: override: axis_mode = 0.5 is not a whole number ('axis_mode' is int32)
plant: ../../../scenarios/antenna/antenna.yaml
duration: 1
parameters: {axis_mode: 0.5}
