"""Runs glint on every broken input in this folder and checks the exact error each must give.

Each case is NAME.json or NAME.pov (a scene, rendered) or images/NAME.png|.exr (an image, read by
`glint info`), with NAME.err beside it: the lines that must appear after "glint: error: " (or
"glint info: "), in order ({here} and {root} stand for this folder and the project's). NAME.args
adds command-line arguments. Every case must exit with status 2 and never crash. Prints "N passed, M failed"."""
import os
import subprocess
import sys
import tempfile
from pathlib import Path

HERE = Path(__file__).resolve().parent
GLINT = os.environ.get("GLINT", str(HERE.parents[1] / "build" / "bin" / "glint"))
BAD_PLUGINS = os.environ.get("GLINT_BAD_PLUGINS", str(HERE.parents[1] / "build" / "tests" / "unit" / "bad_plugins"))


def substitute(text):
    # {here}: this folder, {root}: the project's, as glint resolves them (messages about files a
    # scene may not read name absolute paths).
    return text.replace("{bad_plugins}", BAD_PLUGINS).replace("{here}", str(HERE)).replace("{root}", str(HERE.parents[1]))


def run_case(case: Path, out_dir: str):
    err = case.with_suffix(".err")
    if not err.is_file():
        return f"{case.name}: no .err file with the expected message"
    expected = [substitute(line) for line in err.read_text().splitlines() if line.strip()]
    args_file = case.with_suffix(".args")
    extra = substitute(args_file.read_text()).split() if args_file.is_file() else []
    rel = str(case.relative_to(HERE))
    if case.suffix in (".json", ".pov"):
        cmd, prefix = [GLINT, "render", rel, "-o", out_dir, "--quiet", *extra], "glint: error: "
    else:
        cmd, prefix = [GLINT, "info", rel, *extra], "glint info: "
    proc = subprocess.run(cmd, cwd=HERE, capture_output=True, text=True, errors="replace", timeout=600)  # a hang guard only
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
    cases = sorted(HERE.glob("*.json")) + sorted(HERE.glob("*.pov")) + sorted(p for p in (HERE / "images").iterdir() if p.suffix in (".png", ".exr"))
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
    return 1 if failures or written else 0


if __name__ == "__main__":
    sys.exit(main())
