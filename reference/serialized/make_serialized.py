#!/usr/bin/env python3
"""Writes meshes.serialized for the `serialized` reference scene: three meshes in one
Mitsuba serialized file (format version 4, as written from the format description in
Mitsuba 3's src/shapes/serialized.cpp manual), with the end-of-file dictionary:

  0: a UV sphere (24 x 12), single precision, with unit vertex normals;
  1: a low-poly torus (16 x 8), double precision, no normals (the reader computes them);
  2: a quad with texture coordinates (u right, v up as stored), single precision.

Run from the repository root: python3 reference/serialized/make_serialized.py
(standard library only; the output is deterministic).
"""
import math
import os
import struct
import zlib

HERE = os.path.dirname(os.path.abspath(__file__))


def mesh(flags, name, positions, normals, uvs, triangles):
    double = flags & 0x2000
    fmt = "<d" if double else "<f"
    raw = struct.pack("<I", flags) + name.encode() + b"\0"
    raw += struct.pack("<QQ", len(positions), len(triangles))
    for arr in (positions, normals, uvs):
        for v in arr or []:
            for x in v:
                raw += struct.pack(fmt, x)
    for t in triangles:
        raw += struct.pack("<III", *t)
    return struct.pack("<HH", 0x041C, 4) + zlib.compress(raw, 9)


def sphere(nu, nv):
    pos, nrm, tri = [], [], []
    for j in range(nv + 1):
        th = math.pi * j / nv
        for i in range(nu + 1):
            ph = 2 * math.pi * i / nu
            n = (math.sin(th) * math.cos(ph), math.cos(th), math.sin(th) * math.sin(ph))
            pos.append(n)
            nrm.append(n)
    for j in range(nv):
        for i in range(nu):
            a, b = j * (nu + 1) + i, (j + 1) * (nu + 1) + i
            if j > 0:
                tri.append((a, a + 1, b))
            if j < nv - 1:
                tri.append((a + 1, b + 1, b))
    return pos, nrm, tri


def torus(nu, nv, r0=1.0, r1=0.35):
    pos, tri = [], []
    for j in range(nv):
        th = 2 * math.pi * j / nv
        for i in range(nu):
            ph = 2 * math.pi * i / nu
            rr = r0 + r1 * math.cos(th)
            pos.append((rr * math.cos(ph), r1 * math.sin(th), rr * math.sin(ph)))
    for j in range(nv):
        for i in range(nu):
            a = j * nu + i
            b = j * nu + (i + 1) % nu
            c = ((j + 1) % nv) * nu + i
            d = ((j + 1) % nv) * nu + (i + 1) % nu
            tri.append((a, c, b))
            tri.append((b, c, d))
    return pos, tri


def main():
    s_pos, s_nrm, s_tri = sphere(24, 12)
    t_pos, t_tri = torus(16, 8)
    q_pos = [(-1, -1, 0), (1, -1, 0), (1, 1, 0), (-1, 1, 0)]
    q_uv = [(0, 0), (1, 0), (1, 1), (0, 1)]
    meshes = [
        mesh(0x1000 | 0x1, "sphere", s_pos, s_nrm, None, s_tri),
        mesh(0x2000, "torus", t_pos, None, None, t_tri),
        mesh(0x1000 | 0x2, "quad", q_pos, None, q_uv, [(0, 1, 2), (0, 2, 3)]),
    ]
    out, offsets = b"", []
    for m in meshes:
        offsets.append(len(out))
        out += m
    for o in offsets:
        out += struct.pack("<Q", o)
    out += struct.pack("<I", len(meshes))
    with open(os.path.join(HERE, "meshes.serialized"), "wb") as f:
        f.write(out)


if __name__ == "__main__":
    main()
