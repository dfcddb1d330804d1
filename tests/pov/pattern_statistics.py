#!/usr/bin/env python3
"""Solid patterns against POV-Ray 3.7, statistically: glint's noise is not POV-Ray's point by
point (its own permutation; POV-Ray's tables are not copied), so the test renders each pattern
flat-lit on a 20 x 20 unit plane with a black-to-white colour map in both, and compares the mean
standard deviation and neighbour-to-neighbour change of the pixel values. Same definitions (wave, turbulence, octaves, colour
map) give the same distribution; a wrong wave or octave sum would not.

    python3 tests/pov/pattern_statistics.py --glint build/bin/glint [--tolerance 0.03]
"""

from __future__ import annotations

import argparse
import json
import math
import os
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "tools"))
from exr import read_exr  # noqa: E402

# glint texture parameters (the type is the name unless they say) and the POV-Ray pigment text of
# the same pattern.
PATTERNS = {
    "granite": ({}, "granite"),
    "marble": ({"turbulence": 1}, "marble turbulence 1"),
    "wood": ({"turbulence": 0.1, "scale": 0.2}, "wood turbulence 0.1 scale 0.2"),
    "noise": ({}, "bozo"),
    "wrinkles": ({}, "wrinkles"),
    "wrinkles_turbulent": ({"type": "wrinkles", "turbulence": 0.5}, "wrinkles turbulence 0.5"),
    # The pattern's own transform: rings stretched along z, then turned to lie along x.
    "wood_turned": ({"type": "wood", "turbulence": 0.1, "scale": 0.2,
                     "transform": [{"scale": [1, 1, 4]}, {"rotate": {"axis": [0, 1, 0], "angle": 90}}]},
                    "wood turbulence 0.1 scale 0.2 scale <1, 1, 4> rotate y*90"),
    "crackle": ({}, "crackle"),
    "crackle_nearest": ({"type": "crackle", "form": [1, 0, 0]}, "crackle form <1,0,0>"),
    "crackle_form_large": ({"type": "crackle", "form": [2, 0, 0]}, "crackle form <2,0,0>"),
    "crackle_metric1": ({"type": "crackle", "metric": 1}, "crackle metric 1"),
    "crackle_offset": ({"type": "crackle", "offset": 0.3}, "crackle offset 0.3"),
    "crackle_solid": ({"type": "crackle", "solid": True}, "crackle solid"),
    "cells": ({}, "cells"),
    # A view holds few of agate's large features, so its mean varies by chance (POV-Ray's 0.516
    # to 0.558 between planes): seen large, and turned so the bands lie across the view.
    "agate_large": ({"type": "agate", "scale": 5}, "agate scale 5"),
    "agate_turned": ({"type": "agate", "scale": 0.5, "transform": [{"rotate": {"axis": [1, 0, 0], "angle": 90}}]},
                     "agate scale 0.5 rotate x*90"),
    "leopard": ({"type": "leopard", "scale": 0.3}, "leopard scale 0.3"),
}
SIZE = 400
WIDTH = 20  # units across: 0.05 a pixel, finer than the patterns' features


def stats(path):
    """Mean, standard deviation, mean |difference| of horizontal neighbours (how fast the pattern
    varies: the octaves' frequencies) and the fraction of neighbours more than 1/2 apart (jumps:
    a ramp wave has them, a triangle wave does not)."""
    green = read_exr(path)[:, :, 1]
    h, w = green.shape
    values = [float(v) for v in green.ravel()]
    mean = sum(values) / len(values)
    steps = [abs(values[y * w + x + 1] - values[y * w + x]) for y in range(h) for x in range(w - 1)]
    return (mean, (sum((v - mean) ** 2 for v in values) / len(values)) ** 0.5, sum(steps) / len(steps),
            sum(d > 0.5 for d in steps) / len(steps))


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--glint", required=True)
    ap.add_argument("--povray", default="povray")
    ap.add_argument("--tolerance", type=float, default=0.03, help="largest difference of mean and of deviation")
    ap.add_argument("--only", nargs="*", help="these patterns alone")
    args = ap.parse_args()
    args.glint = os.path.abspath(args.glint)
    worst = 0.0
    with tempfile.TemporaryDirectory(prefix="glint-pattern-stats-") as tmp:
        for name, (params, pigment) in PATTERNS.items():
            if args.only and name not in args.only:
                continue
            scene = {"film": {"width": SIZE, "height": SIZE},
                     # Nearly orthographic: WIDTH units wide seen from 1000 away.
                     "camera": {"type": "pinhole", "position": [0, 0, 1000], "look_at": [0, 0, 0], "fov": 2 * math.degrees(math.atan(WIDTH / 2000))},
                     "ambient_light": 1,
                     "materials": {"m": {"type": "phong", "ambient": 1, "diffuse": 0,
                                         "color": dict({"type": name}, **params)}},
                     "shapes": [{"type": "plane", "normal": [0, 0, 1], "offset": 0.37, "material": "m"}]}
            with open(os.path.join(tmp, name + ".json"), "w") as f:
                json.dump(scene, f)
            pov = (f"#version 3.7;\nglobal_settings {{ assumed_gamma 1.0 }}\n"
                   f"camera {{ orthographic location <0, 0, -10> look_at <0, 0, 0> right <{WIDTH}, 0, 0> up <0, {WIDTH}, 0> }}\n"
                   f"plane {{ z, 0.37 pigment {{ {pigment.split()[0]} color_map {{ [0 rgb 0] [1 rgb 1] }} "
                   f"{' '.join(pigment.split()[1:])} }} finish {{ ambient 1 diffuse 0 }} }}\n")
            with open(os.path.join(tmp, name + ".pov"), "w") as f:
                f.write(pov)
            subprocess.run([args.glint, "render", name + ".json", "-o", ".", "--format", "exr", "--quiet"], cwd=tmp,
                           check=True, capture_output=True)
            subprocess.run([args.povray, f"+I{name}.pov", f"+O{name}.pov.exr", f"+W{SIZE}", f"+H{SIZE}", "-A", "-D",
                            "+FE", "-GA", "+WT1"], cwd=tmp, check=True, capture_output=True)
            g, p = stats(os.path.join(tmp, name + ".exr")), stats(os.path.join(tmp, name + ".pov.exr"))
            d = max(abs(a - b) for a, b in zip(g, p))
            worst = max(worst, d)
            print(f"{name:8s} glint mean {g[0]:.3f} sd {g[1]:.3f} step {g[2]:.3f} jumps {g[3]:.3f}   "
                  f"POV-Ray mean {p[0]:.3f} sd {p[1]:.3f} step {p[2]:.3f} jumps {p[3]:.3f}   largest difference {d:.3f}")
    if worst > args.tolerance:
        print(f"FAIL: {worst:.3f} > {args.tolerance}")
        return 1
    print("PASS")
    return 0


if __name__ == "__main__":
    sys.exit(main())
