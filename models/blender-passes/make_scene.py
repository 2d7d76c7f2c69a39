"""Builds the Blender light-path-passes scene, exports it with Blender's stock glTF exporter and
renders Cycles' light-path passes as the reference.

    python make_scene.py [--samples N] [--seed S] [--out DIR] [--no-render]
                                                   # Python with `pip install bpy` (Blender 5)

Writes into DIR (default: this folder):
  scene.gltf + scene.bin   glTF separate, stock exporter
  cycles_passes.exr        Cycles' Combined and DiffDir … Env passes, multilayer float16 EXR
                           (ViewLayer.<pass>.R/G/B), settings as models/blender_common.py

One surface of each kind the passes tell apart: a default Principled sphere (diffuse and
glossy), rough gold (glossy), a closed rough-glass sphere (its light has crossed two
interfaces, so it is transmission *indirect*), a thin rough-glass pane (one crossing: direct
transmission), an emissive sphere (Emit) and a floor, under a uniform blue world seen above the
horizon (Env, and a light) and a point light. snell renders the export with the world given as
`--background 0.25,0.35,0.55` (the glTF exporter does not write the world).
"""

import argparse
import math
import os
import sys

import bpy

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
import blender_common  # noqa: E402

WIDTH, HEIGHT = 160, 120
WORLD = (0.25, 0.35, 0.55)
PASSES = ["DiffDir", "DiffInd", "DiffCol", "GlossDir", "GlossInd", "GlossCol",
          "TransDir", "TransInd", "TransCol", "Emit", "Env"]


def principled(name, base=None, **inputs):
    return blender_common.principled(name, base, **inputs)[0]


def build():
    scene = blender_common.new_scene(WIDTH, HEIGHT)
    mats = {
        "floor": principled("floor", (0.5, 0.5, 0.5), Roughness=0.6),
        "default_principled": principled("default_principled"),
        "gold": principled("gold", (1.0, 0.766, 0.336), Metallic=1.0, Roughness=0.35),
        "rough_glass": principled("rough_glass", (1.0, 1.0, 1.0), Roughness=0.25,
                                  **{"Transmission Weight": 1.0, "IOR": 1.5}),
        "pane": principled("pane", (1.0, 1.0, 1.0), Roughness=0.15,
                           **{"Transmission Weight": 1.0, "IOR": 1.5}),
        "lamp": principled("lamp", (0.5, 0.5, 0.5),
                           **{"Emission Color": (1.0, 0.75, 0.5, 1.0),
                              "Emission Strength": 4.0}),
    }

    def finish(o, name):
        o.name = o.data.name = name
        o.data.materials.append(mats[name])
        return o

    r = 0.45
    for name, x, y in [("default_principled", -1.6, 0.0), ("gold", -0.5, 0.0),
                       ("rough_glass", 0.6, 0.0), ("lamp", 1.6, 0.6)]:
        bpy.ops.mesh.primitive_uv_sphere_add(segments=64, ring_count=32, radius=r,
                                             location=(x, y, r))
        bpy.ops.object.shade_smooth()
        finish(bpy.context.object, name)
    # The pane stands upright in front of the right half, 1 m wide.
    bpy.ops.mesh.primitive_plane_add(size=1.0, location=(1.05, -1.1, 0.5),
                                     rotation=(math.radians(90), 0, math.radians(8)))
    finish(bpy.context.object, "pane")
    bpy.ops.mesh.primitive_plane_add(size=12, location=(0, 2, 0))
    finish(bpy.context.object, "floor")

    bpy.ops.object.light_add(type="POINT", location=(-2.0, -2.5, 3.5))
    key = bpy.context.object
    key.name = key.data.name = "key"
    key.data.energy = 500.0  # W
    key.data.shadow_soft_size = 0.0

    bpy.ops.object.camera_add(location=(0.0, -5.0, 1.6), rotation=(math.radians(80), 0, 0))
    cam = bpy.context.object
    cam.name = cam.data.name = "camera"
    cam.data.lens = 35
    scene.camera = cam

    world = bpy.data.worlds.new("sky")
    world.use_nodes = True
    world.node_tree.nodes["Background"].inputs["Color"].default_value = (*WORLD, 1.0)
    scene.world = world
    return scene




def render_passes(scene, out, samples, seed):
    blender_common.setup_cycles(scene, samples, seed)
    vl = scene.view_layers[0]
    for lobe in ("diffuse", "glossy", "transmission"):
        for kind in ("direct", "indirect", "color"):
            setattr(vl, f"use_pass_{lobe}_{kind}", True)
    vl.use_pass_emit = True
    vl.use_pass_environment = True
    s = scene.render.image_settings
    s.media_type = "MULTI_LAYER_IMAGE"  # Blender 5: multilayer is a media type
    s.file_format = "OPEN_EXR_MULTILAYER"
    s.color_depth = "16"
    s.exr_codec = "ZIP"
    scene.render.filepath = os.path.join(out, "cycles_passes.exr")
    import time
    t = time.time()
    bpy.ops.render.render(write_still=True)
    print(f"RENDER cycles_passes.exr: {samples} spp seed {seed}: {time.time() - t:.1f} s")


def main():
    argv = sys.argv[sys.argv.index("--") + 1:] if "--" in sys.argv else sys.argv[1:]
    ap = argparse.ArgumentParser()
    ap.add_argument("--samples", type=int, default=256)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--out", default=os.path.dirname(os.path.abspath(__file__)))
    ap.add_argument("--no-render", action="store_true", help="scene and glTF only")
    a = ap.parse_args(argv)
    out = os.path.abspath(a.out)
    os.makedirs(out, exist_ok=True)
    scene = build()
    print("BLENDER", bpy.app.version_string)
    blender_common.export_gltf(out)
    if not a.no_render:
        render_passes(scene, out, a.samples, a.seed)


if __name__ == "__main__":
    main()
