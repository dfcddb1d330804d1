"""Faults a batch renderer meets overnight: kill -9 at random moments, a full disk, a read-only
output folder, plugins that throw, NaN samples. Nothing finished may be lost or left partial."""
import json
import os
import random
import re
import shutil
import signal
import subprocess
import tempfile
import time
import unittest
from pathlib import Path

GLINT = os.environ.get("GLINT", "glint")
FAULT_PLUGINS = os.environ.get("GLINT_FAULT_PLUGINS", "")


def scene(width=160, height=120, spp=8, material=None, shape_type="sphere", integrator=None):
    s = {
        "film": {"width": width, "height": height, "spp": spp},
        "camera": {"type": "pinhole", "position": [0, 1, 4], "look_at": [0, 0.5, 0]},
        "materials": {"m": material or {"type": "phong", "color": [0.7, 0.3, 0.2], "reflection": 0.2}},
        "shapes": [{"type": shape_type, "material": "m"} if shape_type != "sphere" else
                   {"type": "sphere", "center": [0, 0.5, 0], "radius": 0.5, "material": "m"},
                   {"type": "mesh", "material": "m", "positions": [-5, 0, -5, 5, 0, -5, 5, 0, 5, -5, 0, 5],
                    "indices": [0, 2, 1, 0, 3, 2]}],
        "lights": [{"type": "point", "position": [2, 4, 3]}],
    }
    if integrator:
        s["integrator"] = {"type": integrator}
    return s


_verified = {}


def image_size(path):
    """(width, height) if glint can read the whole image, else None. A file that has not changed
    since it was last read whole is not read again."""
    try:
        st = os.stat(path)
    except FileNotFoundError:
        return None
    key = (str(path), st.st_mtime_ns, st.st_size, st.st_ino)
    if key in _verified:
        return _verified[key]
    out = subprocess.run([GLINT, "info", str(path)], capture_output=True, text=True)
    m = re.search(r"size: (\d+)x(\d+)", out.stdout)
    size = (int(m.group(1)), int(m.group(2))) if out.returncode == 0 and m else None
    if size:
        _verified[key] = size
    return size


class TempDir(unittest.TestCase):
    def setUp(self):
        self.dir = Path(tempfile.mkdtemp(prefix="glint-faults-"))

    def tearDown(self):
        shutil.rmtree(self.dir, ignore_errors=True)

    def write_scene(self, name, content):
        path = self.dir / "scenes" / name
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text(json.dumps(content))
        return path


def mount_tmpfs(path: Path, size: str, read_only=False):
    path.mkdir(parents=True, exist_ok=True)
    if subprocess.run(["mount", "-t", "tmpfs", "-o", f"size={size}", "tmpfs", str(path)],
                      capture_output=True).returncode != 0:
        return False
    if read_only:
        subprocess.run(["mount", "-o", "remount,ro", str(path)], check=True)
    return True


class KillDuringBatch(TempDir):
    KILLS = 20

    def test_kill_9_never_leaves_a_partial_or_lost_image(self):
        names = [f"s{i:02d}.json" for i in range(10)]
        for n in names:
            self.write_scene(n, scene())
        out = self.dir / "out"
        rng = random.Random(1234)
        finished = set()
        for attempt in range(self.KILLS):
            log = (self.dir / f"log{attempt}").open("w+")
            proc = subprocess.Popen([GLINT, "render", self.dir / "scenes", "-o", out], stderr=log,
                                    stdout=subprocess.DEVNULL)
            time.sleep(rng.uniform(0.05, 1.5))
            proc.send_signal(signal.SIGKILL)
            proc.wait()
            log.seek(0)
            # Every image the batch reported as written before it died.
            for line in log.read().splitlines():
                m = re.search(r" -> (.*) \(\d+x\d+", line)
                if m:
                    finished.update(m.group(1).split(", "))
            for image in finished:
                self.assertEqual(image_size(image), (160, 120), f"kill {attempt}: a finished image was lost: {image}")
            # No file under a final name is ever partial.
            for image in list(out.rglob("*.exr")) + list(out.rglob("*.png")):
                if not image.name.startswith("."):
                    self.assertEqual(image_size(image), (160, 120), f"kill {attempt}: partial file {image}")
        self.assertGreater(len(finished), 0, "no kill came late enough for an image to finish")
        # Running again finishes the rest and cleans up the killed runs' temporaries.
        done = subprocess.run([GLINT, "render", self.dir / "scenes", "-o", out, "--quiet"], capture_output=True)
        self.assertEqual(done.returncode, 0)
        for n in names:
            for ext in (".exr", ".png"):
                self.assertEqual(image_size(out / n.replace(".json", ext)), (160, 120))
        self.assertEqual([p.name for p in out.iterdir() if p.name.startswith(".")], [])


class FullAndReadOnlyDisk(TempDir):
    def test_full_disk_is_a_clear_error_and_the_rest_renders(self):
        disk = self.dir / "disk"
        if not mount_tmpfs(disk, "96k"):
            self.skipTest("needs root to mount a small tmpfs")
        try:
            self.write_scene("big.json", scene(width=400, height=300, spp=1))
            self.write_scene("small.json", scene(width=8, height=8, spp=1))
            proc = subprocess.run([GLINT, "render", self.dir / "scenes", "-o", disk, "--format", "exr"],
                                  capture_output=True, text=True)
            self.assertEqual(proc.returncode, 2, proc.stderr)
            self.assertRegex(proc.stderr, r"glint: error: .*big\.json: cannot write .*big\.exr: .*")
            self.assertEqual(image_size(disk / "small.exr"), (8, 8))
            self.assertEqual(sorted(p.name for p in disk.iterdir()), ["small.exr"])  # nothing partial
        finally:
            subprocess.run(["umount", str(disk)])

    def test_read_only_folder_is_a_clear_error(self):
        disk = self.dir / "ro"
        if not mount_tmpfs(disk, "1m", read_only=True):
            self.skipTest("needs root to mount a read-only tmpfs")
        try:
            path = self.write_scene("a.json", scene(width=8, height=8, spp=1))
            proc = subprocess.run([GLINT, "render", path, "-o", disk], capture_output=True, text=True)
            self.assertEqual(proc.returncode, 2)
            self.assertIn("a.json: cannot write", proc.stderr)
            self.assertIn("Read-only file system", proc.stderr)
        finally:
            subprocess.run(["umount", str(disk)])


class FailingPlugins(TempDir):
    def render(self, *paths):
        return subprocess.run([GLINT, "render", *paths, "-o", self.dir / "out", "--plugin-path", FAULT_PLUGINS],
                              capture_output=True, text=True)

    def test_throwing_plugins_are_named_and_the_batch_goes_on(self):
        a = self.write_scene("a_factory.json", scene(shape_type="throwing_shape"))
        b = self.write_scene("b_render.json", scene(integrator="throwing_integrator"))
        c = self.write_scene("c_good.json", scene(width=8, height=8))
        proc = self.render(self.dir / "scenes")
        self.assertEqual(proc.returncode, 2)
        self.assertIn(f'glint: error: {a}:1: shape "throwing_shape" ({FAULT_PLUGINS}/test_fault_plugins.so): '
                      "the factory failed on purpose", proc.stderr)
        self.assertIn(f'glint: error: {b}: integrator "throwing_integrator" failed while rendering: '
                      "the render failed on purpose", proc.stderr)
        self.assertEqual(image_size(self.dir / "out" / "c_good.exr"), (8, 8))
        self.assertIn("rendered 1 of 3 scenes; failed:", proc.stderr)

    def test_nan_samples_are_counted_and_never_written(self):
        path = self.write_scene("nan.json", scene(width=40, height=30, spp=2, material={"type": "nan_material"}))
        proc = self.render(path)
        self.assertEqual(proc.returncode, 0, proc.stderr)
        m = re.search(r"warning: (\d+) NaN/Inf samples in (\d+) pixels \(first at x=(\d+), y=(\d+)\)", proc.stderr)
        self.assertIsNotNone(m, proc.stderr)
        samples, pixels = int(m.group(1)), int(m.group(2))
        self.assertGreaterEqual(samples, pixels)
        self.assertLessEqual(samples, 2 * pixels)  # 2 spp: edge pixels may have one good sample
        self.assertGreater(pixels, 100)
        info = subprocess.run([GLINT, "info", self.dir / "out" / "nan.exr"], capture_output=True, text=True).stdout
        for line in info.splitlines():
            if "mean" in line:
                self.assertNotIn("nan", line.lower())
                self.assertNotIn("inf", line.lower())


if __name__ == "__main__":
    unittest.main()
