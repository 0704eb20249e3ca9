#!/usr/bin/python3
"""Malformed and refused Modbus requests, sent as raw frames to a Cadmus Modbus link before a
real master drives the loop; every answer is checked against the standard (Modbus
Application Protocol v1.1b3: exception = function | 0x80 and a code; Modbus over serial line
v1.02: no answer to a frame with a bad CRC).

  modbus_fault_master.py --tcp 127.0.0.1:PORT    also: a bad MBAP header (the connection is
                                                 closed), a reconnect, two masters at once
  modbus_fault_master.py --rtu /dev/pts/N [--unit 1]

Register map assumed (the spindle scenarios): 0 a command, 1 and 2 sensors.
Exits 0 when every answer was as expected, 1 naming the first that was not.
"""
import argparse
import os
import select
import socket
import struct
import sys
import termios
import time
import tty


def crc16(data):
    crc = 0xFFFF
    for b in data:
        crc ^= b
        for _ in range(8):
            crc = (crc >> 1) ^ 0xA001 if crc & 1 else crc >> 1
    return struct.pack("<H", crc)


class Tcp:
    def __init__(self, host, port):
        self.host, self.port, self.tid = host, port, 0
        self.s = socket.create_connection((host, port), timeout=5)

    def frame(self, pdu, unit=1, protocol=0):
        self.tid = (self.tid + 1) & 0xFFFF
        return struct.pack(">HHHB", self.tid, protocol, len(pdu) + 1, unit) + pdu

    def ask(self, pdu, **kw):
        self.s.sendall(self.frame(pdu, **kw))
        head = self.recv(7)
        if head is None:
            return None
        tid, protocol, length, _ = struct.unpack(">HHHB", head)
        if tid != self.tid or protocol != 0:
            fail("reply header %r does not answer transaction %d" % (head, self.tid))
        return self.recv(length - 1)

    def recv(self, n):
        data = b""
        while len(data) < n:
            chunk = self.s.recv(n - len(data))
            if not chunk:
                return None
            data += chunk
        return data

    def closed_by_server(self):
        self.s.settimeout(2)
        try:
            return self.s.recv(1) == b""
        except (ConnectionResetError, socket.timeout):
            return False

    def close(self):
        self.s.close()


class Rtu:
    def __init__(self, device, unit):
        self.unit = unit
        self.fd = os.open(device, os.O_RDWR | os.O_NOCTTY)
        tty.setraw(self.fd)
        termios.tcflush(self.fd, termios.TCIOFLUSH)

    def ask(self, pdu, crc_ok=True, silence=0.2):
        frame = bytes([self.unit]) + pdu
        check = crc16(frame)
        os.write(self.fd, frame + (check if crc_ok else bytes([check[0] ^ 0xFF, check[1]])))
        reply = self.read(silence)
        if not reply:
            return None
        if reply[0] != self.unit or crc16(reply[:-2]) != reply[-2:]:
            fail("reply %s is not a frame of unit %d with a good CRC" % (reply.hex(), self.unit))
        return reply[1:-2]

    def read(self, silence):
        data, deadline = b"", time.monotonic() + 3.0
        while time.monotonic() < deadline:
            wait = 0.05 if data else silence
            if not select.select([self.fd], [], [], wait)[0]:
                break
            data += os.read(self.fd, 512)
        return data

    def close(self):
        os.close(self.fd)


def fail(message):
    sys.exit("modbus_fault_master: " + message)


def expect(master, pdu, wanted, what, **kw):
    got = master.ask(pdu, **kw)
    if got is None and wanted is None:
        return
    if got is None or (wanted is not None and not got.startswith(wanted)):
        fail("%s: got %s, expected %s" % (what, got.hex() if got else "no answer",
                                           wanted.hex() if wanted is not None else "no answer"))


def read(function, address, count):
    return struct.pack(">BHH", function, address, count)


def the_standard_cases(m):
    """Answered per the standard on either transport: 2 illegal function, 4 illegal address
    (3 unmapped reads, 1 refused write), 3 illegal value (1 oversized)."""
    expect(m, read(3, 0, 1), b"\x03\x02", "read the command register")
    expect(m, read(3, 1, 1), b"\x83\x02", "holding register 1 is a sensor")
    expect(m, read(4, 0, 3), b"\x84\x02", "input register 0 is a command")
    expect(m, read(4, 100, 1), b"\x84\x02", "input register 100 is beyond the map")
    expect(m, struct.pack(">BHH", 6, 1, 7), b"\x86\x02", "write to sensor register 1")
    expect(m, bytes.fromhex("0800001234"), b"\x88\x01", "diagnostics (08) is not served")
    expect(m, bytes.fromhex("2b0e0100"), b"\xab\x01", "device identification (2B) is not served")
    expect(m, read(3, 0, 200), b"\x83\x03", "200 registers is more than 125")
    expect(m, struct.pack(">BHHB", 0x10, 0, 127, 254) + bytes(254), b"\x90\x03",
           "a write of 127 registers is longer than a frame")
    # An RTU slave answers that before the rest of the long frame has arrived, then
    # drops what follows until the line is silent for its inter-byte timeout (0.05 s):
    # a master must leave that silence before its next frame, or the frame is dropped too.
    time.sleep(0.2)
    expect(m, struct.pack(">BHH", 5, 0, 0x1234), b"\x85\x03", "a coil value not FF00 or 0000")
    expect(m, read(4, 1, 2), b"\x04\x04", "the sensors still answer after all that")


def tcp_cases(host, port):
    a = Tcp(host, port)
    the_standard_cases(a)
    b = Tcp(host, port)  # two masters at once, served in turn
    expect(b, read(4, 1, 1), b"\x04\x02", "second master reads")
    expect(a, read(4, 2, 1), b"\x04\x02", "first master still served")
    b.s.sendall(a.frame(read(3, 0, 1), protocol=7))  # not Modbus: framing cannot be trusted
    if not b.closed_by_server():
        fail("a frame with protocol id 7 did not close the connection")
    b.close()
    a.close()
    c = Tcp(host, port)  # reconnect
    expect(c, read(4, 1, 1), b"\x04\x02", "a reconnected master is served")
    c.close()


def rtu_cases(device, unit):
    m = Rtu(device, unit)
    expect(m, read(3, 0, 1), None, "a bad CRC gets no answer", crc_ok=False)
    the_standard_cases(m)
    m.close()


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    g = p.add_mutually_exclusive_group(required=True)
    g.add_argument("--tcp", metavar="HOST:PORT")
    g.add_argument("--rtu", metavar="DEVICE")
    p.add_argument("--unit", type=int, default=1)
    args = p.parse_args()
    if args.tcp:
        host, port = args.tcp.rsplit(":", 1)
        tcp_cases(host, int(port))
    else:
        rtu_cases(args.rtu, args.unit)
    print("modbus_fault_master: every answer as the standard says")


if __name__ == "__main__":
    main()
