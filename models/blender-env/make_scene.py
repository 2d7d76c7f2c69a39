"""Environment-light scenes: writes two equirectangular HDRIs, builds Blender worlds that show
them through an Environment Texture (optionally turned by a Mapping node), exports the scenes
with Blender's stock glTF exporter and renders the Cycles references.

    python make_scene.py maps                      # onehot.exr, sky.exr only
    python make_scene.py export                    # maps + orient_a/orient_b/agree .gltf + .bin
    python make_scene.py orient [--samples 64]     # maps + exports + every orientation reference
    python make_scene.py agree --samples N --seed S [--name cycles_agree.exr]
                                                   # one agreement render (see README.md)

Python with `pip install bpy OpenEXR` (Blender 5 as a module). Writes into this folder (or
--out DIR). The maps are made here, never downloaded:

  onehot.exr   256 × 128, black but for a 2 × 2 texel blob of radiance 100 centred at
               (u, v) = (77/256, 45/128) ≈ (0.301, 0.352): off the equator and off every axis,
               so a mirrored or wrongly turned lookup moves it
  sky.exr      256 × 128, a gradient sky over a darker ground with a small sun of radiance ~600

Scenes (Blender Z up; the exporter writes glTF Y up, Blender (x, y, z) → glTF (x, z, −y)):

  orient_a     mirror sphere (Principled Metallic 1, Roughness 0, base 1), radius 1 at the
               origin, camera at azimuth 20°, elevation 20°; one-hot world turned by Mapping Z
               = 0°, 40°, 135° (references cycles_orient_a_r0.exr, …_r40, …_r135)
  orient_b     the same sphere, camera at azimuth 150°, elevation 35°; turn −90°
               (cycles_orient_b_r-90.exr)
  agree        diffuse sphere and rough metal sphere (roughness 0.3) on a diffuse ground
               plane, lit only by sky.exr at strength 1.5 turned by 60° (cycles_agree.exr)
"""

import argparse
import math
import os
import sys

import bpy
import numpy as np
import OpenEXR
from mathutils import Vector

# The settings every Cycles reference under models/ shares (models/blender_common.py).
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
import blender_common  # noqa: E402

MAP_W, MAP_H = 256, 128
WIDTH, HEIGHT = 320, 240

# (scene, Mapping Z rotation in degrees) of every orientation reference.
ORIENT_CASES = [("orient_a", 0.0), ("orient_a", 40.0), ("orient_a", 135.0), ("orient_b", -90.0)]
# Camera (azimuth, elevation) in degrees, Blender's frame, looking at the sphere's centre.
ORIENT_CAMERAS = {"orient_a": (20.0, 20.0), "orient_b": (150.0, 35.0)}

AGREE_STRENGTH = 1.5
AGREE_ROTATION = 60.0

ONEHOT_RADIANCE = 100.0
SUN_RADIANCE = 600.0
# Sun centre in the map (u, v): with the 60° turn it stands behind the camera's left shoulder,
# 35° high, so the spheres' shadows fall back and to the right on the ground.
SUN_UV = (0.708, 0.306)
SUN_RADIUS_TEXELS = 1.6


# ---------------------------------------------------------------- maps
def write_exr(path, rgb):
    """float32 RGB, ZIP, row 0 = the top of the image (+Z in Blender, +Y in glTF)."""
    hdr = {"compression": OpenEXR.ZIP_COMPRESSION, "type": OpenEXR.scanlineimage}
    with OpenEXR.File(hdr, {"RGB": np.ascontiguousarray(rgb, dtype=np.float32)}) as f:
        f.write(path)


def onehot_map(path):
    m = np.zeros((MAP_H, MAP_W, 3), np.float32)
    m[44:46, 76:78] = ONEHOT_RADIANCE
    write_exr(path, m)


def sky_map(path):
    j, i = np.mgrid[0:MAP_H, 0:MAP_W]
    u = (i + 0.5) / MAP_W
    v = (j + 0.5) / MAP_H
    elev = (0.5 - v) * math.pi  # radians above the horizon
    m = np.zeros((MAP_H, MAP_W, 3))
    # Sky: pale at the horizon, deeper blue at the zenith, a little brighter towards the sun's
    # azimuth so that the map has no mirror symmetry even without the sun.
    t = np.clip(elev / (math.pi / 2), 0, 1)[..., None]
    horizon = np.array([1.0, 0.95, 0.85])
    zenith = np.array([0.22, 0.38, 0.85])
    toward_sun = 1.0 + 0.35 * np.cos(2 * math.pi * (u - SUN_UV[0]))[..., None]
    sky = (horizon * (1 - t) ** 2 + zenith * (1 - (1 - t) ** 2)) * toward_sun
    # Ground: dark brown, slightly lighter near the horizon.
    g = np.clip(-elev / (math.pi / 2), 0, 1)[..., None]
    ground = np.array([0.16, 0.12, 0.08]) * (1 - 0.5 * g)
    m = np.where((elev > 0)[..., None], sky, ground)
    # Sun: a disk of SUN_RADIUS_TEXELS texels (measured in texels, i.e. 1.4° each).
    du = (u - SUN_UV[0]) * MAP_W
    dv = (v - SUN_UV[1]) * MAP_H
    sun = du ** 2 + dv ** 2 <= SUN_RADIUS_TEXELS ** 2
    m[sun] = SUN_RADIANCE * np.array([1.0, 0.92, 0.78])
    write_exr(path, m)
    return int(sun.sum())


def write_maps(out):
    onehot_map(os.path.join(out, "onehot.exr"))
    n = sky_map(os.path.join(out, "sky.exr"))
    print(f"MAPS onehot.exr, sky.exr (sun {n} texels)")


# ---------------------------------------------------------------- scene pieces
def principled(name, base, **inputs):
    m = bpy.data.materials.new(name)
    m.use_nodes = True
    b = m.node_tree.nodes["Principled BSDF"]
    b.inputs["Base Color"].default_value = (*base, 1.0)
    for k, v in inputs.items():
        b.inputs[k].default_value = v
    return m


def sphere(name, mat, location, radius):
    # 128 × 64: Cycles renders the polygons with interpolated normals, snell recognises the
    # mesh as a sphere; the facets then lie within 0.03 % of the radius (1 − cos(π/64)) of it.
    bpy.ops.mesh.primitive_uv_sphere_add(segments=128, ring_count=64, radius=radius,
                                         location=location)
    bpy.ops.object.shade_smooth()
    o = bpy.context.object
    o.name = o.data.name = name
    o.data.materials.append(mat)
    return o


def camera(scene, location, target, lens=40.0):
    bpy.ops.object.camera_add(location=location)
    cam = bpy.context.object
    cam.name = cam.data.name = "camera"
    cam.data.lens = lens
    d = Vector(target) - Vector(location)
    cam.rotation_euler = d.to_track_quat("-Z", "Y").to_euler()
    scene.camera = cam
    return cam


def world(scene, map_path, strength, rotation_deg):
    """Texture Coordinate Generated → Mapping (Point, rotation Z) → Environment Texture
    (Linear, Equirectangular) → Background (strength) → World Output."""
    w = bpy.data.worlds.new("env")
    w.use_nodes = True
    nt = w.node_tree
    bg = nt.nodes["Background"]
    bg.inputs["Strength"].default_value = strength
    env = nt.nodes.new("ShaderNodeTexEnvironment")
    env.image = bpy.data.images.load(map_path, check_existing=True)
    env.interpolation = "Linear"
    env.projection = "EQUIRECTANGULAR"
    coord = nt.nodes.new("ShaderNodeTexCoord")
    mapping = nt.nodes.new("ShaderNodeMapping")
    mapping.vector_type = "POINT"
    mapping.inputs["Rotation"].default_value = (0.0, 0.0, math.radians(rotation_deg))
    nt.links.new(coord.outputs["Generated"], mapping.inputs["Vector"])
    nt.links.new(mapping.outputs["Vector"], env.inputs["Vector"])
    nt.links.new(env.outputs["Color"], bg.inputs["Color"])
    scene.world = w
    print(f"WORLD {os.path.basename(map_path)} colourspace "
          f"{env.image.colorspace_settings.name}, strength {strength}, Mapping Z {rotation_deg}°")
    return w


def orient_scene(out, name, rotation_deg):
    scene = blender_common.new_scene(WIDTH, HEIGHT)
    mirror = principled("mirror", (1.0, 1.0, 1.0), Metallic=1.0, Roughness=0.0)
    sphere("mirror_sphere", mirror, (0, 0, 0), 1.0)
    az, el = (math.radians(a) for a in ORIENT_CAMERAS[name])
    dist = 4.5
    camera(scene, (dist * math.cos(el) * math.cos(az), dist * math.cos(el) * math.sin(az),
                   dist * math.sin(el)), (0, 0, 0))
    world(scene, os.path.join(out, "onehot.exr"), 1.0, rotation_deg)
    return scene


def agree_scene(out):
    scene = blender_common.new_scene(WIDTH, HEIGHT)
    # Lambertian ground and sphere (Specular IOR Level 0, roughness 1), as in models/blender.
    ground = principled("ground", (0.5, 0.5, 0.5), Roughness=1.0, **{"Specular IOR Level": 0.0})
    diffuse = principled("diffuse", (0.8, 0.8, 0.8), Roughness=1.0, **{"Specular IOR Level": 0.0})
    metal = principled("rough_metal", (0.9, 0.85, 0.8), Metallic=1.0, Roughness=0.3)
    bpy.ops.mesh.primitive_plane_add(size=30, location=(0, 0, 0))
    o = bpy.context.object
    o.name = o.data.name = "ground"
    o.data.materials.append(ground)
    # No mirror here: a mirror lit by the sun throws caustics on the ground that only BSDF
    # sampling finds (fireflies in both renderers); the orientation scenes test the mirror.
    sphere("diffuse_sphere", diffuse, (-0.75, 0.2, 0.55), 0.55)
    sphere("rough_metal_sphere", metal, (0.75, 0.2, 0.55), 0.55)
    camera(scene, (0.0, -5.0, 1.5), (0.0, 0.3, 0.55))
    world(scene, os.path.join(out, "sky.exr"), AGREE_STRENGTH, AGREE_ROTATION)
    return scene


def export(out, name):
    bpy.ops.export_scene.gltf(filepath=os.path.join(out, name + ".gltf"),
                              export_format="GLTF_SEPARATE",
                              export_cameras=True, export_lights=True, export_extras=True,
                              export_yup=True, export_apply=True)


# ---------------------------------------------------------------- Cycles
def render(scene, path, samples, seed):
    blender_common.setup_cycles(scene, samples, seed)
    dt = blender_common.render_exr(scene, path)
    print(f"RENDER {os.path.basename(path)}: {samples} spp seed {seed}: {dt:.1f} s")


def main():
    argv = sys.argv[sys.argv.index("--") + 1:] if "--" in sys.argv else sys.argv[1:]
    ap = argparse.ArgumentParser()
    ap.add_argument("what", choices=["maps", "export", "orient", "agree"])
    ap.add_argument("--samples", type=int, default=None)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--name", default="cycles_agree.exr")
    ap.add_argument("--out", default=os.path.dirname(os.path.abspath(__file__)))
    a = ap.parse_args(argv)
    out = os.path.abspath(a.out)
    os.makedirs(out, exist_ok=True)
    print("BLENDER", bpy.app.version_string)
    write_maps(out)
    if a.what == "maps":
        return
    if a.what in ("export", "orient"):
        for name in ORIENT_CAMERAS:
            orient_scene(out, name, 0.0)
            export(out, name)
        agree_scene(out)
        export(out, "agree")
    if a.what == "orient":
        for name, rot in ORIENT_CASES:
            scene = orient_scene(out, name, rot)
            render(scene, os.path.join(out, f"cycles_{name}_r{rot:g}.exr"), a.samples or 64, 1)
    if a.what == "agree":
        scene = agree_scene(out)
        render(scene, os.path.join(out, a.name), a.samples or 1024, a.seed)


if __name__ == "__main__":
    main()
