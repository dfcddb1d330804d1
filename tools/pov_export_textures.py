"""glint textures as POV-Ray pigments and normals, for tools/export_pov.py.

Every pattern sees the point glint's texture sees. Patterns in object space undo the z mirror
(`scale <s, s, -s>`); patterns in uv space are POV-Ray functions of glint's own uv, which the
exporter declares per shape as GlintU(x, y, z) and GlintV(x, y, z) (uv_functions), so a material
with a uv texture is a macro expanded after them. Images are read by POV-Ray's image_map through
a pigment function and looked up at glint's (s, t). POV-Ray's noise is not glint's (its hash
tables are its own), so noise patterns match in distribution, not point by point.
Standard library only.
"""

from __future__ import annotations

import math
import os

from pov_export_base import (Params, as_color, fail, is_identity, normalize, num, parse_transform, pov_matrix, rgb,
                             run_glint, vec, warn)

POV_WAVES = {"ramp": "ramp_wave", "triangle": "triangle_wave", "sine": "sine_wave", "scallop": "scallop_wave",
             "cubic": "cubic_wave"}


class Textures:
    """What an export's textures need at the top of the .pov: image functions, functions.inc, and
    files written beside it (synthesized textures)."""

    def __init__(self, asset_dir, glint):
        self.asset_dir, self.glint = asset_dir, glint
        self.declarations, self.includes = [], set()
        self.images = {}  # (path, gamma) -> identifier
        self.warned = set()

    def warn_once(self, key, msg):
        if key not in self.warned:
            self.warned.add(key)
            warn(msg)

    def image_kind(self, path, colorspace, where):
        """POV-Ray's name for the image's format, and the gamma that decodes it as glint does."""
        ext = os.path.splitext(path)[1].lower()
        kinds = {".png": "png", ".jpg": "jpeg", ".jpeg": "jpeg", ".hdr": "hdr", ".exr": "exr", ".tga": "tga",
                 ".tif": "tiff", ".tiff": "tiff", ".ppm": "ppm", ".gif": "gif"}
        if ext not in kinds:
            fail(where, f"POV-Ray cannot read {ext or 'extensionless'} images ({path})")
        if colorspace == "auto":
            colorspace = "linear" if ext in (".hdr", ".exr") else "sRGB"
        if colorspace not in ("sRGB", "linear", "raw"):
            fail(where, f"colorspace \"{colorspace}\" has no POV-Ray export (sRGB, linear, raw and auto do)")
        return kinds[ext], "srgb" if colorspace == "sRGB" else "1.0"

    def image_function(self, path, colorspace, where):
        """A pigment function of the image, declared once per file."""
        kind, gamma = self.image_kind(path, colorspace, where)
        key = (path, gamma)
        if key not in self.images:
            ident = f"GlintImage{len(self.images) + 1}"
            self.images[key] = ident
            self.declarations.append(f"#declare {ident} = function {{ pigment {{ image_map {{ {kind} \"{path}\" "
                                     f"gamma {gamma} interpolate 2 }} }} }}")
        return self.images[key]

    def synthesized_file(self, p):
        """glint synth writes the texture glint renders with; POV-Ray reads that file."""
        if self.asset_dir is None:
            fail(p.where, "a synthesized texture is written as an image beside the .pov: give -o")
        size = p.ints("size")
        example = p.string("example")
        name = (f"{os.path.splitext(os.path.basename(example))[0]}_{size[0]}x{size[1]}_seed{p.int('seed')}"
                f"_l{p.int('levels')}_i{p.int('iterations')}{'_tile' if p.bool('tileable') else ''}.png")
        out = os.path.join(self.asset_dir, name)
        if not os.path.isfile(out):
            args = ["synth", example, "-o", out, "--size", f"{size[0]}x{size[1]}", "--seed", str(p.int("seed")),
                    "--levels", str(p.int("levels")), "--iterations", str(p.int("iterations"))]
            run_glint(self.glint, *(args + (["--tileable"] if p.bool("tileable") else [])), json_out=False)
        return os.path.abspath(out)


# --------------------------------------------------------------------------------------------
# Texture values: ("const", rgb), ("checker", ...), ("brick", ...), and for the patterns below
# ("pattern", head, modifiers, entries, uses_uv): POV-Ray's pattern, its wave and transforms, and
# its colour map; ("average", text, None, None, uses_uv) for an image's three channels.


def texture_const(v):
    """The constant colour of a texture value, or None when it is a pattern."""
    if isinstance(v, (int, float, list)) and not isinstance(v, bool):
        return v
    return None


def constant_colours(p, keys):
    colours = [parse_texture(p.raw(k), p.at(k), None) for k in keys]
    for k, c in zip(keys, colours):
        if c[0] != "const":
            fail(p.at(k), f"a {p.type}'s colours must be constants to export to POV-Ray")
    return [c[1] for c in colours]


def wave_text(p):
    """The value pipeline after the pattern: frequency, phase and wave, as POV-Ray's modifiers."""
    f, phase, wave = p.float("frequency"), p.float("phase"), p.string("wave")
    out = [POV_WAVES[wave]]
    if f == 0:
        out.append("frequency 1")  # glint's 0 leaves values unwrapped; POV-Ray wraps them at 1
    elif f != 1:
        out.append(f"frequency {num(f)}")
    if phase:
        out.append(f"phase {num(phase)}")
    return " ".join(out)


def colour_map(p):
    entries = []
    for i, e in enumerate(p.raw("color_map")):
        if not isinstance(e, list) or len(e) != 2:
            fail(f"{p.at('color_map')}[{i}]", "must be [value, colour]")
        if isinstance(e[1], dict):
            fail(f"{p.at('color_map')}[{i}]", "a texture as a colour map stop (POV-Ray's pigment_map) is not "
                 "exported yet")
        entries.append((float(e[0]), as_color(e[1], f"{p.at('color_map')}[{i}]")))
    return entries


def octaves_text(p):
    return f"octaves {p.int('octaves')} omega {num(p.float('omega'))} lambda {num(p.float('lambda'))}"


def noise_sum(p, absolute):
    """sum_i omega^i n(lambda^i q) at the pattern's point q, n POV-Ray's signed noise."""
    terms = []
    for i in range(p.int("octaves")):
        k = p.float("lambda") ** i
        n = f"f_snoise3d({num(k)} * x, {num(k)} * y, {num(k)} * z)"
        terms.append(f"{num(p.float('omega') ** i)} * " + (f"abs({n})" if absolute else n))
    return " + ".join(terms) or "0"


def solid_pattern(p, ctx):
    # glint evaluates at q = T^-1 P / scale, P its object point; POV-Ray at M^-1 of its own
    # (mirrored) point: M = S T scale, written in POV-Ray's order of application.
    m = parse_transform(p.raw("transform"), p.at("transform"))
    placed = "" if is_identity(m) else " " + pov_matrix(m)
    unmirror = f"scale {num(p.float('scale'))}{placed} scale <1, 1, -1>"
    if p.type in ("granite", "noise"):
        body = "granite" if p.type == "granite" else "bozo"
    elif p.type in ("marble", "wood"):
        body = f"{p.type} turbulence {num(p.float('turbulence'))} {octaves_text(p)}" if p.float("turbulence") else p.type
    elif p.type == "gradient":
        turbulence = p.float("turbulence")
        body = f"gradient {vec(p.vec3('direction'))}" + (f" turbulence {num(turbulence)} {octaves_text(p)}"
                                                        if turbulence else "")
        if not turbulence:  # exact: no noise to differ
            return ("pattern", body, f"{wave_text(p)} {unmirror}".strip(), colour_map(p), False)
    elif p.type == "turbulence":
        ctx.includes.add("functions.inc")
        body = f"function {{ {noise_sum(p, True)} }}"
    else:  # fbm
        ctx.includes.add("functions.inc")
        body = f"function {{ 0.5 + 0.5 * ({noise_sum(p, False)}) }}"
    ctx.warn_once("noise", "POV-Ray's noise is its own: noise patterns (granite, marble, wood, noise, turbulence, "
                  "fbm, a turbulent gradient) match glint's in distribution, not point by point")
    return ("pattern", body, f"{wave_text(p)} {unmirror}".strip(), colour_map(p), False)


def uv_st(p):
    """glint's uv transform st = R(rotate) (uv * scale) + offset, as POV-Ray expressions."""
    sc, off = p.floats("uv_scale"), p.floats("uv_offset")
    a = math.radians(p.float("uv_rotate"))
    c, s = math.cos(a), math.sin(a)
    u, v = "GlintU(x, y, z)", "GlintV(x, y, z)"

    def row(k0, k1, o):
        return f"({num(k0)} * {u} + {num(k1)} * {v} + {num(o)})"
    return row(c * sc[0], -s * sc[1], off[0]), row(s * sc[0], c * sc[1], off[1])


def frac(e):
    return f"({e} - floor({e}))"


def uv_pattern(p, ctx):
    s, t = uv_st(p)
    if p.type == "stripes":
        c1, c2 = constant_colours(p, ("color1", "color2"))
        value = f"select({frac(s)} - {num(p.float('width'))}, 0, 1)"  # 0: colour1 below the width
    else:  # grid: lines of line_width centred on every integer s and t
        c1, c2 = constant_colours(p, ("color1", "color2"))
        w = p.float("line_width")
        on = [f"select({frac(f'{e} + {num(w / 2)}')} - {num(w)}, 1, 0)" for e in (s, t)]
        value = f"1 - max({on[0]}, {on[1]})"  # 0 on a line (colour1), 1 in a cell
    if p.bool("aa"):
        ctx.warn_once("aa", "POV-Ray point-samples stripes and grids: glint's box filter (aa) changes edge pixels")
    return ("pattern", f"function {{ {value} }}", "", [(0.0, c1), (1.0, c2)], True)


def image_pattern(p, ctx):
    if p.type == "synthesized":
        path, colorspace = ctx.synthesized_file(p), p.string("colorspace")
    else:
        path, colorspace = p.string("file"), p.string("colorspace")
    if p.string("wrap") != "periodic":
        fail(p.at("wrap"), f"wrap \"{p.string('wrap')}\" has no POV-Ray export (POV-Ray's image_map repeats)")
    ident = ctx.image_function(path, colorspace, p.at("file" if p.type == "image" else "example"))
    s, t = uv_st(p)
    ctx.warn_once("mip", "POV-Ray interpolates images bilinearly: glint's MIP-mapped filter differs where the "
                  "texture is minified")
    # One function pattern per channel, averaged: each map reaches 3x its channel.
    entries = [f"[1 function {{ {ident}({s}, {t}, 0).{ch} }} color_map {{ [0 rgb 0] [1 rgb {vec(unit)}] }}]"
               for ch, unit in (("red", (3, 0, 0)), ("green", (0, 3, 0)), ("blue", (0, 0, 3)))]
    return ("average", "average pigment_map { " + " ".join(entries) + " }", None, None, True)


def parse_texture(v, where, ctx):
    """A texture value as one of the tuples above."""
    if isinstance(v, bool):
        fail(where, "must be a number, [r, g, b] or a texture object")
    if isinstance(v, (int, float, list)):
        return ("const", as_color(v, where))
    if not isinstance(v, dict):
        fail(where, "must be a number, [r, g, b] or a texture object")
    p = Params("texture", v, where)
    if p.type == "brick":
        # POV-Ray point-samples its brick; glint's box filter (aa) softens the edges only.
        c1, c2 = constant_colours(p, ("color1", "color2"))
        return ("brick", c1, c2, p.vec3("brick_size"), p.float("mortar", positive=True))
    if p.type == "checker":
        # POV-Ray point-samples its checker: aa changes edge pixels only.
        if not is_identity(parse_transform(p.raw("transform"), p.at("transform"))):
            fail(p.at("transform"), 'texture "checker": a turned or stretched checker has no POV-Ray export yet')
        return ("checker", parse_texture(p.raw("color1"), p.at("color1"), ctx),
                parse_texture(p.raw("color2"), p.at("color2"), ctx), p.float("size", positive=True), p.vec3("offset"))
    if p.type in ("stripes", "grid"):
        return uv_pattern(p, ctx)
    if p.type in ("image", "synthesized"):
        return image_pattern(p, ctx)
    return solid_pattern(p, ctx)


def uses_uv(tex):
    if tex[0] == "checker":
        return uses_uv(tex[1]) or uses_uv(tex[2])
    return tex[0] in ("pattern", "average") and tex[4]


# --------------------------------------------------------------------------------------------
# Pigments


def brick_block(tex, leaf):
    """POV-Ray's brick with glint's colours; scale <1, 1, -1> undoes the z mirror, so the
    pattern sees glint's own object-space point."""
    _, c1, c2, size, mortar = tex
    return (f"brick {leaf(c1)}, {leaf(c2)} brick_size <{num(size[0])}, {num(size[1])}, {num(size[2])}> "
            f"mortar {num(mortar)} scale <1, 1, -1>")


# Because of the z mirror the pattern sees z' = -z. glint's checker cell of an axis is
# floor(u + 1e-10) with u = p / size + offset; POV-Ray's floor(-u + 1e-10) has the opposite
# parity. Shifting the pattern by one cell less 2e-10 gives floor(-u + 1 - 1e-10) =
# 1 - ceil(u + 1e-10), whose parity is that of floor(u + 1e-10) everywhere, integer planes
# included. POV-Ray evaluates the pattern at p / size - t for `translate t scale size`.
CHECKER_SHIFT = 0.9999999998


def checker_translation(offset):
    return [-offset[0], -offset[1], offset[2] - CHECKER_SHIFT]


def checker_block(tex, leaf, wrap):
    """POV text for a (possibly nested) checker.

    leaf(rgb) gives the body of a constant entry; wrap(text) wraps a nested pattern entry as a
    list item (pigment {...} or texture {...}). The outer pattern's transforms are applied by
    POV-Ray to its entries too, so nested entries undo them first."""
    if tex[0] != "checker":
        fail("texture", f"a {tex[0]} here cannot be exported to POV-Ray (only as a phong colour)")
    _, t1, t2, size, offset = tex
    t = checker_translation(offset)
    own = f"translate {vec(t)}" + (f" scale {num(size)}" if size != 1 else "")
    undo = (f"scale {num(1 / size)} " if size != 1 else "") + f"translate {vec([-x for x in t])}"
    entries = []
    nested = t1[0] != "const" or t2[0] != "const"
    for t in (t1, t2):
        if t[0] == "const":
            # A list is all colours or all pigments (textures): wrap constants next to patterns.
            entries.append(wrap(leaf(t[1])) if nested and wrap(leaf(t[1])) != leaf(t[1]) else leaf(t[1]))
        else:
            entries.append(wrap(checker_block(t, leaf, wrap) + " " + undo))
    return f"checker {entries[0]}, {entries[1]} {own}"


def pattern_block(tex, leaf):
    """A pattern with its colour map (colours written by leaf), or an averaged image."""
    if tex[0] == "average":
        return tex[1]
    _, head, modifiers, entries, _ = tex
    listed = " ".join(f"[{num(v)} {leaf(c)}]" for v, c in entries)
    return f"{head} {modifiers} color_map {{ {listed} }}".replace("  ", " ")


def pigment_text(tex, filter_one=False):
    """A pigment {} for a texture; filter_one writes rgbf <c, 1> (glass)."""
    def leaf(c):
        return f"color rgbf <{num(c[0])}, {num(c[1])}, {num(c[2])}, 1>" if filter_one else f"color {rgb(c)}"

    if tex[0] == "const":
        return "pigment { " + leaf(tex[1]) + " }"
    if tex[0] == "brick":
        return "pigment { " + brick_block(tex, leaf) + " }"
    if tex[0] in ("pattern", "average"):
        if filter_one and tex[0] == "average":
            fail("texture", "an image tint on glass has no POV-Ray export")
        return "pigment { " + pattern_block(tex, lambda c: leaf(c).removeprefix("color ")) + " }"
    return "pigment { " + checker_block(tex, leaf, lambda s: "pigment { " + s + " }") + " }"


def normal_text(tex, strength, where, ctx):
    """POV-Ray's normal pattern for a glint bump height (channel 0 of the texture, in scene units,
    times strength). POV-Ray perturbs by the slope of the pattern times its amount."""
    if tex[0] == "const":
        return ""  # a constant height moves no normal
    if tex[0] != "pattern":
        fail(where, f"a {tex[0]} bump has no POV-Ray export (solid noise, stripes and grids do)")
    ctx.warn_once("bump", "bump maps are approximate in POV-Ray: its normal patterns take the slope by finite "
                  "differences, glint's Blinn bump from the exact footprint (POV-Ray misses steps, e.g. grid lines)")
    _, head, modifiers, entries, _ = tex
    span = entries[-1][1][0] - entries[0][1][0]  # the height's range over the map (channel 0)
    amount = strength * span / POV_NORMAL_TILT
    return f"normal {{ {head} {num(amount)} {modifiers} }}".replace("  ", " ")


# POV-Ray's normal pattern of amount A tilts the normal by tan = A * 2/15 * |grad pattern|: measured
# on a plane with normal { function { x } A } under a parallel light, A from 0.5 to 8 (constant
# to 0.2 %). Blinn's bump of height h tilts it by |grad h|, so A = h's scale / (2/15).
POV_NORMAL_TILT = 2 / 15


# --------------------------------------------------------------------------------------------
# glint's uv, per shape, as POV-Ray functions of the (mirrored) object-space point


def uv_functions(shape, where):
    """#declare GlintU / GlintV for a shape whose material reads uv."""
    t = shape["type"]
    if t == "sphere":
        c, r = shape["center"], float(shape["radius"])
        qx, qy, qz = f"(x - {num(c[0])})", f"(y - {num(c[1])})", f"(-z - {num(c[2])})"
        u = f"mod(atan2({qz}, {qx}) / {num(2 * math.pi)} + 1, 1)"
        v = f"acos(max(-1, min(1, {qy} / {num(r)}))) / {num(math.pi)}"
    elif t == "plane":
        # glint's plane: uv = (p . t, p . b) with (t, b) the orthonormal basis of the normal
        # (Duff et al. 2017, glint's orthonormal_basis).
        n = normalize([float(x) for x in shape["normal"]])
        sign = math.copysign(1.0, n[2])
        a = -1.0 / (sign + n[2])
        b = n[0] * n[1] * a
        tu = [1.0 + sign * n[0] * n[0] * a, sign * b, -sign * n[0]]
        tv = [b, sign + n[1] * n[1] * a, -n[1]]
        u = f"{num(tu[0])} * x + {num(tu[1])} * y + {num(-tu[2])} * z"
        v = f"{num(tv[0])} * x + {num(tv[1])} * y + {num(-tv[2])} * z"
    else:
        fail(where, f"a uv texture on a {t} has no POV-Ray export (on spheres and planes it has)")
    return ("#ifdef (GlintU) #undef GlintU #undef GlintV #end\n"  # POV-Ray refuses to redeclare functions
            f"#declare GlintU = function {{ {u} }}\n#declare GlintV = function {{ {v} }}")


def sky_sphere_text(p, ctx, tail=""):
    """glint's environment as a sky_sphere. glint looks direction d up at s = (atan2(-d.x, d.z)
    + pi) / 2 pi, t = theta / pi from +y; POV-Ray's spherical image_map (map_type 1) is that
    after a mirror in x and a quarter turn about y (checked against the same lookup written as a
    POV-Ray function, on a test chart)."""
    kind, gamma = ctx.image_kind(p.string("file"), p.string("colorspace"), p.at("file"))
    scale = [c * p.float("scale") for c in p.color("color")]
    emission = f" emission {rgb(scale)}" if scale != [1.0, 1.0, 1.0] else ""
    return (f"sky_sphere {{ pigment {{ image_map {{ {kind} \"{p.string('file')}\" gamma {gamma} interpolate 2 "
            f"map_type 1 }} scale <-1, 1, 1> rotate y*90 }}{emission}{tail} }}")
