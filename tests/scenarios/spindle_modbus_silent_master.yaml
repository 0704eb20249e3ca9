# The Modbus master stops after 300 cycles, still connected, as a hung PLC would: the
# lockstep run must end as stalled with all 300 steps recorded.
plant: ../../scenarios/spindle/spindle_ode.yaml
clock: {mode: lockstep, stall_timeout: 1.5}
link: {transport: modbus_tcp, port: 0}
registers:
  0: {direction: command, encoding: unsigned, offset: 512, scale: 0.0625, variable: torque_command}
  1: {direction: sensor, encoding: signed, scale: 0.01, variable: omega}
record: {file: silent_modbus.csv}
controller:
  command: [/usr/bin/python3, ../../scenarios/spindle/modbus_pi_master.py, --master, pymodbus,
            --tcp, "127.0.0.1:{port}", --cycles, "300"]
  exit_timeout: 0.5
