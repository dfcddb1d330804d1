#!/usr/bin/env python3
"""Writes tests/pov/scenes/parts.gltf, a small glTF 2.0 file for the exporter's mesh checks:
a node hierarchy (translation/rotation/scale and a matrix), a smooth-normal UV sphere with
ushort indices in separate buffer views, a flat box with ubyte indices from an interleaved
(byteStride) view, and a non-indexed primitive with uint positions only."""
import base64, json, math, os, struct

def sphere(nu=16, nv=10):
    pos, nor, idx = [], [], []
    for j in range(nv + 1):
        th = math.pi * j / nv
        for i in range(nu + 1):
            ph = 2 * math.pi * i / nu
            n = [math.sin(th) * math.cos(ph), math.cos(th), math.sin(th) * math.sin(ph)]
            pos += n; nor += n
    for j in range(nv):
        for i in range(nu):
            a, b = j * (nu + 1) + i, (j + 1) * (nu + 1) + i
            if j > 0: idx += [a, a + 1, b]
            if j < nv - 1: idx += [a + 1, b + 1, b]
    return pos, nor, idx

def box():
    pos, idx = [], []
    for x in (-1, 1):
        for y in (-1, 1):
            for z in (-1, 1):
                pos += [x * 0.5, y * 0.5, z * 0.5]
    faces = [(0, 1, 3, 2), (4, 6, 7, 5), (0, 4, 5, 1), (2, 3, 7, 6), (0, 2, 6, 4), (1, 5, 7, 3)]
    for a, b, c, d in faces:
        idx += [a, b, c, a, c, d]
    return pos, idx

blob = bytearray()
views, accessors = [], []
def add_view(data, stride=None):
    while len(blob) % 4: blob.append(0)
    v = {"buffer": 0, "byteOffset": len(blob), "byteLength": len(data)}
    if stride: v["byteStride"] = stride
    blob.extend(data); views.append(v); return len(views) - 1
def add_acc(view, ctype, count, typ, offset=0, minmax=None):
    a = {"bufferView": view, "componentType": ctype, "count": count, "type": typ}
    if offset: a["byteOffset"] = offset
    if minmax: a["min"], a["max"] = minmax
    accessors.append(a); return len(accessors) - 1

sp, sn, si = sphere()
n = len(sp) // 3
a_sp = add_acc(add_view(struct.pack(f"<{len(sp)}f", *sp)), 5126, n, "VEC3", minmax=([-1, -1, -1], [1, 1, 1]))
a_sn = add_acc(add_view(struct.pack(f"<{len(sn)}f", *sn)), 5126, n, "VEC3")
a_si = add_acc(add_view(struct.pack(f"<{len(si)}H", *si)), 5123, len(si), "SCALAR")

bp, bi = box()
inter = bytearray()
for k in range(len(bp) // 3):  # position + a dummy uv, interleaved: stride 20
    inter += struct.pack("<3f2f", *bp[3 * k:3 * k + 3], 0.0, 0.0)
v_int = add_view(bytes(inter), stride=20)
a_bp = add_acc(v_int, 5126, len(bp) // 3, "VEC3", minmax=([-.5, -.5, -.5], [.5, .5, .5]))
a_bi = add_acc(add_view(struct.pack(f"<{len(bi)}B", *bi)), 5121, len(bi), "SCALAR")

# a non-indexed single triangle pair (a roof), positions only
tp = [-0.6, 0.5, -0.6, 0.6, 0.5, -0.6, 0, 1.0, 0,  0.6, 0.5, 0.6, -0.6, 0.5, 0.6, 0, 1.0, 0]
a_tp = add_acc(add_view(struct.pack(f"<{len(tp)}f", *tp)), 5126, 6, "VEC3", minmax=([-.6, .5, -.6], [.6, 1, .6]))
# a uint index list for the box again (second copy, lines mode: must be ignored)
a_ui = add_acc(add_view(struct.pack(f"<{len(bi)}I", *bi)), 5125, len(bi), "SCALAR")

q = [0, math.sin(math.radians(20)), 0, math.cos(math.radians(20))]  # 40 degrees about y
c, s = math.cos(math.radians(-25)), math.sin(math.radians(-25))
gltf = {
    "asset": {"version": "2.0", "generator": "glint tests/pov/make_test_gltf.py"},
    "scene": 0,
    "scenes": [{"nodes": [0]}],
    "nodes": [
        {"name": "root", "translation": [0.3, 0.1, -0.2], "rotation": q, "scale": [1.1, 1.0, 0.9], "children": [1, 2]},
        {"name": "ball", "mesh": 0, "translation": [-1.2, 0.7, 0.0], "scale": [0.7, 0.7, 0.7]},
        {"name": "house", "mesh": 1,
         # column-major: rotate -25 degrees about z, then move
         "matrix": [c, s, 0, 0, -s, c, 0, 0, 0, 0, 1, 0, 1.1, 0.6, 0.3, 1]},
    ],
    "meshes": [
        {"primitives": [{"attributes": {"POSITION": a_sp, "NORMAL": a_sn}, "indices": a_si}]},
        {"primitives": [{"attributes": {"POSITION": a_bp}, "indices": a_bi},
                        {"attributes": {"POSITION": a_tp}},
                        {"attributes": {"POSITION": a_bp}, "indices": a_ui, "mode": 1}]},
    ],
    "accessors": accessors,
    "bufferViews": views,
    "buffers": [{"byteLength": len(blob),
                 "uri": "data:application/octet-stream;base64," + base64.b64encode(bytes(blob)).decode()}],
}
out = os.path.join(os.path.dirname(os.path.abspath(__file__)), "scenes", "parts.gltf")
with open(out, "w") as f:
    json.dump(gltf, f, indent=1)
print(out)
