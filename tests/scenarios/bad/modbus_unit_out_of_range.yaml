# expect: 4:59: unit must be a slave address 1 to 247
plant: ../../../scenarios/spindle/spindle_ode.yaml
clock: lockstep
link: {transport: modbus_rtu, device: /dev/ttyUSB0, unit: 300}
registers:
  0: {direction: command, encoding: unsigned, offset: 512, scale: 0.0625, variable: torque_command}
duration: 1
