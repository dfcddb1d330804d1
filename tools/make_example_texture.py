#!/usr/bin/env python3
"""Writes a small example texture of pebbles for texture synthesis, as an 8-bit sRGB PNG.

The pebbles are the cells of a Voronoi diagram of jittered points on a periodic grid (so the
pattern is stochastic but has a clear structure: rounded blobs of about one size, each one colour,
separated by dark gaps). Each pebble is shaded as a dome by the distance to its cell border
(F2 - F1, Worley's cellular basis), with a little per-pixel grain. Deterministic in --seed.

The PNG is written with the standard library's zlib (no imaging library needed). The bundled one
was made with
    python3 tools/make_example_texture.py scenes/textures/example_pebbles.png --size 64 --seed 4
"""
import argparse
import struct
import zlib

import numpy as np


def pebbles(size, cells, seed):
    rng = np.random.default_rng(seed)
    # One jittered point per grid cell, colours from a palette of river stones.
    gy, gx = np.mgrid[0:cells, 0:cells]
    points = (np.stack([gx, gy], -1) + rng.uniform(0.15, 0.85, (cells, cells, 2))).reshape(-1, 2) * (size / cells)
    palette = np.array([[0.55, 0.47, 0.38], [0.42, 0.40, 0.38], [0.66, 0.60, 0.50], [0.35, 0.30, 0.26],
                        [0.60, 0.52, 0.46], [0.48, 0.50, 0.47]])
    colours = palette[rng.integers(0, len(palette), len(points))] * rng.uniform(0.85, 1.15, (len(points), 1))

    y, x = np.mgrid[0:size, 0:size] + 0.5
    # Distances to every point on the torus (the pattern repeats with period `size`).
    dx = np.abs(x[..., None] - points[:, 0])
    dy = np.abs(y[..., None] - points[:, 1])
    dx = np.minimum(dx, size - dx)
    dy = np.minimum(dy, size - dy)
    d = np.sqrt(dx * dx + dy * dy)
    order = np.argsort(d, axis=-1)
    f1 = np.take_along_axis(d, order[..., :1], -1)[..., 0]
    f2 = np.take_along_axis(d, order[..., 1:2], -1)[..., 0]
    nearest = order[..., 0]

    edge = (f2 - f1) / (size / cells)  # 0 on a border, about 0.5 at a pebble's middle
    dome = np.sqrt(np.clip(edge / 0.35, 0, 1))  # rounded shoulders, flat top
    gap = np.clip((edge - 0.04) / 0.06, 0, 1)  # the dark grout between pebbles
    shade = 0.55 + 0.45 * dome
    grain = rng.normal(1.0, 0.04, (size, size))
    rgb = colours[nearest] * (shade * grain)[..., None]
    rgb = rgb * gap[..., None] + np.array([0.12, 0.10, 0.09]) * (1 - gap[..., None])
    return np.clip(rgb, 0, 1)


def write_png(path, rgb):
    """An 8-bit RGB PNG: signature, IHDR, one zlib-compressed IDAT of filter-0 rows, IEND."""
    height, width, _ = rgb.shape
    # The values are display-referred already (an sRGB-encoded image), stored as they are.
    data = np.round(rgb * 255).astype(np.uint8)
    raw = b"".join(b"\x00" + data[row].tobytes() for row in range(height))

    def chunk(kind, body):
        return struct.pack(">I", len(body)) + kind + body + struct.pack(">I", zlib.crc32(kind + body) & 0xFFFFFFFF)

    with open(path, "wb") as f:
        f.write(b"\x89PNG\r\n\x1a\n")
        f.write(chunk(b"IHDR", struct.pack(">IIBBBBB", width, height, 8, 2, 0, 0, 0)))
        f.write(chunk(b"IDAT", zlib.compress(raw, 9)))
        f.write(chunk(b"IEND", b""))


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("output")
    parser.add_argument("--size", type=int, default=64, help="width and height in pixels")
    parser.add_argument("--cells", type=int, default=5, help="pebbles across the image")
    parser.add_argument("--seed", type=int, default=4)
    args = parser.parse_args()
    write_png(args.output, pebbles(args.size, args.cells, args.seed))


if __name__ == "__main__":
    main()
