#!/usr/bin/env python3
"""Exports a glint scene to a Mitsuba 3 scene dictionary (for mi.load_dict), or writes it as XML.

    python3 tools/export_mitsuba.py scene.json -o scene.xml [--max-depth N] [--spp N]

The mapping, for scenes glint's path integrator and Mitsuba's path tracer both render the same:
  camera      pinhole -> perspective, thin_lens -> thinlens (aperture_radius, focus_distance);
              fov is vertical in both (fov_axis "y"); box pixel filter on both sides.
  shapes      sphere (center, radius); box (min, max) -> cube; mesh with inline positions/indices -> a PLY file in a
              temporary folder; shape transforms become to_world.
  materials   phong -> diffuse with reflectance colour * diffuse (only its Lambertian term: a phong
              with highlights or reflection has no exact peer and is refused); mirror -> conductor
              "none" (perfect reflector) times tint; glass -> dielectric with int_ior = ior; diffuse ->
              diffuse; a material's constant one-sided emission on a mesh -> an area emitter of
              that radiance.
  lights      point (falloff inverse_square only: intensity = pi * colour, glint's point light gives
              irradiance pi * colour / d^2); rect -> rectangle with an area emitter of radiance colour
              on the side of cross(edge_u, edge_v); background -> constant environment.
  integrator  path with max_depth = glint's max_depth + 1 (Mitsuba counts the camera segment).
Anything else is an error naming the value, never a silent approximation.

glint reads the scene (`glint info --json --resolve`: includes merged, every parameter validated
and written out with its default, transforms as matrices), so this file keeps no defaults, ranges
or transform syntax of its own.
"""
import argparse
import json
import math
import os
import struct
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


class ExportError(Exception):
    pass


def vec3(v, default=None):
    if v is None:
        return default
    if isinstance(v, (int, float)):
        return [float(v)] * 3
    return [float(x) for x in v]


def matmul(a, b):
    return [[sum(a[i][k] * b[k][j] for k in range(4)) for j in range(4)] for i in range(4)]


def identity():
    return [[float(i == j) for j in range(4)] for i in range(4)]


IDENTITY16 = [float(i == j) for i in range(4) for j in range(4)]


def transform_matrix(rows):
    """A resolved glint transform (16 numbers, row by row) as a 4x4 row-major matrix."""
    return [[float(rows[4 * i + j]) for j in range(4)] for i in range(4)]


def resolved_scene(scene_path, glint=None):
    """The scene as glint reads it (`glint info --json --resolve`)."""
    glint = glint or os.environ.get("GLINT") or str(ROOT / "build" / "bin" / "glint")
    out = subprocess.run([glint, "info", "--json", "--resolve", str(scene_path)], capture_output=True, text=True)
    if out.returncode != 0:
        raise ExportError(out.stderr.strip() or "glint info failed")
    info = json.loads(out.stdout)["scenes"][0]
    if "error" in info:
        raise ExportError(info["error"])
    return info["resolved"]


def write_ply(path, positions, indices):
    with open(path, "wb") as f:
        f.write(("ply\nformat binary_little_endian 1.0\n"
                 f"element vertex {len(positions) // 3}\nproperty float x\nproperty float y\nproperty float z\n"
                 f"element face {len(indices) // 3}\nproperty list uchar int vertex_indices\nend_header\n").encode())
        f.write(struct.pack(f"<{len(positions)}f", *positions))
        for i in range(0, len(indices), 3):
            f.write(struct.pack("<B3i", 3, *indices[i:i + 3]))


def export_material(name, m):
    kind = m.get("type")
    if kind == "phong":
        if m["phong"] or m["specular"] or any(vec3(m["reflection"])):
            raise ExportError(f"material {name!r}: a phong with highlights or reflection has no exact Mitsuba peer")
        color = m["color"]
        if isinstance(color, dict):
            raise ExportError(f"material {name!r}: textured colours are not exported")
        reflectance = [c * float(m["diffuse"]) for c in vec3(color)]
        return {"type": "diffuse", "reflectance": {"type": "rgb", "value": reflectance}}
    if kind == "mirror":
        if m["roughness"] or m["fresnel"] or isinstance(m["tint"], dict):
            raise ExportError(f"material {name!r}: only a perfect, tinted mirror is exported")
        return {"type": "conductor", "material": "none",
                "specular_reflectance": {"type": "rgb", "value": vec3(m["tint"])}}
    if kind == "glass":
        if m["roughness"] or any(vec3(m["absorption"])) or isinstance(m["tint"], dict):
            raise ExportError(f"material {name!r}: only clear, smooth glass is exported")
        return {"type": "dielectric", "int_ior": float(m["ior"]), "ext_ior": 1.0,
                "specular_transmittance": {"type": "rgb", "value": vec3(m["tint"])}}
    if kind == "diffuse":
        if isinstance(m["reflectance"], dict):
            raise ExportError(f"material {name!r}: textured colours are not exported")
        return {"type": "diffuse", "reflectance": {"type": "rgb", "value": vec3(m["reflectance"])}}
    raise ExportError(f"material {name!r} of type {kind!r} has no Mitsuba export")


def area_emitter(name, m):
    """The Mitsuba area emitter of an emitting material, or None: one-sided emission only, which
    both emit from the front face (the one the winding makes)."""
    emission = m.get("emission")
    if emission is None or not float(m.get("emission_strength", 1.0)):
        return None
    if isinstance(emission, dict):
        raise ExportError(f"material {name!r}: textured emission is not exported")
    if m.get("emission_two_sided", True):
        raise ExportError(f"material {name!r}: Mitsuba's area emitters have one face; set emission_two_sided false")
    radiance = [c * float(m.get("emission_strength", 1.0)) for c in vec3(emission)]
    return {"type": "area", "radiance": {"type": "rgb", "value": radiance}} if any(radiance) else None


def to_world(mi, matrix):
    return mi.ScalarTransform4f(matrix)


def export(scene_path, mesh_dir, max_depth=None, spp=16, mi=None, glint=None):
    """The Mitsuba scene dictionary for the glint scene (mi: the mitsuba module, for transforms)."""
    if mi is None:
        import mitsuba as mi
    scene = resolved_scene(scene_path, glint)
    film = scene["film"]
    cam = scene["camera"]
    out = {"type": "scene"}
    integ = scene["integrator"]
    depth = max_depth if max_depth is not None else int(integ.get("max_depth", 16))
    out["integrator"] = {"type": "path", "max_depth": depth + 1}
    sensor = {
        "type": {"pinhole": "perspective", "thin_lens": "thinlens"}.get(cam["type"]),
        "fov": float(cam["fov"]), "fov_axis": "y",
        "to_world": mi.ScalarTransform4f().look_at(origin=vec3(cam["position"]), target=vec3(cam["look_at"]),
                                                   up=vec3(cam["up"])),
        "film": {"type": "hdrfilm", "width": int(film["width"]), "height": int(film["height"]),
                 "rfilter": {"type": "box"}, "pixel_format": "rgb"},
        "sampler": {"type": "independent", "sample_count": int(spp)},
    }
    if sensor["type"] is None:
        raise ExportError(f"camera {cam['type']!r} has no Mitsuba export")
    if cam["type"] == "thin_lens":
        sensor["aperture_radius"] = float(cam["aperture_radius"])
        if "focus_distance" not in cam:
            raise ExportError("a thin_lens camera needs its focus_distance written to export")
        sensor["focus_distance"] = float(cam["focus_distance"])
    out["sensor"] = sensor

    for name, m in scene["materials"].items():
        out["bsdf_" + name] = export_material(name, m)

    for index, shape in enumerate(scene["shapes"]):
        mat = shape.get("material")
        if isinstance(mat, str):
            bsdf = {"type": "ref", "id": "bsdf_" + mat}
            emitter = area_emitter(mat, scene["materials"][mat])
        elif isinstance(mat, dict):
            bsdf = export_material(f"shapes[{index}]", mat)
            emitter = area_emitter(f"shapes[{index}]", mat)
        else:
            raise ExportError(f"shape {index} has no material")
        if "transform_end" in shape:
            raise ExportError(f"shape {index}: moving shapes are not exported")
        m = transform_matrix(shape["transform"])
        if shape["type"] == "sphere":
            c, r = vec3(shape["center"]), float(shape["radius"])
            local = [[r, 0, 0, c[0]], [0, r, 0, c[1]], [0, 0, r, c[2]], [0, 0, 0, 1]]
            out[f"shape_{index}"] = {"type": "sphere", "to_world": to_world(mi, matmul(m, local)), "bsdf": bsdf}
        elif shape["type"] == "box":
            lo, hi = vec3(shape["min"]), vec3(shape["max"])
            h, c = [(b - a) / 2 for a, b in zip(lo, hi)], [(a + b) / 2 for a, b in zip(lo, hi)]
            # Mitsuba's cube spans [-1, 1]^3.
            local = [[h[0], 0, 0, c[0]], [0, h[1], 0, c[1]], [0, 0, h[2], c[2]], [0, 0, 0, 1]]
            out[f"shape_{index}"] = {"type": "cube", "to_world": to_world(mi, matmul(m, local)), "bsdf": bsdf}
        elif shape["type"] == "mesh" and "positions" in shape:
            ply = Path(mesh_dir) / f"shape_{index}.ply"
            write_ply(ply, [float(p) for p in shape["positions"]], [int(i) for i in shape["indices"]])
            out[f"shape_{index}"] = {"type": "ply", "filename": str(ply), "to_world": to_world(mi, m), "bsdf": bsdf,
                                     "face_normals": "normals" not in shape}
        else:
            raise ExportError(f"shape {index} of type {shape['type']!r} has no Mitsuba export")
        if emitter:
            if shape["type"] != "mesh":
                raise ExportError(f"shape {index}: only emitting meshes are exported (glint samples no other)")
            out[f"shape_{index}"]["emitter"] = emitter

    for index, light in enumerate(scene["lights"]):
        color = vec3(light["color"])
        if light["type"] == "point":
            if light["falloff"] != "inverse_square":
                raise ExportError(f"light {index}: a point light without inverse_square falloff has no physical peer")
            out[f"light_{index}"] = {"type": "point", "position": vec3(light["position"]),
                                     "intensity": {"type": "rgb", "value": [math.pi * c for c in color]}}
        elif light["type"] == "rect":
            if transform_matrix(light.get("transform", IDENTITY16)) != identity() or "power" in light \
                    or light.get("two_sided"):
                raise ExportError(f"light {index}: only a one-sided rect given by center and edges is exported")
            c, u, v = vec3(light["center"]), vec3(light["edge_u"]), vec3(light["edge_v"])
            n = [u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]]
            length = math.sqrt(sum(x * x for x in n))
            n = [x / length for x in n]
            # Mitsuba's rectangle spans [-1, 1]^2 in its xy plane and emits towards +z.
            local = [[u[0] / 2, v[0] / 2, n[0], c[0]], [u[1] / 2, v[1] / 2, n[1], c[1]],
                     [u[2] / 2, v[2] / 2, n[2], c[2]], [0, 0, 0, 1]]
            out[f"light_{index}"] = {"type": "rectangle", "to_world": to_world(mi, local),
                                     "emitter": {"type": "area", "radiance": {"type": "rgb", "value": color}},
                                     "bsdf": {"type": "diffuse", "reflectance": {"type": "rgb", "value": 0.0}}}
        else:
            raise ExportError(f"light {index} of type {light['type']!r} has no Mitsuba export")

    if scene.get("fog"):
        raise ExportError("POV-Ray's fog has no Mitsuba peer")
    background = vec3(scene["background"])
    if any(background):
        out["environment"] = {"type": "constant", "radiance": {"type": "rgb", "value": background}}
    return out


def main():
    ap = argparse.ArgumentParser(description="glint scene -> Mitsuba 3 XML")
    ap.add_argument("scene")
    ap.add_argument("-o", "--output", required=True, help="the XML file (meshes go beside it)")
    ap.add_argument("--max-depth", type=int)
    ap.add_argument("--spp", type=int, default=64)
    args = ap.parse_args()
    import mitsuba as mi
    mi.set_variant("scalar_rgb")
    out = Path(args.output)
    out.parent.mkdir(parents=True, exist_ok=True)
    try:
        scene = export(args.scene, out.parent, args.max_depth, args.spp, mi)
        mi.xml.dict_to_xml(scene, str(out))
    except ExportError as e:
        sys.exit(f"{args.scene}: {e}")
    print(f"wrote {out}")


if __name__ == "__main__":
    main()
