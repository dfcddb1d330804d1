"""Runs inside Blender (`blender -b --factory-startup -P tools/make_cycles_assets.py -- OUT_DIR`):
makes glTF assets with Blender's principled material and exports them with Blender's own glTF
exporter, for tools/compare_cycles.py to render with both renderers:

  sphere_grid.glb    spheres of metallic 0 and 1 (rows) at roughness 0.1 to 1 (columns) over a
                     grey floor, with coloured bases
  dielectrics.glb    rough plastics of three colours and indices of refraction
  emitters.glb       a warm emitting panel (emission strength 6, which the exporter writes as
                     KHR_materials_emissive_strength) and a small blue emitting sphere over
                     white and grey plastics
"""
import math
import sys
from pathlib import Path

import bpy
import mathutils


def principled(name, base, metallic, roughness, ior=1.5):
    m = bpy.data.materials.new(name)
    m.use_nodes = True
    bsdf = m.node_tree.nodes["Principled BSDF"]
    bsdf.inputs["Base Color"].default_value = (*base, 1)
    bsdf.inputs["Metallic"].default_value = metallic
    bsdf.inputs["Roughness"].default_value = roughness
    bsdf.inputs["IOR"].default_value = ior
    # Blender's "Specular" is F0 / 0.08: 0.5 is the F0 of 0.04 that ior 1.5 gives.
    bsdf.inputs["Specular"].default_value = ((ior - 1) / (ior + 1)) ** 2 / 0.08
    return m


def emitter(name, colour, strength):
    m = principled(name, (0, 0, 0), 0, 1)
    bsdf = m.node_tree.nodes["Principled BSDF"]
    bsdf.inputs["Emission"].default_value = (*colour, 1)
    bsdf.inputs["Emission Strength"].default_value = strength
    return m


def sphere(location, material, radius=0.4):
    bpy.ops.mesh.primitive_uv_sphere_add(segments=48, ring_count=24, radius=radius, location=location)
    obj = bpy.context.active_object
    bpy.ops.object.shade_smooth()
    obj.data.materials.append(material)


def floor(size, material):
    bpy.ops.mesh.primitive_plane_add(size=size, location=(0, 0, 0))
    bpy.context.active_object.data.materials.append(material)


def camera(eye, target, fov_degrees=40):
    data = bpy.data.cameras.new("camera")
    data.sensor_fit = "VERTICAL"
    data.angle_y = math.radians(fov_degrees)
    obj = bpy.data.objects.new("camera", data)
    bpy.context.scene.collection.objects.link(obj)
    obj.location = eye
    obj.rotation_euler = (mathutils.Vector(target) - mathutils.Vector(eye)).to_track_quat("-Z", "Y").to_euler()


def export(path):
    bpy.ops.export_scene.gltf(filepath=str(path), export_format="GLB", export_cameras=True, export_lights=False)


def main():
    out = Path(sys.argv[sys.argv.index("--") + 1])
    out.mkdir(parents=True, exist_ok=True)

    bpy.ops.wm.read_factory_settings(use_empty=True)
    floor(6, principled("floor", (0.5, 0.5, 0.5), 0, 0.8))
    camera((0, -4.2, 3.4), (0, 0, 0.3))
    colours = [(0.9, 0.6, 0.2), (0.8, 0.8, 0.8)]
    for row, metallic in enumerate((0.0, 1.0)):
        for col, roughness in enumerate((0.1, 0.3, 0.5, 0.75, 1.0)):
            m = principled(f"m{metallic:g} r{roughness:g}", colours[row], metallic, roughness)
            sphere(((col - 2) * 1.0, (row - 0.5) * 1.2, 0.4), m)
    export(out / "sphere_grid.glb")

    bpy.ops.wm.read_factory_settings(use_empty=True)
    floor(6, principled("floor", (0.6, 0.6, 0.6), 0, 0.6))
    camera((0, -3.2, 2.2), (0, 0, 0.4))
    for i, (base, ior, roughness) in enumerate((((0.7, 0.1, 0.1), 1.3, 0.3), ((0.1, 0.5, 0.2), 1.5, 0.5),
                                                ((0.1, 0.2, 0.7), 2.0, 0.2))):
        sphere(((i - 1) * 1.1, 0, 0.45), principled(f"plastic {i}", base, 0, roughness, ior), radius=0.45)
    export(out / "dielectrics.glb")

    bpy.ops.wm.read_factory_settings(use_empty=True)
    floor(6, principled("floor", (0.6, 0.6, 0.6), 0, 0.7))
    camera((0, -3.6, 2.4), (0, 0, 0.5))
    sphere((-0.6, 0.2, 0.45), principled("white", (0.8, 0.8, 0.8), 0, 0.6), radius=0.45)
    sphere((0.7, -0.1, 0.35), principled("grey", (0.4, 0.4, 0.4), 0, 0.3), radius=0.35)
    sphere((0.2, -0.7, 0.15), emitter("blue lamp", (0.2, 0.4, 1.0), 4), radius=0.15)
    bpy.ops.mesh.primitive_plane_add(size=1.2, location=(0, 0.8, 1.8), rotation=(math.radians(60), 0, 0))
    bpy.context.active_object.data.materials.append(emitter("panel", (1.0, 0.8, 0.5), 6))
    export(out / "emitters.glb")


main()
