#!/usr/bin/env python3
"""glint's benchmark: glint beside POV-Ray 3.7 on the Whitted scene, and beside raw Embree on a mesh, and
its start-up.

  python3 tools/benchmark.py [--threads N] [--quick] [--triangles N] [--json FILE]

(a) scenes/whitted.json at 640x480, without anti-aliasing (glint spp 1; POV-Ray -A) and with it
    (glint --spp 10, jittered filter samples; POV-Ray +A0.0 -J +R3, 1 + 3x3 = 10 samples a pixel),
    POV-Ray rendering the .pov twin that tools/export_pov.py writes (rows skipped when the exporter
    or povray is missing).
(b) a torus-knot mesh of about 1M triangles (tools/make_mesh.py, cached), rendered by glint
    (Whitted, max_depth 1, no reflection: one primary ray a pixel, one shadow ray a lit hit) beside
    build/bin/glint_embree_raycast, which casts the same rays with Embree alone.
(c) start-up: glint rendering an empty 8x8 scene (both default outputs, EXR and PNG) beside
    POV-Ray rendering an empty 8x8 scene: the fixed cost every render pays.

For each run: the whole process's wall time, the render phase (glint's "render Y s", POV-Ray's
Trace Time, the peer's ray-casting phase), rays/s where the ray count is known, and peak RSS
(/usr/bin/time -v, else wait4's rusage). Every command runs on the same thread count. Each figure
is the fastest of --repeat runs (after --warmup untimed ones): on a shared machine the least
disturbed run is the best estimate; the JSON also has every run and the median. A run during which
other processes took a noticeable share of the CPUs (from /proc/stat) is run again (--retries), and
--wait-idle waits for a quiet machine before each run.
"""
from __future__ import annotations

import argparse
import json
import os
import platform
import re
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

HERE = Path(__file__).resolve().parent
ROOT = HERE.parent
TIME_BIN = "/usr/bin/time"


# ----------------------------------------------------------------------------------------------
# Running and measuring one command


class RunError(RuntimeError):
    pass


WAIT_IDLE_S = 0.0  # --wait-idle
RETRIES = 0  # --retries


CLK_TCK = os.sysconf("SC_CLK_TCK") if hasattr(os, "sysconf") else 100


def cpu_sample() -> tuple[int, int] | None:
    """(all jiffies, idle jiffies) summed over the CPUs, from /proc/stat; None where unknown."""
    try:
        with open("/proc/stat") as f:
            v = [int(x) for x in f.readline().split()[1:]]
    except (OSError, ValueError):
        return None
    v = v[:8]  # user nice system idle iowait irq softirq steal (guest time is inside user)
    return sum(v), v[3] + (v[4] if len(v) > 4 else 0)


def cpu_busy(interval: float = 0.5) -> float:
    """The fraction of all CPUs busy over `interval` seconds, or 0 if unknown."""
    a = cpu_sample()
    time.sleep(interval)
    b = cpu_sample()
    if a is None or b is None:
        return 0.0
    return 1.0 - (b[1] - a[1]) / max(1, b[0] - a[0])


def wait_idle() -> None:
    """Waits up to WAIT_IDLE_S seconds for the other processes on the machine to quieten down."""
    if WAIT_IDLE_S <= 0:
        return
    deadline = time.monotonic() + WAIT_IDLE_S
    busy = cpu_busy()
    while busy > 0.15 and time.monotonic() < deadline:
        busy = cpu_busy()
    if busy > 0.15:
        print(f"benchmark: warning: the CPUs are {busy:.0%} busy with other work; timing anyway", file=sys.stderr)


def run_measured(cmd: list[str], env: dict | None = None, cwd: Path | None = None) -> dict:
    """Runs cmd to completion: wall and CPU seconds, peak RSS in KiB, exit code, stdout and stderr."""
    wait_idle()
    use_time = os.access(TIME_BIN, os.X_OK)
    with tempfile.TemporaryDirectory(prefix="glint-bench-run-") as tmp:
        out_path, err_path, time_path = (Path(tmp) / n for n in ("stdout", "stderr", "time"))
        full = [TIME_BIN, "-v", "-o", str(time_path)] + cmd if use_time else cmd
        with open(out_path, "wb") as out, open(err_path, "wb") as err:
            before = cpu_sample()
            start = time.perf_counter()
            proc = subprocess.Popen(full, stdout=out, stderr=err, stdin=subprocess.DEVNULL, env=env, cwd=cwd)
            _, status, usage = os.wait4(proc.pid, 0)
            wall = time.perf_counter() - start
            after = cpu_sample()
            proc.returncode = os.waitstatus_to_exitcode(status)
        cpu = usage.ru_utime + usage.ru_stime
        # CPU time the rest of the machine used meanwhile: what disturbed this run.
        other = None
        if before and after:
            other = max(0.0, ((after[0] - after[1]) - (before[0] - before[1])) / CLK_TCK - cpu)
        rss = usage.ru_maxrss  # KiB on Linux; /usr/bin/time's own RSS when it wraps the command
        if use_time:
            text = time_path.read_text(errors="replace")
            m = re.search(r"Maximum resident set size \(kbytes\):\s*(\d+)", text)
            if m:
                rss = int(m.group(1))
            m = re.search(r"Exit status:\s*(\d+)", text)
            if m and proc.returncode == 0:
                proc.returncode = int(m.group(1))
        return {
            "cmd": cmd,
            "rc": proc.returncode,
            "wall_s": wall,
            "cpu_s": cpu,
            "other_cpu_s": other,
            "peak_rss_kib": rss,
            "stdout": out_path.read_text(errors="replace"),
            "stderr": err_path.read_text(errors="replace"),
        }


def run_checked(cmd: list[str], what: str, **kw) -> dict:
    r = run_measured(cmd, **kw)
    if r["rc"] != 0:
        tail = "\n".join((r["stderr"] or r["stdout"]).strip().splitlines()[-15:])
        raise RunError(f"{what} failed (exit {r['rc']}): {' '.join(cmd)}\n{tail}")
    return r


def summarise(runs: list[dict]) -> dict:
    """Each timing (*_s) is the fastest of the runs (the one least disturbed by anything else on
    the machine), with the median and every run beside it; peak RSS is the largest."""
    summary = {}
    for key in runs[0]:
        values = [r[key] for r in runs]
        numeric = all(isinstance(v, (int, float)) and not isinstance(v, bool) for v in values)
        if numeric and key == "peak_rss_kib":
            summary[key] = max(values)
        elif numeric and key.endswith("_s"):
            summary[key] = min(values)
            summary[key + "_median"] = statistics.median(values)
            summary[key + "_all"] = values
        else:
            summary[key] = values[-1]
    summary["runs"] = len(runs)
    return summary


def interleaved(fns: list, repeat: int, warmup: int) -> list[dict]:
    """Runs each of fns warmup + repeat times, taking turns (A B A B ...) so that a burst of other
    work on the machine hits both sides of a comparison alike; one summary per fn."""
    for _ in range(warmup):
        for fn in fns:
            fn()
    runs: list[list[dict]] = [[] for _ in fns]
    for _ in range(repeat):
        for i, fn in enumerate(fns):
            runs[i].append(undisturbed(fn))
    return [summarise(r) for r in runs]


def undisturbed(fn) -> dict:
    """fn(), run again (up to RETRIES times) while other processes took a noticeable share of the
    CPUs during it; the last try counts whatever happened."""
    for attempt in range(RETRIES + 1):
        r = fn()
        other = r.get("other_cpu_s")
        budget = max(0.03, 0.05 * r["wall_s"] * (os.cpu_count() or 1))
        if other is None or other <= budget:
            break
        if attempt < RETRIES:
            print(f"benchmark: another process used {other:.2f} CPU-s during a {r['wall_s']:.2f} s run; again",
                  file=sys.stderr)
    r["retries"] = attempt
    return r


# ----------------------------------------------------------------------------------------------
# The three programs

GLINT_SUMMARY = re.compile(r"load ([0-9.]+)s, render ([0-9.]+)s")


def glint_run(glint: Path, scene: Path, outdir: Path, threads: int, spp: int, resolution: str | None) -> dict:
    cmd = [str(glint), "render", str(scene), "-o", str(outdir), "--threads", str(threads), "--spp", str(spp),
           "--format", "exr"]
    if resolution:
        cmd += ["--resolution", resolution]
    r = run_checked(cmd, "glint")
    m = GLINT_SUMMARY.search(r["stderr"])
    if not m:
        raise RunError(f"glint printed no 'load X s, render Y s' summary:\n{r['stderr'][-2000:]}")
    return {"wall_s": r["wall_s"], "cpu_s": r["cpu_s"], "other_cpu_s": r["other_cpu_s"], "load_s": float(m.group(1)), "render_s": float(m.group(2)),
            "peak_rss_kib": r["peak_rss_kib"]}


POV_TIME = r"{}:\s+\d+ hours\s+\d+ minutes\s+\d+ seconds \(([0-9.]+) seconds\)"


def povray_run(povray: str, pov: Path, outdir: Path, threads: int, width: int, height: int, aa: bool,
               home: Path) -> dict:
    out = outdir / (pov.stem + ("_aa" if aa else "") + ".exr")
    cmd = [povray, f"+I{pov}", f"+O{out}", "+Fe", f"+W{width}", f"+H{height}", "-D", f"+WT{threads}"]
    cmd += ["+A0.0", "-J", "+R3"] if aa else ["-A"]
    env = dict(os.environ, HOME=str(home))
    r = run_checked(cmd, "povray", env=env, cwd=pov.parent)
    text = r["stderr"] + r["stdout"]
    trace = re.search(POV_TIME.format("Trace Time"), text)
    parse = re.search(POV_TIME.format("Parse Time"), text)
    rays = re.search(r"Rays:\s+(\d+)", text)
    shadow = re.search(r"Shadow Ray Tests:\s+(\d+)", text)
    result = {"wall_s": r["wall_s"], "cpu_s": r["cpu_s"], "other_cpu_s": r["other_cpu_s"], "load_s": float(parse.group(1)) if parse else None,
              "render_s": float(trace.group(1)) if trace else None, "peak_rss_kib": r["peak_rss_kib"],
              "rays": None}
    if rays and shadow:
        # POV-Ray's own statistics: camera, reflected and refracted rays, plus shadow ray tests.
        result["rays"] = int(rays.group(1)) + int(shadow.group(1))
    return result


EMPTY_SCENE = {"camera": {"type": "pinhole", "position": [0, 0, 5], "look_at": [0, 0, 0]},
               "film": {"width": 8, "height": 8}, "shapes": [], "lights": []}
EMPTY_POV = "camera { location <0, 0, -5> look_at <0, 0, 0> }\n"


def startup_glint_run(glint: Path, scene: Path, outdir: Path, threads: int) -> dict:
    r = run_checked([str(glint), "render", str(scene), "-o", str(outdir), "--threads", str(threads)], "glint")
    return {"wall_s": r["wall_s"], "cpu_s": r["cpu_s"], "other_cpu_s": r["other_cpu_s"], "load_s": None,
            "render_s": None, "peak_rss_kib": r["peak_rss_kib"]}


def peer_run(peer: Path, scene: Path, threads: int) -> dict:
    r = run_checked([str(peer), str(scene), "--threads", str(threads)], "glint_embree_raycast")
    j = json.loads(r["stdout"].strip().splitlines()[-1])
    return {"wall_s": r["wall_s"], "cpu_s": r["cpu_s"], "other_cpu_s": r["other_cpu_s"],
            "load_s": j["load_s"] + j["build_s"], "build_s": j["build_s"],
            "render_s": j["cast_s"], "peak_rss_kib": r["peak_rss_kib"], "rays": j["rays"],
            "primary_rays": j["primary_rays"], "shadow_rays": j["shadow_rays"], "hits": j["hits"],
            "triangles": j["triangles"], "internal_wall_s": j["wall_s"]}


# ----------------------------------------------------------------------------------------------
# Output


def fmt(v, spec: str) -> str:
    return "-" if v is None else format(v, spec)


def ratio(a, b):
    return a / b if a is not None and b not in (None, 0) else None


def print_table(rows: list[dict]) -> None:
    head = ["case", "renderer", "wall s", "cpu s", "load s", "render s", "rays", "Mrays/s", "peak MiB"]
    lines = []
    for r in rows:
        rate = ratio(r.get("rays"), r.get("render_s"))
        lines.append([r["case"], r["renderer"], fmt(r.get("wall_s"), ".3f"), fmt(r.get("cpu_s"), ".3f"),
                      fmt(r.get("load_s"), ".3f"),
                      fmt(r.get("render_s"), ".3f"), fmt(r.get("rays"), ",d"),
                      fmt(rate / 1e6 if rate else None, ".2f"),
                      fmt(r["peak_rss_kib"] / 1024 if r.get("peak_rss_kib") else None, ".1f")])
    widths = [max(len(x) for x in col) for col in zip(head, *lines)]
    align = lambda cells: "  ".join(c.ljust(w) if i < 2 else c.rjust(w)  # noqa: E731
                                    for i, (c, w) in enumerate(zip(cells, widths)))
    print(align(head))
    print("  ".join("-" * w for w in widths))
    for line in lines:
        print(align(line))


def print_ratios(ratios: list[dict]) -> None:
    if not ratios:
        return
    print()
    width = max(len(r["what"]) for r in ratios)
    for r in ratios:
        target = ""
        if r.get("target"):
            verdict = "n/a" if r["value"] is None else ("met" if r["met"] else "MISSED")
            target = f"   target {r['target']}: {verdict}"
        print(f"{r['what'].ljust(width)}  {fmt(r['value'], '.3f')}{target}")


# ----------------------------------------------------------------------------------------------


def git_state() -> dict:
    """The commit the benchmarked tree is at, and whether it had uncommitted changes."""
    try:
        head = subprocess.run(["git", "-C", str(ROOT), "rev-parse", "HEAD"], capture_output=True, text=True,
                              timeout=10).stdout.strip()
        dirty = subprocess.run(["git", "-C", str(ROOT), "status", "--porcelain", "--untracked-files=no"],
                               capture_output=True, text=True, timeout=10).stdout.strip()
        return {"commit": head or None, "uncommitted_changes": bool(dirty)}
    except (OSError, subprocess.SubprocessError):
        return {"commit": None, "uncommitted_changes": None}


def find_build(build: Path) -> tuple[Path, Path]:
    glint = build / "bin" / "glint"
    peer = build / "bin" / "glint_embree_raycast"
    if not os.access(glint, os.X_OK):
        sys.exit(f"benchmark: {glint} is missing: build glint first (cmake --build {build})")
    return glint, peer


def ensure_mesh(cache: Path, triangles: int, resolution: str) -> Path:
    cache.mkdir(parents=True, exist_ok=True)
    glb = cache / f"knot_{triangles}.glb"
    scene = cache / f"knot_{triangles}_{resolution}.json"
    generator = HERE / "make_mesh.py"
    stale = lambda p: not p.exists() or p.stat().st_mtime < generator.stat().st_mtime  # noqa: E731
    if stale(glb) or stale(scene):
        print(f"benchmark: generating {glb.name} ({triangles} triangles) in {cache}", file=sys.stderr)
        run_checked([sys.executable, str(generator), "--triangles", str(triangles), "-o", str(glb),
                     "--scene", str(scene), "--resolution", resolution], "make_mesh.py")
    return scene


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                 formatter_class=argparse.RawDescriptionHelpFormatter, epilog=__doc__.split("\n\n", 1)[1])
    ap.add_argument("--threads", type=int, default=os.cpu_count() or 1, help="threads for every program (default: all cores)")
    ap.add_argument("--quick", action="store_true", help="small sizes, one run each: a smoke test")
    ap.add_argument("--triangles", type=int, help="mesh size (default 1000000; --quick 20000)")
    ap.add_argument("--mesh-resolution", help="mesh scene film WxH (default 1600x1200; --quick 320x240)")
    ap.add_argument("--resolution", help="Whitted scene film WxH (default 640x480; --quick 160x120)")
    ap.add_argument("--aa-spp", type=int, default=10,
                    help="glint's samples a pixel with AA (default 10, POV-Ray's +A0.0 +R3 count)")
    ap.add_argument("--repeat", type=int, help="timed runs of each command; the fastest is shown (default 5; --quick 1)")
    ap.add_argument("--warmup", type=int, help="untimed runs first (default 1; --quick 0)")
    ap.add_argument("--build", type=Path, default=ROOT / "build", help="glint's build folder (default: build/)")
    ap.add_argument("--peer", type=Path, help="the raw-Embree peer (default: BUILD/bin/glint_embree_raycast)")
    ap.add_argument("--cache", type=Path, help="where the generated mesh is kept (default ~/.cache/glint-bench)")
    ap.add_argument("--povray", default=shutil.which("povray"), help="the povray program (default: on PATH)")
    ap.add_argument("--wait-idle", type=float, default=0.0, metavar="SECONDS",
                    help="before each run, wait up to this long for the CPUs to be idle (a shared machine)")
    ap.add_argument("--retries", type=int, default=3,
                    help="run a timing again, up to this many times, when other processes disturbed it (default 3)")
    ap.add_argument("--only", choices=["whitted", "mesh", "startup"], help="run one part only")
    ap.add_argument("--json", type=Path, help="also write the results here as JSON")
    args = ap.parse_args(argv)

    global WAIT_IDLE_S, RETRIES
    WAIT_IDLE_S = args.wait_idle
    RETRIES = max(0, args.retries)
    quick = args.quick
    threads = max(1, args.threads)
    triangles = args.triangles or (20_000 if quick else 1_000_000)
    mesh_res = args.mesh_resolution or ("320x240" if quick else "1600x1200")
    whitted_res = args.resolution or ("160x120" if quick else "640x480")
    repeat = args.repeat or (1 if quick else 5)
    warmup = args.warmup if args.warmup is not None else (0 if quick else 1)
    cache = args.cache or Path(os.environ.get("XDG_CACHE_HOME", Path.home() / ".cache")) / "glint-bench"
    w, h = (int(x) for x in whitted_res.lower().split("x"))
    glint, peer = find_build(args.build.resolve())
    if args.peer:
        peer = args.peer.resolve()

    load = os.getloadavg()[0]
    print(f"benchmark: {threads} threads, {platform.processor() or platform.machine()}, {os.cpu_count()} cores, "
          f"load average {load:.2f}; fastest of {repeat} run(s) after {warmup} warm-up", file=sys.stderr)
    if load > 0.5 * (os.cpu_count() or 1):
        print("benchmark: warning: the machine is busy; timings will be noisy", file=sys.stderr)

    rows: list[dict] = []
    ratios: list[dict] = []
    notes: list[str] = []

    def note(msg: str) -> None:
        notes.append(msg)
        print(f"benchmark: {msg}", file=sys.stderr)

    with tempfile.TemporaryDirectory(prefix="glint-bench-") as tmp_name:
        tmp = Path(tmp_name)
        home = tmp / "home"
        home.mkdir()
        (tmp / "pov").mkdir()

        # (a) Whitted: glint beside POV-Ray.
        if args.only in (None, "whitted"):
            scene = ROOT / "scenes" / "whitted.json"
            pov = None
            exporter = HERE / "export_pov.py"
            if not exporter.exists():
                note(f"skipping the POV-Ray rows: {exporter.relative_to(ROOT)} does not exist yet")
            elif not args.povray:
                note("skipping the POV-Ray rows: povray is not installed (tools/setup.sh installs it)")
            else:
                pov = tmp / "whitted.pov"
                try:
                    run_checked([sys.executable, str(exporter), str(scene), "-o", str(pov)], "export_pov.py")
                except RunError as e:
                    note(f"skipping the POV-Ray rows: {e}")
                    pov = None
            for aa in (False, True):
                spp = args.aa_spp if aa else 1
                case = f"whitted {w}x{h} " + (f"AA ({spp} spp)" if aa else "no AA")
                run_glint = lambda: glint_run(glint, scene, tmp / "glint", threads, spp, whitted_res)  # noqa: E731
                run_pov = lambda: povray_run(args.povray, pov, tmp / "pov", threads, w, h, aa, home)  # noqa: E731
                p = None
                if pov is None:
                    (g,) = interleaved([run_glint], repeat, warmup)
                else:
                    try:
                        g, p = interleaved([run_glint, run_pov], repeat, warmup)
                    except RunError as e:
                        if "povray failed" not in str(e):
                            raise
                        note(f"POV-Ray failed: {e}")
                        (g,) = interleaved([run_glint], repeat, warmup)
                rows.append(dict(g, case=case, renderer="glint", rays=None))
                if p is None:
                    continue
                label = "POV-Ray " + ("+A0.0 -J +R3" if aa else "-A")
                rows.append(dict(p, case=case, renderer=label))
                ratios.append({"what": f"{case}: glint/POV-Ray wall", "value": ratio(g["wall_s"], p["wall_s"]),
                               "target": "<= 0.25"})
                ratios.append({"what": f"{case}: glint/POV-Ray render", "value": ratio(g["render_s"], p["render_s"])})
                ratios.append({"what": f"{case}: glint/POV-Ray peak RSS",
                               "value": ratio(g["peak_rss_kib"], p["peak_rss_kib"])})

        # (b) The mesh: glint beside raw Embree.
        if args.only in (None, "mesh"):
            scene = ensure_mesh(cache, triangles, mesh_res)
            case = f"mesh {triangles // 1000}k tris {mesh_res}"
            run_glint = lambda: glint_run(glint, scene, tmp / "glint", threads, 1, None)  # noqa: E731
            p = None
            if not os.access(peer, os.X_OK):
                note(f"skipping the raw-Embree row: {peer} is missing "
                     f"(cmake --build {args.build} --target glint_embree_raycast)")
                (g,) = interleaved([run_glint], repeat, warmup)
            else:
                g, p = interleaved([run_glint, lambda: peer_run(peer, scene, threads)], repeat, warmup)
            g_rays = p["primary_rays"] + p["shadow_rays"] if p else None  # the same rays, counted by the peer
            rows.append(dict(g, case=case, renderer="glint", rays=g_rays))
            if p:
                rows.append(dict(p, case=case, renderer="raw Embree"))
                g_rate, p_rate = ratio(g_rays, g["render_s"]), ratio(p["rays"], p["render_s"])
                ratios.append({"what": f"{case}: glint/raw-Embree rays/s", "value": ratio(g_rate, p_rate),
                               "target": ">= 0.70"})
                ratios.append({"what": f"{case}: glint/raw-Embree wall", "value": ratio(g["wall_s"], p["wall_s"])})
                ratios.append({"what": f"{case}: glint/raw-Embree load+build",
                               "value": ratio(g["load_s"], p["load_s"])})
                ratios.append({"what": f"{case}: glint/raw-Embree peak RSS",
                               "value": ratio(g["peak_rss_kib"], p["peak_rss_kib"])})

        # (c) Start-up: the whole process for an empty 8x8 scene.
        if args.only in (None, "startup"):
            case = "start-up (empty 8x8 scene)"
            scene = tmp / "empty.json"
            scene.write_text(json.dumps(EMPTY_SCENE))
            pov = tmp / "pov" / "empty.pov"
            pov.write_text(EMPTY_POV)
            fns = [lambda: startup_glint_run(glint, scene, tmp / "glint-empty", threads)]
            if args.povray:
                fns.append(lambda: povray_run(args.povray, pov, tmp / "pov", threads, 8, 8, False, home))
            results = interleaved(fns, repeat, warmup)
            g = results[0]
            rows.append(dict(g, case=case, renderer="glint", rays=None))
            ratios.append({"what": f"{case}: glint wall ms", "value": 1000 * g["wall_s"], "target": "<= 50"})
            ratios.append({"what": f"{case}: glint peak RSS MiB", "value": g["peak_rss_kib"] / 1024, "target": "<= 40"})
            if len(results) > 1:
                p = results[1]
                rows.append(dict(p, case=case, renderer="POV-Ray -A"))
                ratios.append({"what": f"{case}: glint/POV-Ray wall", "value": ratio(g["wall_s"], p["wall_s"])})
                ratios.append({"what": f"{case}: glint/POV-Ray peak RSS",
                               "value": ratio(g["peak_rss_kib"], p["peak_rss_kib"])})

    for r in ratios:
        if r.get("target") and r["value"] is not None:
            op, bound = r["target"].split()
            r["met"] = r["value"] <= float(bound) if op == "<=" else r["value"] >= float(bound)

    print()
    print_table(rows)
    print_ratios(ratios)
    if notes:
        print()
        for n in notes:
            print(f"note: {n.splitlines()[0]}")
    if quick:
        print("\n--quick: glint prints its phase times to 0.01 s, so these render times and ratios are a smoke test only.")
    print("\nwall: the whole process; cpu: its user + system seconds; render: glint's render phase, POV-Ray's"
          "\nTrace Time, raw Embree's ray casting. rays: for the mesh, the peer's count of the rays both cast"
          "\n(primary + shadow); POV-Ray's are its own statistics (Rays + Shadow Ray Tests). Mrays/s = rays / render s.")

    if args.json:
        doc = {
            "command": [sys.executable, *sys.argv] if argv is None else ["benchmark.py", *argv],
            "config": {"threads": threads, "quick": quick, "triangles": triangles, "mesh_resolution": mesh_res,
                       "whitted_resolution": whitted_res, "aa_spp": args.aa_spp, "repeat": repeat, "warmup": warmup,
                       "wait_idle_s": WAIT_IDLE_S, "retries": RETRIES},
            "machine": {"cores": os.cpu_count(), "load_average": os.getloadavg(), "platform": platform.platform()},
            "source": git_state(),
            "rows": [{**r, "rays_per_s": ratio(r.get("rays"), r.get("render_s"))} for r in rows],
            "ratios": ratios,
            "notes": notes,
        }
        args.json.parent.mkdir(parents=True, exist_ok=True)
        args.json.write_text(json.dumps(doc, indent=2) + "\n")
        print(f"benchmark: wrote {args.json}", file=sys.stderr)
    return 0


if __name__ == "__main__":
    try:
        sys.exit(main())
    except RunError as e:
        sys.exit(f"benchmark: {e}")
