"""Generates the procedural assets of the BSDF reference scenes (output is committed).

Run once: `python3 reference/make_bsdf_assets.py`. Pure Python (zlib).

* assets/bumps_normal.png : 64x64 8-bit RGB normal map (use raw=true): a 4x4 grid of
  hemispherical bumps (radius 0.45 cell) on a flat background; n = (rgb/255)*2-1 in
  the tangent frame (x along u, y along v as stored: file row 0 is v = 0).
* assets/bumps_height.png : 64x64 8-bit grey height map of the same bumps (use raw=true),
  value = 255 * height (height in [0, 1]).
* assets/holes.png : 32x32 8-bit grey opacity: 1 everywhere except round holes (0) in a
  4x4 grid, with one pixel of anti-aliased edge.
* assets/ramp.png : 32x32 8-bit grey, a horizontal ramp 0..1 (left to right) with a
  vertical ramp of 0.25 added on the lower half: a roughness / blend weight map.
"""
import math, os, struct, zlib

HERE = os.path.dirname(os.path.abspath(__file__))
ASSETS = os.path.join(HERE, "assets")


def write_png(path, rows):
    h, w = len(rows), len(rows[0])
    raw = b"".join(b"\x00" + bytes([c for px in row for c in px]) for row in rows)

    def chunk(tag, data):
        return struct.pack(">I", len(data)) + tag + data + struct.pack(">I", zlib.crc32(tag + data) & 0xFFFFFFFF)

    png = b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", w, h, 8, 2, 0, 0, 0))
    png += chunk(b"IDAT", zlib.compress(raw, 9)) + chunk(b"IEND", b"")
    with open(path, "wb") as f:
        f.write(png)


def q(v):
    return max(0, min(255, int(round(v * 255))))


def bump(x, y, cells=4, r=0.45):
    """Height and normal of the bump field at (x, y) in [0,1)^2."""
    cx, cy = (x * cells) % 1 - 0.5, (y * cells) % 1 - 0.5
    d2 = cx * cx + cy * cy
    if d2 >= r * r:
        return 0.0, (0.0, 0.0, 1.0)
    h = math.sqrt(r * r - d2)
    n = (cx / r, cy / r, h / r)
    return h / r, n


def main():
    n_rows, h_rows = [], []
    for j in range(64):
        nr, hr = [], []
        for i in range(64):
            hgt, n = bump((i + 0.5) / 64, (j + 0.5) / 64)
            # soften: tilt at most ~60 degrees
            nx, ny, nz = n[0] * 0.8, n[1] * 0.8, n[2]
            l = math.sqrt(nx * nx + ny * ny + nz * nz)
            nr.append(tuple(q((c / l + 1) * 0.5) for c in (nx, ny, nz)))
            hr.append((q(hgt),) * 3)
        n_rows.append(nr)
        h_rows.append(hr)
    write_png(os.path.join(ASSETS, "bumps_normal.png"), n_rows)
    write_png(os.path.join(ASSETS, "bumps_height.png"), h_rows)
    holes = []
    for j in range(32):
        row = []
        for i in range(32):
            cx, cy = ((i + 0.5) / 8) % 1 - 0.5, ((j + 0.5) / 8) % 1 - 0.5
            d = math.sqrt(cx * cx + cy * cy) * 8  # in pixels
            row.append((q(min(1.0, max(0.0, d - 2.5))),) * 3)
        holes.append(row)
    write_png(os.path.join(ASSETS, "holes.png"), holes)
    ramp = []
    for j in range(32):
        ramp.append([(q(min(1.0, (i + 0.5) / 32 * 0.75 + (0.25 if j >= 16 else 0.0))),) * 3 for i in range(32)])
    write_png(os.path.join(ASSETS, "ramp.png"), ramp)


if __name__ == "__main__":
    main()
