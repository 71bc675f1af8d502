#!/usr/bin/python3
"""Tampers with the link's datagrams on loopback (tests/net/dds_security.sh, modes wire_*).

    wire_inject.py forge  DOMAIN SECONDS OUT   (security off)
    wire_inject.py tamper DOMAIN SECONDS OUT   (security on)

Listens on `lo` with a raw socket (root) for RTPS datagrams to DOMAIN's ports (Cyclone's
7400 + 250 * domain + ...). `forge`: takes a MasterCommand DATA submessage in clear, rewrites
it as the next few samples of the same writer (RTPS writer sequence numbers +2..+6) with the
session epoch changed to 77 (a "new session" of the bound master), and sends them to the same
port: without security the remote takes them, binds to session 77 and from then on drops the
real master's commands as replays. `tamper`: takes protected datagrams (SRTPS_PREFIX, i.e.
signed and encrypted), re-sends each once as it was (a replay) and once with a byte flipped in
its middle (tampered). Prints what it sent; exits 0 when it found something to send, 1 if not.
"""
import socket
import struct
import sys
import time

RTPS_HDR = 20
DATA, SRTPS_PREFIX = 0x15, 0x33


def command_fields(payload):
    """Offsets of (seq, session_epoch) in a MasterCommand_ CDR payload, or None."""
    if len(payload) < 8:
        return None
    encap = struct.unpack(">H", payload[:2])[0]
    if encap not in (0x0001, 0x0007):  # CDR_LE (XCDR1), PLAIN_CDR2_LE (XCDR2)
        return None
    max_align = 8 if encap == 0x0001 else 4
    body = payload[4:]
    off = 0

    def align(n):
        nonlocal off
        a = min(n, max_align)
        off = (off + a - 1) // a * a

    align(4); off += 8  # stamp sec, nanosec
    align(4)
    (slen,) = struct.unpack_from("<I", body, off)
    if slen != 5 or body[off + 4:off + 9] != b"base\x00":
        return None
    off += 4 + slen
    align(8); off += 7 * 8  # pose
    align(8); seq = off; off += 8
    align(8); off += 8  # send_tick
    align(8); off += 8  # send_time_ns
    align(4); off += 4  # engage_epoch
    off += 1  # engaged
    align(8); off += 8  # energy_in
    align(8); off += 8  # master_id
    align(4); epoch = off; off += 4
    align(8); off += 8  # target
    if off + 1 > len(body):
        return None
    request = body[off]
    (s,) = struct.unpack_from("<Q", body, seq)
    (e,) = struct.unpack_from("<I", body, epoch)
    if request != 0 or not 1 <= s < 10**7 or not 1 <= e < 1000:
        return None
    return 4 + seq, 4 + epoch


def find_command(dgram):
    """(submessage offset, payload offset, fields) of a MasterCommand DATA, or None."""
    off = RTPS_HDR
    while off + 4 <= len(dgram):
        sid, flags = dgram[off], dgram[off + 1]
        (length,) = struct.unpack_from("<H" if flags & 1 else ">H", dgram, off + 2)
        if sid == DATA and flags & 1 and not flags & 2:  # little endian, no inline QoS
            (to_qos,) = struct.unpack_from("<H", dgram, off + 6)
            payload = off + 8 + to_qos
            f = command_fields(dgram[payload:off + 4 + length])
            if f:
                return off, payload, f
        if length == 0:
            break
        off += 4 + length
    return None


def main():
    mode, domain, seconds, out = sys.argv[1], int(sys.argv[2]), float(sys.argv[3]), sys.argv[4]
    lo_port, hi_port = 7400 + 250 * domain, 7400 + 250 * (domain + 1)
    raw = socket.socket(socket.AF_PACKET, socket.SOCK_RAW, socket.ntohs(0x0003))
    raw.bind(("lo", 0))
    raw.settimeout(0.2)
    tx = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    sent = found = 0
    end = time.time() + seconds
    while time.time() < end:
        try:
            pkt = raw.recv(65535)
        except socket.timeout:
            continue
        if pkt[12:14] != b"\x08\x00" or pkt[14 + 9] != 17:
            continue
        ip = pkt[14:]
        udp = ip[(ip[0] & 15) * 4:]
        dport = struct.unpack(">H", udp[2:4])[0]
        dgram = bytearray(udp[8:])
        if dgram[:4] != b"RTPS" or not lo_port <= dport < hi_port or len(dgram) < RTPS_HDR + 4:
            continue
        if mode == "forge":
            hit = find_command(dgram)
            if not hit:
                continue
            sub, payload, (seq_off, epoch_off) = hit
            found += 1
            (hi, lo) = struct.unpack_from("<iI", dgram, sub + 16)
            (seq,) = struct.unpack_from("<Q", dgram, payload + seq_off)
            for k in range(2, 7):  # the writer's next samples, before it sends them itself
                f = bytearray(dgram)
                struct.pack_into("<iI", f, sub + 16, hi, lo + k)
                struct.pack_into("<Q", f, payload + seq_off, seq + k)
                struct.pack_into("<I", f, payload + epoch_off, 77)
                tx.sendto(bytes(f), ("127.0.0.1", dport))
                sent += 1
            break
        elif dgram[RTPS_HDR] == SRTPS_PREFIX:
            found += 1
            tx.sendto(bytes(dgram), ("127.0.0.1", dport))  # replayed as it was
            dgram[len(dgram) // 2] ^= 0x5A  # tampered: one byte of the protected body
            tx.sendto(bytes(dgram), ("127.0.0.1", dport))
            sent += 2
            if sent >= 400:
                break
    with open(out, "w") as f:
        f.write(f"{mode}: found {found}, sent {sent}\n")
    return 0 if sent else 1


if __name__ == "__main__":
    sys.exit(main())
