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
import struct
import subprocess
import sys
import tempfile
import zlib

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
EXPORTER = os.path.join(ROOT, "tools", "export_pov.py")


def run(cmd, what, env=None, cwd=None):
    r = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, env=env, cwd=cwd)
    if r.returncode != 0:
        sys.stderr.write(f"compare_pov: {what} failed (exit {r.returncode}): {' '.join(cmd)}\n{r.stdout}\n")
        raise SystemExit(2)
    return r.stdout


def read_exr(path):
    """A minimal scanline OpenEXR reader (NONE, ZIPS, ZIP; HALF and FLOAT channels), enough for
    glint's images. Returns (width, height, {channel: [values, row by row]})."""
    with open(path, "rb") as f:
        data = f.read()
    if data[:4] != b"\x76\x2f\x31\x01":
        raise ValueError(f"{path} is not an OpenEXR file")
    if struct.unpack_from("<I", data, 4)[0] & 0x200:
        raise ValueError(f"{path} is tiled (not supported)")
    pos, attrs = 8, {}
    while data[pos] != 0:
        end = data.index(b"\0", pos)
        name = data[pos:end].decode()
        tend = data.index(b"\0", end + 1)
        atype = data[end + 1:tend].decode()
        size = struct.unpack_from("<i", data, tend + 1)[0]
        attrs[name] = (atype, data[tend + 5:tend + 5 + size])
        pos = tend + 5 + size
    pos += 1
    channels, raw = [], attrs["channels"][1]
    p = 0
    while raw[p] != 0:
        end = raw.index(b"\0", p)
        pixel_type = struct.unpack_from("<i", raw, end + 1)[0]
        channels.append((raw[p:end].decode(), pixel_type))
        p = end + 1 + 16
    compression = attrs["compression"][1][0]
    x0, y0, x1, y1 = struct.unpack("<4i", attrs["dataWindow"][1])
    w, h = x1 - x0 + 1, y1 - y0 + 1
    lines = {0: 1, 2: 1, 3: 16}.get(compression)
    if lines is None:
        raise ValueError(f"{path}: compression {compression} not supported")
    nchunks = (h + lines - 1) // lines
    offsets = struct.unpack_from(f"<{nchunks}Q", data, pos)
    out = {name: [0.0] * (w * h) for name, _ in channels}
    for off in offsets:
        y, size = struct.unpack_from("<ii", data, off)
        block = data[off + 8:off + 8 + size]
        n_lines = min(lines, y1 + 1 - y)
        expected = n_lines * w * sum(2 if t == 1 else 4 for _, t in channels)
        if compression != 0 and size < expected:
            t = bytearray(zlib.decompress(block))
            for i in range(1, len(t)):
                t[i] = (t[i - 1] + t[i] - 128) & 0xFF
            half = (len(t) + 1) // 2
            b = bytearray(len(t))
            b[0::2] = t[:half]
            b[1::2] = t[half:]
            block = bytes(b)
        q = 0
        for line in range(n_lines):
            row = (y - y0 + line) * w
            for name, ptype in channels:
                fmt, sz = ("e", 2) if ptype == 1 else ("f", 4)
                vals = struct.unpack_from(f"<{w}{fmt}", block, q)
                out[name][row:row + w] = vals
                q += w * sz
    return w, h, out


def error_breakdown(diff_exr, outlier):
    """Share of the squared error from pixels whose largest channel difference exceeds outlier."""
    w, h, chans = read_exr(diff_exr)
    planes = [chans[c] for c in ("R", "G", "B")]
    ch = 3
    d = [v for px in zip(*planes) for v in px]
    n = w * h
    total = out_sq = 0.0
    out_px = 0
    out_max = 0.0
    for i in range(n):
        px = d[i * ch:(i + 1) * ch]
        sq = sum(v * v for v in px)
        total += sq
        if max(px) > outlier:
            out_px += 1
            out_sq += sq
            out_max = max(out_max, max(px))
    rmse_rest = ((total - out_sq) / ((n - out_px) * ch)) ** 0.5 if n > out_px else 0.0
    return n, out_px, (out_sq / total if total > 0 else 0.0), rmse_rest, out_max


def half_rmse(a_path, b_path):
    """RMSE after rounding image A to half floats: what is left beyond POV-Ray's EXR precision."""
    wa, ha, a = read_exr(a_path)
    wb, hb, b = read_exr(b_path)
    if (wa, ha) != (wb, hb):
        raise ValueError("the images differ in size")
    total = 0.0
    for c in ("R", "G", "B"):
        av = struct.unpack(f"<{len(a[c])}e", struct.pack(f"<{len(a[c])}e", *a[c]))
        total += sum((x - y) ** 2 for x, y in zip(av, b[c]))
    return (total / (3 * wa * ha)) ** 0.5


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
        except (OSError, ValueError, KeyError, struct.error, zlib.error) as e:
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
