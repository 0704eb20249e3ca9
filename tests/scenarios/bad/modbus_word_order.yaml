# expect: 4:52: unknown word order 'big'; one of high_first, low_first
plant: ../../../scenarios/spindle/spindle_ode.yaml
clock: lockstep
link: {transport: modbus_tcp, port: 0, word_order: big}
registers:
  0: {direction: command, encoding: unsigned, offset: 512, scale: 0.0625, variable: torque_command}
duration: 1
