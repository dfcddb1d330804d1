"""Past one machine: tiles and sample passes that merge bit for bit, merge's refusals, resumable
batches, and `glint farm` on a local Dask cluster with a worker killed mid-run."""
import json
import os
import re
import shutil
import signal
import subprocess
import tempfile
import time
import unittest
from pathlib import Path

GLINT = os.environ.get("GLINT", "glint")
SOURCE_DIR = os.environ.get("GLINT_SOURCE_DIR", str(Path(__file__).resolve().parents[2]))


def glint(*args, **kw):
    return subprocess.run([GLINT, *map(str, args)], capture_output=True, text=True, timeout=300, **kw)


def scene(spp=6, width=64, height=40, x=0.0):
    return {
        "film": {"width": width, "height": height, "spp": spp, "aov_depth": True, "aov_normal": True,
                 "aov_albedo": True},
        "camera": {"type": "thin_lens", "position": [0, 1.2, 4], "look_at": [0, 0.5, 0], "aperture_radius": 0.1},
        "materials": {"a": {"type": "phong", "color": [0.8, 0.3, 0.1], "reflection": 0.3, "phong": 0.5},
                      "g": {"type": "glass", "ior": 1.5, "absorption": 0.2}},
        "shapes": [{"type": "sphere", "center": [x - 0.6, 0.5, 0], "radius": 0.5, "material": "a"},
                   {"type": "sphere", "center": [x + 0.6, 0.5, 0.3], "radius": 0.5, "material": "g"},
                   {"type": "mesh", "material": "a", "positions": [-9, 0, -9, 9, 0, -9, 9, 0, 9, -9, 0, 9],
                    "indices": [0, 2, 1, 0, 3, 2]}],
        "lights": [{"type": "point", "position": [2, 4, 3]}],
    }


def identical(test, a, b):
    out = glint("compare", a, b)
    test.assertEqual(out.returncode, 0, out.stderr)
    test.assertIn("values_differing 0\n", out.stdout, f"{a} and {b} differ:\n{out.stdout}")
    test.assertIn("channels 10\n", out.stdout)


class TempDir(unittest.TestCase):
    def setUp(self):
        self.dir = Path(tempfile.mkdtemp(prefix="glint-farm-"))

    def tearDown(self):
        shutil.rmtree(self.dir, ignore_errors=True)

    def write(self, name, content):
        path = self.dir / name
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text(json.dumps(content))
        return path


class BitExact(TempDir):
    def test_whole_tiles_and_passes_give_the_same_floats(self):
        s = self.write("s.json", scene(spp=7))
        self.assertEqual(glint("render", s, "-o", self.dir / "whole", "--format", "exr", "--threads", "1").returncode, 0)
        tiles = []
        for i in range(4):
            out = glint("render", s, "-o", self.dir / "parts", "--tile", f"{i}/4", "--threads", "2")
            self.assertEqual(out.returncode, 0, out.stderr)
            tiles.append(self.dir / "parts" / f"s.tile-{i}-of-4.exr")
        passes = []
        for a, b in [(0, 2), (2, 5), (5, 7)]:
            self.assertEqual(glint("render", s, "-o", self.dir / "parts", "--spp-range", f"{a}:{b}").returncode, 0)
            passes.append(self.dir / "parts" / f"s.spp-{a}-{b}.exr")
        self.assertEqual(glint("merge", *tiles, "-o", self.dir / "tiles.exr").returncode, 0)
        self.assertEqual(glint("merge", *reversed(passes), "-o", self.dir / "passes.exr").returncode, 0)
        identical(self, self.dir / "whole" / "s.exr", self.dir / "tiles.exr")
        identical(self, self.dir / "whole" / "s.exr", self.dir / "passes.exr")

    def test_tile_and_pass_options_are_checked(self):
        s = self.write("s.json", scene(spp=4, height=3))
        out = glint("render", s, "--tile", "0/5", "-o", self.dir)
        self.assertEqual(out.returncode, 2)
        self.assertIn("the film has 3 rows: it splits into 1 to 3 tiles, not 5", out.stderr)
        out = glint("render", s, "--spp-range", "2:9", "-o", self.dir)
        self.assertIn("--spp-range 2:9 goes past the scene's 4 samples per pixel", out.stderr)
        out = glint("render", s, "--tile", "4/4", "-o", self.dir)
        self.assertEqual(out.returncode, 1)
        self.assertIn('--tile needs an integer in [0, 3], not "4"', out.stderr)


class MergeRefusals(TempDir):
    def setUp(self):
        super().setUp()
        a, b = self.write("a.json", scene(spp=2)), self.write("b.json", scene(spp=2, x=0.2))
        for i in range(3):
            glint("render", a, "-o", self.dir / "p", "--tile", f"{i}/3")
        glint("render", b, "-o", self.dir / "p", "--tile", "1/3")
        glint("render", a, "-o", self.dir / "p", "--spp-range", "0:1")
        self.t = [self.dir / "p" / f"a.tile-{i}-of-3.exr" for i in range(3)]

    def refuse(self, parts, message):
        out = glint("merge", *parts, "-o", self.dir / "m.exr")
        self.assertEqual(out.returncode, 2)
        self.assertEqual(out.stderr.strip(), "glint merge: " + message)
        self.assertFalse((self.dir / "m.exr").exists())

    def test_missing_tile(self):
        self.refuse([self.t[0], self.t[2]], "the parts do not cover the image: tile 1/3 is missing")

    def test_duplicated_tile(self):
        self.refuse([self.t[0], self.t[1], self.t[1], self.t[2]],
                    f"{self.t[1]} (tile 1/3) covers what {self.t[1]} (tile 1/3) covers: "
                    "pixels (0, 13) - (64, 26), samples 0-1")

    def test_tile_from_another_scene(self):
        foreign = self.dir / "p" / "b.tile-1-of-3.exr"
        out = glint("merge", self.t[0], foreign, self.t[2], "-o", self.dir / "m.exr")
        self.assertEqual(out.returncode, 2)
        self.assertRegex(out.stderr, rf"glint merge: {re.escape(str(foreign))} is from another scene "
                                     rf"\(scene hash [0-9a-f]{{16}}; {re.escape(str(self.t[0]))} has [0-9a-f]{{16}}\)")

    def test_overlapping_pass_and_non_part(self):
        self.refuse([self.t[0], self.t[1], self.t[2], self.dir / "p" / "a.spp-0-1.exr"],
                    f"{self.dir / 'p' / 'a.spp-0-1.exr'} (samples 0-0) covers what {self.t[0]} (tile 0/3) covers: "
                    "pixels (0, 0) - (64, 40), samples 0-0")
        glint("render", self.dir / "a.json", "-o", self.dir / "final", "--format", "exr")
        self.refuse([self.dir / "final" / "a.exr"],
                    f"{self.dir / 'final' / 'a.exr'}: not a glint partial render (rendered with --tile or --spp-range)")

    def test_parts_of_two_builds(self):
        # Another build's part: the same file with its glint:version attribute changed in place
        # (EXR headers are not checksummed).
        version = glint("--version").stdout.split("\n")[0][len("glint "):]
        other = version.replace(version[0], "9", 1)
        data = self.t[1].read_bytes()
        self.assertEqual(data.count(version.encode()), 1)
        foreign = self.dir / "p" / "foreign.exr"
        foreign.write_bytes(data.replace(version.encode(), other.encode()))
        self.refuse([self.t[0], foreign, self.t[2]],
                    f"the parts come from different glint builds: {self.t[0]} from {version}, {foreign} from "
                    f"{other}; render them again with one build")
        merged = glint("merge", *self.t, "-o", self.dir / "m.exr")
        self.assertEqual(merged.returncode, 0, merged.stderr)


class Resume(TempDir):
    def test_resume_after_kill_renders_only_what_is_missing(self):
        for i in range(8):
            self.write(f"scenes/s{i}.json", scene(spp=24, width=120, height=90, x=0.1 * i))
        log = (self.dir / "log").open("w+")
        proc = subprocess.Popen([GLINT, "render", self.dir / "scenes", "-o", self.dir / "out"], stderr=log)
        deadline = time.monotonic() + 120
        while time.monotonic() < deadline:  # kill -9 once two scenes are done
            log.seek(0)
            if log.read().count(" -> ") >= 2:
                break
            time.sleep(0.02)
        proc.send_signal(signal.SIGKILL)
        proc.wait()
        log.seek(0)
        finished = re.findall(r"glint: \S+/(s\d)\.json -> ", log.read())
        self.assertGreaterEqual(len(finished), 2)
        self.assertLess(len(finished), 8, "the batch finished before the kill")
        out = glint("render", self.dir / "scenes", "-o", self.dir / "out", "--resume")
        self.assertEqual(out.returncode, 0, out.stderr)
        skipped = re.findall(r"/(s\d)\.json: up to date, skipped", out.stderr)
        rendered = re.findall(r"/(s\d)\.json -> ", out.stderr)
        self.assertEqual(sorted(skipped), sorted(finished))
        self.assertEqual(sorted(skipped + rendered), [f"s{i}" for i in range(8)])
        # A changed scene, or different settings, is rendered again.
        time.sleep(0.01)
        (self.dir / "scenes" / "s0.json").write_text(json.dumps(scene(spp=24, width=120, height=90, x=0.5)))
        out = glint("render", self.dir / "scenes", "-o", self.dir / "out", "--resume")
        self.assertEqual(re.findall(r"/(s\d)\.json -> ", out.stderr), ["s0"])
        out = glint("render", self.dir / "scenes", "-o", self.dir / "out", "--resume", "--spp", "2")
        self.assertEqual(len(re.findall(r" -> ", out.stderr)), 8)


class Interrupt(TempDir):
    """Ctrl-C or SIGTERM during a render saves its finished tiles; --resume goes on from them to
    the bits an uninterrupted render gives."""

    def interrupt(self, sig, *args):
        """Starts a one-thread render, signals it once a tenth is done; (exit status, stderr)."""
        with (self.dir / "log").open("w+") as log:
            proc = subprocess.Popen([GLINT, "render", *map(str, args), "--threads", "1", "--format", "exr"],
                                    stderr=log, env=dict(os.environ, GLINT_PROGRESS_SECONDS="0"))
            deadline = time.monotonic() + 300
            while time.monotonic() < deadline and proc.poll() is None:
                log.seek(0)
                if re.search(r": \d+%, ", log.read()):
                    break
                time.sleep(0.01)
            proc.send_signal(sig)
            status = proc.wait(timeout=300)
            log.seek(0)
            return status, log.read()

    def test_interrupted_render_resumes_to_the_same_bits(self):
        s = self.write("s.json", scene(spp=48, width=160, height=120))
        out = self.dir / "out"
        plain = glint("render", s, "-o", self.dir / "plain", "--format", "exr")
        self.assertEqual(plain.returncode, 0, plain.stderr)
        partial = out / "s.interrupted.exr"

        status, log = self.interrupt(signal.SIGINT, s, "-o", out)
        self.assertEqual(status, 130, log)
        saved = re.search(r"interrupted by SIGINT; saved (\d+) of (\d+) tiles to ", log)
        self.assertTrue(saved, log)
        self.assertLess(int(saved.group(1)), int(saved.group(2)), "the render finished before the signal")
        self.assertTrue(partial.is_file())
        self.assertEqual(sorted(p.name for p in out.iterdir()), ["s.interrupted.exr"])  # no output, no temporary

        # Interrupted again while going on (SIGTERM): more tiles saved.
        status, log = self.interrupt(signal.SIGTERM, s, "-o", out, "--resume")
        self.assertEqual(status, 143, log)
        self.assertIn("going on from", log)
        again = re.search(r"interrupted by SIGTERM; saved (\d+) of ", log)
        self.assertTrue(again, log)
        self.assertGreater(int(again.group(1)), int(saved.group(1)))

        done = glint("render", s, "-o", out, "--format", "exr", "--resume", "--threads", "2")
        self.assertEqual(done.returncode, 0, done.stderr)
        self.assertIn("going on from", done.stderr)
        self.assertFalse(partial.exists())
        identical(self, self.dir / "plain" / "s.exr", out / "s.exr")

    def test_a_time_limit_stops_one_scene_and_the_batch_goes_on(self):
        # About 40 s of work at one thread (80 tiles); the limit stops it after 1 s and a tile.
        self.write("scenes/a_slow.json", scene(spp=4000, width=160, height=120))
        self.write("scenes/b_quick.json", scene(spp=1, width=32, height=24))
        out = self.dir / "out"
        run = glint("render", self.dir / "scenes", "-o", out, "--format", "exr", "--threads", "1",
                    "--time-limit", "1")
        self.assertEqual(run.returncode, 2, run.stderr)
        stopped = re.search(r"a_slow\.json: stopped at its --time-limit of 1 s; saved (\d+) of 80 tiles", run.stderr)
        self.assertTrue(stopped, run.stderr)
        self.assertLess(int(stopped.group(1)), 80)
        self.assertIn("rendered 1 of 2 scenes", run.stderr)
        self.assertEqual(sorted(p.name for p in out.iterdir()), ["a_slow.interrupted.exr", "b_quick.exr"])
        bad = glint("render", self.dir / "scenes", "--time-limit", "0")
        self.assertEqual(bad.returncode, 1)
        self.assertIn("--time-limit needs an integer in [1, ", bad.stderr)

    def test_a_stale_interrupted_render_is_not_used(self):
        s = self.write("s.json", scene(spp=48, width=160, height=120))
        out = self.dir / "out"
        status, log = self.interrupt(signal.SIGINT, s, "-o", out)
        self.assertEqual(status, 130, log)
        time.sleep(0.01)
        s.write_text(json.dumps(scene(spp=48, width=160, height=120, x=0.3)))
        done = glint("render", s, "-o", out, "--format", "exr", "--resume")
        self.assertEqual(done.returncode, 0, done.stderr)
        self.assertIn("not going on from", done.stderr)
        plain = glint("render", s, "-o", self.dir / "plain", "--format", "exr")
        self.assertEqual(plain.returncode, 0, plain.stderr)
        identical(self, self.dir / "plain" / "s.exr", out / "s.exr")
        # A damaged one, or one whose tile list is not this render's, is not used either.
        for damage in (b"not an image", None):
            (out / "s.exr").unlink()
            status, log = self.interrupt(signal.SIGINT, s, "-o", out)
            self.assertEqual(status, 130, log)
            partial = out / "s.interrupted.exr"
            data = partial.read_bytes()
            partial.write_bytes(damage or data.replace(b"glint:tiles", b"glint:tilez"))
            done = glint("render", s, "-o", out, "--format", "exr", "--resume")
            self.assertEqual(done.returncode, 0, done.stderr)
            self.assertIn("not going on from", done.stderr)
            identical(self, self.dir / "plain" / "s.exr", out / "s.exr")
        # Without --resume an interrupted render is rendered from the start and then removed.
        status, log = self.interrupt(signal.SIGINT, s, "-o", out)
        self.assertEqual(status, 130, log)
        self.assertEqual(glint("render", s, "-o", out, "--format", "exr").returncode, 0)
        self.assertFalse((out / "s.interrupted.exr").exists())


class Farm(TempDir):
    def test_local_cluster_survives_a_killed_worker(self):
        for i in range(3):
            self.write(f"scenes/s{i}.json", scene(spp=48, width=96, height=64, x=0.1 * i))
        for i in range(3):  # plain renders to compare with
            glint("render", self.dir / "scenes" / f"s{i}.json", "-o", self.dir / "plain", "--format", "exr")
        farm = subprocess.Popen([GLINT, "farm", self.dir / "scenes", "--local", "2", "--tiles", "4", "-o",
                                 self.dir / "out", "--format", "exr"], stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                                text=True)
        killed = None
        for line in farm.stdout:
            m = re.search(r"worker pids (\d+) (\d+)", line)
            if m:
                pids = [int(p) for p in m.groups()]
            if killed is None and "] done part:" in line:
                killed = pids[0]
                os.kill(killed, signal.SIGKILL)  # a worker dies in the middle of the run
        self.assertEqual(farm.wait(timeout=300), 0, farm.stderr.read())
        self.assertIsNotNone(killed)
        for i in range(3):
            identical(self, self.dir / "plain" / f"s{i}.exr", self.dir / "out" / f"s{i}.exr")
        self.assertEqual(sorted(p.name for p in (self.dir / "out").iterdir()), [".parts", "s0.exr", "s1.exr", "s2.exr"])
        time.sleep(0.5)
        orphans = subprocess.run(["pgrep", "-f", str(self.dir / "scenes")], capture_output=True, text=True).stdout
        self.assertEqual(orphans.strip(), "", "a glint process outlived its worker")

    def test_a_job_submitted_again_after_its_client_died_finishes_where_it_stopped(self):
        for i in range(2):
            self.write(f"scenes/s{i}.json", scene(spp=48, width=96, height=64, x=0.1 * i))
            glint("render", self.dir / "scenes" / f"s{i}.json", "-o", self.dir / "plain", "--format", "exr")
        # Started from another folder with relative paths: the tasks must not depend on either.
        work = self.dir / "elsewhere"
        work.mkdir()
        cmd = [GLINT, "farm", "../scenes", "--local", "2", "--tiles", "4", "-o", "../out", "--format", "exr"]
        farm = subprocess.Popen(cmd, cwd=work, stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, text=True,
                                start_new_session=True)
        for line in farm.stdout:
            if "] done part:" in line:  # the client and its cluster die with a part or more done
                os.killpg(farm.pid, signal.SIGKILL)
                break
        farm.wait(timeout=300)
        farm.stdout.close()
        parts = self.dir / "out" / ".parts"
        before = {p.name: p.stat().st_mtime_ns for p in parts.glob("s*.exr")}
        self.assertTrue(before)
        again = subprocess.run(cmd, cwd=work, capture_output=True, text=True, timeout=300)
        self.assertEqual(again.returncode, 0, again.stderr)
        after = {p.name: p.stat().st_mtime_ns for p in parts.glob("s*.exr")}
        self.assertEqual(sorted(after), sorted(f"s{i}.tile-{t}-of-4.exr" for i in range(2) for t in range(4)))
        self.assertEqual({n: after[n] for n in before}, before, "a finished part was rendered again")
        self.assertEqual([p.name for p in parts.iterdir() if p.name.startswith(".")], [], "a temporary was left")
        for i in range(2):
            identical(self, self.dir / "plain" / f"s{i}.exr", self.dir / "out" / f"s{i}.exr")

    def test_emit_commands_and_passes(self):
        self.write("scenes/a.json", scene(spp=5))
        out = subprocess.run([GLINT, "farm", self.dir / "scenes", "--passes", "2", "-o", self.dir / "o",
                              "--emit-commands"], capture_output=True, text=True)
        self.assertEqual(out.returncode, 0, out.stderr)
        lines = [l for l in out.stdout.splitlines() if not l.startswith("#")]
        self.assertEqual(len(lines), 3)
        self.assertIn("--spp-range 0:2", lines[0])
        self.assertIn("--spp-range 2:5", lines[1])
        self.assertIn(" merge ", lines[2])
        for cmd in lines:  # the plain command lines, run by hand, do the job
            self.assertEqual(subprocess.run(cmd, shell=True).returncode, 0)
        glint("render", self.dir / "scenes" / "a.json", "-o", self.dir / "plain", "--format", "exr")
        identical(self, self.dir / "plain" / "a.exr", self.dir / "o" / "a.exr")

    def test_tasks_share_one_log_file(self):
        """--log-file reaches every task, absolute, and the tasks then log at the normal level."""
        self.write("scenes/a.json", scene(spp=1, width=8, height=6))
        out = subprocess.run([GLINT, "farm", "scenes", "-o", "o", "--tiles", "2", "--log-file", "farm.log",
                              "--emit-commands"], capture_output=True, text=True, cwd=self.dir)
        self.assertEqual(out.returncode, 0, out.stderr)
        tasks = [l for l in out.stdout.splitlines() if not l.startswith("#")]
        self.assertEqual(len(tasks), 3)  # two parts and their merge
        for task in tasks:
            self.assertIn(f" --log-file {self.dir / 'farm.log'}", task)
            self.assertNotIn("--quiet", task)

    def test_camera_reaches_every_task(self):
        shutil.copy(Path(SOURCE_DIR) / "scenes" / "gltf_scene.gltf", self.dir / "c.gltf")
        out = subprocess.run([GLINT, "farm", self.dir / "c.gltf", "-o", self.dir / "o", "--camera", "0",
                              "--emit-commands"], capture_output=True, text=True)
        self.assertEqual(out.returncode, 0, out.stderr)
        self.assertIn(" --camera 0 ", out.stdout)

    def test_emit_commands_finds_scenes_as_render_does(self):
        """glTF scenes with a camera are scenes, as `glint render DIR` takes them; the farm asks
        glint (`glint info --json`) instead of globbing itself."""
        self.write("scenes/a.json", scene(spp=1, width=8, height=6))
        self.write("scenes/sub/b.json", scene(spp=1, width=8, height=6))
        shutil.copy(Path(SOURCE_DIR) / "scenes" / "gltf_scene.gltf", self.dir / "scenes" / "c.gltf")
        out = subprocess.run([GLINT, "farm", self.dir / "scenes", "-o", self.dir / "o", "--emit-commands"],
                             capture_output=True, text=True)
        self.assertEqual(out.returncode, 0, out.stderr)
        lines = [l for l in out.stdout.splitlines() if not l.startswith("#")]
        rendered = sorted(Path(l.split(" render ")[1].split(" --quiet")[0].strip("'")).relative_to(self.dir / "scenes")
                          .as_posix() for l in lines)
        self.assertEqual(rendered, ["a.json", "c.gltf", "sub/b.json"])
        plain = glint("render", self.dir / "scenes", "-o", self.dir / "plain", "--format", "exr", "--resolution", "8x6")
        self.assertEqual(plain.returncode, 0, plain.stderr)
        self.assertEqual(sorted(p.relative_to(self.dir / "plain").as_posix() for p in (self.dir / "plain").rglob("*.exr")),
                         ["a.exr", "c.exr", "sub/b.exr"])


if __name__ == "__main__":
    unittest.main()
