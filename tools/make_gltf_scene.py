#!/usr/bin/env python3
"""Writes scenes/gltf_scene.gltf: a glTF 2.0 scene that glint renders directly (`glint render
scenes/gltf_scene.gltf`). It holds what the glTF front end maps (docs/gltf.md): a parent node with
a rotation and a scale holding child mesh nodes, a camera on a child of a rotated rig node, a point
light, a spot light placed by a matrix, and a diffuse, a metallic and a transmissive material. The
buffer is embedded as base64, so the scene is one file. Standard library only.

    python3 tools/make_gltf_scene.py [OUT.gltf]
"""
import base64
import json
import math
import struct
import sys
from pathlib import Path


class Buffer:
    """One binary buffer with a buffer view and an accessor per array."""

    def __init__(self):
        self.data = bytearray()
        self.views, self.accessors = [], []

    def add(self, values, kind, component, fmt, target):
        while len(self.data) % 4:
            self.data.append(0)
        flat = [c for v in values for c in (v if isinstance(v, (tuple, list)) else (v,))]
        raw = struct.pack("<%d%s" % (len(flat), fmt), *flat)
        self.views.append({"buffer": 0, "byteOffset": len(self.data), "byteLength": len(raw), "target": target})
        self.data += raw
        accessor = {"bufferView": len(self.views) - 1, "componentType": component, "count": len(values), "type": kind}
        if kind == "VEC3":
            accessor["min"] = [min(v[i] for v in values) for i in range(3)]
            accessor["max"] = [max(v[i] for v in values) for i in range(3)]
        self.accessors.append(accessor)
        return len(self.accessors) - 1

    def triangles(self, positions, normals, indices):
        """Attributes and indices of one triangle primitive (no material yet)."""
        return {"attributes": {"POSITION": self.add(positions, "VEC3", 5126, "f", 34962),
                               "NORMAL": self.add(normals, "VEC3", 5126, "f", 34962)},
                "indices": self.add(indices, "SCALAR", 5123, "H", 34963), "mode": 4}


def uv_sphere(radius, segments=32, rings=16):
    positions, normals, indices = [], [], []
    for r in range(rings + 1):
        theta = math.pi * r / rings
        for s in range(segments + 1):
            phi = 2 * math.pi * s / segments
            n = (math.sin(theta) * math.cos(phi), math.cos(theta), -math.sin(theta) * math.sin(phi))
            normals.append(n)
            positions.append(tuple(radius * c for c in n))
    for r in range(rings):
        for s in range(segments):
            a, b = r * (segments + 1) + s, (r + 1) * (segments + 1) + s
            if r > 0:  # the triangles touching a pole would have two corners on it
                indices += [a, b, a + 1]
            if r < rings - 1:
                indices += [a + 1, b, b + 1]
    return positions, normals, indices


def box(half):
    positions, normals, indices = [], [], []
    for axis in range(3):
        for sign in (-1, 1):
            n = [0, 0, 0]
            n[axis] = sign
            u, v = [0, 0, 0], [0, 0, 0]
            u[(axis + 1) % 3], v[(axis + 2) % 3] = 1, 1
            if sign < 0:
                u, v = v, u  # keep the winding counter-clockwise seen from outside
            base = len(positions)
            for du, dv in ((-1, -1), (1, -1), (1, 1), (-1, 1)):
                positions.append(tuple(half * (n[i] + du * u[i] + dv * v[i]) for i in range(3)))
                normals.append(tuple(n))
            indices += [base, base + 1, base + 2, base, base + 2, base + 3]
    return positions, normals, indices


def quad(half):
    positions = [(-half, 0, half), (half, 0, half), (half, 0, -half), (-half, 0, -half)]
    return positions, [(0, 1, 0)] * 4, [0, 1, 2, 0, 2, 3]


def axis_angle(axis, degrees):
    """A glTF rotation quaternion [x, y, z, w]."""
    length = math.sqrt(sum(c * c for c in axis))
    s = math.sin(math.radians(degrees) / 2) / length
    return [axis[0] * s, axis[1] * s, axis[2] * s, math.cos(math.radians(degrees) / 2)]


def look_matrix(eye, target):
    """A node matrix (column by column) at eye whose -Z axis points at target, +Y up."""
    d = [t - e for t, e in zip(target, eye)]
    length = math.sqrt(sum(c * c for c in d))
    back = [-c / length for c in d]
    right = [back[2], 0.0, -back[0]]  # (0, 1, 0) x back
    length = math.sqrt(sum(c * c for c in right))
    right = [c / length for c in right]
    up = [back[1] * right[2] - back[2] * right[1], back[2] * right[0] - back[0] * right[2],
          back[0] * right[1] - back[1] * right[0]]
    return right + [0.0] + up + [0.0] + back + [0.0] + list(eye) + [1.0]


def scene():
    buf = Buffer()
    sphere = buf.triangles(*uv_sphere(0.5))
    materials = [
        {"name": "diffuse_white", "pbrMetallicRoughness": {"baseColorFactor": [0.8, 0.8, 0.75, 1],
                                                           "metallicFactor": 0, "roughnessFactor": 0.9}},
        {"name": "gold_metal", "pbrMetallicRoughness": {"baseColorFactor": [0.95, 0.75, 0.35, 1],
                                                        "metallicFactor": 1, "roughnessFactor": 0.05}},
        {"name": "clear_glass", "pbrMetallicRoughness": {"baseColorFactor": [0.95, 1.0, 0.97, 1],
                                                         "metallicFactor": 0, "roughnessFactor": 0},
         "extensions": {"KHR_materials_transmission": {"transmissionFactor": 1}, "KHR_materials_ior": {"ior": 1.45}}},
        {"name": "red_plastic", "pbrMetallicRoughness": {"baseColorFactor": [0.7, 0.12, 0.1, 1],
                                                         "metallicFactor": 0, "roughnessFactor": 0.4}},
    ]
    meshes = [
        {"name": "floor", "primitives": [dict(buf.triangles(*quad(5)), material=0)]},
        {"name": "metal_ball", "primitives": [dict(sphere, material=1)]},
        {"name": "glass_ball", "primitives": [dict(sphere, material=2)]},  # the same accessors, another material
        {"name": "box", "primitives": [dict(buf.triangles(*box(0.4)), material=3)]},
    ]
    nodes = [
        {"name": "floor", "mesh": 0},
        # The group turns its children 30 degrees about y and scales them by 1.25 about the origin.
        {"name": "group", "rotation": axis_angle([0, 1, 0], 30), "scale": [1.25, 1.25, 1.25], "children": [2, 3, 4]},
        {"name": "metal_ball", "mesh": 1, "translation": [-1.1, 0.5, 0]},
        {"name": "glass_ball", "mesh": 2, "translation": [1.1, 0.5, 0.3]},
        {"name": "box", "mesh": 3, "translation": [0, 0.4, -1.3], "rotation": axis_angle([0, 1, 0], 20)},
        # The camera sits on a rig turned 15 degrees about y; the camera itself tilts down 12 degrees.
        {"name": "camera_rig", "rotation": axis_angle([0, 1, 0], 15), "children": [6]},
        {"name": "camera", "camera": 0, "translation": [0, 1.9, 6.5], "rotation": axis_angle([1, 0, 0], -12)},
        {"name": "key_light", "translation": [-3, 5, 4], "extensions": {"KHR_lights_punctual": {"light": 0}}},
        {"name": "spot_light", "matrix": look_matrix([3.5, 6, 2.5], [0.3, 0, 0]),
         "extensions": {"KHR_lights_punctual": {"light": 1}}},
    ]
    return {
        "asset": {"version": "2.0", "generator": "glint tools/make_gltf_scene.py"},
        "extensionsUsed": ["KHR_lights_punctual", "KHR_materials_transmission", "KHR_materials_ior"],
        "scene": 0,
        "scenes": [{"name": "gltf_scene", "nodes": [0, 1, 5, 7, 8]}],
        "nodes": nodes,
        "meshes": meshes,
        "materials": materials,
        "cameras": [{"name": "view", "type": "perspective",
                     "perspective": {"yfov": math.radians(40), "aspectRatio": 4 / 3, "znear": 0.1}}],
        "extensions": {"KHR_lights_punctual": {"lights": [
            {"name": "key", "type": "point", "color": [1, 0.95, 0.9], "intensity": 70},
            {"name": "spot", "type": "spot", "color": [0.9, 0.95, 1], "intensity": 120,
             "spot": {"innerConeAngle": math.radians(12), "outerConeAngle": math.radians(22)}},
        ]}},
        "accessors": buf.accessors,
        "bufferViews": buf.views,
        "buffers": [{"byteLength": len(buf.data),
                     "uri": "data:application/octet-stream;base64," + base64.b64encode(bytes(buf.data)).decode()}],
    }


def main():
    out = Path(sys.argv[1]) if len(sys.argv) > 1 else Path(__file__).resolve().parents[1] / "scenes" / "gltf_scene.gltf"
    out.write_text(json.dumps(scene(), indent=1) + "\n")
    print("wrote", out)


if __name__ == "__main__":
    main()
