"""An antenna controller as a student group would write it in Python, with
nothing but the standard library: the serial port opened raw with termios,
Protoc16 by hand (docs/protocols.md), a PID per axis with the azimuth error
wrapped. No feed-forward, no friction compensation: the course's first
attempt. Used by the tests to show the register interface works for a
controller written outside this project's firmware library.

usage: python3 antenna_student.py DEVICE [PERIOD_S]"""
import math
import os
import sys
import termios

device = sys.argv[1]
period = float(sys.argv[2]) if len(sys.argv) > 2 else 0.005

fd = os.open(device, os.O_RDWR | os.O_NOCTTY)
attrs = termios.tcgetattr(fd)
attrs[0] = 0                                          # iflag: no translation
attrs[1] = 0                                          # oflag: raw output
attrs[2] = termios.CS8 | termios.CREAD | termios.CLOCAL
attrs[3] = 0                                          # lflag: no echo, no canonical mode
attrs[4] = attrs[5] = termios.B115200
attrs[6][termios.VMIN] = 1
attrs[6][termios.VTIME] = 20                          # 2 s between bytes at most
termios.tcsetattr(fd, termios.TCSANOW, attrs)


def read_exactly(n):
    data = b""
    while len(data) < n:
        chunk = os.read(fd, n - len(data))
        if not chunk:
            raise EOFError
        data += chunk
    return data


def read_register(reg):
    os.write(fd, bytes([ord("a") + reg]))
    hi, lo = read_exactly(2)
    return hi << 8 | lo


def write_register(reg, value):
    value &= 0xFFFF
    os.write(fd, bytes([ord("A") + reg, value >> 8, value & 0xFF]))


def signed(v):
    return v - 65536 if v >= 32768 else v


COUNTS_PER_RAD = 40000 / (2 * math.pi)


class Axis:
    def __init__(self, kp, ki, kd, wrap):
        self.kp, self.ki, self.kd, self.wrap = kp, ki, kd, wrap
        self.count = None
        self.angle = 0.0
        self.integral = 0.0
        self.last_error = None

    def update(self, count, reference):
        if self.count is not None:
            self.angle += signed((count - self.count) & 0xFFFF) / COUNTS_PER_RAD
        self.count = count
        error = reference - self.angle
        if self.wrap:
            error = math.atan2(math.sin(error), math.cos(error))
        rate = 0.0 if self.last_error is None else (error - self.last_error) / period
        self.last_error = error
        torque = self.kp * error + self.integral + self.kd * rate
        if abs(torque) < 30:                          # no wind-up against the limit
            self.integral += self.ki * error * period
        return max(-30.0, min(30.0, torque))


# Motor torque (N m) per antenna radian: a cautious first tuning, as a group would start.
azimuth = Axis(kp=10.0, ki=20.0, kd=0.3, wrap=True)
elevation = Axis(kp=10.0, ki=20.0, kd=0.3, wrap=False)
periods = 0
try:
    while True:
        az_count, el_count = read_register(0), read_register(1)
        az_ref, el_ref = signed(read_register(2)) * 1e-4, signed(read_register(3)) * 1e-4
        write_register(10, round(azimuth.update(az_count, az_ref) / 1e-3))
        write_register(11, round(elevation.update(el_count, el_ref) / 1e-3))
        periods += 1
except (EOFError, OSError):
    pass                                              # the simulator hung up: the pass is over
print(f"student controller: {periods} periods")
