"""Runs glint on every broken input in this folder and checks the exact error each must give.

Each case is NAME.json, NAME.pov or NAME.gltf (a scene, rendered) or images/NAME.png|.exr (an image, read by
`glint info`), with NAME.err beside it: the lines that must appear after "glint: error: " (or
"glint info: "), in order ({here} and {root} stand for this folder and the project's). NAME.args
adds command-line arguments. Every case must exit with status 2 and never crash. Prints "N passed, M failed"."""
import os
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

HERE = Path(__file__).resolve().parent
GLINT = os.environ.get("GLINT", str(HERE.parents[1] / "build" / "bin" / "glint"))
BAD_PLUGINS = os.environ.get("GLINT_BAD_PLUGINS", str(HERE.parents[1] / "build" / "tests" / "unit" / "bad_plugins"))


# Images inside glTF files are written here (docs/gltf.md), so that messages naming them are the same
# on every machine.
GLTF_IMAGE_CACHE = Path(tempfile.mkdtemp(prefix="glint-bad-gltf-images-"))


def substitute(text):
    # {here}: this folder, {root}: the project's, as glint resolves them (messages about files a
    # scene may not read name absolute paths); {gltf_images}: the cache above.
    return (text.replace("{bad_plugins}", BAD_PLUGINS).replace("{here}", str(HERE)).replace("{root}", str(HERE.parents[1]))
            .replace("{gltf_images}", str(GLTF_IMAGE_CACHE)))


def run_case(case: Path, out_dir: str):
    err = case.with_suffix(".err")
    if not err.is_file():
        return f"{case.name}: no .err file with the expected message"
    expected = [substitute(line) for line in err.read_text().splitlines() if line.strip()]
    args_file = case.with_suffix(".args")
    extra = substitute(args_file.read_text()).split() if args_file.is_file() else []
    rel = str(case.relative_to(HERE))
    if case.suffix in (".json", ".pov", ".gltf"):
        cmd, prefix = [GLINT, "render", rel, "-o", out_dir, "--quiet", *extra], "glint: error: "
    else:
        cmd, prefix = [GLINT, "info", rel, *extra], "glint info: "
    env = dict(os.environ, GLINT_GLTF_IMAGE_CACHE=str(GLTF_IMAGE_CACHE))
    proc = subprocess.run(cmd, cwd=HERE, capture_output=True, text=True, errors="replace", timeout=600, env=env)  # a hang guard only
    if proc.returncode < 0:
        return f"{case.name}: crashed with signal {-proc.returncode}"
    if proc.returncode != 2:
        return f"{case.name}: exit status {proc.returncode}, expected 2"
    lines = proc.stderr.splitlines()
    try:
        start = lines.index(prefix + expected[0])
    except ValueError:
        return f"{case.name}: expected\n    {prefix}{expected[0]}\n  got\n    " + "\n    ".join(lines)
    if lines[start + 1 : start + len(expected)] != expected[1:]:
        return f"{case.name}: the lines after the error differ:\n    " + "\n    ".join(lines[start:])
    return None


def main():
    cases = [p for pattern in ("*.json", "*.pov", "*.gltf") for p in sorted(HERE.glob(pattern))]
    cases += sorted(p for p in (HERE / "images").iterdir() if p.suffix in (".png", ".exr"))
    failures = []
    with tempfile.TemporaryDirectory(prefix="glint-bad-") as out_dir:
        for case in cases:
            problem = run_case(case, out_dir)
            if problem:
                failures.append(problem)
        written = [p for p in Path(out_dir).rglob("*") if p.is_file()]
    for f in failures:
        print("FAIL", f)
    if written:
        print("FAIL: broken scenes left files behind:", written)
    print(f"{len(cases) - len(failures)} passed, {len(failures)} failed")
    shutil.rmtree(GLTF_IMAGE_CACHE, ignore_errors=True)
    return 1 if failures or written else 0


if __name__ == "__main__":
    sys.exit(main())
