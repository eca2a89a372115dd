#!/usr/bin/env python3
# Writes frames.blf, the BLF twin of frames.log and frames.asc, byte by byte, so that the
# fixture holds what the reader must handle: a zlib and a raw log container, an object that goes
# on from one container into the next, header versions 1 and 2, ns and 10 us time stamps,
# CAN_MESSAGE, CAN_MESSAGE2, CAN_ERROR_EXT, CAN_FD_MESSAGE and an object of another type.
# Run: python3 make_blf.py (in this folder). Start: 2025-12-06 05:46:40.000 (read as UTC by the tests).
import struct, zlib

def obj(kind, body, stamp, version=1, unit=2):
    if version == 1:
        head = struct.pack("<LHHQ", unit, 0, 0, stamp)
    else:
        head = struct.pack("<LBxHQQ", unit, 0, 0, stamp, 0)
    size = 16 + len(head) + len(body)
    data = struct.pack("<4sHHLL", b"LOBJ", 16 + len(head), version, size, kind) + head + body
    return data + b"\0" * (size % 4)

def can(channel, flags, dlc, can_id, data):
    return struct.pack("<HBBL8s", channel, flags, dlc, can_id, data)

objects = [
    obj(1, can(1, 0, 8, 0x123, bytes([1, 2, 3, 4, 5, 6, 7, 8])), 1234000),
    obj(86, can(1, 0, 3, 0x80000000 | 0x1ABCDEF0, bytes([0xA1, 0xB2, 0xC3])) + struct.pack("<LB3x", 0, 0), 2500000),
    obj(1, can(1, 0x81, 4, 0x321, bytes(8)), 300, unit=1),  # remote, Tx, 10 us units
    obj(65, b"a text object the reader reads past\0\0\0\0", 3500000),  # APP_TEXT
    obj(73, struct.pack("<HHLBBBxLLH2x8s", 1, 0, 0, 0, 0, 0, 0, 0, 0, bytes(8)), 4000000),
    obj(1, can(1, 0, 0, 0x7FF, bytes(8)), 5000000, version=2),
    obj(1, can(1, 0, 2, 0x0AB, bytes([0xDE, 0xAD, 0, 0, 0, 0, 0, 0])), 6789000),
    obj(100, struct.pack("<HBBLLBBB5x64s", 1, 0, 9, 0x456, 0, 0, 0x03, 12, bytes(range(1, 13))), 7000000),
]
stream = b"".join(objects)
cut = len(b"".join(objects[:2])) + 20  # the third object starts in the first container, ends in the second

def container(method, data):
    payload = zlib.compress(data) if method == 2 else data
    size = 32 + len(payload)
    return struct.pack("<4sHHLL", b"LOBJ", 16, 1, size, 10) + struct.pack("<H6xL4x", method, len(data)) + payload + b"\0" * (size % 4)

body = container(2, stream[:cut]) + container(0, stream[cut:])
start = (2025, 12, 6, 6, 5, 46, 40, 0)  # SYSTEMTIME: year, month, weekday, day, h, min, s, ms
header = struct.pack("<4sLBBBBBBBBQQLL8H8H", b"LOGG", 144, 5, 0, 0, 0, 2, 6, 8, 1,
                     144 + len(body), 144 + len(stream) + 64, len(objects), 0, *start, *start)
header += b"\0" * (144 - len(header))
open("frames.blf", "wb").write(header + body)
