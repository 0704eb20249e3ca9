# expect: 4:46: 'unit' applies to transport modbus_rtu only (a TCP server answers any unit)
plant: ../../../scenarios/spindle/spindle_ode.yaml
clock: lockstep
link: {transport: modbus_tcp, port: 0, unit: 3}
registers:
  0: {direction: command, encoding: unsigned, offset: 512, scale: 0.0625, variable: torque_command}
duration: 1
