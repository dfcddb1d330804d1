"""The glint command line as a user meets it: batches with bad scenes, exact error messages,
exit statuses, atomic outputs, --set, plugins built outside the tree."""
import json
import math
import os
import re
import shutil
import subprocess
import sys
import tempfile
import unittest
from pathlib import Path

GLINT = os.environ.get("GLINT", "glint")
SOURCE = Path(os.environ.get("GLINT_SOURCE_DIR", Path(__file__).resolve().parents[2]))
BUILD = Path(os.environ.get("GLINT_BUILD_DIR", SOURCE / "build"))
sys.path.insert(0, str(SOURCE / "tools"))


def glint(*args, cwd=None, env=None):
    return subprocess.run([GLINT, *map(str, args)], capture_output=True, text=True, cwd=cwd, env=env, timeout=240)


def small_scene(**overrides):
    scene = {
        "film": {"width": 24, "height": 16},
        "camera": {"type": "pinhole", "position": [0, 1, 4], "look_at": [0, 0.5, 0]},
        "materials": {"red": {"type": "phong", "color": [0.8, 0.1, 0.1]}},
        "shapes": [{"type": "sphere", "center": [0, 0.5, 0], "radius": 0.5, "material": "red"}],
        "lights": [{"type": "point", "position": [2, 4, 3]}],
    }
    scene.update(overrides)
    return scene


def image_stats(path):
    """Per-channel (min, mean, max) from `glint info IMAGE`."""
    out = glint("info", path)
    assert out.returncode == 0, out.stderr
    stats = {}
    for line in out.stdout.splitlines():
        m = re.match(r"\s+(\S+)\s+min (\S+) mean (\S+) max (\S+)", line)
        if m:
            stats[m.group(1)] = tuple(float(v) for v in m.group(2, 3, 4))
    size = re.search(r"size: (\d+)x(\d+)", out.stdout)
    return stats, (int(size.group(1)), int(size.group(2)))


class TempDirTest(unittest.TestCase):
    def setUp(self):
        self.dir = Path(tempfile.mkdtemp(prefix="glint-cli-"))

    def tearDown(self):
        shutil.rmtree(self.dir, ignore_errors=True)

    def write(self, name, content):
        path = self.dir / name
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text(content if isinstance(content, str) else json.dumps(content, indent=2))
        return path


class Batch(TempDirTest):
    def test_bad_scenes_are_reported_and_the_rest_render(self):
        scenes = self.dir / "scenes"
        self.write("scenes/a.json", small_scene())
        self.write("scenes/sub/b.json", small_scene())
        self.write("scenes/broken.json", '{\n  "camera": {"type": "pinhole"},\n  "shapes": [\n}\n')
        bad = small_scene()
        bad["shapes"][0]["radius"] = -2
        text = self.write("scenes/negative.json", bad).read_text()
        radius_line = text[: text.index('"radius"')].count("\n") + 1
        out = glint("render", scenes, "-o", self.dir / "out")
        self.assertEqual(out.returncode, 2, out.stderr)
        for name in ["a.exr", "a.png", "sub/b.exr", "sub/b.png"]:
            self.assertTrue((self.dir / "out" / name).is_file(), name)
        self.assertFalse((self.dir / "out" / "broken.exr").exists())
        self.assertIn("rendered 2 of 4 scenes; failed:", out.stderr)
        self.assertIn(f"{scenes}/broken.json:4: JSON syntax error: syntax error while parsing value - unexpected '}}'",
                      out.stderr)
        self.assertIn(f"{scenes}/negative.json:{radius_line}: \"radius\" must be > 0, not -2", out.stderr)
        # Nothing but finished images in the output folder: no temporaries left behind.
        leftovers = [p.name for p in (self.dir / "out").rglob("*") if p.is_file() and p.suffix not in (".exr", ".png")]
        self.assertEqual(leftovers, [])

    def test_all_good_exits_zero(self):
        self.write("one/a.json", small_scene())
        out = glint("render", self.dir / "one", "-o", self.dir / "out", "--quiet")
        self.assertEqual(out.returncode, 0, out.stderr)


class Errors(TempDirTest):
    def check(self, scene_text, message):
        path = self.write("s.json", scene_text)
        out = glint("render", path, "-o", self.dir / "out")
        self.assertEqual(out.returncode, 2, out.stderr)
        self.assertIn(f"glint: error: {path}:{message}", out.stderr)

    def test_missing_file(self):
        out = glint("render", self.dir / "nope.json", "-o", self.dir / "out")
        self.assertEqual(out.returncode, 2)
        self.assertIn(f"{self.dir}/nope.json: no such file", out.stderr)

    def test_exact_messages(self):
        self.check('{"camera": {"type": "pinhole", "fov": 200}}', '1: "fov" must be in (0, 180), not 200')
        self.check('{"camera": {"type": "pinhole"},\n"materials": {"g": {"type": "glass", "ior": -1}}}',
                   '2: "ior" must be > 0, not -1')
        self.check('{"camera": {"type": "light_field"}}', '1: unknown camera type "light_field" (known: cylinder, fisheye, orthographic, panoramic, pinhole, spherical, thin_lens, ultra_wide_angle)')
        self.check('{"camera": {"type": "pinhole", "position": [0, 0, 0], "look_at": [0, 0, 0]}}',
                   '1: "look_at": is the camera position')
        self.check('{"camera": {"type": "pinhole"},\n"shapes": [{"type": "mesh", "file": "missing.glb"}]}',
                   f'2: "file": cannot read {self.dir}/missing.glb: no such file')
        self.check('{"camera": {"type": "pinhole"},\n"backgroud": 1}',
                   '2: unknown top-level key "backgroud" (did you mean "background"?) (known: film, ')
        self.check('{"camera": {"type": "pinhole"},\n"materials": {"m": {"type": "mirorr"}}}',
                   '2: unknown material type "mirorr" (did you mean "mirror"?) (known: ')

    def test_bad_command_line(self):
        out = glint("render")
        self.assertEqual(out.returncode, 1)
        self.assertIn("render needs a scene file or folder", out.stderr)
        out = glint("render", "x.json", "--spp", "zero")
        self.assertEqual(out.returncode, 1)
        self.assertIn('--spp needs an integer in [1, 1048576], not "zero"', out.stderr)

    def test_output_options_are_checked_before_any_scene_loads(self):
        # The scene would fail to load; each bad option must be found first, with exit 1.
        path = self.write("s.json", '{"camera": 1}')
        for args, message in [(["--format", "exr,pnj"], 'cannot write images of format "pnj"'),
                              (["--format", ","], "--format needs a list of image formats"),
                              (["--view", "Filmik"], 'display "sRGB" has no view "Filmik" (views: Standard, Filmic, Raw)'),
                              (["--display", "sRGB - Display"],
                               'the OpenColorIO config has no display "sRGB - Display" (displays: sRGB)'),
                              (["--integrator", "pathh"], '--integrator: unknown integrator "pathh" (did you mean "path"?)'),
                              (["--integrator", "a b"], '--integrator needs a plugin name')]:
            with self.subTest(args=args):
                out = glint("render", path, "-o", self.dir / "out", *args)
                self.assertEqual(out.returncode, 1, out.stderr)
                self.assertIn(message, out.stderr)
                self.assertNotIn("camera", out.stderr)

    def test_integrator_option_replaces_the_whole_block(self):
        scene = small_scene(integrator={"type": "path", "max_depth": 3, "rr_depth": 2})
        path = self.write("s.json", scene)
        info = glint("info", path, "--integrator", "whitted")
        self.assertEqual(info.returncode, 0, info.stderr)
        self.assertRegex(info.stdout, r"integrator: whitted")
        out = glint("render", path, "-o", self.dir / "out", "--quiet", "--format", "exr", "--integrator", "whitted",
                    "--set", "integrator.max_depth=2")
        self.assertEqual(out.returncode, 0, out.stderr)

    def test_readme_shows_the_usage_text(self):
        usage = glint("--help").stdout
        lines = usage[usage.index("usage:\n") + 7:].splitlines()
        commands = "\n".join(l[2:] for l in lines[:next(i for i, l in enumerate(lines) if not l.startswith("  "))])
        readme = (SOURCE / "README.md").read_text()
        marker = "## Command line\n\n```\n"
        block = readme[readme.index(marker) + len(marker):]
        self.assertEqual(block[:block.index("```")].rstrip("\n"), commands)

    def test_every_command_answers_help_and_version(self):
        for command in ("render", "convert", "merge", "farm", "info", "compare", "plugins", "synth", "maketx"):
            with self.subTest(command=command):
                out = glint(command, "--help")
                self.assertEqual(out.returncode, 0, out.stderr)
                self.assertTrue(out.stdout.startswith(f"usage:\n  glint {command} "), out.stdout)
                self.assertNotIn("glint render" if command != "render" else "glint merge", out.stdout)
                self.assertIn("exit status", out.stdout)
        out = glint("--version")
        self.assertEqual(out.returncode, 0, out.stderr)
        self.assertRegex(out.stdout, r"^glint \d+\.\d+\.\d+ \(git ([0-9a-f]{12}|unknown)\)\n"
                                     r"built with Embree 3\.\d+\.\d+, OpenImageIO \d[\d.]*, OpenColorIO \d[\d.]*\n$")


class Output(TempDirTest):
    def test_unwritable_output_folder_is_a_clear_error(self):
        path = self.write("s.json", small_scene())
        blocker = self.write("file-not-folder", "x")
        out = glint("render", path, "-o", blocker / "sub")
        self.assertEqual(out.returncode, 2)
        self.assertIn("glint: error:", out.stderr)

    def test_set_resolution_and_formats(self):
        path = self.write("s.json", small_scene())
        out = glint("render", path, "-o", self.dir / "out", "--set", "film.width=7", "--resolution", "9x5",
                    "--format", "exr", "--quiet")
        self.assertEqual(out.returncode, 0, out.stderr)
        _, size = image_stats(self.dir / "out" / "s.exr")
        self.assertEqual(size, (9, 5))  # --resolution wins over the scene, --set over the file
        self.assertFalse((self.dir / "out" / "s.png").exists())
        glint("render", path, "-o", self.dir / "out2", "--set", "film.width=7", "--format", "exr", "--quiet")
        self.assertEqual(image_stats(self.dir / "out2" / "s.exr")[1], (7, 16))

    def test_aovs_and_compare(self):
        scene = small_scene()
        scene["film"].update({"aov_depth": True, "aov_normal": True, "aov_albedo": True})
        path = self.write("s.json", scene)
        for out_dir in ("a", "b"):
            self.assertEqual(glint("render", path, "-o", self.dir / out_dir, "--quiet", "--threads", "1" if out_dir == "a" else "2").returncode, 0)
        stats, _ = image_stats(self.dir / "a" / "s.exr")
        self.assertEqual(set(stats), {"R", "G", "B", "Z", "N.X", "N.Y", "N.Z", "albedo.R", "albedo.G", "albedo.B"})
        self.assertAlmostEqual(stats["Z"][0], 4.0 ** 0 * (17 ** 0.5 - 0.5) - 0.0, delta=0.6)
        cmp = glint("compare", self.dir / "a" / "s.exr", self.dir / "b" / "s.exr", "--diff", self.dir / "d.exr",
                    "--threshold", "0")
        self.assertEqual(cmp.returncode, 0, cmp.stdout)
        self.assertIn("rmse 0\n", cmp.stdout)
        self.assertTrue((self.dir / "d.exr").is_file())

    def test_compare_decodes_display_images_and_refuses_mixed_encodings(self):
        # Dim enough that nothing clips: the PNG is then the EXR through the sRGB curve, to 8 bits.
        scene = small_scene(lights=[{"type": "point", "position": [2, 4, 3], "color": 0.5}])
        path = self.write("s.json", scene)
        self.assertEqual(glint("render", path, "-o", self.dir, "--quiet", "--format", "exr,png").returncode, 0)
        exr, png = self.dir / "s.exr", self.dir / "s.png"
        same = glint("compare", png, png)
        self.assertEqual(same.returncode, 0, same.stderr)
        self.assertIn(f"decoded from sRGB: {png} {png}\n", same.stdout)
        self.assertIn("rmse 0\n", same.stdout)
        refused = glint("compare", exr, png)
        self.assertEqual(refused.returncode, 2)
        self.assertIn(f"{exr} is linear and {png} is sRGB-encoded for display", refused.stderr)
        mixed = glint("compare", exr, png, "--mixed", "--threshold", "0.002")
        self.assertEqual(mixed.returncode, 0, mixed.stdout + mixed.stderr)
        self.assertEqual(glint("compare", exr, png, "--threshold", "much").returncode, 1)

    def test_compare_flip_agrees_with_the_reference_implementation(self):
        # Renders that differ in light, in colour and by a shift of the camera, compared by glint
        # and by FLIP's authors' own implementation, means to 5e-4 and maps to 2e-3 a pixel.
        import numpy as np
        import flip_evaluator as flip
        from exr import read_exr
        film = {"width": 64, "height": 48}
        variants = {
            "base": small_scene(film=film),
            "light": small_scene(film=film, lights=[{"type": "point", "position": [-2, 4, 3], "color": 0.7}]),
            "colour": small_scene(film=film, materials={"red": {"type": "phong", "color": [0.6, 0.3, 0.1]}}),
            "shift": small_scene(film=film, camera={"type": "pinhole", "position": [0.02, 1, 4], "look_at": [0.02, 0.5, 0]}),
        }
        for name, scene in variants.items():
            path = self.write(f"{name}.json", scene)
            self.assertEqual(glint("render", path, "-o", self.dir, "--quiet", "--format", "png").returncode, 0)
        for name in ("light", "colour", "shift"):
            a, b = self.dir / "base.png", self.dir / f"{name}.png"
            out = glint("compare", a, b, "--metric", "flip", "--diff", self.dir / f"{name}_flip.exr")
            self.assertEqual(out.returncode, 0, out.stderr)
            ours = float(re.search(r"^flip (\S+) \(LDR-FLIP", out.stdout, re.M).group(1))
            error_map, theirs, _ = flip.evaluate(str(a), str(b), "LDR", applyMagma=False)
            self.assertAlmostEqual(ours, theirs, delta=5e-4, msg=name)
            self.assertGreater(theirs, 0.005, name)  # the variants differ visibly
            ours_map = read_exr(self.dir / f"{name}_flip.exr")[..., 0]
            self.assertLess(np.abs(ours_map - np.squeeze(error_map)).max(), 2e-3, name)
        self.assertEqual(glint("compare", a, a, "--metric", "flip", "--threshold", "0").returncode, 0)
        failed = glint("compare", a, b, "--metric", "flip", "--threshold", "0.001")
        self.assertEqual(failed.returncode, 2)
        self.assertIn("FAIL: flip ", failed.stdout)
        self.assertEqual(glint("compare", a, b, "--metric", "psnr").returncode, 1)
        self.assertEqual(glint("compare", a, b, "--ppd", "30").returncode, 1)  # --ppd is FLIP's
        self.assertEqual(glint("compare", a, b, "--metric", "flip", "--ppd", "0").returncode, 1)

    def test_stats_are_printed_and_recorded(self):
        # Whitted over a plane that fills the view, one point light above, no reflection: every
        # sample is one camera ray and one shadow ray, exactly.
        scene = {"film": {"width": 32, "height": 16, "spp": 3},
                 "camera": {"type": "pinhole", "position": [0, 1, 0], "look_at": [0, 0, 0.001]},
                 "integrator": {"type": "whitted"},
                 "materials": {"m": {"type": "phong", "color": 0.5}},
                 "shapes": [{"type": "plane", "normal": [0, 1, 0], "material": "m"}],
                 "lights": [{"type": "point", "position": [0, 3, 0]}]}
        path = self.write("s.json", scene)
        out = glint("render", path, "-o", self.dir, "--format", "exr", "--stats", "--quiet")
        self.assertEqual(out.returncode, 0, out.stderr)
        self.assertRegex(out.stderr, r"glint: stats: load [\d.]+s \(parse [\d.]+s, build [\d.]+s, BVH [\d.]+s, "
                                     r"pre-pass [\d.]+s\), render [\d.]+s, 1536 samples \(\d+ samples/s\), "
                                     r"1536 closest-hit and 1536 shadow rays \(\d+ rays/s, 2.00 a sample\), "
                                     r"peak memory [\d.]+ MiB, write [\d.]+s\n")
        header = (self.dir / "s.exr").read_bytes()
        start = header.index(b"glint:stats\0string\0") + len(b"glint:stats\0string\0")
        size = int.from_bytes(header[start:start + 4], "little")
        recorded = json.loads(header[start + 4:start + 4 + size])
        self.assertEqual((recorded["samples"], recorded["closest_hit_rays"], recorded["shadow_rays"]), (1536, 1536, 1536))
        self.assertEqual(recorded["rays_per_sample"], 2.0)
        for phase in ("parse", "build", "bvh", "prepass", "load", "render"):
            self.assertGreaterEqual(recorded[f"{phase}_seconds"], 0)
        self.assertGreaterEqual(recorded["load_seconds"], recorded["parse_seconds"] + recorded["build_seconds"])
        self.assertGreater(recorded["peak_memory_mib"], 1)

    def test_progress_off_a_terminal_is_plain_lines(self):
        path = self.write("s.json", small_scene(film={"width": 96, "height": 64, "spp": 2}))
        env = dict(os.environ, GLINT_PROGRESS_SECONDS="0")
        out = glint("render", path, "-o", self.dir / "out", "--format", "exr", env=env)
        self.assertEqual(out.returncode, 0, out.stderr)
        lines = re.findall(rf"^glint: {re.escape(str(path))}: (\d+)%, [\d.]+[kM]? samples/s, ETA [\d.]+s$",
                           out.stderr, re.M)
        self.assertTrue(lines, out.stderr)
        percents = [int(p) for p in lines]
        self.assertEqual(percents, sorted(set(percents)))
        self.assertLess(percents[-1], 100)
        self.assertNotIn("\r", out.stderr)

    def test_log_levels_and_log_file(self):
        path = self.write("s.json", small_scene(film={"width": 96, "height": 64, "spp": 2}))
        env = dict(os.environ, GLINT_PROGRESS_SECONDS="0")
        args = ["render", path, "-o", self.dir / "out", "--format", "exr"]
        quiet = glint(*args, "-q", env=env)
        self.assertEqual((quiet.returncode, quiet.stderr), (0, ""))
        normal = glint(*args, env=env)
        self.assertIn("glint: colour: ", normal.stderr)
        self.assertNotIn("glint: stats: ", normal.stderr)
        verbose = glint(*args, "--verbose", env=env)
        self.assertRegex(verbose.stderr, r"glint: stats: load .* rays/s, [\d.]+ a sample\), peak memory [\d.]+ MiB, write")
        self.assertIn("glint: textures: ", verbose.stderr)

        # The file gets what stderr shows, each line stamped, and appends across runs.
        log = self.dir / "logs" / "glint.log"
        log.parent.mkdir()
        for extra in ([], ["-q"]):
            out = glint(*args, "--log-file", log, *extra, env=env)
            self.assertEqual(out.returncode, 0, out.stderr)
        lines = log.read_text().splitlines()
        stamp = r"\d{4}-\d\d-\d\dT\d\d:\d\d:\d\dZ "
        self.assertTrue(all(re.match(stamp, l) for l in lines), lines)
        text = "\n".join(l[21:] for l in lines)
        self.assertIn("glint: colour: ", text)
        self.assertRegex(text, rf"glint: {re.escape(str(path))}: \d+%, ")
        self.assertIn(f"glint: {path} -> ", text)
        self.assertEqual(text.count("glint: colour: "), 1)  # the quiet run added nothing
        bad = glint("render", self.write("bad.json", {"film": {}}), "-o", self.dir / "out", "--log-file", log, "-q")
        self.assertEqual(bad.returncode, 2)
        failed = log.read_text().splitlines()[len(lines):]
        self.assertTrue(all(re.match(stamp, l) for l in failed), failed)
        self.assertTrue(any("glint: error: " in l for l in failed), failed)
        self.assertIn("rendered 0 of 1 scenes; failed:", failed[-2])

        # What cannot be a log is refused before anything renders.
        fifo = self.dir / "fifo"
        os.mkfifo(fifo)
        link = self.dir / "link.log"
        link.symlink_to(log)
        for target, message in ((fifo, "is not a regular file"), (link, "cannot open the log file"),
                                (self.dir / "missing" / "x.log", "cannot open the log file")):
            out = glint(*args, "--log-file", target)
            self.assertEqual(out.returncode, 1, out.stderr)
            self.assertIn(message, out.stderr)
        self.assertEqual(glint(*args, "--log-file").returncode, 1)
        self.assertEqual(glint("compare", "--log-file").returncode, 1)


class Commands(TempDirTest):
    def test_describe_film_and_fog(self):
        for block, param in (("film", "spp"), ("fog", "altitude")):
            out = glint("plugins", "--describe", block)
            self.assertEqual(out.returncode, 0, out.stderr)
            self.assertIn("(scene file block)", out.stdout)
            self.assertIn(param, out.stdout)
        blocks = json.loads(glint("plugins", "--json").stdout)["blocks"]
        self.assertEqual([b["name"] for b in blocks], ["film", "fog"])

    def test_info(self):
        path = self.write("s.json", small_scene())
        out = glint("info", path)
        self.assertEqual(out.returncode, 0, out.stderr)
        self.assertIn("film: 24x16, 1 spp", out.stdout)
        self.assertIn("sphere radius 0.5, bounds", out.stdout)
        self.assertIn("camera: pinhole at (0, 1, 4)", out.stdout)
        self.assertRegex(out.stdout, r"plugins used:\n  pinhole +\S+camera_pinhole.so")
        self.assertIn("bounds: (-0.5, 0, -0.5) - (0.5, 1, 0.5)", out.stdout)

    def test_info_json_resolves_scenes_as_render_finds_them(self):
        scene = small_scene()
        scene["shapes"][0]["transform"] = [{"translate": [1, 2, 3]}, {"scale": 2}]
        self.write("in/a.json", scene)
        self.write("in/sub/b.json", small_scene(film={"width": 8, "height": 8, "spp": 5}))
        self.write("in/broken.json", "{")
        out = glint("info", "--json", "--resolve", self.dir / "in", "-o", "o", "--passes", "2")
        self.assertEqual(out.returncode, 0, out.stderr)
        scenes = {Path(s["scene"]).name: s for s in json.loads(out.stdout)["scenes"]}
        self.assertEqual(sorted(scenes), ["a.json", "b.json", "broken.json"])
        self.assertIn("error", scenes["broken.json"])
        a, b = scenes["a.json"], scenes["b.json"]
        self.assertEqual(a["output_stem"], "o/a")
        self.assertEqual(b["output_stem"], "o/sub/b")
        self.assertEqual(a["film"]["spp"], 1)
        self.assertEqual([p["args"] for p in a["parts"]], [["--spp-range", "0:1"]])  # one pass a sample at most
        self.assertEqual([p["file"] for p in b["parts"]], ["o/sub/b.spp-0-2.exr", "o/sub/b.spp-2-5.exr"])
        self.assertEqual(a["integrator"], "whitted")  # the cheapest, when the scene names none
        self.assertEqual(a["signature"]["features"], ["delta_lights"])
        resolved = a["resolved"]
        self.assertEqual(resolved["film"]["filter"], "gaussian")
        self.assertEqual(resolved["camera"]["fov"], 45)
        self.assertEqual(resolved["materials"]["red"]["diffuse"], 0.6)
        # Translate, then scale 2 (steps apply in the order written): row by row, the last row 0 0 0 1.
        self.assertEqual(resolved["shapes"][0]["transform"], [2, 0, 0, 2, 0, 2, 0, 4, 0, 0, 2, 6, 0, 0, 0, 1])
        self.assertEqual(resolved["integrator"]["type"], "whitted")

    def test_plugins_json_has_every_schema(self):
        out = glint("plugins", "--json")
        self.assertEqual(out.returncode, 0, out.stderr)
        plugins = {(p["kind"], p["name"]): p for p in json.loads(out.stdout)["plugins"]}
        glass = {p["name"]: p for p in plugins[("material", "glass")]["params"]}
        self.assertEqual(glass["ior"]["default"], 1.5)
        self.assertEqual(glass["ior"]["min"], {"value": 0, "open": True})
        self.assertIn("bump", glass)  # the parameters every material has
        self.assertIn("transform_end", {p["name"] for p in plugins[("shape", "sphere")]["params"]})
        whitted = plugins[("integrator", "whitted")]["coverage"]
        self.assertEqual(whitted["transport"], ["delta_lights", "lens"])
        self.assertNotIn("coverage", plugins[("integrator", "auto")])

    def test_plugins_list_and_describe(self):
        out = glint("plugins")
        self.assertEqual(out.returncode, 0)
        self.assertRegex(out.stdout, r"integrator whitted\s+\S+integrator_whitted.so")
        out = glint("plugins", "--describe", "glass")
        self.assertIn('material "glass"', out.stdout)
        self.assertIn("ior (float, 1.5, > 0)", out.stdout)

    def test_plugin_reference_is_up_to_date(self):
        out = glint("plugins", "--markdown")
        committed = (SOURCE / "plugins" / "REFERENCE.md").read_text()
        self.assertEqual(out.stdout, committed,
                         "plugins/REFERENCE.md is stale: regenerate it with `glint plugins --markdown`")


class OutOfTreePlugin(TempDirTest):
    def test_template_builds_against_the_build_tree_and_renders(self):
        build = self.dir / "plugin-build"
        cfg = subprocess.run(["cmake", "-S", SOURCE / "plugins" / "template", "-B", build, "-G", "Ninja",
                              f"-Dglint_DIR={BUILD}", "-DCMAKE_BUILD_TYPE=Release"], capture_output=True, text=True)
        self.assertEqual(cfg.returncode, 0, cfg.stdout + cfg.stderr)
        b = subprocess.run(["cmake", "--build", build], capture_output=True, text=True)
        self.assertEqual(b.returncode, 0, b.stdout + b.stderr)
        # A square facing the camera, lit by ambient light only, so each pixel is the texture.
        scene = {
            "film": {"width": 8, "height": 8},
            "camera": {"type": "pinhole", "position": [0, 0, 5], "look_at": [0, 0, 0], "fov": 10},
            "materials": {"m": {"type": "phong", "ambient": 1, "diffuse": 0,
                                "color": {"type": "blend", "from": [1, 0, 0], "to": [0, 0, 1]}}},
            "shapes": [{"type": "mesh", "material": "m", "positions": [-1, -1, 0, 1, -1, 0, 1, 1, 0, -1, 1, 0],
                        "indices": [0, 1, 2, 0, 2, 3]}],
        }
        path = self.write("s.json", scene)
        out = glint("render", path, "-o", self.dir / "out", "--format", "exr", "--quiet", "--plugin-path", build)
        self.assertEqual(out.returncode, 0, out.stderr)
        stats, _ = image_stats(self.dir / "out" / "s.exr")
        self.assertAlmostEqual(stats["R"][1], 0.5, places=6)  # symmetric about x = 0
        self.assertAlmostEqual(stats["B"][1], 0.5, places=6)
        self.assertLess(stats["R"][0], 0.45)
        self.assertGreater(stats["R"][2], 0.55)
        listing = glint("plugins", "--plugin-path", build)
        self.assertRegex(listing.stdout, r"texture\s+blend\s+\S+texture_blend.so")
        # Without the path, the scene names the missing plugin.
        out = glint("render", path, "-o", self.dir / "out")
        self.assertEqual(out.returncode, 2)
        self.assertRegex(out.stderr, r'unknown texture type "blend" \(known: [a-z_, ]*\bchecker\b')

    def test_auto_picks_an_out_of_tree_integrator_where_it_is_cheapest(self):
        build = self.dir / "integrator-build"
        cfg = subprocess.run(["cmake", "-S", SOURCE / "tests" / "cli" / "out_of_tree_integrator", "-B", build,
                              "-G", "Ninja", f"-Dglint_DIR={BUILD}", "-DCMAKE_BUILD_TYPE=Release"],
                             capture_output=True, text=True)
        self.assertEqual(cfg.returncode, 0, cfg.stdout + cfg.stderr)
        b = subprocess.run(["cmake", "--build", build], capture_output=True, text=True)
        self.assertEqual(b.returncode, 0, b.stdout + b.stderr)
        sphere = {"type": "sphere", "center": [0, 0, 0], "radius": 1, "material": "m"}
        scene = {
            "film": {"width": 8, "height": 8},
            "camera": {"type": "pinhole", "position": [0, 0, 5], "look_at": [0, 0, 0], "fov": 10},
            "integrator": {"type": "auto"},
            "materials": {"m": {"type": "phong", "color": 0.5}},
            "shapes": [sphere],
            "lights": [{"type": "point", "position": [0, 4, 4]}],
        }
        path = self.write("s.json", scene)
        listing = json.loads(glint("plugins", "--json", "--plugin-path", build).stdout)
        flat = [p for p in listing["plugins"] if p["name"] == "flat"]
        self.assertEqual(flat[0]["coverage"], {"transport": ["delta_lights", "lens"], "cost": 0.5, "method": ""})
        # E S* D L with a point light: flat covers it and costs least.
        out = glint("render", path, "-o", self.dir / "out", "--format", "exr", "--plugin-path", build)
        self.assertEqual(out.returncode, 0, out.stderr)
        self.assertRegex(out.stderr, r'signature: [^\n]*  ->  flat\b')
        stats, _ = image_stats(self.dir / "out" / "s.exr")
        self.assertAlmostEqual(stats["R"][2], 0.25, places=6)  # the brightest pixel is flat's grey
        # An area light is beyond flat: auto moves on to the cheapest built-in that covers it.
        scene["lights"] = [{"type": "sphere", "center": [0, 4, 4], "radius": 0.5}]
        path = self.write("s.json", scene)
        out = glint("info", path, "--plugin-path", build)
        self.assertEqual(out.returncode, 0, out.stderr)
        self.assertIn("integrator: auto", out.stdout)
        self.assertIn("->  distributed", out.stdout)


class Install(TempDirTest):
    """`cmake --install` gives a glint that works on its own: plugins, data and libglint found
    relative to the installed program, the same pixels as the build tree, a plugin built against it."""

    def test_installed_glint_renders_the_bundled_scenes_as_the_build_tree_does(self):
        prefix = self.dir / "prefix"
        inst = subprocess.run(["cmake", "--install", BUILD, "--prefix", prefix], capture_output=True, text=True)
        self.assertEqual(inst.returncode, 0, inst.stdout + inst.stderr)
        installed = prefix / "bin" / "glint"
        self.assertTrue((prefix / "share" / "glint" / "ocio" / "config.ocio").is_file())
        self.assertTrue(any((prefix / "lib" / "glint" / "plugins").glob("material_*.so")))
        listing = subprocess.run([installed, "plugins"], capture_output=True, text=True)
        self.assertEqual(listing.returncode, 0, listing.stderr)
        self.assertRegex(listing.stdout, r"material\s+mirror\s+" + re.escape(str(prefix)))
        self.assertNotIn("not loaded", listing.stdout)
        args = ["render", SOURCE / "scenes", "--resolution", "32x24", "--spp", "1", "--quiet", "--format", "exr"]
        ours = subprocess.run([installed, *map(str, args), "-o", str(self.dir / "installed")],
                              capture_output=True, text=True)
        self.assertEqual(ours.returncode, 0, ours.stderr)
        theirs = glint(*args, "-o", self.dir / "build")
        self.assertEqual(theirs.returncode, 0, theirs.stderr)
        outputs = sorted(p.name for p in (self.dir / "build").glob("*.exr"))
        self.assertEqual(len(outputs), len([p for p in (SOURCE / "scenes").iterdir()
                                            if p.suffix in (".json", ".gltf", ".glb")]))
        self.assertEqual(outputs, sorted(p.name for p in (self.dir / "installed").glob("*.exr")))
        for name in outputs:  # every value in every channel (the headers differ in their time stamps)
            same = glint("compare", self.dir / "installed" / name, self.dir / "build" / name)
            self.assertEqual(same.returncode, 0, same.stderr)
            self.assertIn("values_differing 0\n", same.stdout, name)
        # The plugin template builds against the install and the installed glint loads it.
        build = self.dir / "plugin-build"
        cfg = subprocess.run(["cmake", "-S", SOURCE / "plugins" / "template", "-B", build, "-G", "Ninja",
                              f"-Dglint_DIR={prefix / 'lib' / 'cmake' / 'glint'}", "-DCMAKE_BUILD_TYPE=Release"],
                             capture_output=True, text=True)
        self.assertEqual(cfg.returncode, 0, cfg.stdout + cfg.stderr)
        b = subprocess.run(["cmake", "--build", build], capture_output=True, text=True)
        self.assertEqual(b.returncode, 0, b.stdout + b.stderr)
        listing = subprocess.run([installed, "plugins", "--plugin-path", build], capture_output=True, text=True)
        self.assertRegex(listing.stdout, r"texture\s+blend\s+\S+texture_blend.so")

    def test_cpack_builds_a_debian_package_with_the_plugins(self):
        if not shutil.which("dpkg-deb"):
            self.skipTest("dpkg-deb is not installed")
        if "GLINT_SANITIZE:BOOL=ON" in (BUILD / "CMakeCache.txt").read_text():
            self.skipTest("a package is built from the Release build, not the sanitizer one")
        out = subprocess.run(["cpack", "-G", "DEB", "-B", self.dir], cwd=BUILD, capture_output=True, text=True)
        self.assertEqual(out.returncode, 0, out.stdout + out.stderr)
        debs = list(self.dir.glob("glint_*.deb"))
        self.assertEqual(len(debs), 1, out.stdout)
        listing = subprocess.run(["dpkg-deb", "--contents", debs[0]], capture_output=True, text=True).stdout
        for path in ("./usr/bin/glint", "./usr/lib/glint/plugins/material_mirror.so", "./usr/lib/libglint.so",
                     "./usr/share/glint/ocio/config.ocio", "./usr/share/doc/glint/LICENSE",
                     "./usr/include/glint/contract/plugin.h", "./usr/lib/cmake/glint/glintConfig.cmake"):
            self.assertIn(path, listing)
        control = subprocess.run(["dpkg-deb", "--field", debs[0], "Depends"], capture_output=True, text=True).stdout
        for library in ("libembree3", "libopenimageio", "libtbb"):
            self.assertIn(library, control)

    def test_a_glint_without_plugins_says_where_it_looked(self):
        prefix = self.dir / "prefix"
        inst = subprocess.run(["cmake", "--install", BUILD, "--prefix", prefix], capture_output=True, text=True)
        self.assertEqual(inst.returncode, 0, inst.stdout + inst.stderr)
        shutil.rmtree(prefix / "lib" / "glint" / "plugins")
        env = {k: v for k, v in os.environ.items() if k != "GLINT_PLUGIN_PATH"}
        out = subprocess.run([prefix / "bin" / "glint", "render", SOURCE / "scenes" / "whitted.json",
                              "-o", self.dir / "out"], capture_output=True, text=True, env=env)
        self.assertEqual(out.returncode, 2)
        self.assertIn("folders hold no plugin files (*.so): " + str(prefix / "lib" / "glint" / "plugins"), out.stderr)


class Gltf(TempDirTest):
    """glTF 2.0 files as scenes: rendered directly, errors that name them, assets in folders."""

    def test_render_and_info(self):
        scene = SOURCE / "scenes" / "gltf_scene.gltf"
        out = glint("render", scene, "-o", self.dir, "--resolution", "64x48", "--format", "exr", "--quiet")
        self.assertEqual(out.returncode, 0, out.stderr)
        stats, size = image_stats(self.dir / "gltf_scene.exr")
        self.assertEqual(size, (64, 48))
        self.assertGreater(stats["R"][1], 0.05)  # lit, not black
        info = glint("info", scene)
        self.assertEqual(info.returncode, 0, info.stderr)
        self.assertIn("film: 640x480", info.stdout)  # 480 high, aspectRatio 4/3
        self.assertIn("gold_metal: principled", info.stdout)
        self.assertIn("clear_glass: glass", info.stdout)
        self.assertIn("diffuse_white: principled", info.stdout)
        self.assertIn("integrator: auto", info.stdout)
        self.assertIn("spot (delta) at (3.5, 6, 2.5)", info.stdout)
        self.assertIn("camera: pinhole at (1.68232, 1.9, 6.27852)", info.stdout)  # (0, 1.9, 6.5) turned 15 deg

    def test_same_image_as_the_scene_written_by_hand(self):
        """scenes/gltf_scene.gltf against its twin in glint's own terms: the node transforms as
        glint transform steps, the camera and lights placed by hand, the documented material and
        unit mapping (docs/gltf.md)."""
        gltf = SOURCE / "scenes" / "gltf_scene.gltf"
        s12, c12, s15, c15 = (f(math.radians(a)) for a, f in ((12, math.sin), (12, math.cos), (15, math.sin),
                                                                (15, math.cos)))
        eye = [6.5 * s15, 1.9, 6.5 * c15]  # the rig turns (0, 1.9, 6.5) by 15 degrees about y
        forward = [-c12 * s15, -s12, -c12 * c15]  # -z tilted down 12 degrees, then turned
        group = [{"scale": 1.25}, {"rotate": {"axis": [0, 1, 0], "angle": 30}}]

        def principled(color, metallic, roughness):
            return {"type": "principled", "base_color": color, "metallic": metallic, "roughness": roughness}

        def mesh(index, material, steps):
            return {"type": "mesh", "file": str(gltf), "mesh": index, "primitive": 0, "material": material,
                    "transform": steps}

        scene = {
            "camera": {"type": "pinhole", "position": eye, "look_at": [e + f for e, f in zip(eye, forward)],
                       "up": [-s12 * s15, c12, -s12 * c15], "fov": 40},
            "integrator": {"type": "auto"},
            "materials": {"floor": principled([0.8, 0.8, 0.75], 0, 0.9), "red": principled([0.7, 0.12, 0.1], 0, 0.4),
                          "gold": principled([0.95, 0.75, 0.35], 1, 0.05),
                          "glass": {"type": "glass", "ior": 1.45, "tint": [0.95, 1.0, 0.97]}},
            "shapes": [mesh(0, "floor", []),
                       mesh(1, "gold", [{"translate": [-1.1, 0.5, 0]}] + group),
                       mesh(2, "glass", [{"translate": [1.1, 0.5, 0.3]}] + group),
                       mesh(3, "red", [{"rotate": {"axis": [0, 1, 0], "angle": 20}}, {"translate": [0, 0.4, -1.3]}]
                            + group)],
            # Candela / pi, with 1/d^2 (docs/gltf.md, light units).
            "lights": [{"type": "point", "position": [-3, 5, 4], "falloff": "inverse_square",
                        "color": [c * 70 / math.pi for c in (1, 0.95, 0.9)]},
                       {"type": "spot", "position": [3.5, 6, 2.5], "direction": [0.3 - 3.5, -6, -2.5],
                        "inner_angle": 12, "outer_angle": 22, "falloff": "inverse_square",
                        "color": [c * 120 / math.pi for c in (0.9, 0.95, 1)]}],
        }
        twin = self.write("twin.json", scene)
        for path in (gltf, twin):
            out = glint("render", path, "-o", self.dir, "--resolution", "160x120", "--spp", "2", "--format", "exr",
                        "--quiet", "--allow-path", SOURCE / "scenes")  # the twin names the bundled file
            self.assertEqual(out.returncode, 0, out.stderr)
        cmp = glint("compare", self.dir / "gltf_scene.exr", self.dir / "twin.exr", "--threshold", "1e-5")
        self.assertEqual(cmp.returncode, 0, cmp.stdout + cmp.stderr)
        print(cmp.stdout.strip())

    def test_malformed_gltf_names_the_file(self):
        bad = self.write("broken.gltf", '{"asset": {"version": "2.0"}, "nodes": [')
        out = glint("render", bad, "-o", self.dir / "out")
        self.assertEqual(out.returncode, 2)
        self.assertIn(f"{bad}: cannot read glTF", out.stderr)
        nocam = self.dir / "nocam.glb"
        shutil.copy(SOURCE / "scenes" / "assets" / "knot.glb", nocam)
        out = glint("render", nocam, "-o", self.dir / "out", "--resolution", "32x24", "--spp", "1")
        self.assertEqual(out.returncode, 0, out.stderr)
        self.assertIn(f"{nocam}: warning: it has no camera; framed from the front", out.stderr)
        self.assertIn(f"{nocam}: warning: it has no lights; lit by a uniform white environment", out.stderr)

    def test_folder_renders_gltf_files_with_or_without_a_camera(self):
        (self.dir / "scenes" / "assets").mkdir(parents=True)
        for name in ("gltf_scene.gltf", "gltf_mesh.json", "assets/knot.glb"):
            shutil.copy(SOURCE / "scenes" / name, self.dir / "scenes" / name)
        out = glint("render", self.dir / "scenes", "-o", self.dir / "out", "--resolution", "32x24", "--format", "exr",
                    "--spp", "1")
        self.assertEqual(out.returncode, 0, out.stderr)
        made = sorted(str(p.relative_to(self.dir / "out")) for p in (self.dir / "out").rglob("*.exr"))
        self.assertEqual(made, ["assets/knot.exr", "gltf_mesh.exr", "gltf_scene.exr"])


class Synth(TempDirTest):
    EXAMPLE = SOURCE / "scenes" / "textures" / "example_pebbles.png"

    def synth(self, out, *extra):
        return glint("synth", self.EXAMPLE, "-o", out, "--size", "48x40", "--levels", "2", "--iterations", "2", *extra)

    def test_writes_the_texture_deterministically(self):
        out = self.synth(self.dir / "a.png", "--seed", "3", "--tileable")
        self.assertEqual(out.returncode, 0, out.stderr)
        self.assertIn("-> " + str(self.dir / "a.png") + " (48x40, tileable)", out.stderr)
        stats, size = image_stats(self.dir / "a.png")
        self.assertEqual(size, (48, 40))
        self.assertGreater(stats["R"][2], stats["R"][0])  # not flat
        self.assertEqual(self.synth(self.dir / "b.png", "--seed", "3", "--tileable").returncode, 0)
        self.assertEqual(self.synth(self.dir / "c.png", "--seed", "4", "--tileable").returncode, 0)
        self.assertEqual((self.dir / "a.png").read_bytes(), (self.dir / "b.png").read_bytes())
        self.assertNotEqual((self.dir / "a.png").read_bytes(), (self.dir / "c.png").read_bytes())
        self.assertEqual(sorted(p.name for p in self.dir.iterdir()), ["a.png", "b.png", "c.png"])  # no temporaries

    def test_errors(self):
        missing = self.dir / "nope.png"
        out = glint("synth", missing, "-o", self.dir / "o.png", "--size", "32x32")
        self.assertEqual(out.returncode, 2)
        self.assertIn(f"glint synth: cannot read {missing}: no such file", out.stderr)
        self.assertFalse((self.dir / "o.png").exists())
        garbage = self.write("garbage.png", "not a png")
        out = glint("synth", garbage, "-o", self.dir / "o.png", "--size", "32x32")
        self.assertEqual(out.returncode, 2)
        self.assertIn(f"glint synth: cannot read {garbage}", out.stderr)
        for size, message in (("0x10", '--size width needs an integer in [1, 8192], not "0"'),
                              ("big", '--size needs WxH (e.g. 256x256), not "big"')):
            out = glint("synth", self.EXAMPLE, "-o", self.dir / "o.png", "--size", size)
            self.assertEqual(out.returncode, 1)
            self.assertIn(message, out.stderr)
        out = self.synth(self.dir / "o.png", "--levels", "5")
        self.assertEqual(out.returncode, 1)
        self.assertIn("use fewer levels", out.stderr)
        out = glint("synth", self.EXAMPLE, "--size", "32x32")
        self.assertEqual(out.returncode, 1)
        self.assertIn("synth needs an output file (-o OUT)", out.stderr)


if __name__ == "__main__":
    unittest.main()
