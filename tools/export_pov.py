#!/usr/bin/env python3
"""Convert a glint scene (JSON or glTF) into an equivalent POV-Ray 3.7 scene (.pov).

    python3 tools/export_pov.py SCENE.json [-o OUT.pov] [--width W --height H] [--glint GLINT]

The output follows POV-Ray's classic (non-radiosity) model as described in
docs/povray_model.md; glint's whitted integrator, phong/mirror/glass materials,
point/spot/directional lights and pinhole camera are defined to render the same image.
What POV-Ray has only in another form is translated to the nearest one, with a warning
that says what differs: distributed effects (rect lights as area_light, thin_lens as focal
blur, rough surfaces as micro-bumps, motion blur dropped), the light tracer as POV-Ray's photon
map, environments as a sky_sphere, noise patterns (POV-Ray's own noise) and bump maps.

glint is right-handed and POV-Ray left-handed, so every point, direction and normal is mirrored
in z (S = diag(1, 1, -1)); object matrices become S M S and quadrics S Q S. A mirrored camera
looking at the mirrored world gives the same (unmirrored) image.

glint itself reads the scene (`glint info --json --resolve --geometry`: includes merged, every
parameter validated by its plugin's schema and written out with its default, transforms as
matrices, paths absolute, tessellations and instance placements resolved), so nothing here
repeats a schema, a default, a range or the transform syntax. Each plugin the exporter
translates lists the parameters it maps (EXPORTED, tools/pov_export_base.py); any other
parameter that differs from its default (`glint plugins --json`) is refused, never dropped in
silence. Textures are tools/pov_export_textures.py. The film's spp, filter and seed have no
POV-Ray counterpart (render with -A for pixel centres, +A for distributed effects). Anything that
cannot be exported, or that glint rejects, is reported on stderr with exit status 2. A
synthesized texture is written as a PNG beside OUT.pov. Standard library only.
"""

from __future__ import annotations

import argparse
import json
import math
import os
import re
import sys
from pathlib import Path

import pov_export_base as base
from pov_export_base import (EXPORTED, ExportError, Params, as_vec3, cross, dot, fail, is_identity, length,  # noqa: F401
                             as_color, mirror, mirrored_matrix, normalize, num, parse_transform, pov_matrix,
                             rgb, run_glint, sub, vec, warn, xform_point)
from pov_export_textures import (Textures, checker_block, normal_text, parse_texture, pigment_text,
                                 sky_sphere_text, uses_uv, uv_functions)

# --------------------------------------------------------------------------------------------
# Materials


class MaterialOut:
    """A named material: #declared once, or a macro when it reads uv (expanded after each
    shape's GlintU/GlintV)."""

    def __init__(self, ident, body, uv):
        self.ident, self.uv = ident, uv
        self.text = (f"#macro {ident}() {body} #end" if uv else
                     f"#declare {ident} = material {{ {body} }}")
        self.reference = f"material {{ {ident}() }}" if uv else f"material {{ {ident} }}"


def finish_phong(p):
    amb = p.color("ambient")
    parts = [f"ambient {rgb(amb)}", f"diffuse {num(p.float('diffuse', non_negative=True))}",
             f"brilliance {num(p.float('brilliance', non_negative=True))}",
             f"phong {num(p.float('phong', non_negative=True))}",
             f"phong_size {num(p.float('phong_size', non_negative=True))}",
             f"specular {num(p.float('specular', non_negative=True))}",
             f"roughness {num(p.float('roughness', positive=True))}"]
    if p.float("crand", non_negative=True) > 0:
        parts.append(f"crand {num(p.float('crand'))}")
    refl = p.color("reflection")
    if max(refl) > 0:
        parts.append(f"reflection {{ {rgb(refl)} }}")
    return "finish { " + " ".join(parts) + " }"


def surface_normal(p, ctx):
    """A material's POV-Ray normal {}: its bump map, or for rough mirrors and glass the usual
    stand-in for a glossy lobe (POV-Ray has none), a normal pattern far finer than a pixel, which
    anti-aliasing averages into a blur. And whether it reads uv."""
    bump, uv = "", False
    if p.has("bump"):
        height = parse_texture(p.raw("bump"), p.at("bump"), ctx)
        bump, uv = normal_text(height, p.float("bump_strength"), p.at("bump"), ctx), uses_uv(height)
    r = p.float("roughness") if p.type in ("mirror", "glass") else 0.0  # phong's is its highlight size
    if r > 0 and bump:
        warn(f"{p.where}: POV-Ray takes one normal: the bump map is kept, roughness {num(r)} dropped")
    elif r > 0:
        ctx.warn_once("glossy", f"{p.where}: POV-Ray has no rough (glossy) reflection or refraction; roughness "
                      f"{num(r)} becomes a micro-bump normal, which needs anti-aliasing (+A) and blurs differently")
        bump = f"normal {{ bumps {num(r * r)} scale 1e-4 }}"
    return (" " + bump if bump else ""), uv


def constant_scalar(p, key):
    """A scalar texture parameter that must be a constant for the export."""
    v = p.raw(key)
    c = None if isinstance(v, dict) else as_color(v, p.at(key))
    if c is None or len(set(c)) != 1:
        fail(p.at(key), f'material "{p.type}": a textured or coloured "{key}" has no POV-Ray export')
    return c[0]


def finish_principled(p, ctx):
    """POV-Ray's classic finish nearest to the principled material: the base as diffuse, the GGX
    lobe as a normalised Phong highlight of the same width (alpha = roughness^2, Blinn-Phong
    exponent 2/alpha^2 - 2, a quarter of it about the mirror direction; Walter et al. 2007) with
    its peak (n + 2) / 2 times F0, and a near-smooth metal as a tinted mirror."""
    metallic, roughness = constant_scalar(p, "metallic"), constant_scalar(p, "roughness")
    specular = constant_scalar(p, "specular")
    f0 = ((p.float("ior") - 1) / (p.float("ior") + 1)) ** 2 * specular
    ctx.warn_once("principled", f"{p.where}: POV-Ray has no microfacet material; the principled material becomes "
                  "a diffuse finish with a Phong highlight of the same width, which loses its Fresnel and "
                  "energy compensation")
    if metallic >= 0.5 and roughness < 0.2:
        return "finish { ambient 0 diffuse 0 reflection { 1 } metallic }"
    alpha = max(roughness * roughness, 0.05)
    size = (2 / alpha ** 2 - 2) / 4
    peak = (f0 * (1 - metallic) + metallic) * (size + 2) / 2
    return (f"finish {{ ambient 0 diffuse {num(1 - metallic)} phong {num(peak)} phong_size {num(size)}"
            f"{' metallic' if metallic >= 0.5 else ''} }}")


def material_body(obj, where, ctx):
    """The inside of a POV material { } for a glint material object, and whether it reads uv."""
    p = Params("material", obj, where)
    if p.type in ("diffuse", "principled"):
        key = "reflectance" if p.type == "diffuse" else "base_color"
        tex = parse_texture(p.raw(key), p.at(key), ctx)
        normal, uv = surface_normal(p, ctx)
        finish = "finish { ambient 0 diffuse 1 }" if p.type == "diffuse" else finish_principled(p, ctx)
        return f"texture {{ {pigment_text(tex)}{normal} {finish} }}", uv or uses_uv(tex)
    if p.type == "phong":
        tex = parse_texture(p.raw("color"), p.at("color"), ctx)
        normal, uv = surface_normal(p, ctx)
        return f"texture {{ {pigment_text(tex)}{normal} {finish_phong(p)} }}", uv or uses_uv(tex)
    if p.type == "mirror":
        tex = parse_texture(p.raw("tint"), p.at("tint"), ctx)
        rough, uv = surface_normal(p, ctx)
        fresnel = p.bool("fresnel")
        ior = p.float("ior", positive=True)

        def mirror_texture(c):
            refl = f"reflection {{ 0, {rgb(c)} fresnel on }}" if fresnel else f"reflection {{ {rgb(c)} }}"
            return f"texture {{ pigment {{ color rgb 0 }}{rough} finish {{ ambient 0 diffuse 0 {refl} }} }}"

        if tex[0] == "const":
            body = mirror_texture(tex[1])
        else:
            # reflection cannot follow a pigment pattern: use a texture pattern of whole textures.
            body = "texture { " + checker_block(
                tex, mirror_texture, lambda s: s if s.startswith("texture {") else "texture { " + s + " }") + " }"
        return body + (f" interior {{ ior {num(ior)} }}" if fresnel else ""), uv or uses_uv(tex)
    if p.type == "glass":
        ior = p.float("ior", positive=True)
        tex = parse_texture(p.raw("tint"), p.at("tint"), ctx)
        sigma = p.color("absorption")
        normal, uv = surface_normal(p, ctx)
        text = (f"texture {{ {pigment_text(tex, filter_one=True)}{normal} finish {{ ambient 0 diffuse 0 "
                f"reflection {{ 0, 1 fresnel on }} conserve_energy }} }}")
        interior = f"ior {num(ior)}"
        if max(sigma) > 0:
            # POV-Ray: fade_power >= 1000 gives exp(-(1 - fade_color) t / fade_distance).
            fd = 1.0 / max(sigma)
            fc = [max(0.0, 1.0 - s * fd) for s in sigma]
            interior += f" fade_distance {num(fd)} fade_power 1001 fade_color {rgb(fc)}"
        return text + f" interior {{ {interior} }}", uv or uses_uv(tex)
    raise AssertionError(p.type)


def pov_ident(name, used):
    base = "M_" + (re.sub(r"[^A-Za-z0-9_]", "_", name) or "material")
    base = base[:32]
    ident, n = base, 1
    while ident in used:
        n += 1
        ident = f"{base}_{n}"
    used.add(ident)
    return ident


def mesh_text(p, triangles, mat):
    """mesh2 of the triangles glint renders for this shape (`glint info --json --geometry`): world
    space float vertices, degenerate triangles already left out, normals as glint shades with."""
    where = p.where
    source = "file" if p.has("file") else "positions"
    pos = triangles["positions"]
    positions = [pos[i:i + 3] for i in range(0, len(pos), 3)]
    indices = triangles["indices"]
    normals = None
    if "normals" in triangles:
        n = triangles["normals"]
        normals = [n[i:i + 3] for i in range(0, len(n), 3)]
    # Patterns see world space, as glint's mesh hit.p_object: no object transform is left.
    world, wn = positions, normals
    faces = [tuple(indices[t:t + 3]) for t in range(0, len(indices) - 2, 3)]
    if not faces:
        fail(p.at(source), "the mesh has no triangle glint renders")

    lines = ["mesh2 {"]
    lines.append(f"  vertex_vectors {{ {len(world)},")
    lines.extend("    " + vec(mirror(v)) + "," for v in world)
    lines[-1] = lines[-1].rstrip(",")
    lines.append("  }")
    if wn is not None:
        # Vertex normals, plus one face normal per triangle that has no usable vertex normal
        # (glint shades those flat).
        normal_list = [mirror(n) if dot(n, n) > 0 else None for n in wn]
        out_normals, remap = [], {}
        for i, n in enumerate(normal_list):
            if n is not None:
                remap[i] = len(out_normals)
                out_normals.append(n)
        nidx = []
        mixed = 0
        for (a, b, c) in faces:
            ok = [k in remap for k in (a, b, c)]
            if all(ok):
                nidx.append((remap[a], remap[b], remap[c]))
                continue
            face_n = normalize(mirror(cross(sub(world[b], world[a]), sub(world[c], world[a]))))
            if any(ok):
                mixed += 1
            fi = len(out_normals)
            out_normals.append(face_n)
            nidx.append(tuple(remap[k] if k in remap else fi for k in (a, b, c)))
        if mixed:
            warn(f"{where}: {mixed} triangles mix zero and non-zero vertex normals; "
                 "the zero ones are replaced by the face normal (glint interpolates the others only)")
        lines.append(f"  normal_vectors {{ {len(out_normals)},")
        lines.extend("    " + vec(n) + "," for n in out_normals)
        lines[-1] = lines[-1].rstrip(",")
        lines.append("  }")
    lines.append(f"  face_indices {{ {len(faces)},")
    lines.extend(f"    <{a}, {b}, {c}>," for (a, b, c) in faces)
    lines[-1] = lines[-1].rstrip(",")
    lines.append("  }")
    if wn is not None:
        lines.append(f"  normal_indices {{ {len(nidx)},")
        lines.extend(f"    <{a}, {b}, {c}>," for (a, b, c) in nidx)
        lines[-1] = lines[-1].rstrip(",")
        lines.append("  }")
    lines.append(f"  {mat}")
    lines.append("}")
    return "\n".join(lines)


def bezier_patches(p, scene_dir):
    """The patches of a glint bezier_patch shape: 16 control points each, as listed."""
    if p.has("file") == p.has("points"):
        fail(p.at("file" if p.has("file") else "points"),
             "give either \"points\" (16 x, y, z per patch) or a patch \"file\"")
    if p.has("points"):
        v = p.floats("points")
        if not v or len(v) % 48:
            fail(p.at("points"), "must hold 16 control points (x, y, z) per patch, a multiple of 48 numbers "
                 f"({len(v)} numbers)")
        pts = [v[i:i + 3] for i in range(0, len(v), 3)]
        return [pts[i:i + 16] for i in range(0, len(pts), 16)], "points"
    path = p.string("file")
    if not os.path.isabs(path):
        path = os.path.join(scene_dir, path)
    if not os.path.isfile(path):
        fail(p.at("file"), f"{path}: no such file")
    data = read_json(path, p.at("file"))
    verts, patches = (data.get("vertices"), data.get("patches")) if isinstance(data, dict) else (None, None)
    if not isinstance(verts, list) or not isinstance(patches, list) or not patches:
        fail(p.at("file"), f"{path}: a patch file is an object with \"vertices\" and \"patches\"")
    for q in verts:
        as_vec3(q, f"{path}: vertex")
    out = []
    for patch in patches:
        if not isinstance(patch, list) or len(patch) != 16:
            fail(p.at("file"), f"{path}: a patch must list 16 vertex indices")
        for i in patch:
            if isinstance(i, bool) or not isinstance(i, int) or not 0 <= i < len(verts):
                fail(p.at("file"), f"{path}: patch index {i!r} is not a vertex (there are {len(verts)})")
        out.append([[float(c) for c in verts[i]] for i in patch])
    return out, "file"


def bezier_patch_text(p, scene_dir, mat):
    """POV-Ray's bicubic_patch type 1 with flatness 0 is a uniform grid of 2^steps cells per
    direction, split along the (u0, v0)-(u1, v1) diagonal with the surface's normals interpolated:
    glint's tessellation exactly when `subdivisions` is that power of two. Other counts (and the
    adaptive default) get the next power of two up (at least 32 cells): a finer surface, which
    differs from glint's by up to its tolerance at silhouettes."""
    patches, source = bezier_patches(p, scene_dir)
    m = parse_transform(p.raw("transform"), p.at("transform"))
    if p.has("subdivisions"):
        n = p.int("subdivisions")
        steps = max(0, (n - 1).bit_length())
        if 1 << steps != n:
            warn(f"{p.where}: POV-Ray subdivides in powers of two; {n} steps become {1 << steps}")
    else:
        steps = 5
        warn(f"{p.where}: glint's tessellation is adaptive; POV-Ray gets 32 x 32 cells per patch, "
             "so silhouettes differ by up to tolerance_pixels")
    lines = ["union {"]
    for k, patch in enumerate(patches):
        world = [mirror(xform_point(m, q)) for q in patch]
        if not all(math.isfinite(c) and abs(c) <= 1e30 for q in world for c in q):
            fail(p.at(source), f"patch {k} has a control point that is not finite or lies beyond 1e30")
        rows = [", ".join(vec(q) for q in world[r * 4:r * 4 + 4]) for r in range(4)]
        lines.append(f"  bicubic_patch {{ type 1 flatness 0 u_steps {steps} v_steps {steps}")
        lines.extend(f"    {r}" + ("," if i < 3 else "") for i, r in enumerate(rows))
        lines.append("  }")
    lines.append(f"  {mat}")
    lines.append("}")
    return "\n".join(lines)


def quadric_coefficients(p):
    if p.has("Q") == p.has("coefficients"):
        fail(p.at("coefficients" if p.has("Q") else "Q"),
             "give exactly one of \"Q\" (16 numbers) and \"coefficients\" (10)")
    if p.has("Q"):
        q = p.floats("Q")
        if len(q) != 16:
            fail(p.at("Q"), f"must hold 16 numbers (a 4x4 matrix, row by row), not {len(q)}")
        Q = [q[r * 4:(r + 1) * 4] for r in range(4)]
        for r in range(4):
            for c in range(r):
                if abs(Q[r][c] - Q[c][r]) > 1e-12 * (abs(Q[r][c]) + abs(Q[c][r])):
                    fail(p.at("Q"), f"must be symmetric (Q[{r}][{c}] differs from Q[{c}][{r}])")
        # glint uses the symmetric matrix; take the mean of each off-diagonal pair as it does
        # (it reads both and they agree to 1e-12).
        k = [Q[0][0], Q[1][1], Q[2][2], Q[0][1] + Q[1][0], Q[0][2] + Q[2][0], Q[1][2] + Q[2][1],
             Q[0][3] + Q[3][0], Q[1][3] + Q[3][1], Q[2][3] + Q[3][2], Q[3][3]]
    else:
        k = p.floats("coefficients")
        if len(k) != 10:
            fail(p.at("coefficients"), f"must hold 10 numbers A..J, not {len(k)}")
    if all(v == 0 for v in k[:9]):
        fail(p.at("Q" if p.has("Q") else "coefficients"), "describes no surface: every term in x, y, z is zero")
    return k


CSG_CLOSED = ("sphere", "box", "torus", "plane", "cylinder", "cone", "csg")


def csg_parts_have_materials(obj):
    """Whether every operand of a csg has a material of its own, as glint's has_part_materials."""
    return all(isinstance(o, dict) and (o.get("material") is not None or
                                        (o.get("type") == "csg" and csg_parts_have_materials(o)))
               for o in obj.get("shapes") or [])


def csg_text(p, header, mat, tail, scene_dir, ctx):
    """POV-Ray's CSG has glint's semantics; operands without a material take the csg's."""
    op = p.string("operation")
    if op not in ("union", "merge", "intersection", "difference", "clip"):
        fail(p.at("operation"), f"must be one of union, merge, intersection, difference, clip, not \"{op}\"")
    shapes = p.raw("shapes")
    if not isinstance(shapes, list) or not shapes:
        fail(p.at("shapes"), "must be a non-empty array of shape objects")
    parts = []
    for i, o in enumerate(shapes):
        w = f"{p.at('shapes')}[{i}]"
        if isinstance(o, dict) and (o.get("type") not in CSG_CLOSED or o.get("open")):
            fail(w, f"csg operand {i} is not a closed solid")
        text = shape_text(o, w, scene_dir, ctx, operand=True)
        parts.append("\n".join("  " + line for line in text.split("\n") if line.strip()))
    inverse = "\n  inverse" if p.bool("inverse") else ""
    mat_line = f"\n  {mat}" if mat else ""
    if op == "clip":  # the first operand's surface, clipped_by the others
        clippers = "\n".join("  " + line for part in parts[1:] for line in part.split("\n"))
        body = parts[0] + (f"\n  clipped_by {{\n{clippers}\n  }}" if clippers else "")
        return f"{header}\nobject {{\n{body}{inverse}{mat_line}{tail}\n}}"
    body = "\n".join(parts)
    return f"{header}\n{op} {{\n{body}{inverse}{mat_line}{tail}\n}}"


def is_specular(m):
    """Whether a material reflects or refracts specularly: a photon target."""
    if not isinstance(m, dict):
        return False
    reflection = m.get("reflection", 0)
    return m.get("type") in ("mirror", "glass") or (isinstance(reflection, (int, float)) and reflection > 0) or (
        isinstance(reflection, list) and max(reflection) > 0)


def instance_text(p, header, mat, scene_dir, ctx, geometry):
    """The prototype declared once, then one object per placement (glint's placements, resolved:
    grid and seeded turns included)."""
    ctx.instances += 1
    ident = f"GlintInstance{ctx.instances}"
    parts = []
    for i, o in enumerate(p.raw("shapes")):
        text = shape_text(o, f"{p.at('shapes')}[{i}]", scene_dir, ctx, operand=True, geometry=geometry["parts"][i],
                          in_instance=True)
        parts.append("\n".join("  " + line for line in text.split("\n") if line.strip()))
    lines = [header, f"#declare {ident} = union {{", *parts, "}"]
    extra = f" {mat}" if mat else ""
    for m in geometry["placements"]:
        rows = [m[r * 4:r * 4 + 4] for r in range(4)]
        lines.append(f"object {{ {ident} {pov_matrix(mirrored_matrix(rows))}{extra} }}")
    return "\n".join(lines)


def shape_text(obj, where, scene_dir, ctx, operand=False, geometry=None, in_instance=False):
    p = Params("shape", obj, where)
    materials = ctx.materials
    name = obj.get("name")
    if name is not None and not isinstance(name, str):
        fail(f"{where}.name", "must be a string")
    mat_v = obj.get("material")
    if mat_v is None and (operand or (p.type == "csg" and csg_parts_have_materials(obj))):
        mat = ""  # a csg operand takes its csg's material, as in glint
    elif mat_v is None:
        warn(f"{where}: shape has no \"material\"; it renders black")
        mat = "texture { pigment { color rgb 0 } finish { ambient 0 diffuse 0 } }"
    elif isinstance(mat_v, str):
        if mat_v not in materials:
            known = ", ".join(materials) or "there are none"
            fail(f"{where}.material", f"no material named \"{mat_v}\" in \"materials\" (known: {known})")
        mat, uv = materials[mat_v].reference, materials[mat_v].uv
    elif isinstance(mat_v, dict):
        body, uv = material_body(mat_v, where + ".material", ctx)
        mat = f"material {{ {body} }}"
    else:
        fail(f"{where}.material", "must be a material name or a material object")
    prefix = ""
    if mat_v is not None and uv:
        if in_instance:
            fail(f"{where}.material", "a uv texture inside an instance has no POV-Ray export")
        prefix = uv_functions(obj, where) + "\n"
    if ctx.photons and is_specular(ctx.scene_materials.get(mat_v) if isinstance(mat_v, str) else mat_v):
        mat = (mat + " " if mat else "") + "photons { target reflection on refraction on }"
    if p.raw("transform_end") is not None and p.raw("transform_end") != p.raw("transform"):
        ctx.warn_once("motion", f"{where}: POV-Ray 3.7 has no motion blur; moving shapes are exported where they "
                      "are when the shutter opens")

    if obj.get("shadows") is False and not operand:  # csg parts are one shape in glint
        mat = (mat + " " if mat else "") + "no_shadow"
    header = prefix + f"// {where}" + (f": {name}" if name else "") + f" ({p.type})"
    if p.type == "instance":
        return instance_text(p, header, mat, scene_dir, ctx, geometry)
    if p.type in ("mesh", "subdiv"):
        if geometry is None:
            fail(where, "a mesh inside a csg cannot be exported")
        return header + "\n" + mesh_text(p, geometry, mat)
    if p.type == "bezier_patch":
        return header + "\n" + bezier_patch_text(p, scene_dir, mat)
    m = parse_transform(p.raw("transform"), p.at("transform"))
    tail = "" if is_identity(m) else "\n  " + pov_matrix(mirrored_matrix(m))
    if p.type == "sphere":
        c = p.vec3("center")
        r = p.float("radius", positive=True)
        return f"{header}\nsphere {{ {vec(mirror(c))}, {num(r)}\n  {mat}{tail}\n}}"
    if p.type == "quadric":
        A, B, C, D, E, F, G, H, I, J = quadric_coefficients(p)
        # S Q S with S = diag(1, 1, -1, 1): the terms odd in z change sign.
        E, F, I = -E, -F, -I
        lo, hi = p.vec3("bounds_min"), p.vec3("bounds_max")
        if not all(lo[i] < hi[i] for i in range(3)):
            fail(p.at("bounds_max"), "must be greater than bounds_min on every axis")
        blo, bhi = [lo[0], lo[1], -hi[2]], [hi[0], hi[1], -lo[2]]
        # clipped_by keeps the open surface inside the box (both sides visible), like glint.
        return (f"{header}\nquadric {{ {vec([A, B, C])}, {vec([D, E, F])}, {vec([G, H, I])}, {num(J)}\n"
                f"  clipped_by {{ box {{ {vec(blo)}, {vec(bhi)} }} }}\n  {mat}{tail}\n}}")
    if p.type == "plane":
        n = p.vec3("normal")
        if length(n) == 0:
            fail(p.at("normal"), "has zero length")
        if not p.bool("two_sided"):
            warn(f"{where}: POV-Ray planes are two-sided; a one-sided plane exports as two-sided")
        return f"{header}\nplane {{ {vec(mirror(normalize(n)))}, {num(p.float('offset'))}\n  {mat}{tail}\n}}"
    if p.type == "disc":
        n = p.vec3("normal")
        if length(n) == 0:
            fail(p.at("normal"), "has zero length")
        r, hole = p.float("radius", positive=True), p.float("inner_radius", non_negative=True)
        if hole >= r:
            fail(p.at("inner_radius"), "must be smaller than radius")
        return (f"{header}\ndisc {{ {vec(mirror(p.vec3('center')))}, {vec(mirror(normalize(n)))}, {num(r)}, "
                f"{num(hole)}\n  {mat}{tail}\n}}")
    if p.type == "csg":
        return csg_text(p, header, mat, tail, scene_dir, ctx)
    if p.type in ("cylinder", "cone"):
        base, cap = p.vec3("base"), p.vec3("cap")
        if length(sub(cap, base)) == 0:
            fail(p.at("cap"), f"is the base point: the {p.type} has no height")
        if p.type == "cylinder":
            r = p.float("radius", positive=True)
            text = f"cylinder {{ {vec(mirror(base))}, {vec(mirror(cap))}, {num(r)}"
        else:
            r0, r1 = p.float("base_radius", non_negative=True), p.float("cap_radius", non_negative=True)
            if r0 == 0 and r1 == 0:
                fail(p.at("cap_radius"), "and base_radius are both 0: the cone has no volume")
            text = f"cone {{ {vec(mirror(base))}, {num(r0)}, {vec(mirror(cap))}, {num(r1)}"
        if p.bool("open"):
            text += " open"
        return f"{header}\n{text}\n  {mat}{tail}\n}}"
    if p.type == "torus":  # around y, symmetric in z: the mirror leaves it as it is
        R, r = p.float("major_radius", positive=True), p.float("minor_radius", positive=True)
        return f"{header}\ntorus {{ {num(R)}, {num(r)}\n  {mat}{tail}\n}}"
    if p.type == "polygon":  # POV-Ray closes each loop by repeating its first point
        def points(key):
            flat = p.floats(key)
            if len(flat) % 3 or len(flat) < 9:
                fail(p.at(key), "needs at least 3 points, x y z each")
            return [flat[i:i + 3] for i in range(0, len(flat), 3)]
        loops = [points("points")]
        if p.has("holes"):
            hole = points("holes")
            sizes = p.ints("hole_sizes") if p.has("hole_sizes") else [len(hole)]
            if sum(sizes) != len(hole) or min(sizes) < 3:
                fail(p.at("hole_sizes"), "the sizes must add up to the points in \"holes\"")
            at = 0
            for n in sizes:
                loops.append(hole[at:at + n])
                at += n
        pts = [q for loop in loops for q in loop + [loop[0]]]
        body = ", ".join(vec(mirror(q)) for q in pts)
        return f"{header}\npolygon {{ {len(pts)}, {body}\n  {mat}{tail}\n}}"
    if p.type == "box":
        a, b = p.vec3("min"), p.vec3("max")
        lo = [min(a[i], b[i]) for i in range(3)]
        hi = [max(a[i], b[i]) for i in range(3)]
        if any(lo[i] == hi[i] for i in range(3)):
            fail(p.at("max"), "the box has no volume (min and max share a coordinate)")
        return f"{header}\nbox {{ {vec([lo[0], lo[1], -hi[2]])}, {vec([hi[0], hi[1], -lo[2]])}\n  {mat}{tail}\n}}"
    raise AssertionError(p.type)


# --------------------------------------------------------------------------------------------
# Camera, lights, scene


def camera_text(obj, width, height, where="camera"):
    p = Params("camera", obj, where)
    pos, look, up = p.vec3("position"), p.vec3("look_at"), p.vec3("up")
    fov = p.float("fov")
    if not 0 < fov < 180:
        fail(p.at("fov"), f"must be in (0, 180), not {fov}")
    fwd = sub(look, pos)
    if length(fwd) == 0:
        fail(p.at("look_at"), "is the camera position")
    if length(cross(normalize(fwd), up)) < 1e-9:
        fail(p.at("up"), "is parallel to the viewing direction")
    aspect = p.float("aspect") if p.has("aspect") else width / height
    hfov = math.degrees(2 * math.atan(aspect * math.tan(math.radians(fov) / 2)))
    # POV-Ray applies: right, direction, angle, up, sky, location, look_at (whatever the order).
    # angle sets |direction| = |right| / (2 tan(hfov/2)) = 1 / (2 tan(vfov/2)) with |up| = 1,
    # which is glint's frame scaled by 1 / (2 tan(vfov/2)).
    lines = ["camera {", "  perspective", f"  location {vec(mirror(pos))}",
             f"  right x*{num(aspect)}", "  up y", f"  sky {vec(mirror(up))}", f"  angle {num(hfov)}",
             f"  look_at {vec(mirror(look))}"]
    if p.type == "thin_lens":
        r = p.float("aperture_radius", non_negative=True)
        fd = p.float("focus_distance", positive=True) if p.has("focus_distance") else length(fwd)
        if r > 0:
            focal = [pos[i] + fd * fwd[i] / length(fwd) for i in range(3)]
            lines += ["  // glint thin_lens: POV-Ray's lens radius is aperture/4; focus plane through focal_point.",
                      "  // Focal blur is stochastic in POV-Ray: compare statistically.",
                      f"  aperture {num(4 * r)}", f"  focal_point {vec(mirror(focal))}",
                      "  blur_samples 16, 256", "  confidence 0.95", "  variance 1/20000"]
    lines.append("}")
    return "\n".join(lines)


def fade_and_shadows(p, where):
    """The point and spot lights' falloff, area grid and shadows as POV-Ray modifiers."""
    extra = ""
    falloff = p.string("falloff")
    if falloff not in ("none", "inverse_square"):
        fail(p.at("falloff"), f"must be one of none, inverse_square, not \"{falloff}\"")
    if falloff == "inverse_square":
        # glint: colour / d^2. POV-Ray's fade is 2 / (1 + (d/fd)^fp); with fd = 1/sqrt(2),
        # fp = 2 it is 1 / (d^2 + 0.5): exact far from the light, brighter within ~1 unit.
        warn(f"{where}: falloff \"inverse_square\" is approximated by POV-Ray's fade "
             "(1/(d^2 + 0.5) instead of 1/d^2)")
        extra += INVERSE_SQUARE
    size = p.ints("area_size")
    if size != [1, 1]:  # glint's area parameters are POV-Ray's area_light (kits/shading/shadow_grid.h)
        extra += (f"\n  area_light {vec(mirror(p.vec3('area_axis1')))}, {vec(mirror(p.vec3('area_axis2')))}, "
                  f"{size[0]}, {size[1]} adaptive {p.int('adaptive')}")
        extra += "".join(f" {key}" for key in ("jitter", "circular", "orient") if p.bool(key))
        if p.bool("area_illumination"):
            extra += " area_illumination on"
    if not p.bool("shadows"):
        # POV-Ray's shadowless light adds no phong/specular highlights (docs/povray_model.md 2);
        # glint's shadows: false keeps them (see export() for the warning).
        extra += "\n  shadowless"
    return extra


INVERSE_SQUARE = ("\n  // APPROXIMATION of glint inverse_square (1/d^2): POV gives 1/(d^2 + 0.5)"
                  f"\n  fade_distance {num(1 / math.sqrt(2))} fade_power 2")
AREA_LIGHT_GRID = 9  # samples per edge: POV-Ray's adaptive sampling refines from the corners


def area_light_text(p, where, center, axis1, axis2, area, shape, panel, power_area=None):
    """glint's area lights as POV-Ray's area_light: a grid of point lights that shades from its
    centre, shadows averaged over the grid. glint's light of radiance L gives the irradiance
    L * area * cos(theta) / d^2 far away, a point light of colour c gives pi * c / d^2
    (plugins/lights/point.cpp): so the colour is L * area / pi, with the inverse-square fade.
    The panel is the light's own surface, seen by camera and reflected rays with radiance L
    (looks_like is relative to the light's centre, and POV-Ray lets the light through it)."""
    L = p.color("color")
    if p.has("power"):  # glint: power = pi * L * area per emitting side
        sides = 2 if p.raw("two_sided") else 1
        L = [x * p.float("power") / (math.pi * (power_area or area) * sides) for x in L]
    warn(f"{where}: a {p.type} light becomes POV-Ray's area_light of colour L * area / pi with the inverse-square "
         "fade; POV-Ray's grid shines alike in every direction (glint's by cos theta, from its face)")
    n = AREA_LIGHT_GRID
    return (f"// {where} ({p.type}, area {num(area)})\nlight_source {{ {vec(mirror(center))}, color "
            f"{rgb([x * area / math.pi for x in L])}\n  area_light {vec(mirror(axis1))}, {vec(mirror(axis2))}, "
            f"{n}, {n} adaptive 1{shape}{INVERSE_SQUARE}\n  looks_like {{ {panel} pigment {{ color {rgb(L)} }} "
            "finish { ambient 0 diffuse 0 emission 1 } } }\n}")


def light_text(obj, where, far, ctx):
    p = Params("light", obj, where)
    c = p.color("color")
    if p.type == "point":
        pos = p.vec3("position")
        return f"// {where} (point)\nlight_source {{ {vec(mirror(pos))}, color {rgb(c)}{fade_and_shadows(p, where)}\n}}"
    if p.type == "spot":  # glint's spot is POV-Ray's spotlight model (plugins/lights/spot.cpp)
        pos, d = p.vec3("position"), p.vec3("direction")
        if length(d) == 0:
            fail(p.at("direction"), "has zero length")
        target = [pos[i] + d[i] for i in range(3)]
        return (f"// {where} (spot)\nlight_source {{ {vec(mirror(pos))}, color {rgb(c)}\n  spotlight "
                f"point_at {vec(mirror(target))} radius {num(p.float('inner_angle'))} "
                f"falloff {num(p.float('outer_angle'))} tightness {num(p.float('tightness'))}"
                f"{fade_and_shadows(p, where)}\n}}")
    if p.type == "directional":
        d = p.vec3("direction")
        if length(d) == 0:
            fail(p.at("direction"), "has zero length")
        d = normalize(d)
        loc = [-x * far for x in mirror(d)]
        return (f"// {where} (directional, direction {vec(d)})\n"
                f"light_source {{ {vec(loc)}, color {rgb(c)}\n  parallel\n  point_at <0, 0, 0>\n}}")
    if p.type == "rect":
        m = parse_transform(p.raw("transform"), p.at("transform"))
        center = xform_point(m, p.vec3("center"))
        origin = xform_point(m, [0, 0, 0])
        eu, ev = (sub(xform_point(m, p.vec3(k)), origin) for k in ("edge_u", "edge_v"))
        area = length(cross(eu, ev))
        if area == 0:
            fail(p.at("edge_v"), "is parallel to edge_u: the light has no area")
        corners = [[sg * eu[i] / 2 + sh * ev[i] / 2 for i in range(3)] for sg, sh in ((-1, -1), (1, -1), (1, 1), (-1, 1))]
        panel = "polygon { 5, " + ", ".join(vec(mirror(q)) for q in corners + corners[:1])
        return area_light_text(p, where, center, eu, ev, area, "", panel)
    if p.type == "disc":
        n = p.vec3("normal")
        if length(n) == 0:
            fail(p.at("normal"), "has zero length")
        n, r = normalize(n), p.float("radius")
        t = normalize(cross(n, [1, 0, 0] if abs(n[0]) < 0.9 else [0, 1, 0]))
        b = cross(n, t)
        panel = f"disc {{ 0, {vec(mirror(n))}, {num(r)}"
        return area_light_text(p, where, p.vec3("center"), [2 * r * x for x in t], [2 * r * x for x in b],
                               math.pi * r * r, " circular", panel)
    if p.type == "sphere":
        # Far away a sphere of radiance L gives pi L r^2 / d^2: a disc of area pi r^2 facing
        # every lit point (POV-Ray's circular, orient). Its power is spread over 4 pi r^2.
        r = p.float("radius")
        return area_light_text(p, where, p.vec3("center"), [2 * r, 0, 0], [0, 2 * r, 0], math.pi * r * r,
                               " circular orient", f"sphere {{ 0, {num(r)}", power_area=4 * math.pi * r * r)
    if p.type == "environment":
        m = parse_transform(p.raw("transform"), p.at("transform"))
        tail = "" if is_identity(m) else " " + pov_matrix(mirrored_matrix(m))
        return f"// {where} (environment)\n{sky_sphere_text(p, ctx, tail)}"
    raise AssertionError(p.type)


def has_highlights(scene):
    """Whether any phong material (named or inline) has a phong or specular highlight."""
    found = list(scene["materials"].values())
    found += [sh["material"] for sh in scene["shapes"] if isinstance(sh.get("material"), dict)]
    return any(m.get("type") == "phong" and (m.get("phong", 0) > 0 or m.get("specular", 0) > 0) for m in found)


def scene_extent(scene):
    """A rough bound on the scene's size, for placing parallel lights far away."""
    def biggest(v):
        return max([abs(x) for x in v if isinstance(x, (int, float)) and not isinstance(x, bool)], default=0)

    r = 1.0
    for s in scene["shapes"]:
        for key in ("center", "bounds_min", "bounds_max", "positions"):
            if isinstance(s.get(key), list):
                r = max(r, biggest(s[key]))
    return max(r, biggest(scene["camera"].get("position", [])))


def read_json(path, where):
    try:
        with open(path, encoding="utf-8") as f:
            return json.load(f)
    except OSError as e:
        fail(where, f"cannot read {path}: {e.strerror}")
    except (UnicodeDecodeError, json.JSONDecodeError) as e:
        fail(where, f"{path} is not a JSON file: {e}")


def resolve(scene_path, width, height, glint):
    """The scene as glint reads it, the geometry of each top-level shape (or None), and the
    light-transport features of its signature."""
    size = ["--resolution", f"{width}x{height}"] if width is not None and height is not None else []
    info = run_glint(glint, "info", "--json", "--resolve", "--geometry", scene_path, *size)["scenes"]
    if len(info) != 1:
        fail("", f"{scene_path} is not one scene")
    if "error" in info[0]:
        fail("", info[0]["error"])
    for w in info[0].get("warnings", []):
        if ": warning: " in w:
            warn(w)
    return info[0]["resolved"], info[0]["geometry"], info[0]["signature"]["features"]


def global_light_transport(ip, features, ctx):
    """What the integrator adds to POV-Ray's classic model: the light tracer's caustics become
    POV-Ray's photon map (specular shapes are its targets, every light shoots: the default), path
    tracing's interreflection POV-Ray's radiosity. auto gets what the scene's light-transport
    signature asks for."""
    out = ""
    caustics = ip.type == "light_tracer" or (ip.type == "auto" and "caustics" in features)
    if caustics:
        tracer = ip if ip.type == "light_tracer" else None
        count = tracer.int("photons") if tracer else (
            ip.int("photons") if ip.has("photons") else base.GLINT.defaults("integrator", "light_tracer")["photons"])
        gather = (f" gather {tracer.int('nearest')}, {tracer.int('nearest')}"
                  if tracer and tracer.string("gather") == "nearest" else
                  f" radius {num(tracer.float('radius') if tracer else base.GLINT.defaults('integrator', 'light_tracer')['radius'])}")
        bounces = tracer.int("photon_bounces") if tracer else ip.int("max_depth")
        out += f" photons {{ count {count} max_trace_level {bounces}{gather} }}"
    if ip.type == "path" or (ip.type == "auto" and ip.bool("indirect")):
        warn(f"integrator: {ip.type}'s diffuse interreflection becomes POV-Ray's radiosity (irradiance caching); "
             "its glossy and caustic paths are left out")
        out += (f" radiosity {{ count 400 error_bound 0.5 nearest_count 10 recursion_limit "
                f"{min(ip.int('max_depth'), 20)} pretrace_start 0.08 pretrace_end 0.01 }}")
    ctx.photons = caustics
    return out


def fog_text(layers):
    """glint's fog layers as POV-Ray fog blocks (the same model: docs/povray_model.md section 8, "Fog")."""
    out = []
    for f in layers:
        c = f["color"]
        items = [f"color rgbft {vec([c[0], c[1], c[2], f['filter'], f['transmit']])}", f"distance {num(f['distance'])}"]
        if f["type"] == "ground":
            items += ["fog_type 2", f"fog_offset {num(f['offset'])}", f"fog_alt {num(f['altitude'])}",
                      f"up {vec(mirror(f['up']))}"]
        out.append("fog { " + " ".join(items) + " }")
    return out


def export(scene_path, width=None, height=None, glint=None, asset_dir=None):
    """The .pov text of a glint scene. Files it needs beside it (synthesized textures) are
    written into asset_dir."""
    program = base.use_glint(glint or base.default_glint()).program
    if (width is None) != (height is None):
        # glint's --resolution sets both; keep the film's other side.
        film = resolve(scene_path, None, None, program)[0]["film"]
        width, height = width or film["width"], height or film["height"]
    scene, geometry, features = resolve(scene_path, width, height, program)
    film = scene["film"]
    W, H = film["width"], film["height"]
    ip = Params("integrator", scene["integrator"], "integrator")
    max_depth = ip.int("max_depth")
    cutoff = ip.float("cutoff") if ip.has("cutoff") else 1 / 255  # POV-Ray's default adc_bailout
    background, ambient = scene["background"], scene["ambient_light"]
    ctx = Textures(asset_dir, program)
    ctx.materials, ctx.scene_materials, ctx.instances = {}, scene["materials"], 0
    transport = global_light_transport(ip, features, ctx)

    out = [f"// Exported from {os.path.basename(scene_path)} by glint tools/export_pov.py",
           "// glint is right-handed, POV-Ray left-handed: every z is mirrored (same image).",
           "#version 3.7;",
           f"global_settings {{ assumed_gamma 1.0 max_trace_level {max_depth} adc_bailout {num(cutoff)} "
           f"ambient_light {rgb(ambient)}{transport} }}",
           background_text(background, scene["lights"], ctx)] + fog_text(scene.get("fog", [])) + [""]
    description = read_description(scene_path)
    if description:
        out.insert(1, "// " + description.replace("\n", " "))
    if film.get("spp", 1) > 1:
        out.insert(2, f"// glint takes {film['spp']} samples a pixel: render with anti-aliasing (+A0.0 +R3) "
                   "for focal blur, area lights and rough surfaces")
    out.append(camera_text(scene["camera"], W, H))
    out.append("")

    body = []
    used = set()
    for name, m in scene["materials"].items():
        material, uv = material_body(m, f"materials.{name}", ctx)
        ctx.materials[name] = MaterialOut(pov_ident(name, used), material, uv)
        body.append(f"// material \"{name}\"")
        body.append(ctx.materials[name].text)
    body.append("")

    far = max(1e6, 1e3 * scene_extent(scene))
    if not scene["lights"]:
        warn("the scene has no lights")
    highlights = has_highlights(scene)
    for i, light in enumerate(scene["lights"]):
        where = f"lights[{i}]"
        body.append(light_text(light, where, far, ctx))
        if light.get("shadows") is False and highlights:
            warn(f"{where}: \"shadows\": false becomes POV-Ray's shadowless, which also drops phong and "
                 "specular highlights from this light; glint keeps them, so highlights will differ")
        if light.get("type") == "environment" and ip.type != "whitted":
            warn(f"{where}: the {ip.type} integrator lights surfaces by the environment; POV-Ray's sky_sphere "
                 "lights nothing without radiosity")
    body.append("")

    for i, shape in enumerate(scene["shapes"]):
        body.append(shape_text(shape, f"shapes[{i}]", "", ctx, geometry=geometry[i]))
    body.append("")
    head = [f"#include \"{name}\"" for name in sorted(ctx.includes)] + ctx.declarations
    return "\n".join(out + head + ([""] if head else []) + body)


def background_text(background, lights, ctx):
    """A colour as background {}; a texture (glint evaluates it at the unit direction, as POV-Ray
    evaluates a sky_sphere's pigment) as a sky_sphere, unless an environment light hides it."""
    if not isinstance(background, dict):
        return f"background {{ color {rgb(background)} }}"
    if any(light.get("type") == "environment" for light in lights):
        return "background { color 0 }  // glint's textured background is hidden by its environment light"
    tex = parse_texture(background, "background", ctx)
    if uses_uv(tex):
        fail("background", "a background texture read by uv has no POV-Ray export (solid patterns do)")
    return f"sky_sphere {{ {pigment_text(tex)} }}"


def read_description(scene_path):
    """The scene file's own "description" line, for a comment (glTF files have none)."""
    if Path(scene_path).suffix.lower() != ".json":
        return None
    try:
        doc = read_json(scene_path, "")
    except ExportError:
        return None
    return doc.get("description") if isinstance(doc, dict) and isinstance(doc.get("description"), str) else None


def main(argv=None):
    ap = argparse.ArgumentParser(description="Convert a glint scene to a POV-Ray 3.7 .pov file.")
    ap.add_argument("scene", help="glint scene (.json, .gltf, .glb)")
    ap.add_argument("-o", "--output", help="output .pov (default: standard output)")
    ap.add_argument("--width", type=int, help="image width (default: the scene's film)")
    ap.add_argument("--height", type=int, help="image height (default: the scene's film)")
    ap.add_argument("--glint", help="the glint program that reads the scene (default: $GLINT, this tree's build, "
                    "or glint on the PATH)")
    args = ap.parse_args(argv)
    asset_dir = os.path.dirname(os.path.abspath(args.output)) if args.output and args.output != "-" else None
    try:
        text = export(args.scene, args.width, args.height, args.glint, asset_dir)
    except ExportError as e:
        print(f"export_pov: error: {args.scene}: {e}", file=sys.stderr)
        return 2
    except ValueError as e:
        print(f"export_pov: error: {args.scene}: {e}", file=sys.stderr)
        return 2
    if not args.output or args.output == "-":
        sys.stdout.write(text)
        return 0
    out = args.output
    try:
        with open(out, "w", encoding="utf-8") as f:
            f.write(text)
    except OSError as e:
        print(f"export_pov: error: cannot write {out}: {e.strerror}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main())
