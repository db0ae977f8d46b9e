#!/usr/bin/env python3
"""Reads a sphflume VTU frame (raw appended, UInt64 headers) with the standard library only.

    from read_vtu import read_vtu; d = read_vtu("out/demo/frames/frame_00020.vtu")
    d["Points"] (x, y, z triples, flat), d["velocity"], d["pressure"], d["density"], d["kind"]
"""
import array
import re
import struct
import sys

TYPES = {"Float64": "d", "UInt8": "B", "Int64": "q"}


def read_vtu(path):
    raw = open(path, "rb").read()
    start = raw.index(b"<AppendedData")
    data0 = raw.index(b"_", start) + 1
    head = raw[:start].decode()
    out = {}
    for m in re.finditer(r'<DataArray type="(\w+)" Name="(\w+)" NumberOfComponents="(\d+)" '
                         r'format="appended" offset="(\d+)"', head):
        typ, name, off = m.group(1), m.group(2), int(m.group(4))
        p = data0 + off
        (n,) = struct.unpack("<Q", raw[p:p + 8])
        a = array.array(TYPES[typ])
        a.frombytes(raw[p + 8:p + 8 + n])
        out[name] = a
    return out


if __name__ == "__main__":
    d = read_vtu(sys.argv[1])
    for k, v in d.items():
        print(k, len(v), min(v), max(v))
