"""The pure parts of tools/pov_corpus.py, without POV-Ray or glint: reading glint's refusal and
gamma messages, the refusal histogram, the CSV and markdown reports on made-up rows, the
threshold check, and the EXR/PNG helpers the gamma mapping and FLIP rely on."""
import csv
import importlib.util
import sys
import tempfile
import unittest
import zlib
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[2]
_spec = importlib.util.spec_from_file_location("pov_corpus", ROOT / "tools" / "pov_corpus.py")
pov_corpus = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(pov_corpus)
exr = sys.modules["exr"]  # tools/exr.py, which pov_corpus imports


def row(scene, status, **kw):
    return {"scene": scene, "status": status, "glint_s": 1.0, "notes": [], **kw}


ROWS = [
    row("a/one.pov", "imported", povray_s=2.0, rmse=1e-4, flip=0.01),
    row("a/two.pov", "imported", povray_s=3.0, rmse=0.2, flip=0.3, notes=["gamma 2.2"]),
    row("b/fog.pov", "refused", feature="fog", where="b/fog.pov:31"),
    row("b/fog2.pov", "refused", feature="fog", where="b/fog2.pov:30"),
    row("c/wood.pov", "refused", feature="the pigment pattern wood", where="c/x.inc:10"),
    row("d/bad.pov", "failed", notes=['d/bad.pov:47: unknown identifier "Comment"']),
]


class Messages(unittest.TestCase):
    def test_refusal(self):
        msg = ("/usr/share/doc/povray/examples/incdemo/woods/testobjs.inc:10: the pigment pattern wood is not "
               "supported yet (through \"P_WoodGrain7A\", declared at /usr/share/povray-3.7/include/woods.inc:196)")
        self.assertEqual(pov_corpus.parse_refusal(msg),
                         ("the pigment pattern wood", "/usr/share/doc/povray/examples/incdemo/woods/testobjs.inc:10"))
        self.assertEqual(pov_corpus.parse_refusal("fog_f.pov:31: fog is not supported yet"), ("fog", "fog_f.pov:31"))

    def test_refusal_inside_glint_error(self):
        stderr = 'x.pov:3: Doing #include "y"\nglint: error: x.pov:12: interior caustics is not supported yet\n'
        line = pov_corpus.first_error_line(stderr, "")
        self.assertEqual(line, "x.pov:12: interior caustics is not supported yet")
        self.assertEqual(pov_corpus.parse_refusal(line), ("interior caustics", "x.pov:12"))

    def test_not_a_refusal(self):
        self.assertIsNone(pov_corpus.parse_refusal('x.pov:51: unknown identifier "Comment"'))

    def test_short_path(self):
        self.assertEqual(pov_corpus.short_path("/s/ex/a/b.pov:3", Path("/s/ex")), "a/b.pov:3")
        self.assertEqual(pov_corpus.short_path("/usr/inc/c.inc:9", Path("/s/ex")), "/usr/inc/c.inc:9")

    def test_gamma(self):
        self.assertEqual(pov_corpus.scene_gamma("s.pov:2: warning: assumed_gamma 2.200000: POV-Ray works ..."), 2.2)
        self.assertEqual(pov_corpus.scene_gamma("a scene for POV-Ray 3.6 without assumed_gamma: POV-Ray ..."), "sRGB")
        self.assertIsNone(pov_corpus.scene_gamma(""))


class Reports(unittest.TestCase):
    def test_histogram(self):
        self.assertEqual(pov_corpus.refusal_histogram(ROWS), [("fog", 2), ("the pigment pattern wood", 1)])

    def test_csv(self):
        with tempfile.TemporaryDirectory() as d:
            path = Path(d) / "corpus.csv"
            pov_corpus.write_csv(ROWS, path)
            with open(path, newline="") as f:
                read = list(csv.DictReader(f))
        self.assertEqual(list(read[0]), pov_corpus.FIELDS)
        self.assertEqual(len(read), len(ROWS))
        self.assertEqual(read[1]["notes"], "gamma 2.2")
        self.assertEqual(read[2]["feature"], "fog")
        self.assertEqual(read[2]["rmse"], "")
        self.assertEqual(float(read[0]["rmse"]), 1e-4)
        self.assertEqual(read[5]["notes"], 'd/bad.pov:47: unknown identifier "Comment"')

    def test_markdown(self):
        md = pov_corpus.markdown(ROWS, "160x120")
        self.assertIn("6 scenes: 2 imported, 3 refused, 1 failed.", md)
        self.assertIn("Imported with mean FLIP <= 0.05: 1 of 2.", md)
        self.assertIn("| fog | 2 |", md)
        self.assertLess(md.index("| fog | 2 |"), md.index("| the pigment pattern wood | 1 |"))
        self.assertIn("glint 2.00 s", md)
        self.assertIn("POV-Ray 5.00 s", md)
        self.assertIn("glint/POV-Ray 0.4", md)
        self.assertIn("| a/two.pov | 1 | 3 | 0.2 | 0.3 | gamma 2.2 |", md)

    def test_html(self):
        page = pov_corpus.report_html(ROWS, "160x120")
        self.assertIn('src="images/a__one.glint.png"', page)
        self.assertIn('src="images/a__one.povray.png"', page)
        self.assertNotIn("fog", page)


class Check(unittest.TestCase):
    def test_thresholds(self):
        thresholds = {"a/one.pov": {"rmse": 1e-3, "flip": 0.05}, "a/two.pov": {"flip": 0.05},
                      "b/fog.pov": {}, "z/missing.pov": {"rmse": 1}}
        self.assertEqual(pov_corpus.threshold_failures(ROWS, thresholds),
                         ["a/two.pov: flip 0.3 > 0.05", "b/fog.pov: refused", "z/missing.pov: not run"])

    def test_missing_metric_fails(self):
        rows = [row("a.pov", "imported", notes=["pov_failed: exit 1"])]
        self.assertEqual(pov_corpus.threshold_failures(rows, {"a.pov": {"rmse": 1}}), ["a.pov: no rmse"])

    def test_all_within(self):
        self.assertEqual(pov_corpus.threshold_failures(ROWS, {"a/one.pov": {"rmse": 1e-3}}), [])


class Images(unittest.TestCase):
    def test_exr_round_trip(self):
        rgb = np.random.default_rng(1).random((5, 7, 3), dtype=np.float32) * 4
        with tempfile.TemporaryDirectory() as d:
            path = Path(d) / "x.exr"
            exr.write_exr(path, rgb)
            np.testing.assert_array_equal(exr.read_exr(path), rgb)

    def test_unzip_exr(self):
        # EXR's ZIP coding of bytes 0..9: split into even and odd halves, then delta + 128.
        raw = np.arange(10, dtype=np.uint8)
        split = np.concatenate([raw[0::2], raw[1::2]]).astype(np.int64)
        coded = np.concatenate([split[:1], (np.diff(split) + 128) & 0xFF]).astype(np.uint8)
        self.assertEqual(exr.unzip_exr(zlib.compress(coded.tobytes())), raw.tobytes())

    def test_gamma_mapping(self):
        v = np.array([[[0.2, 0.04, 0.9]]], np.float32)
        np.testing.assert_allclose(pov_corpus.to_pov_encoding(v, 2.2), v ** 2.2, rtol=1e-6)
        # POV-Ray's EXR of a legacy scene (measured): 0.2 -> 0.0331, 0.04 -> 0.0031, 0.9 -> 0.7874.
        np.testing.assert_allclose(pov_corpus.to_pov_encoding(v, "sRGB"), [[[0.0331, 0.0031, 0.7874]]], atol=2e-4)

    def test_png(self):
        with tempfile.TemporaryDirectory() as d:
            path = Path(d) / "x.png"
            pov_corpus.write_png(path, np.full((2, 3, 3), 0.5, np.float32))
            data = path.read_bytes()
        self.assertTrue(data.startswith(b"\x89PNG\r\n\x1a\n"))
        idat = data.index(b"IDAT")
        length = int.from_bytes(data[idat - 4:idat], "big")
        rows = zlib.decompress(data[idat + 4:idat + 4 + length])
        self.assertEqual(rows, (b"\0" + bytes([188]) * 9) * 2)  # 0.5 linear is sRGB 188


if __name__ == "__main__":
    unittest.main()
