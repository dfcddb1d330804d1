#!/usr/bin/env python3
"""Generates a test triangle mesh as binary glTF 2.0 (.glb), and optionally a glint scene that uses it.

The mesh is a (p, q) torus knot tube, closed and seamless (no duplicated vertices), with analytic
vertex normals, optionally with a bumpy displacement along the normal. It is written as one glTF
mesh primitive with POSITION (float32 VEC3, with min/max), NORMAL (float32 VEC3) and uint32
indices, the layout glint's loader (src/glint/kits/geometry/mesh_data.cpp, tinygltf) reads.

  python3 tools/make_mesh.py --triangles 1000000 -o knot.glb --scene knot.json

The scene (--scene) frames the mesh with a pinhole camera, lights it with one point light and
shades it with a phong material without reflection, under the whitted integrator with
max_depth 1: exactly one primary ray per pixel and one shadow ray per hit that faces the light.
"""
from __future__ import annotations

import argparse
import json
import math
import os
import struct
import sys

import numpy as np

GLB_MAGIC = 0x46546C67  # "glTF"
CHUNK_JSON = 0x4E4F534A  # "JSON"
CHUNK_BIN = 0x004E4942  # "BIN\0"
FLOAT = 5126
UNSIGNED_INT = 5125
ARRAY_BUFFER = 34962
ELEMENT_ARRAY_BUFFER = 34963


def knot_curve(t: np.ndarray, p: int, q: int, radius: float) -> np.ndarray:
    """Points of a (p, q) torus knot (three.js's parametrisation), shape (len(t), 3)."""
    cu, su = np.cos(t), np.sin(t)
    qr = q / p * t
    cs = np.cos(qr)
    x = radius * (2 + cs) * 0.5 * cu
    y = radius * (2 + cs) * su * 0.5
    z = radius * np.sin(qr) * 0.5
    return np.stack([x, y, z], axis=-1)


def torus_knot(triangles: int, p: int = 2, q: int = 3, radius: float = 1.0, tube: float = 0.28,
               bumps: float = 0.0) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """A closed torus-knot tube with about `triangles` triangles: positions, normals, indices."""
    # 2 * U * V triangles; tube segments are roughly square when U / V ~ knot length / tube girth.
    aspect = 8.0
    radial = max(3, int(round(math.sqrt(triangles / (2 * aspect)))))
    tubular = max(3, int(round(triangles / (2 * radial))))
    u = np.arange(tubular, dtype=np.float64) / tubular * p * 2 * math.pi
    c1 = knot_curve(u, p, q, radius)
    c2 = knot_curve(u + 0.01, p, q, radius)
    tangent = c2 - c1
    normal = c2 + c1
    binormal = np.cross(tangent, normal)
    normal = np.cross(binormal, tangent)
    binormal /= np.linalg.norm(binormal, axis=1, keepdims=True)
    normal /= np.linalg.norm(normal, axis=1, keepdims=True)

    v = np.arange(radial, dtype=np.float64) / radial * 2 * math.pi
    cx = -np.cos(v)[None, :, None]
    cy = np.sin(v)[None, :, None]
    # Unit outward directions around the tube, shape (tubular, radial, 3).
    outward = cx * normal[:, None, :] + cy * binormal[:, None, :]
    r = np.full((tubular, radial, 1), tube)
    if bumps > 0:
        # A smooth, periodic bump field (closes up around both loops).
        uu = (np.arange(tubular) / tubular * 2 * math.pi)[:, None]
        vv = v[None, :]
        field = np.sin(37 * uu) * np.cos(5 * vv) + 0.5 * np.sin(91 * uu + 3 * vv)
        r = r * (1 + bumps * field[..., None])
    positions = c1[:, None, :] + r * outward
    normals = outward.copy()
    if bumps > 0:
        # Normals of a displaced tube from the position grid's finite differences (periodic).
        du = np.roll(positions, -1, axis=0) - np.roll(positions, 1, axis=0)
        dv = np.roll(positions, -1, axis=1) - np.roll(positions, 1, axis=1)
        n = np.cross(dv, du)
        n /= np.linalg.norm(n, axis=-1, keepdims=True)
        flip = np.sum(n * outward, axis=-1, keepdims=True) < 0
        normals = np.where(flip, -n, n)

    i = np.arange(tubular)[:, None]
    j = np.arange(radial)[None, :]
    i1 = (i + 1) % tubular
    j1 = (j + 1) % radial
    a = i * radial + j
    b = i1 * radial + j
    c = i1 * radial + j1
    d = i * radial + j1
    # Counter-clockwise seen from outside (matches the outward normals).
    tris = np.stack([np.stack([a, b, d], -1), np.stack([b, c, d], -1)], axis=2)
    indices = tris.reshape(-1, 3).astype(np.uint32)
    positions = positions.reshape(-1, 3).astype(np.float32)
    normals = normals.reshape(-1, 3).astype(np.float32)
    # Make sure the winding agrees with the normals (the frame's handedness decides it).
    p0, p1, p2 = (positions[indices[:, k]].astype(np.float64) for k in range(3))
    face = np.cross(p1 - p0, p2 - p0)
    if np.sum(face * normals[indices[:, 0]]) < 0:
        indices = indices[:, [0, 2, 1]].copy()
    return positions, normals, indices


def _pad4(data: bytes, fill: bytes) -> bytes:
    return data + fill * ((4 - len(data) % 4) % 4)


def write_glb(path: str, positions: np.ndarray, normals: np.ndarray, indices: np.ndarray) -> None:
    positions = np.ascontiguousarray(positions, dtype="<f4")
    normals = np.ascontiguousarray(normals, dtype="<f4")
    indices = np.ascontiguousarray(indices, dtype="<u4").reshape(-1)
    blobs = [positions.tobytes(), normals.tobytes(), indices.tobytes()]
    views, offset = [], 0
    for blob, target in zip(blobs, (ARRAY_BUFFER, ARRAY_BUFFER, ELEMENT_ARRAY_BUFFER)):
        views.append({"buffer": 0, "byteOffset": offset, "byteLength": len(blob), "target": target})
        offset += len(blob)  # every blob is a multiple of 4 bytes
    binary = b"".join(blobs)
    vertex_count = int(positions.shape[0])
    doc = {
        "asset": {"version": "2.0", "generator": "glint tools/make_mesh.py"},
        "scene": 0,
        "scenes": [{"nodes": [0]}],
        "nodes": [{"mesh": 0, "name": "knot"}],
        "meshes": [{"name": "knot", "primitives": [
            {"attributes": {"POSITION": 0, "NORMAL": 1}, "indices": 2, "mode": 4}]}],
        "accessors": [
            {"bufferView": 0, "componentType": FLOAT, "count": vertex_count, "type": "VEC3",
             "min": [float(x) for x in positions.min(axis=0)], "max": [float(x) for x in positions.max(axis=0)]},
            {"bufferView": 1, "componentType": FLOAT, "count": vertex_count, "type": "VEC3"},
            {"bufferView": 2, "componentType": UNSIGNED_INT, "count": int(indices.size), "type": "SCALAR",
             "min": [int(indices.min())], "max": [int(indices.max())]},
        ],
        "bufferViews": views,
        "buffers": [{"byteLength": len(binary)}],
    }
    json_chunk = _pad4(json.dumps(doc, separators=(",", ":")).encode("utf-8"), b" ")
    bin_chunk = _pad4(binary, b"\0")
    total = 12 + 8 + len(json_chunk) + 8 + len(bin_chunk)
    tmp = path + ".tmp"
    with open(tmp, "wb") as f:
        f.write(struct.pack("<III", GLB_MAGIC, 2, total))
        f.write(struct.pack("<II", len(json_chunk), CHUNK_JSON))
        f.write(json_chunk)
        f.write(struct.pack("<II", len(bin_chunk), CHUNK_BIN))
        f.write(bin_chunk)
    os.replace(tmp, path)


def scene_document(mesh_path: str, lo: np.ndarray, hi: np.ndarray, width: int, height: int) -> dict:
    """A scene framing the box [lo, hi]: one primary ray per pixel, one shadow ray per lit hit."""
    centre = (lo + hi) / 2
    radius = float(np.linalg.norm(hi - lo)) / 2
    fov = 40.0
    # Far enough that the bounding sphere fits the vertical field of view, a little from above.
    distance = radius / math.sin(math.radians(fov) / 2) * 0.72
    view = np.array([0.15, 0.35, 1.0])
    view /= np.linalg.norm(view)
    eye = centre + distance * view
    light = centre + radius * np.array([-3.0, 5.0, 4.0])
    r = lambda a: [round(float(x), 6) for x in a]  # noqa: E731
    return {
        "description": "Benchmark: one triangle mesh (tools/make_mesh.py), one point light, no reflection: "
                       "one primary ray per pixel and one shadow ray per lit hit.",
        "film": {"width": width, "height": height, "spp": 1},
        "camera": {"type": "pinhole", "position": r(eye), "look_at": r(centre), "up": [0, 1, 0], "fov": fov},
        "integrator": {"type": "whitted", "max_depth": 1},
        "background": [0.1, 0.1, 0.12],
        "ambient_light": 1,
        "materials": {
            "clay": {"type": "phong", "color": [0.8, 0.55, 0.35], "ambient": 0.1, "diffuse": 0.8},
        },
        "shapes": [{"type": "mesh", "name": "knot", "material": "clay", "file": mesh_path}],
        "lights": [{"type": "point", "position": r(light), "color": [1, 1, 1]}],
    }


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--triangles", type=int, default=1_000_000, help="target triangle count (approximate)")
    ap.add_argument("-o", "--output", required=True, help="the .glb to write")
    ap.add_argument("--scene", help="also write a glint scene (.json) that renders the mesh")
    ap.add_argument("--resolution", default="1280x960", help="the scene's film size, WxH (default 1280x960)")
    ap.add_argument("--p", type=int, default=2, help="torus knot p (default 2)")
    ap.add_argument("--q", type=int, default=3, help="torus knot q (default 3)")
    ap.add_argument("--bumps", type=float, default=0.0,
                    help="relative displacement of the tube's surface (0: smooth tube; e.g. 0.15)")
    args = ap.parse_args(argv)
    if args.triangles < 18:
        ap.error("--triangles must be at least 18")
    if math.gcd(args.p, args.q) != 1:
        ap.error("--p and --q must be coprime")
    try:
        width, height = (int(x) for x in args.resolution.lower().split("x"))
    except ValueError:
        ap.error("--resolution takes WxH, e.g. 1280x960")

    positions, normals, indices = torus_knot(args.triangles, args.p, args.q, bumps=args.bumps)
    out_dir = os.path.dirname(os.path.abspath(args.output))
    os.makedirs(out_dir, exist_ok=True)
    write_glb(args.output, positions, normals, indices)
    print(f"make_mesh: {args.output}: {len(indices)} triangles, {len(positions)} vertices", file=sys.stderr)

    if args.scene:
        scene_dir = os.path.dirname(os.path.abspath(args.scene))
        os.makedirs(scene_dir, exist_ok=True)
        # glint resolves a relative "file" against the scene's folder.
        mesh_ref = os.path.relpath(os.path.abspath(args.output), scene_dir)
        doc = scene_document(mesh_ref, positions.min(axis=0).astype(np.float64),
                             positions.max(axis=0).astype(np.float64), width, height)
        with open(args.scene, "w") as f:
            json.dump(doc, f, indent=2)
            f.write("\n")
        print(f"make_mesh: {args.scene}: {width}x{height}, camera {doc['camera']['position']}", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
