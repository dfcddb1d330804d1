"""What every part of the POV-Ray exporter (tools/export_pov.py) shares: errors, the z mirror's
small linear algebra, number formatting, and the resolved plugin nodes checked against glint's own
schemas (EXPORTED lists what each translated plugin maps). Standard library only."""

from __future__ import annotations

import json
import math
import os
import subprocess
import sys
from pathlib import Path

# --------------------------------------------------------------------------------------------
# Errors


class ExportError(Exception):
    """Something in the scene has no POV-Ray equivalent, or the scene is invalid."""

    def __init__(self, where: str, what: str):
        super().__init__(f"{where}: {what}" if where else what)


def fail(where: str, what: str):
    raise ExportError(where, what)


def warn(msg: str) -> None:
    print(f"export_pov: warning: {msg}", file=sys.stderr)


# --------------------------------------------------------------------------------------------
# Small linear algebra (4x4 as row-major nested lists, column-vector convention: p' = M p)

IDENTITY = [[1.0 if r == c else 0.0 for c in range(4)] for r in range(4)]
MIRROR = [[1.0, 0, 0, 0], [0, 1.0, 0, 0], [0, 0, -1.0, 0], [0, 0, 0, 1.0]]


def matmul(a, b):
    return [[sum(a[r][k] * b[k][c] for k in range(4)) for c in range(4)] for r in range(4)]


def xform_point(m, p):
    return [m[r][0] * p[0] + m[r][1] * p[1] + m[r][2] * p[2] + m[r][3] for r in range(3)]


def mirror(v):
    return [v[0], v[1], -v[2]]


def sub(a, b):
    return [a[i] - b[i] for i in range(3)]


def cross(a, b):
    return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]


def dot(a, b):
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]


def length(a):
    return math.sqrt(dot(a, a))


def normalize(a):
    n = length(a)
    return [x / n for x in a]


# --------------------------------------------------------------------------------------------
# Number formatting


def num(x) -> str:
    x = float(x)
    if not math.isfinite(x):
        raise ValueError(f"non-finite number {x}")
    if x == 0:
        return "0"
    if x == int(x) and abs(x) < 1e15:
        return str(int(x))
    return repr(x)


def vec(v) -> str:
    return "<" + ", ".join(num(x) for x in v) + ">"


def rgb(c) -> str:
    if c[0] == c[1] == c[2]:
        return f"rgb {num(c[0])}"
    return f"rgb {vec(c)}"


def pov_matrix(m) -> str:
    """POV-Ray's `matrix` takes row vectors: <m00 m01 m02, m10 ..., m20 ..., t0 t1 t2> with
    p' = p * M, i.e. the transpose of the column-vector 3x3, then the translation."""
    vals = [m[0][0], m[1][0], m[2][0], m[0][1], m[1][1], m[2][1], m[0][2], m[1][2], m[2][2],
            m[0][3], m[1][3], m[2][3]]
    return "matrix <" + ", ".join(num(v) for v in vals) + ">"


def is_identity(m) -> bool:
    return all(m[r][c] == IDENTITY[r][c] for r in range(4) for c in range(4))


# --------------------------------------------------------------------------------------------
# What glint says: the resolved scene and the plugins' schemas

ROOT = Path(__file__).resolve().parents[1]

# The parameters each exported plugin translates. A resolved parameter outside its list must hold
# its schema default, or the export is refused (a new parameter is an error, not a silent drop).
SHAPE_BASE = {"transform", "transform_end", "material", "name", "shadows"}
UV_TRANSFORM = {"uv_scale", "uv_offset", "uv_rotate"}
SOLID = {"scale", "transform", "color_map", "wave", "frequency", "phase"}
OCTAVES = {"octaves", "omega", "lambda"}
# The light tracer's estimator settings (gather, kernel, passes) change how fast its image
# converges, not what it converges to; POV-Ray's photon map has its own estimator.
TRACER = {"max_depth", "cutoff", "max_rays"}
# POV-Ray's area_light, which the point and spot lights take over (kits/shading/shadow_grid.h).
AREA_GRID = {"area_size", "area_axis1", "area_axis2", "adaptive", "jitter", "circular", "orient", "area_illumination"}
EXPORTED = {
    ("camera", "pinhole"): {"position", "look_at", "up", "fov", "aspect"},
    ("camera", "thin_lens"): {"position", "look_at", "up", "fov", "aspect", "aperture_radius", "focus_distance"},
    ("integrator", "whitted"): TRACER,
    ("integrator", "distributed"): TRACER,
    ("integrator", "path"): {"max_depth", "rr_depth", "clamp"},
    ("integrator", "auto"): {"indirect", "max_depth", "photons"},
    ("integrator", "light_tracer"): TRACER | {"photons", "photon_bounces", "radius", "gather", "nearest", "kernel",
                                              "passes", "alpha", "filtered_shadows"},
    ("light", "point"): {"position", "color", "falloff", "shadows"} | AREA_GRID,
    ("light", "spot"): {"position", "direction", "color", "inner_angle", "outer_angle", "tightness", "falloff",
                        "shadows"} | AREA_GRID,
    ("light", "directional"): {"direction", "color"},
    ("light", "rect"): {"center", "edge_u", "edge_v", "transform", "color", "power", "two_sided"},
    ("light", "disc"): {"center", "normal", "radius", "color", "power", "two_sided"},
    ("light", "sphere"): {"center", "radius", "color", "power"},
    ("light", "environment"): {"file", "colorspace", "color", "scale", "transform"},
    ("material", "phong"): {"color", "ambient", "diffuse", "brilliance", "phong", "phong_size", "specular",
                            "roughness", "reflection", "crand", "bump", "bump_strength"},
    ("material", "mirror"): {"tint", "fresnel", "ior", "roughness", "bump", "bump_strength"},
    ("material", "glass"): {"ior", "tint", "absorption", "roughness", "bump", "bump_strength"},
    ("material", "diffuse"): {"reflectance", "bump", "bump_strength"},
    ("material", "principled"): {"base_color", "metallic", "roughness", "ior", "specular", "bump", "bump_strength"},
    ("shape", "sphere"): SHAPE_BASE | {"center", "radius"},
    ("shape", "quadric"): SHAPE_BASE | {"Q", "coefficients", "bounds_min", "bounds_max"},
    ("shape", "plane"): SHAPE_BASE | {"normal", "offset", "two_sided"},
    ("shape", "disc"): SHAPE_BASE | {"center", "normal", "radius", "inner_radius"},
    ("shape", "box"): SHAPE_BASE | {"min", "max"},
    ("shape", "torus"): SHAPE_BASE | {"major_radius", "minor_radius"},
    ("shape", "cylinder"): SHAPE_BASE | {"base", "cap", "radius", "open"},
    ("shape", "cone"): SHAPE_BASE | {"base", "base_radius", "cap", "cap_radius", "open"},
    ("shape", "csg"): SHAPE_BASE | {"operation", "shapes", "inverse"},
    ("shape", "instance"): SHAPE_BASE | {"shapes", "transforms", "grid", "spacing", "rotate_jitter", "seed"},
    ("shape", "polygon"): SHAPE_BASE | {"points", "holes", "hole_sizes"},
    ("shape", "bezier_patch"): SHAPE_BASE | {"points", "file", "tolerance_pixels", "subdivisions"},
    ("shape", "mesh"): SHAPE_BASE | {"file", "mesh", "primitive", "positions", "indices", "normals", "uvs", "smooth"},
    # Exported as the triangles glint refines it to, so every parameter of the refinement counts.
    ("shape", "subdiv"): SHAPE_BASE | {"scheme", "file", "positions", "face_counts", "face_indices", "indices",
                                       "creases", "corners", "boundary", "level", "edge_pixels", "limit"},
    ("texture", "checker"): {"color1", "color2", "size", "offset", "transform", "aa"},
    ("texture", "brick"): {"color1", "color2", "brick_size", "mortar", "aa"},
    ("texture", "stripes"): {"color1", "color2", "width", "aa"} | UV_TRANSFORM,
    ("texture", "grid"): {"color1", "color2", "line_width", "aa"} | UV_TRANSFORM,
    ("texture", "image"): {"file", "colorspace", "wrap", "filter"} | UV_TRANSFORM,
    ("texture", "synthesized"): {"example", "size", "seed", "tileable", "levels", "iterations", "colorspace", "wrap",
                                 "filter"} | UV_TRANSFORM,
    ("texture", "noise"): SOLID,
    ("texture", "granite"): SOLID,
    ("texture", "marble"): SOLID | {"turbulence"} | OCTAVES,
    ("texture", "gradient"): SOLID | {"direction", "turbulence"} | OCTAVES,
    ("texture", "wood"): SOLID | {"turbulence"} | OCTAVES,
    ("texture", "turbulence"): SOLID | OCTAVES,
    ("texture", "fbm"): SOLID | OCTAVES,
}


def default_glint():
    """The glint program: $GLINT, else this tree's build, else glint on the PATH."""
    if os.environ.get("GLINT"):
        return os.environ["GLINT"]
    built = ROOT / "build" / "bin" / "glint"
    return str(built) if built.is_file() else "glint"


def run_glint(glint, *args, json_out=True):
    """Runs glint; its JSON answer (or None with json_out=False). A failure is an ExportError."""
    try:
        out = subprocess.run([glint, *map(str, args)], capture_output=True, text=True, timeout=600)
    except OSError as e:
        fail("", f"cannot run {glint}: {e.strerror}")
    if out.returncode != 0:
        fail("", out.stderr.strip() or f"{glint} {args[0]} failed")
    return json.loads(out.stdout) if json_out else None


class Glint:
    """The schemas of every plugin glint loads, by (kind, name)."""

    def __init__(self, glint):
        self.program = glint
        self.schemas = {(p["kind"], p["name"]): p for p in run_glint(glint, "plugins", "--json")["plugins"]}

    def defaults(self, kind, name):
        return {q["name"]: q.get("default") for q in self.schemas[(kind, name)]["params"]}


GLINT = None  # the Glint of the running export: use_glint()


def use_glint(program):
    """The schemas of `program`, read once for many exports."""
    global GLINT
    if GLINT is None or GLINT.program != program:
        GLINT = Glint(program)
    return GLINT


class Params:
    """One resolved plugin node: every parameter present (defaults written out by glint)."""

    def __init__(self, kind: str, obj, where: str):
        t = obj.get("type")
        if (kind, t) not in EXPORTED:
            known = sorted(n for k, n in EXPORTED if k == kind)
            fail(where, f"{kind} type \"{t}\" cannot be exported to POV-Ray (supported: {', '.join(known)})")
        self.kind, self.type, self.obj, self.where = kind, t, obj, where
        defaults = GLINT.defaults(kind, t)
        for key, v in obj.items():
            if key != "type" and key not in EXPORTED[(kind, t)] and v != defaults.get(key):
                fail(f"{where}.{key}", f"{kind} \"{t}\": parameter \"{key}\" has no POV-Ray export")

    def at(self, key):
        return f"{self.where}.{key}"

    def has(self, key):
        return self.obj.get(key) is not None

    def raw(self, key):
        return self.obj.get(key)

    def float(self, key, positive=False, non_negative=False):
        return float(self.raw(key))

    def int(self, key):
        return int(self.raw(key))

    def bool(self, key):
        return bool(self.raw(key))

    def string(self, key):
        return str(self.raw(key))

    def vec3(self, key):
        return as_vec3(self.raw(key), self.at(key))

    def color(self, key):
        return as_color(self.raw(key), self.at(key))

    def floats(self, key):
        return [float(x) for x in self.raw(key)]

    def ints(self, key):
        return list(self.raw(key))


def as_vec3(v, where):
    if (not isinstance(v, list) or len(v) != 3
            or any(isinstance(x, bool) or not isinstance(x, (int, float)) or not math.isfinite(x) for x in v)):
        fail(where, "must be an array of 3 finite numbers")
    return [float(x) for x in v]


def as_color(v, where):
    if isinstance(v, (int, float)) and not isinstance(v, bool):
        c = [float(v)] * 3
    elif isinstance(v, list):
        c = as_vec3(v, where)
    else:
        fail(where, "must be a colour: a number or [r, g, b]")
    if any(not math.isfinite(x) or x < 0 for x in c):
        fail(where, "must be a colour with finite components >= 0")
    return c


# --------------------------------------------------------------------------------------------
# Transforms: glint resolves every transform to 16 numbers, row by row


def parse_transform(v, where):
    if v is None:
        return [row[:] for row in IDENTITY]
    return [[float(v[r * 4 + c]) for c in range(4)] for r in range(4)]


def mirrored_matrix(m):
    return matmul(MIRROR, matmul(m, MIRROR))
