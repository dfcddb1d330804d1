"""The POV-Ray exporter against glint's own schemas (`glint plugins --json`), so that it cannot
drift from them: every parameter it says it exports exists; every other parameter, set away from
its default, is refused by name; a scene writing out every parameter of every exported plugin
exports; and every bundled scene exports."""
import json
import os
import shutil
import subprocess
import sys
import tempfile
import unittest
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
GLINT = os.environ.get("GLINT", str(ROOT / "build" / "bin" / "glint"))
# The scenes written here, in a temporary folder, name the bundled textures.
os.environ["GLINT_ALLOW_PATH"] = str(ROOT / "scenes")
sys.path.insert(0, str(ROOT / "tools"))
import export_pov  # noqa: E402

PLUGINS = {(p["kind"], p["name"]): p for p in json.loads(
    subprocess.run([GLINT, "plugins", "--json"], capture_output=True, text=True, check=True).stdout)["plugins"]}

# Values for parameters that have no default (required ones, and optional ones such as a mesh's
# inline data): what a scene writing "every parameter" needs besides the defaults.
TRIANGLE = {"positions": [-1, 0, -1, 1, 0, -1, 0, 0, 1], "indices": [0, 1, 2]}
NO_DEFAULT = {
    ("light", "point"): {"position": [0, 5, 0]},
    ("light", "directional"): {"direction": [0, -1, 0]},
    ("light", "spot"): {"position": [0, 5, 0], "direction": [0, -1, 0]},
    ("light", "rect"): {"center": [0, 5, 0], "power": 20},
    ("light", "disc"): {"center": [0, 5, 0], "radius": 0.5, "power": 20},
    ("light", "sphere"): {"center": [0, 5, 0], "radius": 0.5, "power": 20},
    ("camera", "pinhole"): {"aspect": 1.5},
    ("camera", "thin_lens"): {"aspect": 1.5},
    ("integrator", "auto"): {"photons": 1000},
    ("material", "phong"): {"bump": {"type": "noise", "scale": 0.1}},
    ("material", "mirror"): {"bump": {"type": "granite"}},
    ("material", "glass"): {"bump": {"type": "stripes"}},
    ("shape", "sphere"): {"transform_end": [{"translate": [0, 0.1, 0]}]},
    ("light", "environment"): {"file": str(ROOT / "scenes" / "textures" / "sky.hdr")},
    ("shape", "instance"): {"shapes": [{"type": "sphere"}], "grid": [2, 1, 2], "rotate_jitter": 30},
    ("texture", "image"): {"file": str(ROOT / "scenes" / "textures" / "chart.png")},
    ("texture", "synthesized"): {"example": str(ROOT / "scenes" / "textures" / "example_pebbles.png"),
                                 "size": [32, 32], "levels": 1, "iterations": 1},
    ("shape", "csg"): {"operation": "union", "shapes": [{"type": "sphere"}, {"type": "box"}]},
    ("shape", "polygon"): {"points": [0, 0, 0, 1, 0, 0, 0, 1, 0]},
    ("shape", "bezier_patch"): {"points": [float(x) for i in range(16) for x in (i % 4, i // 4, 0)]},
    ("shape", "mesh"): TRIANGLE,
    ("shape", "subdiv"): {"positions": [x for i in range(8) for x in (i & 1, i >> 1 & 1, i >> 2 & 1)],
                          "face_counts": [4] * 6,
                          "face_indices": [0, 2, 3, 1, 4, 5, 7, 6, 0, 1, 5, 4, 2, 6, 7, 3, 0, 4, 6, 2, 1, 3, 7, 5]},
    ("shape", "quadric"): {"coefficients": [1, 1, 1, 0, 0, 0, 0, 0, 0, -1]},
}


def defaults(kind, name):
    """Every parameter that has a default, at its default, plus the values above."""
    node = {"type": name}
    for p in PLUGINS[(kind, name)]["params"]:
        if "default" in p:
            node[p["name"]] = p["default"]
    node.update(NO_DEFAULT.get((kind, name), {}))
    return node


def scene_with(kind, node):
    scene = {"film": {"width": 8, "height": 6}, "camera": {"type": "pinhole", "position": [0, 1, 5]},
             "materials": {"m": {"type": "phong"}}, "shapes": [{"type": "sphere", "material": "m"}],
             "lights": [{"type": "point", "position": [0, 5, 5]}]}
    if kind == "camera":
        scene["camera"] = node
    elif kind == "integrator":
        scene["integrator"] = node
    elif kind == "light":
        scene["lights"] = [node]
    elif kind == "material":
        scene["materials"] = {"m": node}
    elif kind == "texture":
        scene["materials"] = {"m": {"type": "phong", "color": node}}
    elif kind == "shape":
        scene["shapes"] = [dict(node, material="m")]
    return scene


def moved(p):
    """A value away from the parameter's default that its schema accepts, or None."""
    d = p.get("default")
    if p["type"] == "color|texture" and d is None:
        return 0.5  # an optional texture (a bump or normal map), given
    if p["type"] == "bool":
        return not d
    if p["type"] in ("float", "int") and isinstance(d, (int, float)):
        lo = p.get("min", {}).get("value", -1e9)
        hi = p.get("max", {}).get("value", 1e9)
        for v in (d + 1, d - 1, (d + hi) / 2 if p["type"] == "float" else None):
            if v is not None and lo < v < hi and v != d:
                return int(v) if p["type"] == "int" else v
    return None


class ExportCoverage(unittest.TestCase):
    def setUp(self):
        self.dir = Path(tempfile.mkdtemp(prefix="glint-export-"))

    def export(self, scene):
        path = self.dir / "s.json"
        path.write_text(json.dumps(scene))
        return export_pov.export(str(path), glint=GLINT, asset_dir=str(self.dir))

    def test_every_exported_parameter_is_in_the_schema(self):
        for (kind, name), handled in export_pov.EXPORTED.items():
            with self.subTest(plugin=name):
                self.assertIn((kind, name), PLUGINS, f"{kind} {name} is exported but glint has no such plugin")
                params = {p["name"] for p in PLUGINS[(kind, name)]["params"]}
                self.assertEqual(handled - params, set(), f"{kind} {name}: exported parameters glint lacks")

    def test_a_scene_with_every_parameter_of_every_exported_plugin_exports(self):
        for kind, name in export_pov.EXPORTED:
            with self.subTest(plugin=name):
                text = self.export(scene_with(kind, defaults(kind, name)))
                self.assertIn("#version 3.7;", text)
                self.assert_povray_reads(text)

    def assert_povray_reads(self, text):
        """POV-Ray, where installed, parses and renders the export (8 x 6, no file)."""
        if not shutil.which("povray"):
            return
        pov = self.dir / "s.pov"
        pov.write_text(text)
        run = subprocess.run(["povray", f"+I{pov}", "-F", "-D", "+W8", "+H6", "-GA", "+WT1"], capture_output=True,
                             text=True, cwd=self.dir, env=dict(os.environ, HOME=str(self.dir)), timeout=300)
        self.assertEqual(run.returncode, 0, run.stderr[-2000:])

    def test_a_parameter_without_an_export_is_refused_by_name(self):
        refused = []
        for kind, name in export_pov.EXPORTED:
            for p in PLUGINS[(kind, name)]["params"]:
                if p["name"] in export_pov.EXPORTED[(kind, name)]:
                    continue
                value = moved(p)
                if value is None:
                    continue
                node = dict(defaults(kind, name), **{p["name"]: value})
                with self.subTest(plugin=name, parameter=p["name"]):
                    with self.assertRaises(export_pov.ExportError) as e:
                        self.export(scene_with(kind, node))
                    self.assertIn(f'parameter "{p["name"]}" has no POV-Ray export', str(e.exception))
                    refused.append(f"{name}.{p['name']}")
        print("\nrefused when set: " + ", ".join(refused))
        self.assertIn("phong.normal_map", refused)

    def test_a_smooth_mirror_written_with_roughness_0_exports(self):
        out = self.export(scene_with("material", {"type": "mirror", "roughness": 0}))
        self.assertIn("reflection", out)

    def test_every_bundled_scene_exports(self):
        exported, bundled = [], sorted((ROOT / "scenes").glob("*.json")) + sorted((ROOT / "scenes").glob("*.gltf"))
        for scene in bundled:
            with self.subTest(scene=scene.name):
                try:
                    export_pov.export(str(scene), 40, 30, glint=GLINT, asset_dir=str(self.dir))
                    exported.append(scene.name)
                except export_pov.ExportError as e:
                    if "LeakSanitizer has encountered a fatal error" in str(e):
                        # The sanitizer build's leak checker crashes at exit after a Loop
                        # subdivision under ctest (tools/test.sh says more); not the exporter's.
                        print(f"\n{scene.name}: skipped, LeakSanitizer's own crash at exit")
                        continue
                    raise
        print(f"\n{len(exported)} of {len(bundled)} bundled scenes export")
        self.assertGreaterEqual(len(bundled), 26)


if __name__ == "__main__":
    unittest.main()
