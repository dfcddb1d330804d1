#!/usr/bin/env python3
"""Writes the texture test chart the texture scenes use (scenes/textures/chart.png).

A 256 x 256 8-bit sRGB image: a black and white checkerboard of 16-texel cells (high contrast,
for aliasing), a colour ramp band across the middle, a one-texel grid every 64 texels and a
ring, so orientation, wrap, filtering and colour decoding all show. Pure Python: no packages.
"""
import math
import struct
import sys
import zlib
from pathlib import Path

SIZE = 256


def pixel(x, y):
    if x % 64 == 0 or y % 64 == 0:
        return (255, 40, 40)  # grid lines
    r = math.hypot(x - 191.5, y - 63.5)
    if 38 <= r <= 44:
        return (40, 90, 255)  # ring in the top right quadrant: shows which way is up
    if 112 <= y < 144:  # hue ramp band, left to right
        h = x / SIZE * 6.0
        i, f = int(h) % 6, h - int(h)
        q, t = int(255 * (1 - f)), int(255 * f)
        return [(255, t, 0), (q, 255, 0), (0, 255, t), (0, q, 255), (t, 0, 255), (255, 0, q)][i]
    return (235, 235, 235) if ((x // 16) + (y // 16)) % 2 else (20, 20, 20)


def png(width, height, rows):
    raw = b"".join(b"\x00" + bytes(v for p in row for v in p) for row in rows)
    chunk = lambda tag, data: struct.pack(">I", len(data)) + tag + data + struct.pack(">I", zlib.crc32(tag + data))
    header = struct.pack(">IIBBBBB", width, height, 8, 2, 0, 0, 0)
    srgb = b"\x00"  # sRGB chunk: perceptual intent
    return b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", header) + chunk(b"sRGB", srgb) + chunk(b"IDAT", zlib.compress(raw, 9)) + chunk(b"IEND", b"")


def main():
    out = Path(sys.argv[1]) if len(sys.argv) > 1 else Path(__file__).resolve().parent.parent / "scenes" / "textures" / "chart.png"
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_bytes(png(SIZE, SIZE, [[pixel(x, y) for x in range(SIZE)] for y in range(SIZE)]))
    print(out)


if __name__ == "__main__":
    main()
