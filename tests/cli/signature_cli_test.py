"""The light-transport signature as a user sees it: `glint info` prints it, a render with a method
that misses paths warns once with the paths it misses, and the auto integrator says what it chose."""
import os
import unittest

from cli_test import TempDirTest, glint

FLOOR = {"type": "mesh", "name": "floor", "material": "floor",
                "positions": [-20, 0, -20, 20, 0, -20, 20, 0, 20, -20, 0, 20], "indices": [0, 2, 1, 0, 3, 2]}


def glass_ball_scene(integrator="whitted", falloff="inverse_square"):
    return {
        "film": {"width": 24, "height": 16},
        "camera": {"type": "pinhole", "position": [0, 2, 6], "look_at": [0, 0.5, 0]},
        "integrator": {"type": integrator},
        "materials": {"floor": {"type": "phong", "color": 0.8}, "glass": {"type": "glass", "ior": 1.5}},
        "shapes": [FLOOR,
                   {"type": "sphere", "name": "ball", "material": "glass", "center": [0, 1, 0], "radius": 0.5}],
        "lights": [{"type": "point", "position": [0, 4, 0], "color": 4, "falloff": falloff}],
    }


def line_of(text, key):
    """Line number (1-based) of the first line holding key in a JSON text."""
    return text[: text.index(key)].count("\n") + 1


class Signature(TempDirTest):
    def test_info_prints_the_signature(self):
        scene = self.write("caustic.json", glass_ball_scene())
        out = glint("info", scene)
        self.assertEqual(out.returncode, 0, out.stderr)
        self.assertIn('signature: E S* D S+ L  (caustics: glass sphere "ball" over diffuse "floor")\n', out.stdout)

    def test_whitted_scene_is_whitted(self):
        out = glint("info", os.path.join(os.environ.get("GLINT_SOURCE_DIR", "."), "scenes/whitted.json"))
        self.assertEqual(out.returncode, 0, out.stderr)
        self.assertIn("signature: E S* D L\n", out.stdout)
        self.assertNotIn("misses", out.stdout)

    def test_whitted_on_a_caustic_scene_warns_once(self):
        path = self.write("caustic.json", glass_ball_scene())
        line = line_of(path.read_text(), '"integrator"')
        warning = (f'{path}:{line}: warning: whitted misses L S+ D paths (caustics of "ball" on "floor"); '
                   'try "auto" or "light_tracer"')
        info = glint("info", path)
        self.assertIn(warning + "\n", info.stdout)
        out = glint("render", path, "-o", self.dir / "out", "--quiet")
        self.assertEqual(out.returncode, 0, out.stderr)
        self.assertEqual(out.stderr.count("misses"), 1, out.stderr)
        self.assertIn(warning + "\n", out.stderr)

    def test_no_warning_without_photons(self):
        # POV-Ray's no-falloff light has no finite power: no caustics, nothing missed.
        path = self.write("pov.json", glass_ball_scene(falloff="none"))
        out = glint("render", path, "-o", self.dir / "out", "--quiet")
        self.assertEqual(out.returncode, 0, out.stderr)
        self.assertNotIn("warning", out.stderr)

    def test_auto_says_what_it_chose(self):
        path = self.write("auto.json", glass_ball_scene(integrator="auto"))
        line = line_of(path.read_text(), '"integrator"')
        out = glint("render", path, "-o", self.dir / "out", "--quiet")
        self.assertEqual(out.returncode, 0, out.stderr)
        self.assertIn(f'{path}:{line}: signature: E S* D S+ L  ->  whitted + caustic photons '
                      '(glass sphere "ball" over diffuse "floor"); integrator "light_tracer"\n', out.stderr)
        self.assertNotIn("warning", out.stderr)

    def test_auto_on_a_whitted_scene(self):
        path = self.write("auto.json", glass_ball_scene(integrator="auto", falloff="none"))
        out = glint("info", path)
        self.assertEqual(out.returncode, 0, out.stderr)
        self.assertIn(": signature: E S* D L  ->  whitted\n", out.stdout)


if __name__ == "__main__":
    unittest.main()
