#!/usr/bin/env python3
"""Compares two 8-bit RGBA PNGs of the same size (what jcf-render writes), Python's standard
library only. Prints the share of pixels whose worst colour channel differs by more than
--level, and the RMSE of the colour channels (in 1/255); alpha is not compared. Exit 1 when
the share is above --max-share percent or the RMSE above --max-rmse, 2 on a bad file. Two
identical files are not decoded.

    png_compare.py [--level 16] [--max-share 0.5] [--max-rmse 1.0] EXPECTED.png ACTUAL.png
"""
import argparse
import math
import struct
import sys
import zlib


def read_png(path):
    """(width, height, RGBA bytes) of an 8-bit RGBA PNG, non-interlaced."""
    data = open(path, "rb").read()
    if data[:8] != b"\x89PNG\r\n\x1a\n":
        raise ValueError(f"{path}: not a PNG")
    pos, idat, width, height = 8, [], 0, 0
    while pos < len(data):
        (length,) = struct.unpack(">I", data[pos:pos + 4])
        kind, body = data[pos + 4:pos + 8], data[pos + 8:pos + 8 + length]
        if kind == b"IHDR":
            width, height, depth, colour, _, _, interlace = struct.unpack(">IIBBBBB", body)
            if depth != 8 or colour != 6 or interlace != 0:
                raise ValueError(f"{path}: only 8-bit RGBA non-interlaced PNGs (what jcf-render writes)")
        elif kind == b"IDAT":
            idat.append(body)
        pos += 12 + length
    raw, stride = zlib.decompress(b"".join(idat)), width * 4
    if len(raw) != height * (stride + 1):
        raise ValueError(f"{path}: image data is {len(raw)} bytes, expected {height * (stride + 1)}")
    out, prev = bytearray(), bytearray(stride)
    for y in range(height):
        base = y * (stride + 1)
        kind, line = raw[base], bytearray(raw[base + 1:base + 1 + stride])
        if kind == 1:
            for x in range(4, stride):
                line[x] = (line[x] + line[x - 4]) & 255
        elif kind == 2:
            for x in range(stride):
                line[x] = (line[x] + prev[x]) & 255
        elif kind == 3:
            for x in range(stride):
                left = line[x - 4] if x >= 4 else 0
                line[x] = (line[x] + (left + prev[x]) // 2) & 255
        elif kind == 4:
            for x in range(stride):
                a = line[x - 4] if x >= 4 else 0
                b = prev[x]
                c = prev[x - 4] if x >= 4 else 0
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                line[x] = (line[x] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
        elif kind != 0:
            raise ValueError(f"{path}: unknown PNG filter {kind} in row {y}")
        out += line
        prev = line
    return width, height, bytes(out)


def compare(expected, actual, level):
    """(share of pixels off by more than level in some colour channel, colour RMSE)."""
    off, squares = 0, 0
    for i in range(0, len(expected), 4):
        worst = 0
        for c in range(3):
            d = expected[i + c] - actual[i + c]
            squares += d * d
            worst = max(worst, abs(d))
        if worst > level:
            off += 1
    pixels = len(expected) // 4
    return off / pixels, math.sqrt(squares / (3 * pixels))


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--level", type=int, default=16)
    parser.add_argument("--max-share", type=float, default=0.5, help="percent of pixels")
    parser.add_argument("--max-rmse", type=float, default=1.0)
    parser.add_argument("expected")
    parser.add_argument("actual")
    args = parser.parse_args()
    try:
        if open(args.expected, "rb").read() == open(args.actual, "rb").read():
            print(f"{args.actual}: identical to {args.expected}")
            return 0
        w1, h1, a = read_png(args.expected)
        w2, h2, b = read_png(args.actual)
    except (OSError, ValueError, zlib.error) as e:
        print(f"png_compare: {e}", file=sys.stderr)
        return 2
    if (w1, h1) != (w2, h2):
        print(f"{args.actual}: {w2}x{h2}, expected {w1}x{h1} like {args.expected}")
        return 1
    share, rmse = compare(a, b, args.level)
    ok = share * 100 <= args.max_share and rmse <= args.max_rmse
    print(f"{args.actual}: {share * 100:.3f} % of pixels off by more than {args.level} "
          f"(at most {args.max_share} %), RMSE {rmse:.3f} (at most {args.max_rmse})"
          f"{'' if ok else ': differs from ' + args.expected}")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
