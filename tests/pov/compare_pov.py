#!/usr/bin/env python3
"""Render a glint scene with glint and, through tools/export_pov.py, with POV-Ray 3.7, and compare.

    python3 tests/pov/compare_pov.py --glint build/bin/glint --scene scenes/whitted.json \
        --threshold 0.002 [--resolution 160x120] [--keep DIR]

Both renders are linear EXR at the same resolution; glint samples pixel centres (--spp 1) unless
told otherwise, as POV-Ray does without anti-aliasing. POV-Ray runs with the deterministic reference
options of docs/povray_model.md section 10 (+Fe -A -D), one thread. The RMSE (linear light, over all
pixels and RGB channels) comes from `glint compare`; the script exits 1 when it exceeds the
threshold, 2 when something could not be run. It also prints how much of the squared error
comes from a few strongly differing pixels (typically silhouettes).
"""

from __future__ import annotations

import argparse
import os
import shutil
import subprocess
import sys
import tempfile

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
EXPORTER = os.path.join(ROOT, "tools", "export_pov.py")
sys.path.insert(0, os.path.join(ROOT, "tools"))
from exr import read_exr  # noqa: E402


def run(cmd, what, env=None, cwd=None):
    r = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, env=env, cwd=cwd)
    if r.returncode != 0:
        sys.stderr.write(f"compare_pov: {what} failed (exit {r.returncode}): {' '.join(cmd)}\n{r.stdout}\n")
        raise SystemExit(2)
    return r.stdout


def error_breakdown(diff_exr, outlier):
    """Share of the squared error from pixels whose largest channel difference exceeds outlier."""
    d = np.abs(read_exr(diff_exr).astype(np.float64)).reshape(-1, 3)
    sq = (d * d).sum(axis=1)
    out = d.max(axis=1) > outlier
    n, out_px, total, out_sq = len(d), int(out.sum()), sq.sum(), sq[out].sum()
    rmse_rest = ((total - out_sq) / ((n - out_px) * 3)) ** 0.5 if n > out_px else 0.0
    return n, out_px, (out_sq / total if total > 0 else 0.0), rmse_rest, float(d.max(axis=1)[out].max()) if out_px else 0.0


def half_rmse(a_path, b_path):
    """RMSE after rounding image A to half floats: what is left beyond POV-Ray's EXR precision."""
    a, b = read_exr(a_path), read_exr(b_path)
    if a.shape != b.shape:
        raise ValueError("the images differ in size")
    return float(np.sqrt(np.mean((a.astype(np.float16).astype(np.float64) - b.astype(np.float64)) ** 2)))


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--glint", required=True, help="glint binary")
    ap.add_argument("--scene", required=True, help="glint scene (.json)")
    ap.add_argument("--threshold", type=float, required=True, help="largest acceptable RMSE (linear)")
    ap.add_argument("--resolution", default="160x120", help="WxH (default 160x120)")
    ap.add_argument("--keep", help="keep the .pov, both EXRs and the difference image in this folder")
    ap.add_argument("--spp", type=int, default=1,
                    help="glint samples per pixel (default 1: pixel centres, as POV-Ray without "
                         "anti-aliasing); raise it for thin_lens scenes, whose twin uses stochastic focal blur")
    ap.add_argument("--povray", default="povray", help="POV-Ray 3.7 binary (default: povray)")
    ap.add_argument("--outlier", type=float, default=0.05,
                    help="a pixel differing by more than this in some channel counts as an outlier "
                         "in the breakdown (default 0.05)")
    args = ap.parse_args(argv)

    try:
        w_s, h_s = args.resolution.lower().split("x")
        width, height = int(w_s), int(h_s)
        assert width > 0 and height > 0
    except (ValueError, AssertionError):
        ap.error("--resolution takes WxH, e.g. 160x120")
    if shutil.which(args.povray) is None:
        sys.stderr.write(f"compare_pov: POV-Ray not found ({args.povray})\n")
        return 2

    work = tempfile.mkdtemp(prefix="compare_pov.")
    try:
        out = os.path.abspath(args.keep) if args.keep else work
        os.makedirs(out, exist_ok=True)
        stem = os.path.splitext(os.path.basename(args.scene))[0]
        glint_dir = os.path.join(work, "glint")
        glint_exr = os.path.join(out, f"{stem}.glint.exr")
        pov_file = os.path.join(out, f"{stem}.pov")
        pov_exr = os.path.join(out, f"{stem}.povray.exr")
        diff_exr = os.path.join(work if not args.keep else out, f"{stem}.diff.exr")

        print(f"scene {args.scene} at {width}x{height}, threshold {args.threshold:g}", flush=True)

        # 1. glint
        run([args.glint, "render", args.scene, "-o", glint_dir, "--resolution", f"{width}x{height}",
             "--format", "exr", "--quiet", "--spp", str(args.spp)], "glint render")
        shutil.move(os.path.join(glint_dir, f"{stem}.exr"), glint_exr)

        # 2. export and POV-Ray (a private HOME: no user configuration file, no warning about it)
        log = run([sys.executable, EXPORTER, args.scene, "-o", pov_file, "--width", str(width), "--height",
                   str(height), "--glint", args.glint], "export_pov")
        for line in log.splitlines():
            if "warning" in line.lower():
                print(line)
        home = os.path.join(work, "home")
        conf_dir = os.path.join(home, ".povray", "3.7")
        os.makedirs(conf_dir, exist_ok=True)
        system_conf = "/etc/povray/3.7/povray.conf"
        if os.path.exists(system_conf):
            shutil.copy(system_conf, os.path.join(conf_dir, "povray.conf"))
        else:
            open(os.path.join(conf_dir, "povray.conf"), "w").close()
        env = dict(os.environ, HOME=home)
        log = run([args.povray, f"+I{pov_file}", f"+O{pov_exr}", "+Fe", f"+W{width}", f"+H{height}",
                   "-D", "-A", "+WT1", "-P", "-V", "-GS", "-GR", "-GD"], "povray", env=env, cwd=out)
        for line in log.splitlines():
            if "warning" in line.lower() or line.startswith("Possible"):
                print(f"povray: {line}")
        if not os.path.exists(pov_exr):
            sys.stderr.write(f"compare_pov: povray wrote no {pov_exr}\n")
            return 2

        # 3. compare
        r = subprocess.run([args.glint, "compare", glint_exr, pov_exr, "--threshold", str(args.threshold),
                            "--diff", diff_exr], stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
        sys.stdout.write(r.stdout)
        if r.returncode not in (0, 2) or "rmse" not in r.stdout:
            sys.stderr.write(f"compare_pov: glint compare failed (exit {r.returncode})\n")
            return 2
        try:
            n, out_px, share, rest, out_max = error_breakdown(diff_exr, args.outlier)
            print(f"outliers (> {args.outlier:g}): {out_px} of {n} pixels ({100.0 * out_px / n:.3g}%), "
                  f"{100.0 * share:.1f}% of the squared error, largest {out_max:.4g}; "
                  f"rmse of the others {rest:.6g}")
            print(f"half_rmse {half_rmse(glint_exr, pov_exr):.6g} (glint rounded to half floats, as POV-Ray writes EXR)")
        except (OSError, ValueError, KeyError) as e:
            print(f"(no error breakdown: {e})")
        if args.keep:
            print(f"kept in {out}")
        if r.returncode != 0:
            print("FAIL")
            return 1
        print("PASS")
        return 0
    finally:
        shutil.rmtree(work, ignore_errors=True)


if __name__ == "__main__":
    sys.exit(main())
