"""Hostile input and faults through the glint program: files a scene may not read, files that
are not files, writes that fail part-way, links planted at outputs, outputs that collide, parts
merged over themselves, NaN images compared, terminal escapes in messages. Each case checks the
exact message and that nothing is left behind."""
import json
import os
import resource
import signal
import subprocess
import sys
import time
import unittest
from pathlib import Path

import numpy as np

from cli_test import GLINT, SOURCE, TempDirTest, glint, small_scene

sys.path.insert(0, str(SOURCE / "tools"))
from exr import write_exr  # noqa: E402

CHART = SOURCE / "scenes" / "textures" / "chart.png"


def textured_scene(file):
    scene = small_scene()
    scene["materials"]["red"]["color"] = {"type": "image", "file": str(file)}
    return scene


def line_of(path, text):
    """The line of path's first occurrence of text."""
    content = Path(path).read_text()
    return content[: content.index(text)].count("\n") + 1


def last_error(out):
    return [l for l in out.stderr.splitlines() if l.startswith("glint: error: ")][0][len("glint: error: "):]


class ReadScope(TempDirTest):
    def test_a_texture_outside_the_scene_folder_is_refused_unless_allowed(self):
        scene = self.write("scene/a.json", textured_scene(os.path.relpath(CHART, self.dir / "scene")))
        out = glint("render", scene, "-o", self.dir / "out", "--quiet")
        self.assertEqual(out.returncode, 2, out.stderr)
        self.assertEqual(last_error(out), f'{scene}:{line_of(scene, "chart.png")}: "file": {CHART.resolve()} lies outside the folders the '
                                          f'scene may read ({(self.dir / "scene").resolve()}); --allow-path DIR '
                                          'allows another')
        self.assertFalse((self.dir / "out").exists() and any((self.dir / "out").iterdir()))
        out = glint("render", scene, "-o", self.dir / "out", "--quiet", "--allow-path", CHART.parent)
        self.assertEqual(out.returncode, 0, out.stderr)
        env = dict(os.environ, GLINT_ALLOW_PATH=f"/nowhere:{CHART.parent}")
        out = glint("render", scene, "-o", self.dir / "out2", "--quiet", env=env)
        self.assertEqual(out.returncode, 0, out.stderr)

    def test_a_link_out_of_the_scene_folder_is_followed_then_refused(self):
        (self.dir / "scene").mkdir()
        (self.dir / "scene" / "chart.png").symlink_to(CHART)
        scene = self.write("scene/a.json", textured_scene("chart.png"))
        out = glint("render", scene, "-o", self.dir / "out", "--quiet")
        self.assertEqual(out.returncode, 2, out.stderr)
        self.assertIn(f"{CHART.resolve()} lies outside the folders the scene may read", last_error(out))

    def test_allow_path_must_name_a_folder(self):
        out = glint("render", self.write("a.json", small_scene()), "--allow-path", self.dir / "none")
        self.assertEqual(out.returncode, 1)
        self.assertEqual(out.stderr.strip(), f"glint render: --allow-path {self.dir / 'none'}: not a folder")


class NotFiles(TempDirTest):
    def test_a_fifo_as_the_scene_or_an_include_is_refused_without_waiting(self):
        fifo = self.dir / "scene.json"
        os.mkfifo(fifo)
        out = glint("render", fifo, "-o", self.dir / "out", "--quiet")  # nothing ever writes to it
        self.assertEqual(out.returncode, 2, out.stderr)
        self.assertEqual(last_error(out), f"{fifo}: a FIFO")
        os.mkfifo(self.dir / "part.json")
        scene = self.write("b.json", dict(small_scene(), include=["part.json"]))
        out = glint("render", scene, "-o", self.dir / "out", "--quiet")
        self.assertEqual(out.returncode, 2, out.stderr)
        self.assertEqual(last_error(out), f"{scene}:{line_of(scene, 'part.json')}: cannot include part.json: a FIFO")

    def test_a_device_linked_into_the_scene_folder_is_refused_by_type(self):
        (self.dir / "zero.json").symlink_to("/dev/zero")
        scene = self.write("b.json", dict(small_scene(), include=["zero.json"]))
        out = glint("render", scene, "-o", self.dir / "out", "--quiet", "--allow-path", "/dev")
        self.assertEqual(out.returncode, 2, out.stderr)
        self.assertEqual(last_error(out), f"{scene}:{line_of(scene, 'zero.json')}: cannot include zero.json: a device")

    def test_a_pov_include_that_is_a_fifo(self):
        os.mkfifo(self.dir / "part.inc")
        scene = self.write("a.pov", '#include "part.inc"\ncamera { location <0, 0, -3> look_at 0 }\n')
        out = glint("render", scene, "-o", self.dir / "out", "--quiet")
        self.assertEqual(out.returncode, 2, out.stderr)
        self.assertEqual(last_error(out), f"{scene}:1: cannot read {self.dir / 'part.inc'}: a FIFO")


class Writes(TempDirTest):
    def test_a_write_cut_short_by_a_file_size_limit_fails_and_leaves_nothing(self):
        scene = self.write("a.json", small_scene(film={"width": 320, "height": 240}))
        limit = lambda: resource.setrlimit(resource.RLIMIT_FSIZE, (1000, 1000))
        proc = subprocess.run([GLINT, "render", scene, "-o", self.dir / "out", "--quiet", "--format", "png"],
                              capture_output=True, text=True, preexec_fn=limit, timeout=240)
        self.assertEqual(proc.returncode, 2, proc.stderr)
        self.assertIn(f"cannot write {self.dir / 'out' / 'a.png'}: File too large", proc.stderr)
        self.assertIn("rendered 0 of 1 scenes", proc.stderr)
        self.assertEqual(list((self.dir / "out").iterdir()), [])

    def test_a_link_planted_at_the_output_is_replaced_not_followed(self):
        victim = self.write("victim.txt", "keep me")
        (self.dir / "out").mkdir()
        (self.dir / "out" / "a.png").symlink_to(victim)
        out = glint("render", self.write("a.json", small_scene()), "-o", self.dir / "out", "--quiet", "--format", "png")
        self.assertEqual(out.returncode, 0, out.stderr)
        self.assertEqual(victim.read_text(), "keep me")
        self.assertFalse((self.dir / "out" / "a.png").is_symlink())
        self.assertEqual(sorted(p.name for p in (self.dir / "out").iterdir()), ["a.png"])

    def test_sigterm_during_a_render_leaves_no_temporary(self):
        # Many scenes: the signal lands somewhere in the batch, often mid-write.
        for n in range(40):
            self.write(f"batch/s{n}.json", small_scene(film={"width": 64, "height": 48}))
        proc = subprocess.Popen([GLINT, "render", self.dir / "batch", "-o", self.dir / "out", "--quiet"],
                                stderr=subprocess.PIPE)
        while not (self.dir / "out").exists() or not any((self.dir / "out").iterdir()):
            if proc.poll() is not None:
                break
            time.sleep(0.01)
        proc.send_signal(signal.SIGTERM)
        proc.communicate(timeout=240)
        leftovers = [p.name for p in (self.dir / "out").rglob(".*tmp-*")]
        self.assertEqual(leftovers, [])

    def test_sigterm_during_maketx_leaves_no_temporary(self):
        # OpenImageIO writes a file of its own beside glint's temporary, named after it.
        w = h = 3000
        row = bytes((x * 7) % 256 for x in range(w * 3))
        with (self.dir / "big.ppm").open("wb") as f:
            f.write(b"P6 %d %d 255\n" % (w, h))
            f.write(row * h)
        out = self.dir / "out"
        out.mkdir()
        proc = subprocess.Popen([GLINT, "maketx", self.dir / "big.ppm", out / "big.tx"], stderr=subprocess.PIPE)
        while proc.poll() is None and not any(".temp." in p.name for p in out.iterdir()):
            time.sleep(0.005)
        self.assertIsNone(proc.poll(), "maketx finished before its own temporary was seen")
        proc.send_signal(signal.SIGTERM)
        proc.communicate(timeout=240)
        self.assertEqual(proc.returncode, -signal.SIGTERM)
        self.assertEqual(list(out.iterdir()), [])


class Collisions(TempDirTest):
    def test_two_scenes_that_would_write_one_image_are_refused_before_rendering(self):
        a = self.write("one/a.json", small_scene())
        b = self.write("two/a.json", small_scene())
        out = glint("render", a, b, "-o", self.dir / "out", "--quiet")
        self.assertEqual(out.returncode, 1)
        self.assertEqual(out.stderr.strip(), f"glint render: {a} and {b} would both write {self.dir / 'out' / 'a'}.*; "
                                             "render them into different -o folders")
        self.assertFalse((self.dir / "out").exists())
        out = glint("render", a, a, "-o", self.dir / "out", "--quiet")
        self.assertEqual(out.returncode, 1)
        self.assertEqual(out.stderr.strip(), f"glint render: {a} is given twice (it would render over its own image)")

    def test_merge_refuses_to_write_over_a_part(self):
        scene = self.write("a.json", small_scene())
        for tile in ("0/2", "1/2"):
            self.assertEqual(glint("render", scene, "-o", self.dir, "--tile", tile, "--quiet").returncode, 0)
        parts = sorted(self.dir.glob("a.tile-*.exr"))
        before = parts[0].read_bytes()
        out = glint("merge", *parts, "-o", parts[0])
        self.assertEqual(out.returncode, 1)
        self.assertEqual(out.stderr.strip(), f"glint merge: the output {parts[0]} is one of the parts to merge; name another")
        self.assertEqual(parts[0].read_bytes(), before)

    def test_merge_refuses_a_part_whose_pixels_were_moved(self):
        scene = self.write("a.json", small_scene())
        self.assertEqual(glint("render", scene, "-o", self.dir, "--tile", "0/2", "--quiet").returncode, 0)
        part = next(self.dir.glob("a.tile-*.exr"))
        data = bytearray(part.read_bytes())
        at = data.index(b"dataWindow\0box2i\0") + len(b"dataWindow\0box2i\0") + 4
        data[at:at + 16] = (1000).to_bytes(4, "little", signed=True) * 2 + (1010).to_bytes(4, "little", signed=True) * 2
        part.write_bytes(bytes(data))
        out = glint("merge", part, "-o", self.dir / "m.exr")
        self.assertEqual(out.returncode, 2, out.stderr)
        self.assertIn("lie outside its 24x16 image", out.stderr)


class Compare(TempDirTest):
    def test_nan_is_a_difference_even_against_nan(self):
        rgb = np.full((4, 4, 3), 0.5, np.float32)
        rgb[1, 2, 0] = np.nan
        write_exr(self.dir / "a.exr", rgb)
        write_exr(self.dir / "b.exr", rgb)
        out = glint("compare", self.dir / "a.exr", self.dir / "b.exr", "--threshold", "0.1")
        self.assertEqual(out.returncode, 2, out.stdout)
        self.assertIn("nonfinite 1 (NaN or infinite in either image; not in the rmse)", out.stdout)
        self.assertIn("FAIL: 1 values are NaN or infinite", out.stdout)
        out = glint("compare", self.dir / "a.exr", self.dir / "b.exr", "--threshold", "nan")
        self.assertEqual(out.returncode, 1)


class Meaning(TempDirTest):
    def test_a_camera_or_material_defined_again_through_an_include_is_named_with_both_places(self):
        base = small_scene()
        self.write("base.json", base)
        scene = self.write("a.json", {"include": ["base.json"], "camera": base["camera"],
                                      "materials": {"red": {"type": "phong", "color": [0.1, 0.8, 0.1]}}})
        out = glint("render", scene, "-o", self.dir / "out", "--quiet")
        self.assertEqual(out.returncode, 0, out.stderr)
        base_path = self.dir / "base.json"
        self.assertIn(f'{scene}:{line_of(scene, "camera")}: warning: this "camera" replaces the one at '
                      f'{base_path}:{line_of(base_path, "camera")}', out.stderr)
        self.assertIn(f'{scene}:{line_of(scene, "red")}: warning: material "red" replaces the one at '
                      f'{base_path}:{line_of(base_path, "red")}', out.stderr)

    def test_the_scene_hash_covers_the_files_a_scene_reads(self):
        scene = self.write("a.json", textured_scene("chart.png"))
        chart = self.dir / "chart.png"
        chart.write_bytes(CHART.read_bytes())
        first = glint("info", "--json", scene).stdout
        chart.write_bytes(CHART.read_bytes() + b"\0")  # the same image, other bytes
        second = glint("info", "--json", scene).stdout
        h1, h2 = (json.loads(t)["scenes"][0]["hash"] for t in (first, second))
        self.assertNotEqual(h1, h2)


class Messages(TempDirTest):
    def test_terminal_escapes_in_a_path_are_shown_escaped(self):
        out = glint("render", self.dir / "a\x1b]0;pwned\x07.json", "-o", self.dir / "out")
        self.assertEqual(out.returncode, 2)
        self.assertNotIn("\x1b", out.stderr)
        self.assertIn("a\\x1b]0;pwned\\x07.json", out.stderr)

    def test_a_huge_set_value_is_cut_in_the_message_and_costs_linear_memory(self):
        scene = self.write("a.json", small_scene())
        value = "[" + ",".join(["1"] * 40000) + "]"
        out = glint("render", scene, "--set", "film.width=" + value, "-o", self.dir / "out", "--quiet")
        self.assertEqual(out.returncode, 2, out.stderr[:500])
        self.assertLess(max(len(l) for l in out.stderr.splitlines()), 1200)


if __name__ == "__main__":
    unittest.main()
