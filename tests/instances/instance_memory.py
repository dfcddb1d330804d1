#!/usr/bin/env python3
"""Peak memory of instancing: one placement of a 100k-triangle mesh against 10,000 placements.

    python3 tests/instances/instance_memory.py --glint build/bin/glint [--copies 10000] [--limit 1.25]

Makes the mesh with tools/make_mesh.py, renders the same small frame of a scene holding one
`instance` placement and one holding COPIES placements on a grid, and compares the peak resident
memory of the two glint processes (wait4's ru_maxrss). Instances share the prototype's
triangles and its acceleration structure, so the ratio must stay under LIMIT; a copy per
placement would need COPIES times the mesh: for scale, it also measures ten separate mesh
shapes and prints what one more copy of the mesh costs.
"""
from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


def scene(mesh: str, grid: list[int] | None) -> dict:
    if grid is None:  # ten separate copies of the mesh, for the per-copy cost
        shapes = [{"type": "mesh", "file": mesh, "material": "m", "transform": [{"translate": [3 * i, 0, 0]}]}
                  for i in range(10)]
    else:
        shapes = [{"type": "instance", "material": "m", "grid": grid, "spacing": [3, 3, 3], "rotate_jitter": 90,
                   "shapes": [{"type": "mesh", "file": mesh}]}]
    return {
        "film": {"width": 96, "height": 64, "spp": 1},
        "camera": {"type": "pinhole", "position": [0, 40, 90], "look_at": [0, 0, 0], "fov": 50},
        "materials": {"m": {"type": "phong", "color": [0.7, 0.5, 0.3]}},
        "shapes": shapes,
        "lights": [{"type": "point", "position": [0, 100, 100], "color": 1}],
    }


def peak_rss_mib(glint: str, scene_file: str, outdir: str) -> float:
    proc = subprocess.Popen([glint, "render", scene_file, "-o", outdir, "--format", "exr", "--quiet"],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    _, status, usage = os.wait4(proc.pid, 0)
    err = proc.stderr.read()
    if os.waitstatus_to_exitcode(status) != 0:
        sys.exit(f"glint failed on {scene_file}:\n{err}")
    return usage.ru_maxrss / 1024.0


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--glint", required=True)
    ap.add_argument("--copies", type=int, default=10000)
    ap.add_argument("--triangles", type=int, default=100000)
    ap.add_argument("--limit", type=float, default=1.25, help="largest allowed peak ratio, many / one")
    args = ap.parse_args()
    side = round(args.copies ** 0.5)
    with tempfile.TemporaryDirectory() as tmp:
        mesh = os.path.join(tmp, "mesh.glb")
        subprocess.run([sys.executable, os.path.join(ROOT, "tools", "make_mesh.py"), "--triangles",
                        str(args.triangles), "-o", mesh], check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        peaks = {}
        for name, grid in (("one", [1, 1, 1]), ("many", [side, 1, args.copies // side]), ("ten meshes", None)):
            path = os.path.join(tmp, name + ".json")
            with open(path, "w") as f:
                json.dump(scene(mesh, grid), f)
            peaks[name] = peak_rss_mib(args.glint, path, os.path.join(tmp, "out"))
    copies = side * (args.copies // side)
    ratio = peaks["many"] / peaks["one"]
    per_copy = (peaks["ten meshes"] - peaks["one"]) / 9
    print(f"peak memory: 1 placement {peaks['one']:.1f} MiB, {copies} placements {peaks['many']:.1f} MiB, "
          f"ratio {ratio:.3f} (limit {args.limit}); a separate copy of the mesh costs {per_copy:.1f} MiB, "
          f"so {copies} copies would need about {per_copy * copies / 1024:.0f} GiB")
    return 0 if ratio <= args.limit else 1


if __name__ == "__main__":
    sys.exit(main())
