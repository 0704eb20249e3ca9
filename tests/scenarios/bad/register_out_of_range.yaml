# expect: 7:3: register 'torque' (id 26): id outside 0..25
plant: ../../../scenarios/spindle/spindle_ode.yaml
clock: lockstep
link: {transport: udp, port: 0}
duration: 1
registers:
  26: {direction: command, encoding: signed, scale: 0.001, variable: torque_command, name: torque}
