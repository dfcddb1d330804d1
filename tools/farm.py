#!/usr/bin/env python3
"""glint farm: renders scenes as tasks on a Dask distributed cluster.

One task per scene, per tile (--tiles N) or per sample pass (--passes N). Each task runs one
`glint render` command line with one atomic output, so it is safe to run twice; tasks are
submitted with retries, and a task whose worker dies is run again elsewhere (its glint process
dies with the worker). When all parts of a scene are in, `glint merge` adds them in index order,
which gives bit for bit the image one machine renders.

  glint farm scenes/ --local 4                      # an in-process cluster on 127.0.0.1
  glint farm big.json --tiles 16 --scheduler tcp://farm-head:8786
  glint farm scenes/ --passes 4 --emit-commands     # plain command lines for any other farm

The parts are written under OUTDIR/.parts/, so workers must share OUTDIR (a network file system
on a real farm). Every path in a task is absolute, so a worker started in any folder runs it.
Every render runs with --resume: a job submitted again (after its client died, say) renders only
the parts that are missing or stale, and merges; the result is bit for bit the same.
"""
import argparse
import ctypes
import json
import os
import shlex
import signal
import subprocess
import sys
import time
from pathlib import Path

PR_SET_PDEATHSIG = 1


def end_with_parent():
    """Runs in the forked child: the kernel kills it when the worker that started it dies, so a
    re-run task never races a second, orphaned copy of itself."""
    ctypes.CDLL("libc.so.6", use_errno=True).prctl(PR_SET_PDEATHSIG, signal.SIGKILL)


def run_command(cmd, *_dependencies):
    """A Dask task: one glint command; a failure raises, so Dask retries it."""
    proc = subprocess.run(cmd, capture_output=True, text=True, preexec_fn=end_with_parent)
    if proc.returncode != 0:
        raise RuntimeError(f"{shlex.join(cmd)} failed ({proc.returncode}):\n{proc.stderr}")
    return shlex.join(cmd)


def describe_scenes(args, render_args):
    """Every scene `glint render` would render for these targets, with its output stem (relative
    to OUTDIR) and its parts, as `glint info --json` resolves them: glint finds the scenes, reads
    each film and names the part files, so nothing here re-declares how."""
    for target in map(Path, args.targets):
        if not target.exists():
            sys.exit(f"glint farm: {target}: no such scene file or folder")
    split = ["--tiles", str(args.tiles)] if args.tiles else ["--passes", str(args.passes)] if args.passes else []
    read_flags = ("--set", "--spp", "--resolution", "--seed", "--integrator", "--camera", "--plugin-path",
                  "--pov-include", "--allow-path")
    film_args = [a for i, a in enumerate(render_args)
                 if a in read_flags or (i > 0 and render_args[i - 1] in read_flags)]
    out = subprocess.run([args.glint, "info", "--json", *args.targets, "-o", "", *split, *film_args],
                         capture_output=True, text=True)
    if out.returncode != 0:
        sys.exit(f"glint farm: {out.stderr.strip() or 'glint info failed'}")
    return json.loads(out.stdout)["scenes"]


def log_args(args):
    """A task's log options: quiet on the worker's stderr unless asked, everything in the log file."""
    if args.log_file:
        return ["--log-file", str(Path(args.log_file).absolute())] + (["--verbose"] if args.verbose else [])
    return ["--verbose"] if args.verbose else ["--quiet"]


def plan(args, render_args):
    """The task list: [(key, command, [keys it waits for])], parts before their merge."""
    tasks = []
    out = Path(args.output).absolute()
    for described in describe_scenes(args, render_args):
        scene, stem = str(Path(described["scene"]).absolute()), Path(described["output_stem"])
        name = stem.as_posix()
        base = [args.glint, "render", scene, *log_args(args), "--resume", *render_args]
        # A scene that does not build renders alone, so that its error is reported as a render's.
        if (not args.tiles and not args.passes) or "error" in described:
            tasks.append((f"render:{name}", base + ["-o", str(out / stem.parent), "--format", args.format], []))
            continue
        parts_dir = out / ".parts" / stem.parent
        splits = [part["args"] for part in described["parts"]]
        files = [out / ".parts" / part["file"] for part in described["parts"]]
        keys = []
        for i, split in enumerate(splits):
            keys.append(f"part:{name}:{i}")
            tasks.append((keys[-1], base + ["-o", str(parts_dir)] + split, []))
        merge = [args.glint, "merge", *map(str, files), "-o", str(out / stem), "--format", args.format,
                 *log_args(args)]
        tasks.append((f"merge:{name}", merge, keys))
    return tasks


def run_on_dask(args, tasks):
    from dask.distributed import Client, LocalCluster, as_completed

    if args.scheduler:
        client = Client(args.scheduler)
    else:
        cluster = LocalCluster(n_workers=args.local, threads_per_worker=1, processes=True, host="127.0.0.1",
                               dashboard_address=None, scheduler_port=0, silence_logs=40)
        client = Client(cluster)
        pids = client.run(os.getpid)
        print("glint farm: local cluster on 127.0.0.1, worker pids " + " ".join(str(p) for p in pids.values()),
              flush=True)
    futures = {}
    for key, cmd, deps in tasks:
        futures[key] = client.submit(run_command, cmd, *[futures[d] for d in deps], key=f"{key}-{time.time_ns()}",
                                     retries=args.retries, pure=False)
    start, done, failed = time.monotonic(), 0, []
    names = {f.key: key for key, f in futures.items()}
    for future in as_completed(list(futures.values())):
        done += 1
        elapsed = time.monotonic() - start
        eta = elapsed / done * (len(futures) - done)
        if future.status == "error":
            failed.append((names[future.key], future.exception()))
            state = "FAILED"
        else:
            state = "done"
        if not args.quiet or state == "FAILED":
            print(f"glint farm: [{done}/{len(futures)}] {state} {names[future.key]} "
                  f"(elapsed {elapsed:.1f}s, ETA {eta:.1f}s)", flush=True)
    client.close()
    for key, err in failed:
        print(f"glint farm: error: {key}: {err}", file=sys.stderr)
    return 2 if failed else 0


def main(argv=None):
    p = argparse.ArgumentParser(prog="glint farm", description=__doc__.split("\n\n")[0])
    p.add_argument("targets", nargs="+", help="scene files or folders")
    p.add_argument("--glint", default="glint", help="the glint program the tasks run")
    p.add_argument("-o", "--output", default="out", help="output folder (default out)")
    split = p.add_mutually_exclusive_group()
    split.add_argument("--tiles", type=int, help="split each scene into N tiles of rows")
    split.add_argument("--passes", type=int, help="split each scene's samples into N passes")
    where = p.add_mutually_exclusive_group()
    where.add_argument("--local", type=int, metavar="WORKERS", help="start a local cluster of N workers")
    where.add_argument("--scheduler", metavar="ADDRESS", help="join a running cluster, e.g. tcp://host:8786")
    p.add_argument("--emit-commands", action="store_true", help="print the tasks as command lines and stop")
    p.add_argument("--retries", type=int, default=3, help="retries of a failed task (default 3)")
    p.add_argument("--format", default="exr,png", help="formats of the final images (default exr,png)")
    p.add_argument("--spp", type=int, help="passed to glint render")
    p.add_argument("--resolution", help="passed to glint render (WxH)")
    p.add_argument("--seed", type=int, help="passed to glint render")
    p.add_argument("--set", action="append", default=[], metavar="KEY=VALUE", help="passed to glint render")
    p.add_argument("--threads", type=int, help="threads per task (passed to glint render)")
    p.add_argument("--integrator", help="passed to glint render")
    p.add_argument("--camera", help="a glTF scene's camera, by index or name (passed to glint render)")
    p.add_argument("--plugin-path", action="append", default=[], metavar="DIR", help="passed to glint render")
    p.add_argument("--pov-include", action="append", default=[], metavar="DIR", help="passed to glint render")
    p.add_argument("--allow-path", action="append", default=[], metavar="DIR", help="passed to glint render")
    p.add_argument("--log-file", metavar="FILE",
                   help="every task appends its messages and progress there (made absolute for the workers)")
    level = p.add_mutually_exclusive_group()
    level.add_argument("-q", "--quiet", action="store_true", help="print failures only")
    level.add_argument("-v", "--verbose", action="store_true", help="tasks report their details too")
    args = p.parse_args(argv)
    args.glint = str(Path(args.glint).absolute()) if os.sep in args.glint else args.glint
    render_args = []
    for flag in ("spp", "resolution", "seed", "threads", "integrator", "camera"):
        if getattr(args, flag) is not None:
            render_args += [f"--{flag}", str(getattr(args, flag))]
    for assignment in args.set:
        render_args += ["--set", assignment]
    for flag in ("plugin_path", "pov_include", "allow_path"):  # folders, absolute for workers started anywhere
        for folder in getattr(args, flag):
            render_args += ["--" + flag.replace("_", "-"), str(Path(folder).absolute())]
    for flag in ("tiles", "passes"):
        if getattr(args, flag) is not None and getattr(args, flag) < 1:
            p.error(f"--{flag} needs a positive count")
    tasks = plan(args, render_args)
    if args.emit_commands:
        for key, cmd, deps in tasks:
            print(("# after the parts above\n" if deps else "") + shlex.join(cmd))
        return 0
    if not args.local and not args.scheduler:
        args.local = os.cpu_count() or 1
    return run_on_dask(args, tasks)


if __name__ == "__main__":
    sys.exit(main())
