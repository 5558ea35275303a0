#!/usr/bin/env python3
"""An agent outside skyweave taking part in an emulated run through a MAV's NCU port (scenario `ncu_port:`).

It speaks the NCU framing of docs/ncu-protocol.md over UDP with nothing but the standard library: it says hello,
sends `--message` to MAV `--to` once a second and prints every packet the emulated network delivers to its MAV.
A real mission would also fly the vehicle, e.g. with pymavlink through the MAV's ground-station port
(mavutil.mavlink_connection("tcp:127.0.0.1:5770") for MAV 2).

  build/bin/skyweave run scenarios/external-agent.yaml --speed 1 &
  python3 examples/external-agent/ncu_agent.py --id 2 --port 14700 --to 1 --expect "hello" --count 3

Exits 0 once `--count` packets whose payload contains `--expect` have arrived, 1 on `--timeout`.
"""
import argparse
import socket
import struct
import sys
import time

HEADER = struct.Struct("<4sBBHHHIQq")  # magic, version, kind, src, dst, reserved, length, packet id, send time ns
MAGIC, VERSION, DATA, HELLO, BROADCAST = b"SWN1", 1, 0, 1, 0xFFFF


def encode(kind, src, dst, packet_id, send_time_ns, payload=b""):
    return HEADER.pack(MAGIC, VERSION, kind, src, dst, 0, len(payload), packet_id, send_time_ns) + payload


def decode(datagram):
    """(src, dst, packet id, send time ns, payload) of a data datagram, None for anything else."""
    if len(datagram) < HEADER.size:
        return None
    magic, version, kind, src, dst, reserved, length, packet_id, send_ns = HEADER.unpack_from(datagram)
    if magic != MAGIC or version != VERSION or kind != DATA or reserved != 0 or length != len(datagram) - HEADER.size:
        return None
    return src, dst, packet_id, send_ns, datagram[HEADER.size:]


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--id", type=int, required=True, help="the MAV this agent speaks for")
    ap.add_argument("--port", type=int, required=True, help="the MAV's ncu_port on 127.0.0.1")
    ap.add_argument("--to", type=int, default=BROADCAST, help="where --message goes (default: broadcast)")
    ap.add_argument("--message", default="start", help="payload sent once a second")
    ap.add_argument("--expect", default="", help="count only deliveries whose payload contains this text")
    ap.add_argument("--count", type=int, default=1, help="deliveries to wait for")
    ap.add_argument("--timeout", type=float, default=60.0, help="give up after this many seconds")
    a = ap.parse_args()

    sock = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    sock.settimeout(0.2)
    port = ("127.0.0.1", a.port)
    start = time.monotonic()
    sent, got, next_send = 0, 0, 0.0
    while time.monotonic() - start < a.timeout:
        now = time.monotonic() - start
        if now >= next_send:
            try:
                sock.sendto(encode(HELLO, a.id, BROADCAST, 0, int(now * 1e9)), port)
                sent += 1
                sock.sendto(encode(DATA, a.id, a.to, sent, int(now * 1e9), a.message.encode()), port)
            except OSError:
                pass  # skyweave is not listening yet
            next_send = now + 1.0
        try:
            datagram = sock.recv(65536)
        except (socket.timeout, ConnectionRefusedError):
            continue
        packet = decode(datagram)
        if packet is None:
            continue
        src, dst, packet_id, send_ns, payload = packet
        text = payload.decode(errors="replace")
        print(f"MAV {a.id} got packet {packet_id} from MAV {src} (sent at {send_ns / 1e9:.3f} s): {text}", flush=True)
        if a.expect in text:
            got += 1
            if got >= a.count:
                return 0
    print(f"timeout: {got} of {a.count} packets containing {a.expect!r} in {a.timeout} s", file=sys.stderr)
    return 1


if __name__ == "__main__":
    sys.exit(main())
