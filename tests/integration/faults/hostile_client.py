#!/usr/bin/env python3
"""Clients for skyweave's listening ports, well-behaved and hostile (tests/integration/faults).

  garbage  tcp|udp HOST PORT --bytes N      random bytes and truncated MAVLink frames, then close
  flood    tcp|udp HOST PORT --mb N         N MiB of random bytes as fast as the socket takes them
  slow     HOST PORT --seconds S            SET_MESSAGE_INTERVAL 1 ms for every stream, a tiny receive buffer,
                                            and never read (a frozen ground station)
  storm    HOST PORT --count N              N connections: half opened all at once, the rest one by one, each
                                            closed at once (some with a reset)
  listen   HOST PORT --seconds S            read telemetry; print JSON {msgid: frames, ..., "bytes": n, "seconds": s}
  gcs      HOST PORT --seconds S [--fly]    a ground station as SYSID_MYGCS 255: HEARTBEAT at 1 Hz, reads and
                                            counts; --fly sets GUIDED, arms and takes off to 5 m first
  udp-peer PORT --seconds S                 bind 127.0.0.1:PORT, print the address that sends to it first

Random bytes come from a seeded generator (--seed), so a failing case can be replayed. MAVLink v2 frames are
built here from the MAVLink common message set (CRC_EXTRA values from its XML definitions); no pymavlink needed.
"""
import argparse
import json
import random
import socket
import struct
import sys
import time

CRC_EXTRA = {0: 50, 11: 89, 76: 152}  # HEARTBEAT, SET_MODE, COMMAND_LONG
GCS_SYSID = 255  # ArduPilot's SYSID_MYGCS default


def x25(data, crc=0xFFFF):
    for b in data:
        tmp = b ^ (crc & 0xFF)
        tmp = (tmp ^ (tmp << 4)) & 0xFF
        crc = ((crc >> 8) ^ (tmp << 8) ^ (tmp << 3) ^ (tmp >> 4)) & 0xFFFF
    return crc


class Framer:
    def __init__(self, sysid=GCS_SYSID, compid=190):
        self.seq = 0
        self.sysid = sysid
        self.compid = compid

    def frame(self, msgid, payload):
        header = struct.pack("<BBBBBB", len(payload), 0, 0, self.seq & 0xFF, self.sysid, self.compid) + \
            struct.pack("<I", msgid)[:3]
        self.seq += 1
        crc = x25(header + payload)
        crc = x25(bytes([CRC_EXTRA[msgid]]), crc)
        return b"\xfd" + header + payload + struct.pack("<H", crc)

    def heartbeat(self):  # type GCS (6), autopilot INVALID (8)
        return self.frame(0, struct.pack("<IBBBBB", 0, 6, 8, 0, 4, 3))

    def command_long(self, target, command, *params):
        p = list(params) + [0.0] * (7 - len(params))
        return self.frame(76, struct.pack("<7fHBBB", *p, command, target, 1, 0))

    def set_mode(self, target, custom_mode):
        return self.frame(11, struct.pack("<IBB", custom_mode, target, 1))


STREAM_IDS = [0, 1, 2, 24, 29, 30, 32, 33, 36, 42, 62, 65, 74, 87, 147, 193, 241, 242, 245]
MAV_CMD_SET_MESSAGE_INTERVAL, MAV_CMD_COMPONENT_ARM_DISARM, MAV_CMD_NAV_TAKEOFF = 511, 400, 22


class FrameCounter:
    """Counts whole MAVLink v2 frames by message id in a byte stream (and STATUSTEXT texts)."""

    def __init__(self):
        self.buf = b""
        self.counts = {}
        self.bytes = 0
        self.texts = []

    def feed(self, data):
        self.bytes += len(data)
        self.buf += data
        while True:
            i = self.buf.find(b"\xfd")
            if i < 0:
                self.buf = b""
                return
            self.buf = self.buf[i:]
            if len(self.buf) < 10:
                return
            n = self.buf[1] + 12 + (13 if self.buf[2] & 1 else 0)
            if len(self.buf) < n:
                return
            msgid = int.from_bytes(self.buf[7:10], "little")
            self.counts[msgid] = self.counts.get(msgid, 0) + 1
            if msgid == 253:  # STATUSTEXT: severity, char[50]
                self.texts.append(self.buf[11:11 + min(50, self.buf[1] - 1)].split(b"\0")[0].decode("latin-1"))
            self.buf = self.buf[n:]


def connect(host, port, timeout=10.0, rcvbuf=None):
    deadline = time.monotonic() + timeout
    while True:
        s = socket.socket(socket.AF_INET, socket.SOCK_STREAM)
        if rcvbuf:
            s.setsockopt(socket.SOL_SOCKET, socket.SO_RCVBUF, rcvbuf)
        try:
            s.connect((host, port))
            return s
        except OSError:
            s.close()
            if time.monotonic() > deadline:
                raise
            time.sleep(0.1)


def garbage_chunks(rng, total):
    """Random bytes mixed with MAVLink-looking starts (magic, plausible lengths) cut short."""
    sent = 0
    while sent < total:
        kind = rng.randrange(3)
        if kind == 0:
            chunk = rng.randbytes(rng.randrange(1, 4096))
        elif kind == 1:  # a frame header with a length, then too few bytes
            chunk = b"\xfd" + bytes([rng.randrange(256), 0, 0]) + rng.randbytes(rng.randrange(0, 40))
        else:  # v1 magic and signed-frame flag
            chunk = bytes([rng.choice([0xFE, 0xFD]), 255, 1]) + rng.randbytes(rng.randrange(0, 300))
        yield chunk[: total - sent]
        sent += len(chunk)


def send_all_tcp(s, chunks, drain=False):
    s.setblocking(True)
    for c in chunks:
        s.sendall(c)
        if drain:
            s.setblocking(False)
            try:
                while s.recv(65536):
                    pass
            except (BlockingIOError, OSError):
                pass
            s.setblocking(True)


def cmd_garbage(a):
    rng = random.Random(a.seed)
    if a.proto == "tcp":
        s = connect(a.host, a.port)
        try:
            send_all_tcp(s, garbage_chunks(rng, a.bytes))
        except (BrokenPipeError, ConnectionResetError):
            pass
        s.close()
    else:
        u = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
        for c in garbage_chunks(rng, a.bytes):
            u.sendto(c[:65000], (a.host, a.port))
    return 0


def cmd_flood(a):
    rng = random.Random(a.seed)
    block = rng.randbytes(1 << 16)
    total = a.mb << 20
    if a.proto == "tcp":
        s = connect(a.host, a.port)
        try:
            send_all_tcp(s, (block for _ in range(total >> 16)), drain=True)
        except (BrokenPipeError, ConnectionResetError):
            pass
        s.close()
    else:
        u = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
        u.setblocking(False)
        sent = 0
        while sent < total:
            n = rng.randrange(1, 1500)
            try:
                u.sendto(block[:n], (a.host, a.port))
                sent += n
            except BlockingIOError:
                time.sleep(0.0005)
            except ConnectionRefusedError:  # nobody listens (any more): counts as sent, so the flood ends
                sent += n
    return 0


def cmd_slow(a):
    s = connect(a.host, a.port, rcvbuf=1024)
    f = Framer()
    s.sendall(b"".join(f.command_long(a.target, MAV_CMD_SET_MESSAGE_INTERVAL, m, 1000.0) for m in STREAM_IDS))
    print(json.dumps({"rcvbuf": s.getsockopt(socket.SOL_SOCKET, socket.SO_RCVBUF)}), flush=True)
    time.sleep(a.seconds)  # never reads
    s.close()
    return 0


def cmd_storm(a):
    held = []
    for _ in range(a.count // 2):  # all at once
        try:
            held.append(connect(a.host, a.port, timeout=5))
        except OSError:
            pass
    for i, s in enumerate(held):
        if i % 2:  # a reset instead of a close
            s.setsockopt(socket.SOL_SOCKET, socket.SO_LINGER, struct.pack("ii", 1, 0))
        s.close()
    for _ in range(a.count - a.count // 2):  # one by one
        try:
            connect(a.host, a.port, timeout=5).close()
        except OSError:
            pass
    print(json.dumps({"connected_at_once": len(held)}))
    return 0


def read_for(s, counter, seconds, on_tick=None):
    s.settimeout(0.05)
    end = time.monotonic() + seconds
    next_tick = time.monotonic()
    while time.monotonic() < end:
        if on_tick and time.monotonic() >= next_tick:
            on_tick()
            next_tick += 1.0
        try:
            data = s.recv(65536)
            if not data:
                return False
            counter.feed(data)
        except socket.timeout:
            pass
    return True


def report(counter, seconds, **extra):
    out = {str(k): v for k, v in sorted(counter.counts.items())}
    out.update(bytes=counter.bytes, seconds=seconds, **extra)
    print(json.dumps(out), flush=True)


def cmd_listen(a):
    s = connect(a.host, a.port)
    c = FrameCounter()
    start = time.monotonic()
    open_ = read_for(s, c, a.seconds)
    report(c, round(time.monotonic() - start, 3), open=open_)
    return 0


def cmd_gcs(a):
    s = connect(a.host, a.port)
    f = Framer()
    c = FrameCounter()
    beat = lambda: s.sendall(f.heartbeat())
    start = time.monotonic()
    if a.fly:
        read_for(s, c, 2.0, beat)
        s.sendall(f.set_mode(a.target, 4))  # GUIDED
        read_for(s, c, 1.0, beat)
        for _ in range(30):  # pre-arm checks may need a few seconds
            s.sendall(f.command_long(a.target, MAV_CMD_COMPONENT_ARM_DISARM, 1.0))
            read_for(s, c, 1.0, beat)
            if any("Arm" in t or "arm" in t for t in c.texts) or c.counts.get(77, 0) > 0:
                break
        s.sendall(f.command_long(a.target, MAV_CMD_NAV_TAKEOFF, 0, 0, 0, 0, 0, 0, 5.0))
    print(json.dumps({"ready": True}), flush=True)
    open_ = read_for(s, c, a.seconds, beat)
    report(c, round(time.monotonic() - start, 3), open=open_, texts=c.texts)
    return 0


def cmd_udp_peer(a):
    u = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    u.bind(("127.0.0.1", a.port))
    u.settimeout(a.seconds)
    try:
        _, addr = u.recvfrom(65536)
        print(f"{addr[0]} {addr[1]}", flush=True)
        return 0
    except socket.timeout:
        return 1


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = p.add_subparsers(dest="cmd", required=True)
    for name in ("garbage", "flood"):
        q = sub.add_parser(name)
        q.add_argument("proto", choices=["tcp", "udp"])
        q.add_argument("host")
        q.add_argument("port", type=int)
        q.add_argument("--seed", type=int, default=1)
        q.add_argument("--bytes", type=int, default=1 << 20)
        q.add_argument("--mb", type=int, default=20)
    for name in ("slow", "storm", "listen", "gcs"):
        q = sub.add_parser(name)
        q.add_argument("host")
        q.add_argument("port", type=int)
        q.add_argument("--seconds", type=float, default=10.0)
        q.add_argument("--count", type=int, default=200)
        q.add_argument("--target", type=int, default=1, help="the vehicle's system id")
        q.add_argument("--fly", action="store_true")
    q = sub.add_parser("udp-peer")
    q.add_argument("port", type=int)
    q.add_argument("--seconds", type=float, default=10.0)
    a = p.parse_args()
    return {"garbage": cmd_garbage, "flood": cmd_flood, "slow": cmd_slow, "storm": cmd_storm, "listen": cmd_listen,
            "gcs": cmd_gcs, "udp-peer": cmd_udp_peer}[a.cmd](a)


if __name__ == "__main__":
    sys.exit(main())
