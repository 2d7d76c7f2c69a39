"""Builds the Blender PBR-materials scene, exports it with Blender's stock glTF exporter and
renders the Cycles reference and an object-index mask.

    python make_scene.py [--samples N] [--seed S] [--name cycles.exr] [--no-render]
                         [--mask-only] [--out DIR]     # Python with `pip install bpy` (Blender 5)

Writes into DIR (default: this folder):
  scene.gltf + scene.bin      glTF separate, stock exporter, textures beside it
  rough_checker.png           metallic-roughness texture of the textured metal (made here)
  bumps_normal.png            tangent-space normal map (made here)
  leaf.png                    RGBA leaf card, alpha = leaf shape (made here)
  cycles.exr (or --name)      a Cycles render, float32 RGBA (settings in README.md); the
                              committed reference is the mean of two runs, seeds 1 and 2
                              (`preview.py --average`, see README.md)
  mask.png + mask.json        object-index mask (Cycles IndexOB pass) and its legend

Every material is what a Blender user sets in the Principled BSDF; everything else is Blender's
own default except where the comments say why.
"""

import argparse
import json
import math
import os
import sys
import zlib
import struct

import bpy
import numpy as np

# The settings every Cycles reference under models/ shares (models/blender_common.py).
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
import blender_common  # noqa: E402

WIDTH, HEIGHT = 320, 240

# Tinted glass: the glTF KHR_materials_volume values wanted in the file.
ATT_COLOR = (0.45, 0.75, 0.95)
ATT_DISTANCE = 0.25  # m
COAT_ROUGHNESS = 0.0301

# pass_index → feature (written to mask.json); 0 is nothing hit (never on screen here).
LEGEND = {
    1: "default_principled",
    2: "gold_rough_metal",
    3: "metal_roughness_texture",
    4: "rough_glass",
    5: "tinted_glass_volume",
    6: "clearcoat_paint",
    7: "normal_mapped",
    8: "alpha_mask_leaf",
    9: "floor",
    10: "back_wall",
}


# ---------------------------------------------------------------- images
def save_image(name, path, rgba, non_color):
    """rgba: float array (h, w, 4), row 0 = bottom (Blender's order), values as stored."""
    h, w, _ = rgba.shape
    img = bpy.data.images.new(name, w, h, alpha=True)
    img.pixels.foreach_set(np.ascontiguousarray(rgba, dtype=np.float32).ravel())
    img.filepath_raw = path
    img.file_format = "PNG"
    img.save()
    if non_color:
        img.colorspace_settings.name = "Non-Color"
    return img


def rough_checker(path, size=64, cu=8, cv=4):
    """Checker of roughness 0.1 / 0.7 in G, metal 1 in B (glTF metallicRoughness packing)."""
    j, i = np.mgrid[0:size, 0:size]
    odd = ((i * cu // size) + (j * cv // size)) % 2 == 1
    px = np.ones((size, size, 4))
    px[..., 1] = np.where(odd, 0.7, 0.1)
    return save_image("rough_checker", path, px, non_color=True)


def bump_normals(path, size=128, cells=4, tilt=1.3):
    """Tangent-space normal map (OpenGL convention: G = +V) of a grid of round bumps,
    height h = A cos²(π r / 2R) inside radius R of each cell centre."""
    j, i = np.mgrid[0:size, 0:size]
    u = (i + 0.5) / size * cells
    v = (j + 0.5) / size * cells
    du, dv = u - np.floor(u) - 0.5, v - np.floor(v) - 0.5
    r = np.hypot(du, dv)
    R = 0.4
    k = math.pi / (2 * R)
    # dh/dr = -A k sin(2 k r); A chosen so the steepest slope is `tilt`.
    dhdr = np.where(r < R, -tilt * np.sin(2 * k * r), 0.0)
    with np.errstate(invalid="ignore", divide="ignore"):
        gx = np.where(r > 0, dhdr * du / r, 0.0)
        gy = np.where(r > 0, dhdr * dv / r, 0.0)
    n = np.stack([-gx, -gy, np.ones_like(gx)], -1)
    n /= np.linalg.norm(n, axis=-1, keepdims=True)
    px = np.ones((size, size, 4))
    px[..., :3] = n * 0.5 + 0.5
    return save_image("bumps_normal", path, px, non_color=True)


def leaf_image(path, size=128):
    """Leaf colour everywhere (so filtering never bleeds another colour in), alpha = leaf."""
    j, i = np.mgrid[0:size, 0:size]
    x = (i + 0.5) / size - 0.5          # across
    y = (j + 0.5) / size                # up (row 0 is the bottom)
    t = (y - 0.16) / 0.80
    half = np.where((t > 0) & (t < 1), 0.34 * np.sin(math.pi * np.clip(t, 0, 1)) ** 0.75
                    * (1 - 0.35 * t), 0.0)
    blade = np.abs(x) < half
    stem = (np.abs(x) < 0.022) & (y > 0.02) & (y <= 0.2)
    alpha = (blade | stem).astype(float)
    px = np.zeros((size, size, 4))
    base = np.array([0.30, 0.62, 0.16])  # sRGB-encoded
    vein = np.array([0.78, 0.85, 0.45])
    midrib = np.abs(x) < 0.012
    # side veins: lines y = y0 + 0.7 |x|
    sv = (np.abs(((y - 0.9 * np.abs(x)) * 9.0) % 1.0 - 0.5) < 0.07) & (np.abs(x) < half * 0.85)
    col = np.where((midrib | sv)[..., None], vein, base)
    px[..., :3] = col
    px[..., 3] = alpha
    return save_image("leaf", path, px, non_color=False)


# ---------------------------------------------------------------- materials
principled = blender_common.principled


def tex_node(m, img, interpolation="Linear"):
    t = m.node_tree.nodes.new("ShaderNodeTexImage")
    t.image = img
    t.interpolation = interpolation
    return t


def gltf_output_group():
    """The exporter's "glTF Material Output" node group (Occlusion, Thickness inputs)."""
    name = "glTF Material Output"
    if name in bpy.data.node_groups:
        return bpy.data.node_groups[name]
    try:
        from io_scene_gltf2.blender.com.material_helpers import create_settings_group
        return create_settings_group(name)
    except ImportError:  # the same as the add-on's helper
        g = bpy.data.node_groups.new(name, "ShaderNodeTree")
        g.interface.new_socket("Occlusion", socket_type="NodeSocketFloat")
        th = g.interface.new_socket("Thickness", socket_type="NodeSocketFloat")
        th.default_value = 0.0
        g.nodes.new("NodeGroupOutput")
        g.nodes.new("NodeGroupInput")
        return g


def materials(out):
    mats = {}
    # 1. Default Principled BSDF: nothing touched (base 0.8, roughness 0.5, IOR 1.5, ...).
    mats[1], _ = principled("default_principled")
    # 2. Rough gold.
    mats[2], _ = principled("gold", (1.0, 0.766, 0.336), Metallic=1.0, Roughness=0.35)
    # 3. Metal, roughness (G) and metalness (B) from a texture through Separate Color.
    m, b = principled("textured_metal", (0.95, 0.93, 0.88), Metallic=1.0)
    t = tex_node(m, rough_checker(os.path.join(out, "rough_checker.png")))
    sep = m.node_tree.nodes.new("ShaderNodeSeparateColor")
    m.node_tree.links.new(t.outputs["Color"], sep.inputs["Color"])
    m.node_tree.links.new(sep.outputs["Green"], b.inputs["Roughness"])
    m.node_tree.links.new(sep.outputs["Blue"], b.inputs["Metallic"])
    mats[3] = m
    # 4. Rough glass (white, so only the Fresnel and roughness act).
    mats[4], _ = principled("rough_glass", (1.0, 1.0, 1.0), Roughness=0.25,
                            **{"Transmission Weight": 1.0, "IOR": 1.5})
    # 5. Tinted glass: smooth clear dielectric + absorbing volume.
    m, b = principled("tinted_glass", (1.0, 1.0, 1.0), Roughness=0.0,
                      **{"Transmission Weight": 1.0, "IOR": 1.5})
    nt = m.node_tree
    vol = nt.nodes.new("ShaderNodeVolumeAbsorption")
    out_node = nt.nodes["Material Output"]
    nt.links.new(vol.outputs["Volume"], out_node.inputs["Volume"])
    # glTF: T(x) = c^(x/d), σ_i = −ln(c_i)/d. Cycles' Volume Absorption: σ_i = ρ (1 − C_i).
    # The exporter writes attenuationColor = the Color socket's value and attenuationDistance
    # = 1 / Density, i.e. it takes Cycles' C as c. With ρ = 1/d, C_i = 1 + ln c_i gives Cycles
    # the glTF σ exactly (needs c_i > 1/e). The Color socket holds c for the exporter (it reads
    # the socket's own value) and is driven by an RGB node holding C, which is what Cycles uses.
    vol.inputs["Density"].default_value = 1.0 / ATT_DISTANCE
    vol.inputs["Color"].default_value = (*ATT_COLOR, 1.0)
    rgb = nt.nodes.new("ShaderNodeRGB")
    rgb.label = "Cycles colour 1 + ln(attenuationColor)"
    rgb.outputs[0].default_value = (*[1.0 + math.log(c) for c in ATT_COLOR], 1.0)
    nt.links.new(rgb.outputs[0], vol.inputs["Color"])
    grp = nt.nodes.new("ShaderNodeGroup")
    grp.node_tree = gltf_output_group()
    grp.inputs["Thickness"].default_value = 0.84  # the sphere's diameter
    mats[5] = m
    # 6. Clear-coated red paint.
    # Coat Roughness: Blender's default 0.03, nudged to 0.0301 because the exporter omits
    # clearcoatRoughnessFactor whenever it is within 1e-5 of 0.03 (Blender's default), and an
    # omitted factor means 0 in glTF: a mirror coat that shows no highlight of a point light.
    mats[6], _ = principled("clearcoat_paint", (0.8, 0.05, 0.04), Roughness=0.5,
                            **{"Coat Weight": 1.0, "Coat Roughness": COAT_ROUGHNESS})
    # 7. Normal-mapped dielectric.
    m, b = principled("normal_mapped", (0.55, 0.6, 0.75), Roughness=0.35)
    t = tex_node(m, bump_normals(os.path.join(out, "bumps_normal.png")))
    nm = m.node_tree.nodes.new("ShaderNodeNormalMap")  # tangent space, strength 1
    m.node_tree.links.new(t.outputs["Color"], nm.inputs["Color"])
    m.node_tree.links.new(nm.outputs["Normal"], b.inputs["Normal"])
    mats[7] = m
    # 8. Alpha-masked leaf: base colour and alpha from the RGBA PNG, alpha through Math Round.
    m, b = principled("leaf", Roughness=0.6)
    t = tex_node(m, leaf_image(os.path.join(out, "leaf.png")))
    rnd = m.node_tree.nodes.new("ShaderNodeMath")
    rnd.operation = "ROUND"
    m.node_tree.links.new(t.outputs["Color"], b.inputs["Base Color"])
    m.node_tree.links.new(t.outputs["Alpha"], rnd.inputs[0])
    m.node_tree.links.new(rnd.outputs[0], b.inputs["Alpha"])
    mats[8] = m
    # Floor and wall: Lambertian (Specular IOR Level 0, roughness 1), as in models/blender.
    mats[9], _ = principled("floor", (0.5, 0.5, 0.5), Roughness=1.0,
                            **{"Specular IOR Level": 0.0})
    mats[10], _ = principled("wall", (0.35, 0.4, 0.45), Roughness=1.0,
                             **{"Specular IOR Level": 0.0})
    return mats


# ---------------------------------------------------------------- scene
def build(out):
    scene = blender_common.new_scene(WIDTH, HEIGHT)
    mats = materials(out)

    def finish(o, idx, name):
        o.name = name
        o.data.name = name
        o.pass_index = idx
        o.data.materials.append(mats[idx])
        return o

    r = 0.42
    front, back = -0.85, 1.6
    xs = (-2.1, -0.7, 0.7, 2.1)
    spheres = {1: (xs[0], front), 2: (xs[1], front), 3: (xs[2], front), 6: (xs[3], front),
               4: (xs[0], back), 5: (xs[1], back)}
    for idx, (x, y) in spheres.items():
        bpy.ops.mesh.primitive_uv_sphere_add(segments=64, ring_count=32, radius=r,
                                             location=(x, y, r))
        bpy.ops.object.shade_smooth()
        finish(bpy.context.object, idx, LEGEND[idx])
    # 7. normal-mapped tile: 0.8 m square tilted back 60° towards the camera.
    bpy.ops.mesh.primitive_plane_add(size=0.8, location=(xs[3], back, 0.42),
                                     rotation=(math.radians(60), 0, 0))
    finish(bpy.context.object, 7, LEGEND[7])
    # 8. leaf card: 0.85 m upright quad facing the camera.
    bpy.ops.mesh.primitive_plane_add(size=0.85, location=(xs[2], back, 0.425),
                                     rotation=(math.radians(90), 0, 0))
    finish(bpy.context.object, 8, LEGEND[8])
    bpy.ops.mesh.primitive_plane_add(size=14, location=(0, 1, 0))
    finish(bpy.context.object, 9, LEGEND[9])
    bpy.ops.mesh.primitive_plane_add(size=14, location=(0, 3.2, 3), rotation=(math.radians(90), 0, 0))
    wall = finish(bpy.context.object, 10, LEGEND[10])
    wall.scale = (1, 3 / 7, 1)  # 14 × 6 m

    # ---- lights (radius 0 / angle 0: glTF carries neither) ----
    bpy.ops.object.light_add(type="POINT", location=(-2.2, -2.6, 3.6))
    key = bpy.context.object
    key.name = key.data.name = "key"
    key.data.energy = 700.0  # W
    key.data.shadow_soft_size = 0.0
    bpy.ops.object.light_add(type="SUN", rotation=(math.radians(55), 0, math.radians(35)))
    sun = bpy.context.object
    sun.name = sun.data.name = "sun"
    sun.data.energy = 1.2  # W/m²
    sun.data.angle = 0.0

    bpy.ops.object.camera_add(location=(0.0, -6.2, 3.4), rotation=(math.radians(64), 0, 0))
    cam = bpy.context.object
    cam.name = cam.data.name = "camera"
    cam.data.lens = 40
    scene.camera = cam

    blender_common.black_world(scene)
    return scene


export = blender_common.export_gltf


# ---------------------------------------------------------------- Cycles
def render_cycles(scene, out, samples, seed, name):
    blender_common.setup_cycles(scene, samples, seed)
    dt = blender_common.render_exr(scene, os.path.join(out, name))
    print(f"RENDER {name}: {samples} spp seed {seed}: {dt:.1f} s")
    return dt


def write_png(path, arr):
    """arr: uint8 (h, w) grey or (h, w, 3) RGB, row 0 = top."""
    h, w = arr.shape[:2]
    ch = 1 if arr.ndim == 2 else arr.shape[2]
    raw = b"".join(b"\x00" + arr[y].tobytes() for y in range(h))
    def chunk(t, d):
        return struct.pack(">I", len(d)) + t + d + struct.pack(">I", zlib.crc32(t + d))
    ctype = {1: 0, 3: 2}[ch]
    png = (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", w, h, 8, ctype, 0, 0, 0))
           + chunk(b"IDAT", zlib.compress(raw, 9)) + chunk(b"IEND", b""))
    with open(path, "wb") as f:
        f.write(png)


def render_mask(scene, out, samples=16):
    """Cycles' IndexOB pass (object pass_index of the camera ray's first opaque hit; the leaf's
    cut-out texels, alpha < the view layer's 0.5 alpha threshold, pass through) → mask.png."""
    import OpenEXR
    blender_common.setup_cycles(scene, samples, 1)
    vl = scene.view_layers[0]
    vl.use_pass_object_index = True
    s = scene.render.image_settings
    s.media_type = "MULTI_LAYER_IMAGE"  # Blender 5: multilayer is a media type
    s.file_format = "OPEN_EXR_MULTILAYER"
    s.color_depth = "32"
    s.exr_codec = "ZIP"
    tmp = os.path.join(out, "_index_tmp.exr")
    scene.render.filepath = tmp
    bpy.ops.render.render(write_still=True)
    vl.use_pass_object_index = False
    s.media_type = "IMAGE"
    # Blender 5 writes the pass as its own EXR part, "ViewLayer.Object Index" (was IndexOB).
    with OpenEXR.File(tmp) as f:
        chans = {k: c for p in f.parts for k, c in p.channels.items()}
    key = [k for k in chans if "Object Index" in k or "IndexOB" in k][0]
    idx = np.rint(chans[key].pixels).astype(np.uint8)
    os.remove(tmp)
    write_png(os.path.join(out, "mask.png"), idx)
    counts = {int(k): int((idx == k).sum()) for k in np.unique(idx)}
    legend = {"image": "mask.png", "size": [WIDTH, HEIGHT],
              "meaning": "pixel value = Blender object pass_index of the first opaque surface "
                         "the camera ray hits (Cycles IndexOB pass, 16 spp, box filter 1 px: the "
                         "id of one sample in the pixel); row 0 is the top of the image",
              "legend": {str(k): LEGEND.get(k, "nothing") for k in sorted(counts)},
              "pixels": {str(k): counts[k] for k in sorted(counts)}}
    with open(os.path.join(out, "mask.json"), "w") as f:
        json.dump(legend, f, indent=2)
        f.write("\n")
    print("MASK", counts)


def main():
    argv = sys.argv[sys.argv.index("--") + 1:] if "--" in sys.argv else sys.argv[1:]
    ap = argparse.ArgumentParser()
    ap.add_argument("--samples", type=int, default=1536)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--name", default="cycles.exr")
    ap.add_argument("--out", default=os.path.dirname(os.path.abspath(__file__)))
    ap.add_argument("--no-render", action="store_true", help="scene, textures and glTF only")
    ap.add_argument("--no-mask", action="store_true")
    ap.add_argument("--mask-only", action="store_true")
    a = ap.parse_args(argv)
    out = os.path.abspath(a.out)
    os.makedirs(out, exist_ok=True)
    scene = build(out)
    print("BLENDER", bpy.app.version_string)
    if not a.mask_only:
        export(out)
    if a.no_render:
        return
    if not a.no_mask:
        render_mask(scene, out)
    if not a.mask_only:
        render_cycles(scene, out, a.samples, a.seed, a.name)


if __name__ == "__main__":
    main()
