#!/usr/bin/env python3
"""Renders a glTF asset with glint's path tracer and with Blender's Cycles (Blender's own glTF
importer, tools/cycles_render.py), from the same camera and lights, twice each with different
seeds, and prints RMSE in linear light, mean FLIP on the sRGB pair, and each renderer's noise:

  rmse(glint, cycles)^2 = sigma_glint^2 + sigma_cycles^2 + bias^2,

with sigma one image's noise, measured from the two seeds (rmse(seed 1, seed 2) / sqrt 2).

    python3 tools/compare_cycles.py asset.glb [--resolution 160x120] [--spp 256] [--save DIR]

The camera and lights are glint's (`glint info --json --resolve`): the file's first camera, or the
default framing; its lights, or the uniform white environment. Exits 2 when mean FLIP exceeds
--flip, and 77 (ctest's skip code) when Blender or flip-evaluator is missing.
"""
import argparse
import json
import math
import os
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parent
sys.path.insert(0, str(ROOT))
from exr import read_exr, write_exr  # noqa: E402
from image_metrics import rmse, srgb  # noqa: E402

SKIP = 77


def run(cmd, what, env=None):
    done = subprocess.run([str(c) for c in cmd], capture_output=True, text=True, env=env)
    if done.returncode != 0:
        sys.exit(f"{what} failed ({done.returncode}):\n{done.stderr[-3000:]}{done.stdout[-3000:]}")
    return done.stdout


def render_glint(glint, asset, out, args, seed):
    settings = json.dumps({"type": "path", "max_depth": args.max_depth})
    run([glint, "render", asset, "-o", out, "--spp", args.spp, "--resolution", args.resolution, "--seed", seed,
         "--set", "integrator=" + settings, "--set", 'film.filter="box"', "--format", "exr", "--quiet"], "glint")
    return read_exr(Path(out) / (Path(asset).stem + ".exr"))


def render_cycles(blender, asset, work, resolved, args, seed):
    width, height = (int(v) for v in args.resolution.split("x"))
    output = Path(work) / f"cycles{seed}.exr"
    job = {"gltf": str(Path(asset).resolve()), "camera": resolved["camera"], "lights": resolved["lights"],
           "width": width, "height": height, "samples": args.cycles_spp, "seed": seed,
           "max_depth": args.max_depth, "output": str(output)}
    job_path = Path(work) / f"job{seed}.json"
    job_path.write_text(json.dumps(job))
    # Blender embeds the system's Python and finds its prefix through PATH: the folder it lives in
    # goes first, ahead of another Python (such as the one running this script) and its modules.
    env = {k: v for k, v in os.environ.items() if not k.startswith("PYTHON")}
    env["PATH"] = str(Path(blender).resolve().parent) + os.pathsep + env.get("PATH", "")
    log = run([blender, "-b", "--factory-startup", "-noaudio", "-P", ROOT / "cycles_render.py", "--", job_path],
              "blender", env)
    if not output.is_file():  # Blender exits 0 when its script fails
        sys.exit(f"blender wrote no image:\n{log[-3000:]}")
    return read_exr(output)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("asset")
    ap.add_argument("--glint", default=os.environ.get("GLINT", str(ROOT.parent / "build" / "bin" / "glint")))
    ap.add_argument("--blender", default=shutil.which("blender"))
    ap.add_argument("--resolution", default="160x120")
    ap.add_argument("--spp", type=int, default=256, help="glint's samples a pixel")
    ap.add_argument("--cycles-spp", type=int, default=256, help="Cycles' samples a pixel")
    ap.add_argument("--max-depth", type=int, default=8, help="scattering events on a path, in both")
    ap.add_argument("--flip", type=float, default=0.05, help="largest mean FLIP allowed")
    ap.add_argument("--save", help="folder for both renders (EXR) and a side-by-side sRGB image")
    args = ap.parse_args()
    if not args.blender:
        print("blender is not installed: skipped")
        return SKIP
    try:
        import flip_evaluator as flip
    except ImportError:
        print("flip-evaluator is not installed (pip install -r tools/requirements.txt): skipped")
        return SKIP

    resolved = json.loads(run([args.glint, "info", args.asset, "--json", "--resolve"], "glint info"))["scenes"][0]["resolved"]
    with tempfile.TemporaryDirectory(prefix="glint-cycles-") as work:
        glint = [render_glint(args.glint, args.asset, Path(work) / f"g{s}", args, s) for s in (1, 2)]
        cycles = [render_cycles(args.blender, args.asset, work, resolved, args, s) for s in (1, 2)]
    sigma_g, sigma_c = rmse(*glint) / math.sqrt(2), rmse(*cycles) / math.sqrt(2)
    cross = rmse(glint[0], cycles[0])
    bias = math.sqrt(max(cross ** 2 - sigma_g ** 2 - sigma_c ** 2, 0.0))

    def mean_flip(a, b):
        return flip.evaluate(srgb(a).astype(np.float32), srgb(b).astype(np.float32), "LDR", applyMagma=False)[1]

    flip_mean, flip_noise = mean_flip(cycles[0], glint[0]), mean_flip(cycles[0], cycles[1])
    print(f"asset {args.asset}, {args.resolution}, glint {args.spp} spp, cycles {args.cycles_spp} spp, "
          f"depth {args.max_depth}")
    print(f"rmse glint-cycles {cross:.6f}  (noise: glint {sigma_g:.6f}, cycles {sigma_c:.6f}; bias {bias:.6f})")
    print(f"flip glint-cycles {flip_mean:.5f}  (cycles seed 1 against seed 2: {flip_noise:.5f})")
    print("mean rgb glint " + " ".join(f"{v:.5f}" for v in glint[0].mean(axis=(0, 1))) + ", cycles " +
          " ".join(f"{v:.5f}" for v in cycles[0].mean(axis=(0, 1))))
    if args.save:
        out = Path(args.save)
        out.mkdir(parents=True, exist_ok=True)
        stem = Path(args.asset).stem
        write_exr(out / f"{stem}.glint.exr", glint[0])
        write_exr(out / f"{stem}.cycles.exr", cycles[0])
        side = np.concatenate([srgb(glint[0]), srgb(cycles[0])], axis=1)
        write_png(out / f"{stem}.glint_cycles.png", side)
    return 2 if flip_mean > args.flip else 0


def write_png(path, rgb):
    """An 8-bit PNG of values in [0, 1] (zlib only)."""
    import struct
    import zlib
    data = (np.clip(rgb, 0, 1) * 255 + 0.5).astype(np.uint8)
    h, w, _ = data.shape
    raw = b"".join(b"\0" + data[y].tobytes() for y in range(h))

    def chunk(kind, payload):
        return struct.pack(">I", len(payload)) + kind + payload + struct.pack(">I", zlib.crc32(kind + payload))

    Path(path).write_bytes(b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", w, h, 8, 2, 0, 0, 0)) +
                           chunk(b"IDAT", zlib.compress(raw, 9)) + chunk(b"IEND", b""))


if __name__ == "__main__":
    sys.exit(main())
