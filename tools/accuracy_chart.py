#!/usr/bin/env python3
"""Speed against accuracy: renders a scene with each applicable integrator at a ladder of sample
(and photon) counts, times each render (wall time of the glint process), measures its error
against a reference and draws error against time on log-log axes.

    python3 tools/accuracy_chart.py scenes/soft_shadow.json -o docs/charts/

Errors: RMSE in linear light (`glint compare` on the EXR pair) and mean FLIP (flip-evaluator, on
the sRGB PNG pair, 67 pixels per degree). The reference is the path integrator at --reference-spp
(the light tracer with --reference-photons for scenes with caustics, which path tracing cannot
find from point lights), or POV-Ray's render of the scene's tools/export_pov.py twin with --pov-reference (then FLIP only:
POV-Ray writes no linear image). Writes
NAME.csv (one row per render) and NAME.png (RMSE and FLIP against seconds, one curve per
integrator) into the output folder.
"""
import argparse
import csv
import json
import os
import re
import shutil
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def run(cmd, **kw):
    out = subprocess.run([str(c) for c in cmd], capture_output=True, text=True, **kw)
    if out.returncode != 0:
        sys.exit(f"accuracy_chart: {' '.join(map(str, cmd))} failed:\n{out.stderr}")
    return out


def scene_signature(glint, scene):
    """The scene's light-transport signature as glint reads it: {"paths": "E S* D S+ L", "features": [...]}."""
    info = json.loads(run([glint, "info", "--json", scene]).stdout)["scenes"][0]
    if "error" in info:
        sys.exit(f"accuracy_chart: {info['error']}")
    return info["signature"]


def integrators_to_chart(glint, features):
    """The integrators that declare their coverage, cheapest first (as auto orders them), less any
    that renders nothing here that a cheaper one does not. Diffuse interreflection counts as part
    of every scene (the path-traced reference has it, whether or not the scene asks for it)."""
    plugins = json.loads(run([glint, "plugins", "--json"]).stdout)["plugins"]
    found = sorted((p for p in plugins if p["kind"] == "integrator" and "coverage" in p),
                   key=lambda p: p["coverage"]["cost"])
    present = set(features) | {"interreflection"}
    chosen, seen = [], []
    for p in found:
        covers = set(p["coverage"]["transport"]) & present
        if covers not in seen:
            chosen.append(p["name"])
            seen.append(covers)
    return chosen


def render(glint, scene, out_dir, integrator, spp, resolution, seed, photons=None, max_depth=None, passes=None):
    """Renders once; returns (exr, png, wall seconds). The scene's own integrator settings are kept
    when it names this integrator (a light tracer's gather radius, say)."""
    written = json.loads(Path(scene).read_text()).get("integrator", {})
    settings = dict(written) if written.get("type") == integrator else {"type": integrator}
    if max_depth:
        settings["max_depth"] = written.get("max_depth", max_depth)
    if photons:
        settings["photons"] = photons
    if passes:
        settings["passes"] = passes
    out_dir.mkdir(parents=True, exist_ok=True)
    cmd = [glint, "render", scene, "-o", out_dir, "--spp", spp, "--resolution", resolution, "--seed", seed,
           "--set", "integrator=" + json.dumps(settings), "--format", "exr,png", "--quiet"]
    start = time.perf_counter()
    run(cmd)
    seconds = time.perf_counter() - start
    stem = Path(scene).stem
    return out_dir / f"{stem}.exr", out_dir / f"{stem}.png", seconds


def rmse(glint, a, b):
    out = subprocess.run([str(glint), "compare", str(a), str(b)], capture_output=True, text=True)
    m = re.search(r"^rmse (\S+)", out.stdout, re.M)
    if not m:
        sys.exit(f"accuracy_chart: glint compare {a} {b}: {out.stdout}{out.stderr}")
    return float(m.group(1))


def flip_error(reference_png, test_png):
    import flip_evaluator as flip
    _, mean, _ = flip.evaluate(str(reference_png), str(test_png), "LDR", applyMagma=False)
    return float(mean)


def pov_reference(scene, resolution, work):
    """POV-Ray's render of the scene's twin, as EXR and PNG through glint (see tests/pov)."""
    povray = shutil.which("povray")
    if not povray:
        sys.exit("accuracy_chart: --pov-reference needs povray (tools/setup.sh installs it)")
    w, h = resolution.split("x")
    pov = work / "reference.pov"
    run([sys.executable, ROOT / "tools" / "export_pov.py", scene, "-o", pov])
    png = work / "reference" / (Path(scene).stem + ".png")
    png.parent.mkdir(parents=True, exist_ok=True)
    run([povray, f"+I{pov}", f"+O{png}", f"+W{w}", f"+H{h}", "+FN16", "-D", "+A0.0", "-GA"])
    return None, png


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("scene")
    ap.add_argument("-o", "--out", default="docs/charts", help="folder for NAME.csv and NAME.png")
    ap.add_argument("--glint", default=os.environ.get("GLINT", str(ROOT / "build" / "bin" / "glint")))
    ap.add_argument("--resolution", default="160x120")
    ap.add_argument("--spp", default="1,4,16,64,256", help="sample counts of the ladder")
    ap.add_argument("--photons", default="12500,50000,200000,800000",
                    help="photon counts of light_tracer's ladder (its spp rises with them, from --spp)")
    ap.add_argument("--reference-spp", type=int, default=2048)
    ap.add_argument("--reference-photons", type=int, default=4000000,
                    help="for scenes with caustics: light_tracer's photons in the reference")
    ap.add_argument("--pov-reference", action="store_true", help="POV-Ray's render as the reference")
    ap.add_argument("--integrators", help="comma-separated; default: those registered, light_tracer only "
                                          "for scenes with caustics")
    ap.add_argument("--max-depth", type=int, default=8)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--work", help="keep the renders here (default: a temporary folder)")
    args = ap.parse_args()

    glint = Path(args.glint)
    scene = Path(args.scene)
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    work = Path(args.work) if args.work else Path(tempfile.mkdtemp(prefix="glint-accuracy-"))
    signature = scene_signature(glint, scene)
    if args.integrators:
        integrators = args.integrators.split(",")
    else:
        integrators = integrators_to_chart(glint, signature["features"])
    print(f"{scene}: signature {signature['paths']}; integrators {', '.join(integrators)}", flush=True)

    if args.pov_reference:
        ref_exr, ref_png = pov_reference(scene, args.resolution, work)
    else:
        # Path tracing cannot find L S+ D paths from a point light through a delta surface (no
        # direction sampled at the floor reaches the point), so caustic scenes take as reference
        # the light tracer with many photons: biased by its kernel, a bias that shrinks with them.
        caustics = "caustics" in signature["features"]
        integrator = "light_tracer" if caustics else "path"
        spp = min(args.reference_spp, 64) if caustics else args.reference_spp
        ref_exr, ref_png, seconds = render(glint, scene, work / "reference", integrator, spp,
                                           args.resolution, args.seed + 1000, max_depth=args.max_depth,
                                           photons=args.reference_photons if caustics else None,
                                           passes=4 if caustics else None)
        args.reference_name = f"{integrator} at {spp} spp" + (
            f", 4 passes of {args.reference_photons // 1000}k photons" if caustics else "")
        print(f"reference: {args.reference_name}, {seconds:.1f} s", flush=True)

    spp_ladder = [int(s) for s in args.spp.split(",")]
    photon_ladder = [int(p) for p in args.photons.split(",")]
    rows = []
    for integrator in integrators:
        if integrator == "light_tracer":
            rungs = [(spp_ladder[min(i, len(spp_ladder) - 1)], p) for i, p in enumerate(photon_ladder)]
        elif integrator == "whitted":
            rungs = [(s, None) for s in spp_ladder[:3]]  # deterministic per pixel: more samples only antialias
        else:
            rungs = [(s, None) for s in spp_ladder]
        for spp, photons in rungs:
            folder = work / f"{integrator}-{spp}-{photons or 0}"
            exr, png, seconds = render(glint, scene, folder, integrator, spp, args.resolution, args.seed,
                                       photons=photons, max_depth=args.max_depth)
            row = {"scene": scene.stem, "integrator": integrator, "spp": spp, "photons": photons or "",
                   "seconds": round(seconds, 3),
                   "rmse": rmse(glint, ref_exr, exr) if ref_exr else "",
                   "flip": round(flip_error(ref_png, png), 5)}
            rows.append(row)
            print(", ".join(f"{k} {v}" for k, v in row.items()), flush=True)

    csv_path = out / f"{scene.stem}.csv"
    with open(csv_path, "w", newline="") as f:
        writer = csv.DictWriter(f, fieldnames=list(rows[0].keys()))
        writer.writeheader()
        writer.writerows(rows)
    chart(rows, out / f"{scene.stem}.png", f"{scene.stem}: {signature['paths']}", args)
    print(f"wrote {csv_path} and {out / (scene.stem + '.png')}")
    if not args.work:
        shutil.rmtree(work, ignore_errors=True)


def chart(rows, path, title, args):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    metrics = [m for m in ("rmse", "flip") if any(r[m] != "" for r in rows)]
    fig, axes = plt.subplots(1, len(metrics), figsize=(5.2 * len(metrics), 4.2), squeeze=False)
    reference = "POV-Ray" if args.pov_reference else args.reference_name
    for ax, metric in zip(axes[0], metrics):
        for integrator in dict.fromkeys(r["integrator"] for r in rows):
            points = [r for r in rows if r["integrator"] == integrator and r[metric] != "" and float(r[metric]) > 0]
            if not points:
                continue
            ax.plot([r["seconds"] for r in points], [float(r[metric]) for r in points], marker="o", label=integrator)
            for r in points:
                label = str(r["spp"]) + (f"/{r['photons'] // 1000}k" if r["photons"] else "")
                ax.annotate(label, (r["seconds"], float(r[metric])), fontsize=7, xytext=(3, 3),
                            textcoords="offset points")
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_xlabel("wall time (s)")
        ax.set_ylabel({"rmse": "RMSE (linear)", "flip": "mean FLIP"}[metric])
        ax.grid(True, which="both", alpha=0.3)
        ax.legend()
    fig.suptitle(f"{title}\nreference: {reference}, {args.resolution}", fontsize=9)
    fig.tight_layout()
    fig.savefig(path, dpi=110)


if __name__ == "__main__":
    main()
