"""Builds the Blender round-trip scene, exports it with Blender's stock exporters and renders the
Cycles reference.

    python make_scene.py [--samples N] [--out DIR]      # Python with `pip install bpy` (Blender 5)

Writes into DIR (default: this folder):
  scene.blend                  the scene itself
  scene.gltf + scene.bin       glTF separate (default exporter settings), checker.png beside it
  scene.glb                    GLB (default exporter settings, texture embedded)
  scene.obj + scene.mtl        OBJ with the PBR extensions of the MTL (export_pbr_extensions=True)
  checker.png                  the floor texture (made here)
  cycles.exr                   Cycles reference, float32 RGBA (settings in README.md)

Everything is made with Blender's own defaults except where the comments say why.
"""

import argparse
import math
import os
import sys

import bpy

# The settings every Cycles reference under models/ shares (models/blender_common.py).
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
import blender_common  # noqa: E402

WIDTH, HEIGHT = 320, 240


def principled(name, base=(0.8, 0.8, 0.8), metallic=0.0, roughness=0.5, transmission=0.0,
               ior=1.5, specular_level=None, emission=None, strength=0.0):
    m = bpy.data.materials.new(name)
    m.use_nodes = True
    b = m.node_tree.nodes["Principled BSDF"]
    b.inputs["Base Color"].default_value = (*base, 1.0)
    b.inputs["Metallic"].default_value = metallic
    b.inputs["Roughness"].default_value = roughness
    b.inputs["Transmission Weight"].default_value = transmission
    b.inputs["IOR"].default_value = ior
    if specular_level is not None:
        b.inputs["Specular IOR Level"].default_value = specular_level
    if emission is not None:
        b.inputs["Emission Color"].default_value = (*emission, 1.0)
        b.inputs["Emission Strength"].default_value = strength
    return m


def checker_image(path, size=64, cells=8):
    img = bpy.data.images.new("checker", size, size)
    a, b = (0.85, 0.85, 0.80), (0.20, 0.30, 0.55)  # sRGB-encoded texel values
    px = []
    for j in range(size):
        for i in range(size):
            c = a if ((i * cells // size) + (j * cells // size)) % 2 == 0 else b
            # A small gradient across the image makes a V flip or a wrong transform visible.
            g = 0.15 * j / (size - 1)
            px += [min(1.0, c[0] + g), c[1], c[2], 1.0]
    img.pixels = px
    img.filepath_raw = path
    img.file_format = "PNG"
    img.save()
    return img


def plane(name, size, location, rotation, material):
    bpy.ops.mesh.primitive_plane_add(size=size, location=location, rotation=rotation)
    o = bpy.context.object
    o.name = name
    o.data.materials.append(material)
    return o


def build(out):
    scene = blender_common.new_scene(WIDTH, HEIGHT)

    # ---- materials: what a Blender user sets for diffuse, mirror, glass and a lamp ----
    # Diffuse surfaces: Specular IOR Level 0 (exported as KHR_materials_specular factor 0),
    # the way to ask Principled for a pure Lambertian.
    white = principled("white", (0.75, 0.75, 0.75), specular_level=0.0, roughness=1.0)
    red = principled("red", (0.63, 0.065, 0.05), specular_level=0.0, roughness=1.0)
    green = principled("green", (0.14, 0.45, 0.091), specular_level=0.0, roughness=1.0)
    mirror = principled("mirror", (0.9, 0.9, 0.9), metallic=1.0, roughness=0.0)
    glass = principled("glass", (1.0, 1.0, 1.0), roughness=0.0, transmission=1.0, ior=1.5)
    lamp = principled("lamp", (0.0, 0.0, 0.0), specular_level=0.0, roughness=1.0,
                      emission=(1.0, 0.9, 0.75), strength=12.0)
    floor = principled("floor", specular_level=0.0, roughness=1.0)
    tex = floor.node_tree.nodes.new("ShaderNodeTexImage")
    tex.image = checker_image(os.path.join(out, "checker.png"))
    floor.node_tree.links.new(tex.outputs["Color"],
                              floor.node_tree.nodes["Principled BSDF"].inputs["Base Color"])

    # ---- geometry: an open-fronted box 4 × 4 × 3 m, Z up ----
    plane("floor", 4, (0, 0, 0), (0, 0, 0), floor)
    plane("ceiling", 4, (0, 0, 3), (math.pi, 0, 0), white)
    plane("back", 4, (0, 2, 1.5), (math.pi / 2, 0, 0), white)
    # Walls only 3 m high: scale the 4 m planes.
    for o in (bpy.data.objects["back"],):
        o.scale = (1, 0.75, 1)
    left = plane("left", 4, (-2, 0, 1.5), (0, math.pi / 2, 0), red)
    left.scale = (0.75, 1, 1)
    right = plane("right", 4, (2, 0, 1.5), (0, -math.pi / 2, 0), green)
    right.scale = (0.75, 1, 1)
    bpy.ops.mesh.primitive_plane_add(size=1, location=(0.3, 0.2, 2.97), rotation=(math.pi, 0, 0))
    light_quad = bpy.context.object
    light_quad.name = "lamp"
    light_quad.data.materials.append(lamp)

    bpy.ops.mesh.primitive_uv_sphere_add(segments=64, ring_count=32, radius=0.6,
                                         location=(0.75, -0.2, 0.6))
    g = bpy.context.object
    g.name = "glass_ball"
    bpy.ops.object.shade_smooth()
    g.data.materials.append(glass)
    g["sphere"] = 1  # custom property → glTF node extras: snell fits an analytic sphere

    bpy.ops.mesh.primitive_uv_sphere_add(segments=64, ring_count=32, radius=0.7,
                                         location=(-0.95, 0.7, 0.7))
    m = bpy.context.object
    m.name = "mirror_ball"
    bpy.ops.object.shade_smooth()  # untagged: snell detects a smooth closed sphere
    m.data.materials.append(mirror)

    bpy.ops.mesh.primitive_cube_add(size=0.8, location=(0.9, 1.2, 0.4), rotation=(0, 0, 0.5))
    c = bpy.context.object
    c.name = "block"
    c.data.materials.append(white)

    # ---- lights and camera ----
    bpy.ops.object.light_add(type="POINT", location=(-0.6, -0.6, 2.5))
    pl = bpy.context.object
    pl.data.energy = 120.0  # W
    pl.data.shadow_soft_size = 0.0  # a point: the radius is not exported to glTF

    bpy.ops.object.camera_add(location=(0.0, -5.5, 1.5), rotation=(math.radians(90), 0, 0))
    cam = bpy.context.object
    cam.data.lens = 35
    scene.camera = cam

    blender_common.black_world(scene)
    return scene


def export(out):
    gltf = dict(export_cameras=True, export_lights=True, export_extras=True)
    bpy.ops.export_scene.gltf(filepath=os.path.join(out, "scene.gltf"),
                              export_format="GLTF_SEPARATE", **gltf)
    bpy.ops.export_scene.gltf(filepath=os.path.join(out, "scene.glb"), export_format="GLB",
                              **gltf)
    bpy.ops.wm.obj_export(filepath=os.path.join(out, "scene.obj"), export_pbr_extensions=True,
                          path_mode="RELATIVE")


def render_cycles(scene, out, samples, name="cycles.exr"):
    blender_common.setup_cycles(scene, samples, 1)
    blender_common.render_exr(scene, os.path.join(out, name))


def render_obj_reference(scene, out, samples):
    """What snell renders of the OBJ export, which has neither camera nor lights: the
    emissive quad alone, seen through snell's automatic camera (it frames the bounds from the
    OBJ's +Z side, i.e. Blender's −Y, at the distance where a 40° vertical field of view holds
    the bounding sphere)."""
    bpy.data.objects["Point"].hide_render = True
    lo = [min(v) for v in zip(*[(o.matrix_world @ v.co)[:] for o in scene.objects
                                if o.type == "MESH" for v in o.data.vertices])]
    hi = [max(v) for v in zip(*[(o.matrix_world @ v.co)[:] for o in scene.objects
                                if o.type == "MESH" for v in o.data.vertices])]
    centre = [(a + b) / 2 for a, b in zip(lo, hi)]
    radius = math.dist(lo, hi) / 2
    dist = radius / math.sin(math.radians(20))
    cam = scene.camera
    cam.location = (centre[0], centre[1] - dist, centre[2])
    cam.rotation_euler = (math.radians(90), 0, 0)
    cam.data.sensor_fit = "VERTICAL"
    cam.data.angle_y = math.radians(40)
    render_cycles(scene, out, samples, "cycles-obj.exr")


def main():
    argv = sys.argv[sys.argv.index("--") + 1:] if "--" in sys.argv else sys.argv[1:]
    ap = argparse.ArgumentParser()
    ap.add_argument("--samples", type=int, default=1024)
    ap.add_argument("--out", default=os.path.dirname(os.path.abspath(__file__)))
    ap.add_argument("--no-render", action="store_true")
    ap.add_argument("--only-obj-reference", action="store_true",
                    help="render only cycles-obj.exr (from the saved scene.blend)")
    a = ap.parse_args(argv)
    out = os.path.abspath(a.out)
    os.makedirs(out, exist_ok=True)
    if a.only_obj_reference:
        bpy.ops.wm.open_mainfile(filepath=os.path.join(out, "scene.blend"))
        render_obj_reference(bpy.context.scene, out, a.samples)
        return
    scene = build(out)
    bpy.ops.wm.save_as_mainfile(filepath=os.path.join(out, "scene.blend"))
    export(out)
    if not a.no_render:
        render_cycles(scene, out, a.samples)
        render_obj_reference(scene, out, a.samples)


if __name__ == "__main__":
    main()
