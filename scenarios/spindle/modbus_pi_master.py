#!/usr/bin/python3
"""The spindle speed loop's PI controller as a Modbus master, standing in for a PLC.

Each cycle, as a PLC's cyclic task: read the speed (input register 1), compute the PI law of
spindle_pid.conf (the reference controller's: backward-rectangle integral, clamping
anti-windup), write the torque command (holding register 0). In a lockstep scenario that
write steps the plant once (docs/protocols.md "Modbus"). The Modbus traffic goes through a
master nobody on this project wrote:

  --master pymodbus   pymodbus's synchronous client (Debian python3-pymodbus)
  --master mbpoll     one mbpoll process per request (Debian mbpoll): every request is a
                      new TCP connection, or a fresh open of the serial line

  modbus_pi_master.py --master pymodbus --tcp 127.0.0.1:1502
  modbus_pi_master.py --master mbpoll --rtu /dev/pts/3 --baud 115200 --unit 1

It ends, with status 0, when a write is answered with exception 04: the run is over.
With --cycles N it falls silent after N cycles, still connected, as a hung PLC would.
"""
import argparse
import os
import re
import subprocess
import sys
import time

RUN_OVER = 4  # the exception Cadmus answers a write with once the run has ended


class RunOver(Exception):
    pass


def read_conf(path):
    """spindle_pid.conf's key = value lines (comments after #)."""
    values = {}
    with open(path) as f:
        for line in f:
            line = line.split("#", 1)[0].strip()
            if "=" in line:
                key, value = (part.strip() for part in line.split("=", 1))
                values[key] = value
    return values


def round_into(x, lo, hi):
    """The firmware's rounding: halves away from zero, saturating at lo and hi."""
    if x >= hi + 0.5:
        return hi
    if x <= lo - 0.5:
        return lo
    return int(x + 0.5) if x >= 0.0 else -int(-x + 0.5)


class PiLaw:
    """cadmus_pid_update with kd = 0 and cadmus_ctl's ramp reference, operation for operation."""

    def __init__(self, conf):
        c = read_conf(conf)
        self.period = float(c["period_s"])
        self.kp, self.ki = float(c["axis0.kp"]), float(c["axis0.ki"])
        self.out_min, self.out_max = float(c["axis0.out_min"]), float(c["axis0.out_max"])
        self.value = float(c["axis0.reference.value"])
        self.slope = float(c["axis0.reference.slope"])
        self.final = float(c["axis0.reference.final"])
        self.sensor_scale = float(c["axis0.sensor.scale"])
        self.command_offset = int(c["axis0.command.offset"])
        self.command_scale = float(c["axis0.command.scale"])
        self.sensor_register = int(c["axis0.sensor.register"])
        self.command_register = int(c["axis0.command.register"])
        self.integral = 0.0
        self.cycle = 0

    def command(self, speed_raw):
        raw = speed_raw & 0xFFFF
        measurement = (raw - 65536 if raw >= 32768 else raw) * self.sensor_scale
        reference = self.value + self.slope * (float(self.cycle) * self.period)
        if self.slope > 0.0 and reference > self.final:
            reference = self.final
        e = reference - measurement
        increment = self.ki * self.period * e
        fixed = self.kp * e
        trial = fixed + self.integral + increment
        winding_up = (trial > self.out_max and increment > 0.0) or (
            trial < self.out_min and increment < 0.0)
        if not winding_up:
            self.integral += increment
        out = min(max(fixed + self.integral, self.out_min), self.out_max)
        self.cycle += 1
        return round_into(out / self.command_scale + float(self.command_offset), 0, 65535)


class PymodbusMaster:
    def __init__(self, args):
        from pymodbus.client import ModbusSerialClient, ModbusTcpClient
        if args.tcp:
            host, port = args.tcp.rsplit(":", 1)
            self.client = ModbusTcpClient(host, port=int(port), timeout=5)
        else:
            self.client = ModbusSerialClient(port=args.rtu, baudrate=args.baud, bytesize=8,
                                             parity="N", stopbits=1, timeout=5)
        if not self.client.connect():
            sys.exit("modbus_pi_master: cannot connect to " + (args.tcp or args.rtu))
        self.unit = args.unit

    def read_input(self, address):
        r = self.client.read_input_registers(address, 1, slave=self.unit)
        if r.isError():
            sys.exit("modbus_pi_master: reading input register %d: %s" % (address, r))
        return r.registers[0]

    def write_holding(self, address, value):
        r = self.client.write_registers(address, [value], slave=self.unit)
        if r.isError():
            if getattr(r, "exception_code", None) == RUN_OVER:
                raise RunOver()
            sys.exit("modbus_pi_master: writing holding register %d: %s" % (address, r))

    def close(self):
        self.client.close()


class MbpollMaster:
    def __init__(self, args):
        self.base = ["mbpoll", "-1", "-0", "-o", "5", "-a", str(args.unit)]
        if args.tcp:
            host, port = args.tcp.rsplit(":", 1)
            self.base += ["-m", "tcp", "-p", port]
            self.target = host
        else:
            self.base += ["-m", "rtu", "-b", str(args.baud), "-P", "none", "-d", "8", "-s", "1"]
            self.target = args.rtu

    def run(self, options, values=()):
        command = self.base + options + [self.target] + (["--"] + [str(v) for v in values] if values else [])
        return subprocess.run(command, capture_output=True, text=True)

    def read_input(self, address):
        p = self.run(["-t", "3", "-r", str(address), "-c", "1"])
        m = re.search(r"^\[%d\]:\s+(-?\d+)" % address, p.stdout, re.M)
        if p.returncode != 0 or m is None:
            sys.exit("modbus_pi_master: mbpoll read failed: " + (p.stderr or p.stdout).strip())
        return int(m.group(1)) & 0xFFFF

    def write_holding(self, address, value):
        p = self.run(["-t", "4", "-r", str(address)], [value])
        if p.returncode != 0:
            if "Slave device or server failure" in p.stderr + p.stdout:
                raise RunOver()
            sys.exit("modbus_pi_master: mbpoll write failed: " + (p.stderr or p.stdout).strip())

    def close(self):
        pass


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--master", choices=["pymodbus", "mbpoll"], default="pymodbus")
    where = parser.add_mutually_exclusive_group(required=True)
    where.add_argument("--tcp", metavar="HOST:PORT")
    where.add_argument("--rtu", metavar="DEVICE")
    parser.add_argument("--baud", type=int, default=115200)
    parser.add_argument("--unit", type=int, default=1)
    parser.add_argument("--config", default=os.path.join(here, "spindle_pid.conf"))
    parser.add_argument("--cycles", type=int, default=0,
                        help="after this many cycles fall silent, connected, as a hung PLC (0: never)")
    args = parser.parse_args()
    law = PiLaw(args.config)
    master = PymodbusMaster(args) if args.master == "pymodbus" else MbpollMaster(args)
    try:
        while not args.cycles or law.cycle < args.cycles:
            speed = master.read_input(law.sensor_register)
            master.write_holding(law.command_register, law.command(speed))
        time.sleep(60)  # silent until the run, stalled, ends and stops this process
    except RunOver:
        print("modbus_pi_master: run over after %d cycles" % law.cycle)
    finally:
        master.close()


if __name__ == "__main__":
    main()
