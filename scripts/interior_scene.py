"""The bench's interior scene, made in Blender 5 (`bpy`) with default Principled materials where
the issue asks for them, for `snell bench --scenes interior`.

    python interior_scene.py OUT_DIR --sky SKY.hdr --size N --depth D

Writes into OUT_DIR:
  scene.blend               the scene, with the Cycles reference settings of blender_common.py
                            (every kind of bounce capped at D) at N x N pixels
  scene.gltf + scene.bin    its glTF export (Blender's stock exporter, as blender_common.py
                            calls it), floor.png and plaster.png beside it
  world.json                the world for snell: sky file, Background strength, Mapping Z turn

A room of 6 x 5 x 2.8 m with a window opening in the -X wall, lit by SKY (the sun comes in
through the window) and an emissive ceiling panel. Textured floor (planks) and walls
(plaster); a table with rough-metal legs; three Suzannes subdivided three times (default
Principled, glass, rough steel), a rough gold sphere (which snell finds to be a sphere), a
rough copper torus and a default-Principled vase: 300 k triangles besides the sphere.
"""

import argparse
import json
import math
import os
import random
import sys

import bpy

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path[:0] = [HERE, os.path.join(HERE, "..", "models")]
import blender_common as bc  # noqa: E402

SKY_STRENGTH = 1.0
SKY_TURN_DEG = 0.0


def principled(name, base=None, image=None, **inputs):
    m, b = bc.principled(name, base, **inputs)
    if image is not None:
        tex = m.node_tree.nodes.new("ShaderNodeTexImage")
        tex.image = image
        m.node_tree.links.new(tex.outputs["Color"], b.inputs["Base Color"])
    return m


def image(name, path, size, texel):
    """A `size` x `size` sRGB PNG at `path` whose texel (i, j) is `texel(i, j)` (RGB, 0..1)."""
    img = bpy.data.images.new(name, size, size)
    px = [0.0] * (size * size * 4)
    for j in range(size):
        for i in range(size):
            r, g, b = texel(i, j)
            k = 4 * (j * size + i)
            px[k:k + 4] = (r, g, b, 1.0)
    img.pixels = px
    img.filepath_raw = path
    img.file_format = "PNG"
    img.save()
    return img


def planks(i, j):
    """Wood planks: 8 boards across, a grain along them, each board its own shade."""
    board = i * 8 // 256
    rnd = random.Random(board * 7919 + (j * 3 // 256) * 104729)
    shade = 0.75 + 0.25 * rnd.random()
    grain = 0.9 + 0.1 * math.sin(j * 0.35 + 3.0 * math.sin(i * 0.11 + board))
    gap = 0.35 if i % 32 == 0 else 1.0
    f = shade * grain * gap
    return (0.62 * f, 0.42 * f, 0.25 * f)


def plaster(i, j):
    f = 0.86 + 0.05 * math.sin(i * 0.7) * math.sin(j * 0.9) + 0.03 * math.sin((i + j) * 0.23)
    return (0.90 * f, 0.87 * f, 0.80 * f)


def add(obj_op, name, material, smooth=False, subdivide=0, **kw):
    obj_op(**kw)
    o = bpy.context.object
    o.name = name
    o.data.materials.append(material)
    if subdivide:
        mod = o.modifiers.new("subsurf", "SUBSURF")
        mod.levels = mod.render_levels = subdivide
        bpy.ops.object.modifier_apply(modifier=mod.name)
    if smooth:
        bpy.ops.object.shade_smooth()
    return o


def box(name, material, lo, hi, uv_scale=None):
    """An axis-aligned box from `lo` to `hi`; `uv_scale` (metres per texture repeat) lays the
    texture out by world position, so planks and plaster keep their size on every face."""
    c = [(a + b) / 2 for a, b in zip(lo, hi)]
    s = [(b - a) / 2 for a, b in zip(lo, hi)]
    bpy.ops.mesh.primitive_cube_add(location=c, scale=s)
    o = bpy.context.object
    o.name = name
    bpy.ops.object.transform_apply(location=False, rotation=False, scale=True)
    o.data.materials.append(material)
    if uv_scale:
        uv = o.data.uv_layers.active.data
        for poly in o.data.polygons:
            n = poly.normal
            axis = max(range(3), key=lambda k: abs(n[k]))
            u_ax, v_ax = [k for k in range(3) if k != axis]
            for li in poly.loop_indices:
                p = o.data.vertices[o.data.loops[li].vertex_index].co
                q = [p[k] + c[k] for k in range(3)]
                uv[li].uv = (q[u_ax] / uv_scale, q[v_ax] / uv_scale)
    return o


def main():
    p = argparse.ArgumentParser()
    p.add_argument("out")
    p.add_argument("--sky", required=True)
    p.add_argument("--size", type=int, required=True)
    p.add_argument("--depth", type=int, required=True)
    a = p.parse_args()
    out = os.path.abspath(a.out)
    os.makedirs(out, exist_ok=True)
    scene = bc.new_scene(a.size, a.size)

    floor_img = image("floor", os.path.join(out, "floor.png"), 256, planks)
    wall_img = image("plaster", os.path.join(out, "plaster.png"), 128, plaster)
    floor = principled("floor", image=floor_img, **{"Roughness": 0.45})
    wall = principled("plaster", image=wall_img, **{"Roughness": 0.9})
    default = principled("default")  # Blender's default Principled BSDF
    glass = principled("glass", **{"Transmission Weight": 1.0, "Roughness": 0.0})
    gold = principled("gold", (1.0, 0.77, 0.34), **{"Metallic": 1.0, "Roughness": 0.35})
    copper = principled("copper", (0.95, 0.64, 0.54), **{"Metallic": 1.0, "Roughness": 0.25})
    steel = principled("steel", (0.56, 0.57, 0.58), **{"Metallic": 1.0, "Roughness": 0.4})
    wood = principled("table", (0.35, 0.22, 0.12), **{"Roughness": 0.6})
    panel = principled("panel", (1, 1, 1), **{"Emission Color": (1.0, 0.95, 0.85, 1.0),
                                               "Emission Strength": 6.0})

    # The shell: floor, ceiling, walls; the -X wall has a window opening (y in ±1.1,
    # z in 0.8–2.2) built from four blocks around it.
    t = 0.1
    box("floor", floor, (-3 - t, -2.5 - t, -t), (3 + t, 2.5 + t, 0), uv_scale=2.0)
    box("ceiling", wall, (-3 - t, -2.5 - t, 2.8), (3 + t, 2.5 + t, 2.8 + t), uv_scale=2.0)
    box("wall +x", wall, (3, -2.5, 0), (3 + t, 2.5, 2.8), uv_scale=2.0)
    box("wall +y", wall, (-3, 2.5, 0), (3, 2.5 + t, 2.8), uv_scale=2.0)
    box("wall -y", wall, (-3, -2.5 - t, 0), (3, -2.5, 2.8), uv_scale=2.0)
    box("window below", wall, (-3 - t, -2.5, 0), (-3, 2.5, 0.8), uv_scale=2.0)
    box("window above", wall, (-3 - t, -2.5, 2.2), (-3, 2.5, 2.8), uv_scale=2.0)
    box("window left", wall, (-3 - t, -2.5, 0.8), (-3, -1.1, 2.2), uv_scale=2.0)
    box("window right", wall, (-3 - t, 1.1, 0.8), (-3, 2.5, 2.2), uv_scale=2.0)
    box("panel", panel, (0.2, -0.6, 2.78), (1.4, 0.6, 2.8))

    # A table with rough-metal legs.
    box("table top", wood, (-1.0, -0.7, 0.72), (0.6, 0.7, 0.76))
    for k, (x, y) in enumerate([(-0.9, -0.6), (0.5, -0.6), (-0.9, 0.6), (0.5, 0.6)]):
        add(bpy.ops.mesh.primitive_cylinder_add, f"leg {k}", steel, smooth=True,
            vertices=48, radius=0.03, depth=0.72, location=(x, y, 0.36))

    # The objects: subdivided Suzannes (default Principled and glass), a rough gold sphere,
    # a rough copper torus, a vase.
    add(bpy.ops.mesh.primitive_monkey_add, "suzanne", default, smooth=True, subdivide=3,
        size=0.5, location=(-0.5, -0.25, 1.08), rotation=(0, 0, math.radians(-60)))
    add(bpy.ops.mesh.primitive_monkey_add, "glass suzanne", glass, smooth=True, subdivide=3,
        size=0.45, location=(0.2, 0.35, 1.04), rotation=(0, 0, math.radians(-100)))
    add(bpy.ops.mesh.primitive_monkey_add, "steel suzanne", steel, smooth=True, subdivide=3,
        size=0.6, location=(-0.2, -1.5, 0.42), rotation=(math.radians(-20), 0, math.radians(40)))
    add(bpy.ops.mesh.primitive_uv_sphere_add, "gold sphere", gold, smooth=True,
        segments=384, ring_count=192, radius=0.45, location=(1.6, 1.3, 0.45))
    add(bpy.ops.mesh.primitive_torus_add, "copper torus", copper, smooth=True,
        major_segments=384, minor_segments=192, major_radius=0.45, minor_radius=0.15,
        location=(1.5, -1.2, 0.15))
    add(bpy.ops.mesh.primitive_cylinder_add, "vase", default, smooth=True, subdivide=3,
        vertices=64, radius=0.18, depth=0.6, location=(-2.2, 1.8, 0.3))

    # The world: the sky map, through the window.
    world = bc.black_world(scene)
    nt = world.node_tree
    tex = nt.nodes.new("ShaderNodeTexEnvironment")
    tex.image = bpy.data.images.load(os.path.abspath(a.sky))
    nt.links.new(tex.outputs["Color"], nt.nodes["Background"].inputs["Color"])
    nt.nodes["Background"].inputs["Strength"].default_value = SKY_STRENGTH

    bpy.ops.object.camera_add(location=(2.7, 2.1, 1.55))
    cam = bpy.context.object
    cam.name = "camera"
    direction = [-2.6 - 2.7, -0.9 - 2.1, 0.95 - 1.55]
    cam.rotation_euler = (
        math.atan2(math.hypot(direction[0], direction[1]), -direction[2]),
        0.0,
        math.atan2(direction[1], direction[0]) - math.pi / 2,
    )
    cam.data.sensor_fit = "VERTICAL"
    cam.data.angle_y = math.radians(60)
    scene.camera = cam

    bc.setup_cycles(scene, 16, 0)
    cy = scene.cycles
    for k in ("max_bounces", "diffuse_bounces", "glossy_bounces", "transmission_bounces",
              "volume_bounces", "transparent_max_bounces"):
        setattr(cy, k, a.depth)
    bc.export_gltf(out)
    bpy.ops.wm.save_as_mainfile(filepath=os.path.join(out, "scene.blend"))
    for o in scene.objects:
        if o.type == "MESH":
            o.data.calc_loop_triangles()
    tris = sum(len(o.data.loop_triangles) for o in scene.objects if o.type == "MESH")
    with open(os.path.join(out, "world.json"), "w") as f:
        json.dump({"sky": os.path.abspath(a.sky), "strength": SKY_STRENGTH,
                   "rotation_degrees": SKY_TURN_DEG}, f)
    print(json.dumps({"triangles": tris}))


if __name__ == "__main__":
    main()
