#!/usr/bin/env python3
"""Corpus runner for POV-Ray's bundled example scenes: which glint imports, which it refuses (and
for what feature), how close its renders come to POV-Ray's, and how long each takes.

    python3 tools/pov_corpus.py [--scenes /usr/share/doc/povray/examples] [--list FILE]
        [-o out/pov_corpus] [--width 160 --height 120] [--glint build/bin/glint] [--povray povray]
        [--cache DIR] [--timeout 120] [--jobs 1] [--all-references]
    python3 tools/pov_corpus.py --check THRESHOLDS.json [the options above]

For every .pov scene under --scenes (sorted; only those in --list, one path relative to --scenes
a line, if given):
  1. glint: `glint render SCENE --format exr --resolution WxH --quiet`, cwd the scene's folder.
     `imported` (exit 0), `refused` (exit 2, "FILE:LINE: FEATURE is not supported yet": the
     feature and FILE:LINE are kept) or `failed` (anything else: another error, a timeout, a crash,
     NaN/Inf samples; the first line of the error is kept). Lenient drops ("dropped" warnings)
     are noted; there should be none, as --pov-lenient is not passed. The time is the wall time
     of the glint process (import and render, default thread count).
  2. POV-Ray, for imported scenes (every scene with --all-references): `povray +ISCENE
     +OCACHE/REL.WxH.exr +Fe +WW +HH -D -A +WT1 -P -V -GS -GR -GD` (frame 0 of an animation),
     cwd the scene's folder, with a private HOME holding a copy of /etc/povray/3.7/povray.conf.
     The EXR and its time (wall time of the process: parse and trace, one thread) are cached;
     CACHE/REL.WxH.json records the scene file's mtime they were made from. A failure or a
     timeout is noted as `pov_failed`.
  3. Gamma: POV-Ray's EXR is linear light, but with `assumed_gamma G` (G != 1) POV-Ray computes
     on gamma-encoded values and its EXR holds value^G; a scene for POV-Ray < 3.7 without
     assumed_gamma has its values taken as sRGB-encoded (EXR = sRGB decoding of the value, not
     value^2.2: measured on a flat ambient-only plane, 0.04 -> 0.0031). glint reads the colours
     as linear and says so in a warning ("assumed_gamma G:", "without assumed_gamma"); for those
     scenes glint's image is mapped the same way before comparing (note `gamma G` / `gamma sRGB`).
  4. Metrics: RMSE in linear light from `glint compare GLINT.exr POV.exr`; mean FLIP
     (flip_evaluator, LDR, 67 pixels per degree) on sRGB PNGs of both.

Route for gamma and PNGs: there is no OpenEXR or OpenImageIO binding nor an EXR tool here, and
glint has no conversion command, so this script reads and writes EXR itself with numpy (scanline
files, uncompressed, ZIPS or ZIP, half or float channels: what glint and POV-Ray write). The
gamma-mapped glint image is written as an uncompressed float EXR for `glint compare`. Both PNGs
(glint's after the gamma mapping) are encoded here the same way, clamp and sRGB curve, so FLIP
and the thumbnails see the two images through one display transform.

Writes into -o: corpus.csv (one row per scene), report.md (counts, the refusal histogram, the
imported scenes' metrics and times), report.html (glint | POV-Ray thumbnails, from images/),
glint/ (glint's EXRs). --check THRESHOLDS.json runs the scenes named in the file, a JSON object
{"REL.pov": {"rmse": MAX, "flip": MAX}} (either key optional), and exits 1 listing every scene
not imported or over a threshold (0 when none is).
"""
import argparse
import concurrent.futures
import csv
import html
import json
import os
import re
import shutil
import struct
import subprocess
import sys
import tempfile
import time
import zlib
from collections import Counter
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
from exr import read_exr, write_exr  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]
FIELDS = ["scene", "status", "feature", "where", "glint_s", "povray_s", "rmse", "flip", "notes"]
FLIP_GOOD = 0.05
POV_CONF = Path("/etc/povray/3.7/povray.conf")


# --- reading glint's messages -------------------------------------------------------------------

def parse_refusal(message):
    """(feature, "FILE:LINE") from glint's "FILE:LINE: FEATURE is (are) not supported yet", else None."""
    m = re.search(r"([^:\s][^:]*:\d+): (.+?) (?:is|are) not supported yet", message)
    return (m.group(2), m.group(1)) if m else None


def scene_gamma(stderr):
    """How POV-Ray encodes this scene's values, from glint's warnings: G for assumed_gamma G,
    "sRGB" for a legacy scene without assumed_gamma, None for linear."""
    m = re.search(r"assumed_gamma ([0-9.eE+-]+):", stderr)
    if m:
        return float(m.group(1))
    return "sRGB" if "without assumed_gamma" in stderr else None


def first_error_line(stderr, fallback):
    """The first line that says "error" (without glint's "glint: error: "), else the first line."""
    lines = [line.strip() for line in stderr.splitlines() if line.strip()]
    errors = [line for line in lines if "error" in line.lower()]
    return re.sub(r"^glint: error: ", "", (errors or lines or [fallback])[0])


def glint_failure(out):
    """Why a glint run that neither rendered cleanly nor refused failed."""
    if out.returncode < 0:
        return f"glint crashed (signal {-out.returncode})"
    nan = [line for line in out.stderr.splitlines() if "NaN/Inf" in line]
    if out.returncode == 0 and nan:
        return nan[0]
    return first_error_line(out.stderr, f"glint exit {out.returncode}")


def short_path(where, scenes):
    """FILE:LINE with FILE relative to the scenes folder when it lies inside."""
    prefix = str(scenes).rstrip("/") + "/"
    return where[len(prefix):] if where.startswith(prefix) else where


# --- images -------------------------------------------------------------------------------------

def to_pov_encoding(rgb, gamma):
    """Linear values as POV-Ray's EXR holds a scene of this gamma (see scene_gamma)."""
    v = np.maximum(rgb, 0)
    if gamma == "sRGB":
        return np.where(v <= 0.04045, v / 12.92, ((v + 0.055) / 1.055) ** 2.4).astype(np.float32)
    return (v ** gamma).astype(np.float32)


def write_png(path, rgb):
    """Linear rgb as an 8-bit sRGB PNG (clamped)."""
    v = np.clip(np.nan_to_num(rgb), 0, 1)
    encoded = np.where(v <= 0.0031308, 12.92 * v, 1.055 * v ** (1 / 2.4) - 0.055)
    pixels = np.round(encoded * 255).astype(np.uint8)
    h, w, _ = pixels.shape
    def chunk(kind, body):
        return struct.pack(">I", len(body)) + kind + body + struct.pack(">I", zlib.crc32(kind + body))
    rows = b"".join(b"\0" + pixels[y].tobytes() for y in range(h))
    Path(path).write_bytes(b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", w, h, 8, 2, 0, 0, 0))
                           + chunk(b"IDAT", zlib.compress(rows)) + chunk(b"IEND", b""))


def rmse(glint, a, b):
    out = subprocess.run([str(glint), "compare", str(a), str(b)], capture_output=True, text=True)
    m = re.search(r"^rmse (\S+)", out.stdout, re.M)
    if not m:
        raise RuntimeError(f"glint compare: {first_error_line(out.stderr, 'no rmse')}")
    return float(m.group(1))


def flip_mean(reference_png, test_png):
    import flip_evaluator as flip
    _, mean, _ = flip.evaluate(str(reference_png), str(test_png), "LDR", applyMagma=False)
    return float(mean)


# --- the two renderers --------------------------------------------------------------------------

def timed(cmd, cwd, timeout, env=None):
    """(CompletedProcess or None on timeout, wall seconds)."""
    start = time.perf_counter()
    try:
        out = subprocess.run([str(c) for c in cmd], cwd=cwd, env=env, capture_output=True, text=True,
                             errors="replace", timeout=timeout, stdin=subprocess.DEVNULL)
    except subprocess.TimeoutExpired:
        out = None
    return out, time.perf_counter() - start


def run_glint(args, scene, rel):
    """Renders with glint; returns (the row so far, glint's EXR, the scene's gamma (see
    scene_gamma)), the EXR and gamma None unless imported."""
    out_dir = args.out / "glint" / rel.parent
    cmd = [args.glint, "render", scene, "-o", out_dir, "--format", "exr",
           "--resolution", f"{args.width}x{args.height}", "--quiet"]
    out, seconds = timed(cmd, scene.parent, args.timeout)
    row = {"scene": str(rel), "glint_s": seconds, "notes": []}
    if out is None:
        return dict(row, status="failed", notes=[f"glint timed out after {args.timeout:g} s"]), None, None
    drops = sum("warning" in line and "dropped" in line for line in out.stderr.splitlines())
    if drops:
        row["notes"].append(f"lenient drops: {drops}")
    refusal = parse_refusal(first_error_line(out.stderr, ""))
    if out.returncode == 2 and refusal:
        feature, where = refusal
        return dict(row, status="refused", feature=feature, where=short_path(where, args.scenes)), None, None
    exr = out_dir / f"{scene.stem}.exr"
    if out.returncode != 0 and "LeakSanitizer has encountered a fatal error" in out.stderr and exr.exists():
        # The sanitizer build's leak checker can crash at exit after the image is written (its
        # tracer on a bogus dynamic-TLS entry, tools/test.sh says more): the image stands.
        row["notes"].append("LeakSanitizer's own crash at exit")
    elif out.returncode != 0 or "NaN/Inf" in out.stderr:
        row["notes"].append(short_path(glint_failure(out), args.scenes))
        return dict(row, status="failed"), None, None
    return dict(row, status="imported"), exr, scene_gamma(out.stderr)


class PovFailed(Exception):
    """POV-Ray gave no reference image."""


def povray_home(work):
    """A private HOME with the system's povray.conf, so no user configuration is read."""
    conf = work / "home" / ".povray" / "3.7" / "povray.conf"
    conf.parent.mkdir(parents=True, exist_ok=True)
    if POV_CONF.exists():
        shutil.copy(POV_CONF, conf)
    else:
        conf.touch()
    return work / "home"


def povray_reference(args, scene, rel, home):
    """(reference EXR, POV-Ray seconds), from the cache when the scene file has not changed;
    raises PovFailed when POV-Ray fails."""
    size = f"{args.width}x{args.height}"
    exr = args.cache / rel.parent / f"{rel.stem}.{size}.exr"
    stamp = exr.with_suffix(".json")
    mtime = scene.stat().st_mtime
    if exr.exists() and stamp.exists():
        cached = json.loads(stamp.read_text())
        if cached.get("mtime") == mtime:
            return exr, cached["seconds"]
    exr.parent.mkdir(parents=True, exist_ok=True)
    exr.unlink(missing_ok=True)
    cmd = [args.povray, f"+I{scene.name}", f"+O{exr}", "+Fe", f"+W{args.width}", f"+H{args.height}",
           "-D", "-A", "+WT1", "-P", "-V", "-GS", "-GR", "-GD"]
    out, seconds = timed(cmd, scene.parent, args.timeout, env=dict(os.environ, HOME=str(home)))
    if out is None:
        raise PovFailed(f"timed out after {args.timeout:g} s")
    if out.returncode != 0 or not exr.exists():
        raise PovFailed(first_error_line(out.stderr, f"exit {out.returncode}, no image"))
    stamp.write_text(json.dumps({"scene": str(rel), "size": size, "mtime": mtime, "seconds": seconds}))
    return exr, seconds


def image_name(rel):
    return str(rel.with_suffix("")).replace("/", "__")


def compare(args, rel, glint_exr, pov_exr, gamma, row):
    """Fills the row's rmse and flip, and writes both thumbnails into images/."""
    glint_rgb = read_exr(glint_exr)
    if gamma is not None:
        glint_rgb = to_pov_encoding(glint_rgb, gamma)
        glint_exr = glint_exr.with_suffix(".gamma.exr")
        write_exr(glint_exr, glint_rgb)
        row["notes"].append(f"gamma {gamma}")
    row["rmse"] = rmse(args.glint, glint_exr, pov_exr)
    images = args.out / "images"
    images.mkdir(parents=True, exist_ok=True)
    glint_png, pov_png = images / f"{image_name(rel)}.glint.png", images / f"{image_name(rel)}.povray.png"
    write_png(glint_png, glint_rgb)
    write_png(pov_png, read_exr(pov_exr))
    row["flip"] = flip_mean(pov_png, glint_png)


def run_scene(args, rel, home):
    scene = args.scenes / rel
    row, glint_exr, gamma = run_glint(args, scene, rel)
    if row["status"] == "imported" or args.all_references:
        try:
            pov_exr, row["povray_s"] = povray_reference(args, scene, rel, home)
        except PovFailed as e:
            row["notes"].append(f"pov_failed: {e}")
            return row
        if glint_exr:
            try:
                compare(args, rel, glint_exr, pov_exr, gamma, row)
            except (RuntimeError, ValueError) as e:
                row["notes"].append(f"compare failed: {e}")
    return row


def summary_line(row):
    parts = [f"{row['status']:8}", row["scene"]]
    if row.get("feature"):
        parts.append(f"[{row['feature']} at {row['where']}]")
    for key in ("rmse", "flip"):
        if row.get(key) is not None:
            parts.append(f"{key} {row[key]:.4g}")
    if row.get("glint_s") is not None:
        parts.append(f"glint {row['glint_s']:.2f}s")
    if row.get("povray_s") is not None:
        parts.append(f"povray {row['povray_s']:.2f}s")
    parts += row.get("notes", [])
    return "  ".join(parts)


# --- reports ------------------------------------------------------------------------------------

def refusal_histogram(rows):
    """[(feature, number of scenes)], most frequent first, then by name."""
    counts = Counter(r["feature"] for r in rows if r["status"] == "refused")
    return sorted(counts.items(), key=lambda kv: (-kv[1], kv[0]))


def cell(value):
    if value is None:
        return ""
    if isinstance(value, float):
        return f"{value:.4g}"
    if isinstance(value, list):
        return "; ".join(value)
    return str(value)


def write_csv(rows, path):
    with open(path, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(FIELDS)
        for r in rows:
            w.writerow([cell(r.get(k)) for k in FIELDS])


def time_totals(rows):
    """(glint seconds, POV-Ray seconds, scenes) over the imported scenes both rendered."""
    both = [r for r in rows if r["status"] == "imported" and r.get("povray_s") is not None]
    return sum(r["glint_s"] for r in both), sum(r["povray_s"] for r in both), len(both)


def markdown(rows, size):
    counts = Counter(r["status"] for r in rows)
    imported = [r for r in rows if r["status"] == "imported"]
    good = sum(1 for r in imported if r.get("flip") is not None and r["flip"] <= FLIP_GOOD)
    no_reference = sum(1 for r in imported if any(n.startswith("pov_failed") for n in r["notes"]))
    md = [f"# glint on POV-Ray's example scenes ({size})", "",
          f"{len(rows)} scenes: {counts['imported']} imported, {counts['refused']} refused, "
          f"{counts['failed']} failed. POV-Ray failed on {no_reference} of the imported scenes.", "",
          f"Imported with mean FLIP <= {FLIP_GOOD:g}: {good} of {len(imported)}.", ""]
    glint_s, pov_s, n = time_totals(rows)
    if n:
        md += [f"Time over the {n} imported scenes POV-Ray rendered: glint {glint_s:.2f} s (import + render, "
               f"default threads), POV-Ray {pov_s:.2f} s (parse + trace, one thread): "
               f"glint/POV-Ray {glint_s / pov_s:.3g}.", ""]
    md += ["## Refusals", "", "| feature | scenes |", "|---|---|"]
    md += [f"| {md_escape(f)} | {k} |" for f, k in refusal_histogram(rows)] or ["| (none) | 0 |"]
    md += ["", "## Imported", "", "| scene | glint s | POV-Ray s | rmse | flip | notes |", "|---|---|---|---|---|---|"]
    md += [f"| {r['scene']} | {cell(r['glint_s'])} | {cell(r.get('povray_s'))} | {cell(r.get('rmse'))} | "
           f"{cell(r.get('flip'))} | {md_escape(cell(r['notes']))} |" for r in imported]
    failed = [r for r in rows if r["status"] == "failed"]
    if failed:
        md += ["", "## Failed", "", "| scene | error |", "|---|---|"]
        md += [f"| {r['scene']} | {md_escape(cell(r['notes']))} |" for r in failed]
    return "\n".join(md) + "\n"


def md_escape(text):
    return text.replace("|", "\\|")


def report_html(rows, size):
    items = []
    for r in rows:
        if r["status"] != "imported" or r.get("flip") is None:
            continue
        name = html.escape(image_name(Path(r["scene"])))
        items.append(f"<tr><td>{html.escape(r['scene'])}<br>rmse {cell(r['rmse'])}, flip {cell(r['flip'])}"
                     f"<br>{html.escape(cell(r['notes']))}</td>"
                     f"<td><img src=\"images/{name}.glint.png\"></td>"
                     f"<td><img src=\"images/{name}.povray.png\"></td></tr>")
    return ("<!doctype html>\n<html><head><meta charset=\"utf-8\"><title>glint vs POV-Ray</title>"
            "<style>td{vertical-align:top;padding:4px;font-family:sans-serif}</style></head><body>\n"
            f"<h1>glint vs POV-Ray ({size})</h1>\n<table>\n<tr><th>scene</th><th>glint</th><th>POV-Ray</th></tr>\n"
            + "\n".join(items) + "\n</table>\n</body></html>\n")


def threshold_failures(rows, thresholds):
    """Every scene of the thresholds not imported or over one of its limits, with why."""
    by_scene = {r["scene"]: r for r in rows}
    failures = []
    for scene, limits in thresholds.items():
        r = by_scene.get(scene)
        if r is None or r["status"] != "imported":
            failures.append(f"{scene}: {r['status'] if r else 'not run'}")
            continue
        for key, limit in limits.items():
            value = r.get(key)
            if value is None:
                failures.append(f"{scene}: no {key}")
            elif value > limit:
                failures.append(f"{scene}: {key} {value:.4g} > {limit:g}")
    return failures


# --- main ---------------------------------------------------------------------------------------

def scene_list(args, thresholds):
    if thresholds is not None:
        return [Path(s) for s in sorted(thresholds)]
    if args.list:
        return sorted(Path(line.strip()) for line in Path(args.list).read_text().splitlines() if line.strip())
    return sorted(p.relative_to(args.scenes) for p in args.scenes.rglob("*.pov"))


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--scenes", type=Path, default=Path("/usr/share/doc/povray/examples"))
    ap.add_argument("--list", help="only these scenes: one path relative to --scenes a line")
    ap.add_argument("-o", "--out", type=Path, default=Path("out/pov_corpus"))
    ap.add_argument("--width", type=int, default=160)
    ap.add_argument("--height", type=int, default=120)
    ap.add_argument("--glint", type=Path, default=Path(os.environ.get("GLINT", ROOT / "build" / "bin" / "glint")))
    ap.add_argument("--povray", default="povray")
    ap.add_argument("--cache", type=Path, help="POV-Ray's reference EXRs (default OUT/povray-cache)")
    ap.add_argument("--timeout", type=float, default=120, help="seconds per render, for each renderer")
    ap.add_argument("--jobs", type=int, default=1, help="scenes at once (times are only comparable with 1)")
    ap.add_argument("--all-references", action="store_true", help="render POV-Ray's image of every scene")
    ap.add_argument("--check", help="THRESHOLDS.json: exit 1 if a scene in it is not imported or over a threshold")
    args = ap.parse_args(argv)
    args.scenes, args.out, args.glint = args.scenes.resolve(), args.out.resolve(), args.glint.resolve()
    args.cache = (args.cache or args.out / "povray-cache").resolve()
    thresholds = json.loads(Path(args.check).read_text()) if args.check else None

    args.out.mkdir(parents=True, exist_ok=True)
    with tempfile.TemporaryDirectory(prefix="pov_corpus.") as work:
        home = povray_home(Path(work))
        with concurrent.futures.ThreadPoolExecutor(max_workers=args.jobs) as pool:
            rows = []
            for row in pool.map(lambda rel: run_scene(args, rel, home), scene_list(args, thresholds)):
                print(summary_line(row), flush=True)
                rows.append(row)

    size = f"{args.width}x{args.height}"
    write_csv(rows, args.out / "corpus.csv")
    (args.out / "report.md").write_text(markdown(rows, size))
    (args.out / "report.html").write_text(report_html(rows, size))
    print(f"wrote {args.out / 'corpus.csv'}, report.md, report.html")
    if thresholds is None:
        return 0
    failures = threshold_failures(rows, thresholds)
    for f in failures:
        print(f"FAIL {f}")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
