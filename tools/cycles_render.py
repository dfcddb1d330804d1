"""Runs inside Blender (`blender -b --factory-startup -P tools/cycles_render.py -- JOB.json`): imports
a glTF file with Blender's own importer and renders it with Cycles from glint's camera and lights,
as tools/compare_cycles.py writes them in JOB.json, to a linear OpenEXR. The principled BSDFs the
importer makes use Cycles' multiple-scattering GGX, the peer of glint's energy compensation.

glint's frame is glTF's (+Y up); Blender's importer turns it into Blender's (+Z up):
(x, y, z) -> (x, -z, y). Lights are glint's, in Cycles' units: a point or spot light of glint colour
c gives irradiance pi c / d^2, a Cycles point light of power P gives P / (4 pi d^2), so
P = 4 pi^2 c; a directional light of colour c gives irradiance pi c, a sun's strength is its
irradiance; glint's environment colour is the world's radiance."""
import json
import math
import sys

import bpy
import mathutils
import numpy

# Debian 12's Blender 3.4 glTF importer still names numpy.bool, which its numpy 1.24 removed.
if "bool" not in numpy.__dict__:
    numpy.bool = bool


def to_blender(v):
    return mathutils.Vector((v[0], -v[2], v[1]))


def main():
    job = json.loads(open(sys.argv[sys.argv.index("--") + 1]).read())
    bpy.ops.wm.read_factory_settings(use_empty=True)
    bpy.ops.import_scene.gltf(filepath=job["gltf"])
    scene = bpy.context.scene
    # Cycles' own energy-compensated GGX, as glint's principled material compensates.
    for material in bpy.data.materials:
        for node in material.node_tree.nodes if material.use_nodes else []:
            if node.type == "BSDF_PRINCIPLED":
                node.distribution = "MULTI_GGX"
    for obj in list(scene.objects):
        if obj.type in ("CAMERA", "LIGHT"):
            bpy.data.objects.remove(obj, do_unlink=True)

    cam = job["camera"]
    data = bpy.data.cameras.new("glint camera")
    data.sensor_fit = "VERTICAL"
    data.angle_y = math.radians(cam["fov"])
    data.clip_start, data.clip_end = 1e-4, 1e6
    camera = bpy.data.objects.new("glint camera", data)
    scene.collection.objects.link(camera)
    eye, target, up = to_blender(cam["position"]), to_blender(cam["look_at"]), to_blender(cam["up"])
    forward = (target - eye).normalized()
    right = forward.cross(up).normalized()
    true_up = right.cross(forward)
    # A Blender camera looks down its local -Z with +Y up.
    camera.matrix_world = mathutils.Matrix((
        (right.x, true_up.x, -forward.x, eye.x),
        (right.y, true_up.y, -forward.y, eye.y),
        (right.z, true_up.z, -forward.z, eye.z),
        (0, 0, 0, 1)))
    scene.camera = camera

    world = bpy.data.worlds.new("glint world")
    world.use_nodes = True
    background = world.node_tree.nodes["Background"]
    background.inputs["Color"].default_value = (0, 0, 0, 1)
    background.inputs["Strength"].default_value = 1.0
    scene.world = world
    for index, light in enumerate(job["lights"]):
        kind, color = light["type"], light.get("color", [1, 1, 1])
        color = color if isinstance(color, list) else [color] * 3
        if kind == "environment":
            background.inputs["Color"].default_value = (*color, 1)
            continue
        peak = max(color)
        blender_kind = {"point": "POINT", "spot": "SPOT", "directional": "SUN"}[kind]
        data = bpy.data.lights.new(f"glint light {index}", blender_kind)
        data.color = [c / peak for c in color] if peak > 0 else (1, 1, 1)
        data.energy = (peak * 4 * math.pi ** 2) if kind != "directional" else peak * math.pi
        if kind == "directional":
            data.angle = 0
        else:
            data.shadow_soft_size = 0
        obj = bpy.data.objects.new(f"glint light {index}", data)
        scene.collection.objects.link(obj)
        if kind in ("point", "spot"):
            obj.location = to_blender(light["position"])
        if kind in ("spot", "directional"):
            direction = to_blender(light["direction"]).normalized()
            obj.rotation_euler = direction.to_track_quat("-Z", "Y").to_euler()
        if kind == "spot":
            data.spot_size = 2 * math.radians(light["outer_angle"])
            data.spot_blend = 1 - light["inner_angle"] / light["outer_angle"]

    render = scene.render
    render.engine = "CYCLES"
    render.resolution_x, render.resolution_y = job["width"], job["height"]
    render.resolution_percentage = 100
    render.image_settings.file_format = "OPEN_EXR"
    render.image_settings.color_depth = "32"
    render.image_settings.exr_codec = "ZIP"
    scene.view_settings.view_transform = "Standard"
    scene.view_settings.look = "None"
    cycles = scene.cycles
    cycles.device = "CPU"
    cycles.samples = job["samples"]
    cycles.seed = job["seed"]
    cycles.use_denoising = False
    cycles.use_adaptive_sampling = False
    cycles.pixel_filter_type = "BOX"
    cycles.filter_width = 1.0
    cycles.max_bounces = cycles.diffuse_bounces = cycles.glossy_bounces = job["max_depth"]
    cycles.transmission_bounces = cycles.transparent_max_bounces = job["max_depth"]
    cycles.sample_clamp_direct = cycles.sample_clamp_indirect = 0
    cycles.blur_glossy = 0
    render.filepath = job["output"]
    bpy.ops.render.render(write_still=True)


main()
