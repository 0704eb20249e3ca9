# expect: 2:1: a plant file must be a mapping
- name: lag
- solver: rk4
