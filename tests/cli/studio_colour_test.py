"""glint under a studio's OpenColorIO config whose scene_linear is ACEScg: its linear Rec.709
pixels must reach the display as OpenColorIO itself converts them, not be taken for ACEScg.

The configs are made here with PyOpenColorIO (pinned in tools/requirements.txt), their matrices
computed from the colour spaces' chromaticities (Bradford adaptation), independently of glint's."""
import json
import os
import shutil
import struct
import subprocess
import sys
import tempfile
import unittest
import zlib
from pathlib import Path

import numpy as np

GLINT = os.environ.get("GLINT", "glint")

try:
    import PyOpenColorIO as ocio
except ImportError:  # tools/setup.sh installs it; say so rather than fail obscurely
    ocio = None

D65, D60 = (0.3127, 0.3290), (0.32168, 0.33767)
REC709 = ((0.64, 0.33), (0.30, 0.60), (0.15, 0.06))
AP0 = ((0.7347, 0.2653), (0.0, 1.0), (0.0001, -0.0770))
AP1 = ((0.713, 0.293), (0.165, 0.830), (0.128, 0.044))
BRADFORD = np.array([[0.8951, 0.2664, -0.1614], [-0.7502, 1.7135, 0.0367], [0.0389, -0.0685, 1.0296]])


def xyz(xy):
    return np.array([xy[0] / xy[1], 1.0, (1 - xy[0] - xy[1]) / xy[1]])


def rgb_to_xyz(primaries, white):
    p = np.stack([xyz(c) for c in primaries], axis=1)
    return p * np.linalg.solve(p, xyz(white))


def adapt(src, dst):
    lms_src, lms_dst = BRADFORD @ xyz(src), BRADFORD @ xyz(dst)
    return np.linalg.inv(BRADFORD) @ np.diag(lms_dst / lms_src) @ BRADFORD


XYZ_TO_AP0 = np.linalg.inv(rgb_to_xyz(AP0, D60)) @ adapt(D65, D60)
REC709_TO_XYZ = rgb_to_xyz(REC709, D65)
REC709_TO_AP0 = XYZ_TO_AP0 @ REC709_TO_XYZ
AP1_TO_AP0 = np.linalg.inv(rgb_to_xyz(AP0, D60)) @ rgb_to_xyz(AP1, D60)


def matrix(m):
    t = ocio.MatrixTransform()
    t.setMatrix([*m[0], 0, *m[1], 0, *m[2], 0, 0, 0, 0, 1])
    return t


def studio_config(path, with_rec709_space):
    """ACES2065-1 as the reference, scene_linear ACEScg, both interchange roles, one sRGB display."""
    c = ocio.Config()
    c.setMajorVersion(2)
    c.setMinorVersion(1)  # readable by the OpenColorIO 2.1 glint is built with
    spaces = [("ACES2065-1", None), ("ACEScg", AP1_TO_AP0), ("CIE-XYZ-D65", XYZ_TO_AP0)]
    if with_rec709_space:
        spaces.append(("Linear Rec.709 (sRGB)", REC709_TO_AP0))
    for name, to_reference in spaces:
        cs = ocio.ColorSpace(name=name)
        if to_reference is not None:
            cs.setTransform(matrix(to_reference), ocio.COLORSPACE_DIR_TO_REFERENCE)
        c.addColorSpace(cs)
    display = ocio.ColorSpace(name="sRGB - Display")
    curve = ocio.ExponentWithLinearTransform(gamma=[2.4] * 3 + [1], offset=[0.055] * 3 + [0],
                                             direction=ocio.TRANSFORM_DIR_INVERSE)
    display.setTransform(ocio.GroupTransform([matrix(np.linalg.inv(REC709_TO_AP0)), curve]),
                         ocio.COLORSPACE_DIR_FROM_REFERENCE)
    c.addColorSpace(display)
    for role, name in [("scene_linear", "ACEScg"), ("default", "ACEScg"), ("reference", "ACES2065-1"),
                       ("aces_interchange", "ACES2065-1"), ("cie_xyz_d65_interchange", "CIE-XYZ-D65")]:
        c.setRole(role, name)
    c.addDisplayView("sRGB", "Standard", "sRGB - Display")
    c.setActiveDisplays("sRGB")
    c.setActiveViews("Standard")
    c.validate()
    Path(path).write_text(c.serialize())
    return c


def paeth(a, b, c):
    p = a + b - c
    pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
    return a if pa <= pb and pa <= pc else b if pb <= pc else c


def read_png(path):
    """An 8-bit RGB or RGBA, non-interlaced PNG as (h, w, 3) ints."""
    data = Path(path).read_bytes()
    pos, chunks = 8, {}
    while pos < len(data):
        n, kind = struct.unpack(">I4s", data[pos:pos + 8])
        chunks.setdefault(kind, []).append(data[pos + 8:pos + 8 + n])
        pos += 12 + n
    w, h, depth, colour = struct.unpack(">IIBB", chunks[b"IHDR"][0][:10])
    assert depth == 8 and colour in (2, 6), (depth, colour)
    bpp, raw = (3 if colour == 2 else 4), zlib.decompress(b"".join(chunks[b"IDAT"]))
    stride, rows, prev = w * (3 if colour == 2 else 4), [], [0] * (w * (3 if colour == 2 else 4))
    for y in range(h):
        kind, line, out = raw[y * (stride + 1)], raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)], []
        for i, v in enumerate(line):
            a, b, c = (out[i - bpp] if i >= bpp else 0), prev[i], (prev[i - bpp] if i >= bpp else 0)
            out.append((v + [0, a, b, (a + b) // 2, paeth(a, b, c)][kind]) & 255)
        rows.append(out)
        prev = out
    return np.array(rows, dtype=int).reshape(h, w, bpp)[:, :, :3]


COLOURS = [[0.9, 0.05, 0.02], [0.05, 0.8, 0.1], [0.02, 0.1, 0.9], [0.18, 0.18, 0.18], [0.7, 0.4, 0.1]]
SCENE = {  # ambient only, so each pixel is a material's colour or the background, exactly
    "film": {"width": 24, "height": 16},
    "camera": {"type": "pinhole", "position": [0, 0, 5], "look_at": [0, 0, 0], "fov": 30},
    "ambient_light": 1,
    "materials": {f"m{i}": {"type": "phong", "ambient": 1, "diffuse": 0, "specular": 0, "color": c}
                  for i, c in enumerate(COLOURS[:4])},
    "shapes": [{"type": "sphere", "center": [x, 0, 0], "radius": 0.45, "material": f"m{i}"}
               for i, x in enumerate([-1.5, -0.5, 0.5, 1.5])],
    "background": COLOURS[4],
}


@unittest.skipIf(ocio is None, "PyOpenColorIO is not installed (tools/setup.sh installs it)")
class StudioConfig(unittest.TestCase):
    def setUp(self):
        self.dir = Path(tempfile.mkdtemp(prefix="glint-colour-"))
        (self.dir / "s.json").write_text(json.dumps(SCENE))

    def tearDown(self):
        shutil.rmtree(self.dir, ignore_errors=True)

    def render(self, config):
        env = dict(os.environ, OCIO=str(config))
        out = subprocess.run([GLINT, "render", self.dir / "s.json", "-o", self.dir / config.stem, "--format", "png"],
                             capture_output=True, text=True, env=env, timeout=120)
        self.assertEqual(out.returncode, 0, out.stderr)
        return read_png(self.dir / config.stem / "s.png"), out.stderr

    def check(self, with_rec709_space, source, entered_as):
        config = self.dir / ("named.ocio" if with_rec709_space else "interchange.ocio")
        c = studio_config(config, with_rec709_space)
        png, log = self.render(config)
        self.assertIn(entered_as, log)

        def display(rgb, src):
            t = ocio.DisplayViewTransform(src=src, display="sRGB", view="Standard")
            pixels = np.ascontiguousarray(rgb, dtype=np.float32).copy()
            c.getProcessor(t).getDefaultCPUProcessor().applyRGB(pixels)
            return np.round(np.clip(pixels, 0, 1) * 255).astype(int).reshape(-1, 3)

        # Every pixel is one of the scene's flat colours (one sample at each pixel centre).
        linear = np.array(COLOURS, dtype=np.float64)
        expected = display(linear if source != "CIE-XYZ-D65" else linear @ REC709_TO_XYZ.T, source)
        pixels = png.reshape(-1, 3)
        nearest = np.abs(pixels[:, None, :] - expected[None, :, :]).max(axis=2)
        self.assertLessEqual(nearest.min(axis=1).max(), 1)  # rounding only
        self.assertEqual(set(nearest.argmin(axis=1)), set(range(len(COLOURS))))  # each colour is there
        # The test can fail: the same colours taken for ACEScg are far off.
        naive = display(linear, "ACEScg")
        self.assertGreater(np.abs(naive - expected).max(), 20)

    def test_a_config_that_names_linear_rec709(self):
        self.check(True, "Linear Rec.709 (sRGB)", "glint's linear Rec.709 is its \"Linear Rec.709 (sRGB)\"")

    def test_a_config_with_only_interchange_roles(self):
        self.check(False, "CIE-XYZ-D65", "glint's linear Rec.709 enters it as CIE XYZ D65")

    def test_textures_come_in_through_the_same_config(self):
        # A flat ACEScg texture, shown by an ambient-only material: the EXR (linear Rec.709) holds
        # OpenColorIO's own conversion of its texels, to half-float rounding (textures are half).
        sys.path.insert(0, str(Path(__file__).resolve().parents[2] / "tools"))
        from exr import read_exr, write_exr
        acescg = np.array([0.6, 0.2, 0.05], dtype=np.float32)
        write_exr(self.dir / "acescg.exr", np.tile(acescg, (4, 4, 1)))
        scene = {"film": {"width": 8, "height": 6}, "ambient_light": 1, "background": 0,
                 "camera": {"type": "pinhole", "position": [0, 0, 1], "look_at": [0, 0, 0]},
                 "materials": {"m": {"type": "phong", "ambient": 1, "diffuse": 0, "specular": 0,
                                     "color": {"type": "image", "file": "acescg.exr", "colorspace": "ACEScg"}}},
                 "shapes": [{"type": "plane", "normal": [0, 0, 1], "material": "m"}]}
        (self.dir / "t.json").write_text(json.dumps(scene))
        for with_rec709_space in (True, False):
            config = self.dir / ("named.ocio" if with_rec709_space else "interchange.ocio")
            c = studio_config(config, with_rec709_space)
            env = dict(os.environ, OCIO=str(config), GLINT_TEXTURE_CACHE=str(self.dir / "cache"))
            out = subprocess.run([GLINT, "render", self.dir / "t.json", "-o", self.dir / config.stem, "--format", "exr"],
                                 capture_output=True, text=True, env=env, timeout=120)
            self.assertEqual(out.returncode, 0, out.stderr)
            pixels = read_exr(self.dir / config.stem / "t.exr").reshape(-1, 3)
            target = "Linear Rec.709 (sRGB)" if with_rec709_space else "CIE-XYZ-D65"
            expected = acescg.copy().reshape(1, 3)
            c.getProcessor("ACEScg", target).getDefaultCPUProcessor().applyRGB(expected)
            if not with_rec709_space:
                expected = expected @ np.linalg.inv(REC709_TO_XYZ).T
            self.assertLess(np.abs(pixels / expected - 1).max(), 1e-3, (pixels[0], expected))
            self.assertGreater(np.abs(pixels[0] - acescg).max(), 0.05)  # taken as Rec.709 it would be far off
        # A name the config lacks is refused, listing what it has.
        scene["materials"]["m"]["color"]["colorspace"] = "ACEScc"
        (self.dir / "t.json").write_text(json.dumps(scene))
        out = subprocess.run([GLINT, "render", self.dir / "t.json", "-o", self.dir / "bad"], capture_output=True,
                             text=True, env=dict(os.environ, OCIO=str(config)), timeout=120)
        self.assertEqual(out.returncode, 2)
        self.assertIn('unknown colour space "ACEScc"', out.stderr)
        self.assertIn("ACEScg, CIE-XYZ-D65", out.stderr)

    def test_builtin_config_uris_need_a_newer_opencolorio(self):
        out = subprocess.run([GLINT, "render", self.dir / "s.json", "-o", self.dir / "o"], capture_output=True,
                             text=True, env=dict(os.environ, OCIO="ocio://default"), timeout=120)
        self.assertEqual(out.returncode, 2, out.stderr)
        self.assertIn("built-in configs (ocio://...) need OpenColorIO 2.2 or later", out.stderr)


if __name__ == "__main__":
    unittest.main()
