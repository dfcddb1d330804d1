#!/usr/bin/env python3
"""Cross-check with an independent renderer: renders a scene with glint's path integrator and with
Mitsuba 3 (variant scalar_rgb, its path tracer, the same depth; tools/export_mitsuba.py), twice
each with different seeds, and prints RMSE in linear light, mean FLIP on the sRGB pair, and the
noise each renderer has, so that a difference can be told from noise:

  rmse(glint, mitsuba)^2 = sigma_glint^2 + sigma_mitsuba^2 + bias^2,

with sigma the per-image noise measured from the two seeds (rmse(seed 1, seed 2) / sqrt 2).

    python3 tools/compare_mitsuba.py tests/mitsuba/scenes/cross_check.json [--spp 256] [--threshold 0.01]

Exits 2 when the bias (the RMSE left once both noises are taken out) exceeds --threshold, and 77
(ctest's skip code) when mitsuba is not installed.
"""
import argparse
import json
import math
import os
import subprocess
import sys
import tempfile
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parent
sys.path.insert(0, str(ROOT))
from image_metrics import rmse, srgb  # noqa: E402

SKIP = 77


def read_exr(mi, path):
    bitmap = mi.Bitmap(str(path)).convert(mi.Bitmap.PixelFormat.RGB, mi.Struct.Type.Float32, srgb_gamma=False)
    return np.array(bitmap, dtype=np.float64)


def render_glint(glint, scene, out, spp, resolution, seed, max_depth):
    settings = json.dumps({"type": "path", "max_depth": max_depth})
    cmd = [glint, "render", scene, "-o", out, "--spp", str(spp), "--resolution", resolution, "--seed", str(seed),
           "--set", "integrator=" + settings, "--set", "film.filter=\"box\"", "--format", "exr", "--quiet"]
    done = subprocess.run([str(c) for c in cmd], capture_output=True, text=True)
    if done.returncode != 0:
        sys.exit(f"glint failed: {done.stderr}")
    return Path(out) / (Path(scene).stem + ".exr")


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("scene")
    ap.add_argument("--glint", default=os.environ.get("GLINT", str(ROOT.parent / "build" / "bin" / "glint")))
    ap.add_argument("--spp", type=int, default=256)
    ap.add_argument("--resolution", default="160x120")
    ap.add_argument("--max-depth", type=int, default=8, help="glint's (scattering events); Mitsuba gets one more")
    ap.add_argument("--threshold", type=float, default=0.01, help="largest bias allowed (linear RMSE)")
    ap.add_argument("--save", help="folder for both renders as EXR")
    args = ap.parse_args()
    try:
        import mitsuba as mi
    except ImportError:
        print("mitsuba is not installed (pip install -r tools/requirements-mitsuba.txt): skipped")
        return SKIP
    try:
        import flip_evaluator as flip
    except ImportError:
        print("flip-evaluator is not installed (pip install -r tools/requirements.txt): skipped")
        return SKIP
    from export_mitsuba import export

    mi.set_variant("scalar_rgb")
    width, height = (int(v) for v in args.resolution.split("x"))
    with tempfile.TemporaryDirectory(prefix="glint-mitsuba-") as work:
        description = export(args.scene, work, args.max_depth, args.spp, mi, args.glint)
        description["sensor"]["film"]["width"], description["sensor"]["film"]["height"] = width, height
        scene = mi.load_dict(description)
        mitsuba = [np.array(mi.render(scene, spp=args.spp, seed=seed), dtype=np.float64) for seed in (1, 2)]
        glint = [read_exr(mi, render_glint(args.glint, args.scene, Path(work) / f"g{seed}", args.spp,
                                           args.resolution, seed, args.max_depth)) for seed in (1, 2)]
        if args.save:
            Path(args.save).mkdir(parents=True, exist_ok=True)
            mi.util.write_bitmap(str(Path(args.save) / "mitsuba.exr"), mitsuba[0].astype(np.float32))
            mi.util.write_bitmap(str(Path(args.save) / "glint.exr"), glint[0].astype(np.float32))

    sigma_g = rmse(*glint) / math.sqrt(2)
    sigma_m = rmse(*mitsuba) / math.sqrt(2)
    cross = rmse(glint[0], mitsuba[0])
    bias = math.sqrt(max(cross ** 2 - sigma_g ** 2 - sigma_m ** 2, 0.0))
    _, flip_mean, _ = flip.evaluate(srgb(mitsuba[0]).astype(np.float32), srgb(glint[0]).astype(np.float32), "LDR",
                                    applyMagma=False)
    _, flip_noise, _ = flip.evaluate(srgb(mitsuba[0]).astype(np.float32), srgb(mitsuba[1]).astype(np.float32), "LDR",
                                     applyMagma=False)
    mean_g, mean_m = glint[0].mean(axis=(0, 1)), mitsuba[0].mean(axis=(0, 1))
    print(f"scene {args.scene}, {args.resolution}, {args.spp} spp, glint max_depth {args.max_depth}")
    print(f"rmse glint-mitsuba {cross:.6f}  (noise: glint {sigma_g:.6f}, mitsuba {sigma_m:.6f}; bias {bias:.6f})")
    print(f"flip glint-mitsuba {flip_mean:.5f}  (mitsuba seed 1 against seed 2: {flip_noise:.5f})")
    print("mean rgb glint " + " ".join(f"{v:.5f}" for v in mean_g) + ", mitsuba " +
          " ".join(f"{v:.5f}" for v in mean_m))
    if bias > args.threshold:
        print(f"bias {bias:.6f} exceeds {args.threshold}")
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main())
