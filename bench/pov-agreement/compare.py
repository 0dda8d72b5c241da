#!/usr/bin/env python3
"""Pixel agreement of glint and POV-Ray renders of the flat-colour scene
pairs in this directory (see README.md), standard library only so that it
runs on a fresh machine.

    compare.py scenes OUT_DIR NAME...      compare OUT_DIR/NAME-pov.ppm with
                                           OUT_DIR/NAME-glint.ppm for each NAME
    compare.py camera-check IMAGE XRES YRES [SHIFT]
                                           check POV-Ray's camera-check.pov
                                           render (16-bit PPM): pixel (i, j)
                                           sees screen point (i, j), or
                                           (i + SHIFT, j + SHIFT)

Images are binary PPM (P6, maxval 255 or 65535) or 8/16-bit RGB(A) PNG.
"""

import os
import struct
import sys
import zlib

# Per-channel tolerance in 8-bit levels. The scenes use colour components
# 0, 0.5 and 1 only, so two objects' colours differ by at least 127 levels
# in some channel; what is left to absorb is quantisation: Rayshade (and so
# glint's reader, spec 10.5) truncates 255·c, POV-Ray rounds it, which puts
# 0.5 at 127 and 128 respectively. Two levels cover that with a margin and
# cannot confuse one object with another.
TOLERANCE = 2
# Scenes pass when at least this fraction of pixels agrees.
THRESHOLD = 0.99
# How many mismatching pixels and colour pairs to list per scene.
LIST = 8


def read_image(path):
    """(width, height, rows) with rows top first, each a list of (r, g, b)
    in 8-bit levels (16-bit input is scaled down, rounding)."""
    with open(path, "rb") as f:
        data = f.read()
    if data[:2] == b"P6":
        return _read_ppm(data, path)
    if data[:8] == b"\x89PNG\r\n\x1a\n":
        return _read_png(data, path)
    raise ValueError(f"{path}: neither a binary PPM nor a PNG")


def _ppm_header(data):
    """(width, height, maxval, offset of the first pixel byte) of a P6."""
    fields = []
    i = 2
    while len(fields) < 3:
        c = data[i:i + 1]
        if c == b"#":  # a comment runs to the end of its line
            i = data.index(b"\n", i)
        elif c.isspace():
            i += 1
        else:
            j = i
            while not data[j:j + 1].isspace():
                j += 1
            fields.append(int(data[i:j]))
            i = j
    # A single whitespace byte separates maxval from the pixels.
    return fields[0], fields[1], fields[2], i + 1


def _read_ppm(data, path):
    w, h, maxval, i = _ppm_header(data)
    size = 2 if maxval > 255 else 1
    raw = data[i:i + w * h * 3 * size]
    if len(raw) < w * h * 3 * size:
        raise ValueError(f"{path}: truncated PPM")
    if size == 2:
        vals = struct.unpack(f">{w * h * 3}H", raw)
    else:
        vals = raw
    return w, h, _rows(vals, w, h, 3, maxval)


def _rows(vals, w, h, channels, maxval):
    rows = []
    scale = 255.0 / maxval
    for y in range(h):
        row = []
        base = y * w * channels
        for x in range(w):
            o = base + x * channels
            if maxval == 255:
                row.append((vals[o], vals[o + 1], vals[o + 2]))
            else:
                row.append(tuple(int(vals[o + k] * scale + 0.5) for k in range(3)))
        rows.append(row)
    return rows


def _read_png(data, path):
    pos = 8
    idat = []
    w = h = depth = ctype = None
    while pos < len(data):
        (length,) = struct.unpack(">I", data[pos:pos + 4])
        kind = data[pos + 4:pos + 8]
        body = data[pos + 8:pos + 8 + length]
        pos += 12 + length
        if kind == b"IHDR":
            w, h, depth, ctype, _, _, interlace = struct.unpack(">IIBBBBB", body)
            if interlace or ctype not in (2, 6) or depth not in (8, 16):
                raise ValueError(f"{path}: only non-interlaced 8/16-bit RGB(A) PNG is read")
        elif kind == b"IDAT":
            idat.append(body)
        elif kind == b"IEND":
            break
    channels = 3 if ctype == 2 else 4
    bpp = channels * depth // 8  # bytes per pixel, the filters' unit
    stride = w * bpp
    raw = zlib.decompress(b"".join(idat))
    out = bytearray()
    prev = bytearray(stride)
    for y in range(h):
        f = raw[y * (stride + 1)]
        line = bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
        for i in range(stride):
            a = line[i - bpp] if i >= bpp else 0
            b = prev[i]
            c = prev[i - bpp] if i >= bpp else 0
            if f == 1:
                line[i] = (line[i] + a) & 255
            elif f == 2:
                line[i] = (line[i] + b) & 255
            elif f == 3:
                line[i] = (line[i] + (a + b) // 2) & 255
            elif f == 4:
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                pred = a if pa <= pb and pa <= pc else (b if pb <= pc else c)
                line[i] = (line[i] + pred) & 255
        out += line
        prev = line
    if depth == 16:
        vals = struct.unpack(f">{w * h * channels}H", bytes(out))
        return w, h, _rows(vals, w, h, channels, 65535)
    return w, h, _rows(out, w, h, channels, 255)


def write_png(path, w, h, rows):
    """An 8-bit RGB PNG of rows (top first) of (r, g, b)."""
    raw = bytearray()
    for row in rows:
        raw.append(0)
        for px in row:
            raw += bytes(px)

    def chunk(kind, body):
        return (struct.pack(">I", len(body)) + kind + body
                + struct.pack(">I", zlib.crc32(kind + body) & 0xFFFFFFFF))

    with open(path, "wb") as f:
        f.write(b"\x89PNG\r\n\x1a\n")
        f.write(chunk(b"IHDR", struct.pack(">IIBBBBB", w, h, 8, 2, 0, 0, 0)))
        f.write(chunk(b"IDAT", zlib.compress(bytes(raw), 9)))
        f.write(chunk(b"IEND", b""))


def agree(a, b):
    return all(abs(p - q) <= TOLERANCE for p, q in zip(a, b))


def compare(out_dir, name):
    """Compares one pair; returns (fraction, mismatches, total, inexact,
    notes), inexact counting the agreeing pixels that are not identical."""
    pov = os.path.join(out_dir, f"{name}-pov.ppm")
    gl = os.path.join(out_dir, f"{name}-glint.ppm")
    for path in (pov, gl):
        if not os.path.exists(path):
            return None, None, None, None, [f"missing {os.path.basename(path)} (render failed)"]
    w, h, a = read_image(pov)
    w2, h2, b = read_image(gl)
    if (w, h) != (w2, h2):
        return None, None, None, None, [f"sizes differ: POV-Ray {w}x{h}, glint {w2}x{h2}"]
    bad = []
    pairs = {}
    inexact = 0
    near = {}
    # The difference picture: POV-Ray | glint | agreement, where agreeing
    # pixels are the POV-Ray colour at a quarter and mismatches white.
    panel = []
    for y in range(h):
        line = []
        for x in range(w):
            pa, pb = a[y][x], b[y][x]
            if agree(pa, pb):
                line.append(tuple(v // 4 for v in pa))
                if pa != pb:
                    inexact += 1
                    near[(pa, pb)] = near.get((pa, pb), 0) + 1
            else:
                line.append((255, 255, 255))
                bad.append((x, y, pa, pb))
                pairs[(pa, pb)] = pairs.get((pa, pb), 0) + 1
        gap = [(64, 64, 64)] * 4
        panel.append(a[y] + gap + b[y] + gap + line)
    write_png(os.path.join(out_dir, f"{name}-diff.png"), 3 * w + 8, h, panel)
    notes = []
    # Pixels are named (i, j) as in Rayshade: column from the left, row
    # from the bottom; "top" gives the row from the top as image viewers do.
    for x, y, pa, pb in bad[:LIST]:
        notes.append(f"pixel i={x} j={h - 1 - y} (top row {y}): POV-Ray {pa} glint {pb}")
    if len(bad) > LIST:
        notes.append(f"... {len(bad) - LIST} more")
    for (pa, pb), n in sorted(pairs.items(), key=lambda kv: -kv[1])[:LIST]:
        notes.append(f"{n} pixels POV-Ray {pa} where glint {pb}")
    for (pa, pb), n in sorted(near.items(), key=lambda kv: -kv[1])[:LIST]:
        notes.append(f"within tolerance, not identical: {n} pixels POV-Ray {pa} glint {pb}")
    with open(os.path.join(out_dir, f"{name}-mismatches.txt"), "w") as f:
        for x, y, pa, pb in bad:
            f.write(f"{x} {h - 1 - y} {' '.join(map(str, pa))} {' '.join(map(str, pb))}\n")
    total = w * h
    return (total - len(bad)) / total, len(bad), total, inexact, notes


def cmd_scenes(out_dir, names):
    print("| scene | agreement | mismatched pixels | of | agreeing but not identical |")
    print("| --- | ---: | ---: | ---: | ---: |")
    failed = []
    details = []
    for name in names:
        frac, nbad, total, inexact, notes = compare(out_dir, name)
        if frac is None:
            print(f"| {name} | failed | - | - | - |")
            failed.append(name)
        else:
            print(f"| {name} | {100 * frac:.3f} % | {nbad} | {total} | {inexact} |")
            if frac < THRESHOLD:
                failed.append(name)
        if notes:
            details.append((name, notes))
    for name, notes in details:
        print(f"\n{name}:")
        for n in notes:
            print(f"  {n}")
    print(f"\ndifference images (POV-Ray | glint | mismatches in white): {out_dir}/NAME-diff.png")
    if failed:
        print(f"below {100 * THRESHOLD:.0f} % or failed: {' '.join(failed)}")
        return 1
    print(f"all {len(names)} scenes at or above {100 * THRESHOLD:.0f} %")
    return 0


def cmd_camera_check(path, xres, yres, shift=0.0):
    """camera-check.pov colours each pixel with (s + 8)/(res + 16) of its
    Rayshade screen coordinates; pixel (i, j) must read back (i, j), moved
    by the diagnostic shift if one was asked for."""
    w, h, rows = _read_raw16(path)
    if (w, h) != (xres, yres):
        print(f"camera check: image is {w}x{h}, expected {xres}x{yres}")
        return 1
    worst = 0.0
    where = None
    for y in range(h):
        for x in range(w):
            r, g, _ = rows[y][x]
            sx = r / 65535 * (xres + 16) - 8
            sy = g / 65535 * (yres + 16) - 8
            j = h - 1 - y
            err = max(abs(sx - x - shift), abs(sy - j - shift))
            if err > worst:
                worst, where = err, (x, j, sx, sy)
    # One 16-bit step is (res + 16)/65535 ≈ 0.0033 pixel; the camera is
    # right when every pixel reads back within a few steps.
    ok = worst < 0.01
    x, j, sx, sy = where
    at = "(i, j)" if shift == 0 else f"(i{shift:+g}, j{shift:+g})"
    print(f"camera check: POV-Ray samples Rayshade screen positions within {worst:.4f} pixel "
          f"of {at} (worst at i={x} j={j}: read {sx:.4f} {sy:.4f})"
          + ("" if ok else "  FAILED"))
    return 0 if ok else 1


def _read_raw16(path):
    """(width, height, rows) of a 16-bit binary PPM, values kept."""
    with open(path, "rb") as f:
        data = f.read()
    if data[:2] != b"P6":
        raise ValueError(f"{path}: expected a 16-bit binary PPM")
    w, h, maxval, i = _ppm_header(data)
    if maxval != 65535:
        raise ValueError(f"{path}: expected maxval 65535, got {maxval}")
    vals = struct.unpack(f">{w * h * 3}H", data[i:i + w * h * 6])
    rows = [[vals[(y * w + x) * 3:(y * w + x) * 3 + 3] for x in range(w)] for y in range(h)]
    return w, h, rows


def main(argv):
    if len(argv) >= 3 and argv[1] == "scenes":
        return cmd_scenes(argv[2], argv[3:])
    if len(argv) in (5, 6) and argv[1] == "camera-check":
        shift = float(argv[5]) if len(argv) == 6 else 0.0
        return cmd_camera_check(argv[2], int(argv[3]), int(argv[4]), shift)
    print(__doc__, file=sys.stderr)
    return 2


if __name__ == "__main__":
    sys.exit(main(sys.argv))
