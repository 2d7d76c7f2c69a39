"""Timed Cycles renders for `snell bench` (Blender 5 as a Python module, `bpy`).

    python cycles_render.py prepare SCENE.gltf SCENE.blend --size N --depth D
    python cycles_render.py render SCENE.blend OUT.exr --spp N [--seed S] [--threads T]

`prepare` imports snell's glTF export (`src/export/gltf.rs`) with Blender's stock importer
into an empty scene from factory settings, sets the world from the file's
`extras.snell_world`, the Principled distribution from each material's `snell_ggx`, the
camera's vertical field of view, and the reference settings of `models/blender_common.py`
(`docs/blender.md`: no denoising, no adaptive sampling, no clamping), with `--depth` bounces
of every kind; then saves the `.blend`. `render` opens that `.blend` and renders it.

Both print one JSON line. `render`'s: `load_seconds` (opening the file, Cycles' scene sync and
BVH build: until the first sample), `render_seconds` (from the first sample to the last, read
from Cycles' status messages), `render_cpu_seconds` (the process's CPU time from the render's
start to its end, so it includes the sync), `peak_rss_bytes`.
"""

import argparse
import json
import math
import os
import resource
import sys
import time

import bpy

# blender_common.py lies beside this script where the bench writes them, in models/ in the
# repository.
HERE = os.path.dirname(os.path.abspath(__file__))
sys.path[:0] = [HERE, os.path.join(HERE, "..", "models")]
import blender_common as bc  # noqa: E402


def peak_rss():
    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss * 1024


def set_world(scene, gltf_dir, w):
    world = bc.black_world(scene)
    nt = world.node_tree
    bg = nt.nodes["Background"]
    if "color" in w:
        bg.inputs["Color"].default_value = (*w["color"], 1.0)
        bg.inputs["Strength"].default_value = 1.0
    elif "map" in w:
        tex = nt.nodes.new("ShaderNodeTexEnvironment")
        tex.image = bpy.data.images.load(os.path.join(gltf_dir, w["map"]))
        tex.image.colorspace_settings.name = "Linear Rec.709"
        tex.interpolation = "Linear"
        mapping = nt.nodes.new("ShaderNodeMapping")
        mapping.vector_type = "POINT"
        mapping.inputs["Rotation"].default_value = (0.0, 0.0, math.radians(w["rotation_degrees"]))
        coord = nt.nodes.new("ShaderNodeTexCoord")
        nt.links.new(coord.outputs["Generated"], mapping.inputs["Vector"])
        nt.links.new(mapping.outputs["Vector"], tex.inputs["Vector"])
        nt.links.new(tex.outputs["Color"], bg.inputs["Color"])
        bg.inputs["Strength"].default_value = w["strength"]


def prepare(a):
    scene = bc.new_scene(a.size, a.size)
    with open(a.scene) as f:
        root = json.load(f)
    bpy.ops.import_scene.gltf(filepath=os.path.abspath(a.scene))
    scene = bpy.context.scene
    bc.set_resolution(scene, a.size, a.size)
    set_world(scene, os.path.dirname(os.path.abspath(a.scene)),
              root.get("extras", {}).get("snell_world", {}))
    for m in bpy.data.materials:
        if not m.use_nodes:
            continue
        single = m.get("snell_ggx") == "single"
        for n in m.node_tree.nodes:
            if n.bl_idname == "ShaderNodeBsdfPrincipled":
                n.distribution = "GGX" if single else "MULTI_GGX"
    cams = [o for o in scene.objects if o.type == "CAMERA"]
    if not cams:
        sys.exit("cycles_render.py: the glTF has no camera")
    scene.camera = cams[0]
    cam = cams[0].data
    cam.sensor_fit = "VERTICAL"
    cam.angle_y = root["cameras"][0]["perspective"]["yfov"]
    cam.clip_start = 1e-3
    cam.clip_end = 1e6
    bc.setup_cycles(scene, 1, 0)
    cy = scene.cycles
    for k in ("max_bounces", "diffuse_bounces", "glossy_bounces", "transmission_bounces",
              "volume_bounces", "transparent_max_bounces"):
        setattr(cy, k, a.depth)
    bpy.ops.wm.save_as_mainfile(filepath=os.path.abspath(a.out))
    print(json.dumps({"objects": len(scene.objects), "peak_rss_bytes": peak_rss()}))


def render(a):
    t0 = time.time()
    bpy.ops.wm.open_mainfile(filepath=os.path.abspath(a.scene))
    scene = bpy.context.scene
    scene.cycles.samples = a.spp
    scene.cycles.seed = a.seed
    if a.threads:
        scene.render.threads_mode = "FIXED"
        scene.render.threads = a.threads
    stamps = {}

    def stats(s):
        s = str(s)
        now = time.time()
        if "Sample 0/" in s and "first" not in stamps:
            stamps["first"] = now
        if "Finished" in s:
            stamps["last"] = now

    bpy.app.handlers.render_stats.append(stats)
    c0 = time.process_time()
    t1 = time.time()
    bc.render_exr(scene, os.path.abspath(a.out))
    t2 = time.time()
    cpu = time.process_time() - c0
    first = stamps.get("first", t1)
    last = stamps.get("last", t2)
    print(json.dumps({
        "load_seconds": first - t0,
        "render_seconds": last - first,
        "render_cpu_seconds": cpu,
        "call_seconds": t2 - t1,
        "peak_rss_bytes": peak_rss(),
    }))


def main():
    argv = sys.argv[1:]
    p = argparse.ArgumentParser(prog="cycles_render.py")
    sub = p.add_subparsers(dest="cmd", required=True)
    pp = sub.add_parser("prepare")
    pp.add_argument("scene")
    pp.add_argument("out")
    pp.add_argument("--size", type=int, required=True)
    pp.add_argument("--depth", type=int, required=True)
    pr = sub.add_parser("render")
    pr.add_argument("scene")
    pr.add_argument("out")
    pr.add_argument("--spp", type=int, required=True)
    pr.add_argument("--seed", type=int, default=0)
    pr.add_argument("--threads", type=int, default=0)
    a = p.parse_args(argv)
    (prepare if a.cmd == "prepare" else render)(a)


if __name__ == "__main__":
    main()
