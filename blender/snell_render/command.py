"""From a Blender scene to a `snell render` command line: the glTF export, the world, the
image size and the engine's settings. No rendering here."""

import json
import math
import os
import struct
import subprocess

import bpy

# snell versions before the JSON progress mode cannot report progress or be cancelled cleanly.
REQUIRED_FLAG = "--progress"
REQUIRED_VALUE = "json"


# The light-path passes: snell's layer name (`--aov`), Blender's pass name, the view layer's
# switch for it (the ones Cycles' Passes ▸ Light panel shows).
LIGHT_PASSES = [
    ("DiffDir", "Diffuse Direct", "use_pass_diffuse_direct"),
    ("DiffInd", "Diffuse Indirect", "use_pass_diffuse_indirect"),
    ("DiffCol", "Diffuse Color", "use_pass_diffuse_color"),
    ("GlossDir", "Glossy Direct", "use_pass_glossy_direct"),
    ("GlossInd", "Glossy Indirect", "use_pass_glossy_indirect"),
    ("GlossCol", "Glossy Color", "use_pass_glossy_color"),
    ("TransDir", "Transmission Direct", "use_pass_transmission_direct"),
    ("TransInd", "Transmission Indirect", "use_pass_transmission_indirect"),
    ("TransCol", "Transmission Color", "use_pass_transmission_color"),
    ("Emit", "Emission", "use_pass_emit"),
    ("Env", "Environment", "use_pass_environment"),
]


def light_passes(view_layer):
    """The light-path passes switched on in `view_layer`, as (snell name, Blender name)."""
    return [(s, b) for s, b, prop in LIGHT_PASSES if getattr(view_layer, prop, False)]


# Cryptomatte: snell's `--aov` name, the layer's type name (snell's and Cycles'), the view
# layer's switch.
CRYPTOMATTES = [
    ("crypto_object", "CryptoObject", "use_pass_cryptomatte_object"),
    ("crypto_material", "CryptoMaterial", "use_pass_cryptomatte_material"),
]


def cryptomattes(view_layer):
    """The Cryptomatte types switched on in `view_layer`, as (snell name, type name), and the
    ranks (Levels) asked for."""
    kinds = [(s, t) for s, t, prop in CRYPTOMATTES if getattr(view_layer, prop, False)]
    return kinds, int(getattr(view_layer, "pass_cryptomatte_depth", 6))


def cryptomatte_pass_names(view_layer):
    """The render passes of the Cryptomatte types switched on: CryptoObject00, … (two ranks
    each), as Cycles names them."""
    kinds, ranks = cryptomattes(view_layer)
    return [f"{t}{i:02d}" for _, t in kinds for i in range((ranks + 1) // 2)]


class SnellError(Exception):
    """A problem the user can fix; its text goes to Blender's report area as is."""


def check_executable(exe):
    """Raises SnellError unless `exe` runs and knows `--progress json`."""
    if not exe:
        raise SnellError("snell executable not found: install it (cargo install --path . in the "
                         "snell repository) or set its path in the add-on's preferences")
    if not os.path.isfile(exe):
        raise SnellError(f"snell executable not found at '{exe}': fix the path in "
                         "Preferences ▸ Add-ons ▸ snell")
    try:
        out = subprocess.run([exe, "render", "--help"], capture_output=True, text=True,
                             timeout=30)
    except (OSError, subprocess.SubprocessError) as e:
        raise SnellError(f"cannot run snell at '{exe}': {e}") from None
    text = out.stdout + out.stderr
    if out.returncode != 0 or REQUIRED_FLAG not in text or REQUIRED_VALUE not in text:
        raise SnellError(f"'{exe}' is too old or not snell: it has no `render --progress json`; "
                         "install a newer snell")


def export_gltf(scene, directory):
    """The stock exporter with what snell needs (the exporter's defaults drop cameras and
    punctual lights). Returns the .gltf path."""
    path = os.path.join(os.path.abspath(directory), "scene.gltf")
    # Absolute paths: a relative one put the .bin elsewhere.
    bpy.ops.export_scene.gltf(
        filepath=path,
        export_format="GLTF_SEPARATE",
        use_active_scene=True,
        # What F12 renders: objects hidden from renders stay out (the exporter's default
        # exports them all).
        use_renderable=True,
        export_cameras=True,
        export_lights=True,
        export_extras=True,
        export_tangents=True,
        export_apply=True,
        # The frame being rendered, as it stands: otherwise the nodes carry the rest pose
        # (the first keyframe), and snell renders no glTF animation.
        export_animations=False,
        export_current_frame=True,
        export_yup=True,
        export_import_convert_lighting_mode="SPEC",
    )
    if not os.path.isfile(path):
        raise SnellError(f"the glTF exporter wrote no file at {path}")
    return path


def world_args(world, directory, warnings):
    """`--env IMAGE --env-strength S --env-rotate DEG` for an Environment Texture world (with
    an optional Mapping node's Z rotation), `--background R,G,B` for a constant colour."""
    if world is None:
        return []
    nt = world.node_tree
    if nt is None:
        c = world.color
        return _background(c, 1.0)
    out = next((n for n in nt.nodes if n.bl_idname == "ShaderNodeOutputWorld"
                and n.is_active_output), None) or next(
        (n for n in nt.nodes if n.bl_idname == "ShaderNodeOutputWorld"), None)
    if out is None or not out.inputs["Surface"].is_linked:
        return []
    bg = out.inputs["Surface"].links[0].from_node
    if bg.bl_idname != "ShaderNodeBackground":
        warnings.append(f"world: '{bg.name}' ({bg.bl_idname}) is not a Background node: "
                        "rendered black")
        return []
    strength_in = bg.inputs["Strength"]
    strength = strength_in.default_value
    if strength_in.is_linked:
        warnings.append("world: a linked Background Strength is not supported: 1 used")
        strength = 1.0
    color_in = bg.inputs["Color"]
    if not color_in.is_linked:
        return _background(color_in.default_value, strength)
    tex = color_in.links[0].from_node
    if tex.bl_idname != "ShaderNodeTexEnvironment" or tex.image is None:
        warnings.append(f"world: '{tex.name}' ({tex.bl_idname}) feeding the Background is not "
                        "an Environment Texture with an image: rendered black")
        return []
    if tex.projection != "EQUIRECTANGULAR":
        warnings.append(f"world: {tex.projection} projection is not supported: read as "
                        "equirectangular")
    image = _image_file(tex.image, directory, warnings)
    args = ["--env", image, "--env-strength", _num(strength)]
    rotate = _mapping_z_degrees(tex, warnings)
    if rotate:
        args += ["--env-rotate", _num(rotate)]
    return args


def _background(c, strength):
    rgb = [c[0] * strength, c[1] * strength, c[2] * strength]
    if max(rgb) <= 0.0:
        return []
    return ["--background", ",".join(_num(v) for v in rgb)]


def _mapping_z_degrees(tex, warnings):
    vec = tex.inputs["Vector"]
    if not vec.is_linked:
        return 0.0
    m = vec.links[0].from_node
    if m.bl_idname != "ShaderNodeMapping":
        warnings.append(f"world: '{m.name}' before the Environment Texture is not a Mapping "
                        "node: ignored")
        return 0.0
    rot = m.inputs["Rotation"].default_value
    if abs(rot[0]) > 1e-6 or abs(rot[1]) > 1e-6:
        warnings.append("world: Mapping X/Y rotation is not supported: only Z is used")
    z = math.degrees(rot[2])
    # A Texture-type Mapping applies the inverse transform.
    return -z if m.vector_type == "TEXTURE" else z


def _image_file(image, directory, warnings):
    path = bpy.path.abspath(image.filepath, library=image.library) if image.filepath else ""
    if path and os.path.isfile(path) and not image.packed_file:
        return os.path.abspath(path)
    # Packed or generated: written out for snell as float EXR.
    out = os.path.join(directory, "world.exr")
    copy = image.copy()
    try:
        copy.filepath_raw = out
        copy.file_format = "OPEN_EXR"
        copy.save()
    finally:
        bpy.data.images.remove(copy)
    return out


def _num(v):
    return repr(float(v))


def camera_yfov(gltf, name):
    """The vertical field of view (radians) of the exported camera snell renders, or None."""
    try:
        with open(gltf) as f:
            cams = json.load(f).get("cameras", [])
    except (OSError, ValueError):
        return None
    for c in cams:
        if c.get("name") == name and c.get("type") == "perspective":
            return c["perspective"]["yfov"]
    return None


def add_area_lights(gltf, scene):
    """Appends each visible area light to the export as a one-sided emitter of its shape
    (square, rectangle, disk, ellipse) and size, emitting along the light's −Z with Cycles'
    radiance for it: power P over area A is L = P / (π A) per unit colour; marked as a light's
    surface (material extras `snell_light`), which rays pass. The stock exporter drops area
    lights. Returns the names added."""
    lights = [o for o in scene.objects if o.type == "LIGHT" and o.data.type == "AREA"
              and not o.hide_render]
    if not lights:
        return []
    with open(gltf) as f:
        doc = json.load(f)
    blob = bytearray()
    names = []
    # All the lights' data goes into one new buffer, area_lights.bin beside the export.
    buf = len(doc.setdefault("buffers", []))
    for o in lights:
        d = o.data
        sx = d.size
        sy = d.size if d.shape in ("SQUARE", "DISK") else d.size_y
        if d.shape in ("DISK", "ELLIPSE"):
            n = 64
            local = [(0.0, 0.0)] + [(0.5 * sx * math.cos(2 * math.pi * k / n),
                                     0.5 * sy * math.sin(2 * math.pi * k / n)) for k in range(n)]
            # Clockwise seen from +Z: the front face (counter-clockwise) looks down −Z.
            tris = [(0, k % n + 1, (k + 1) % n + 1)[::-1] for k in range(n)]
        else:
            local = [(-0.5 * sx, -0.5 * sy), (0.5 * sx, -0.5 * sy), (0.5 * sx, 0.5 * sy),
                     (-0.5 * sx, 0.5 * sy)]
            tris = [(0, 2, 1), (0, 3, 2)]
        m = o.matrix_world
        world = [m @ _vec(x, y) for x, y in local]
        if m.determinant() < 0:
            tris = [t[::-1] for t in tris]
        area = sum(((world[b] - world[a]).cross(world[c] - world[a])).length / 2
                   for a, b, c in tris)
        if area <= 0:
            continue
        radiance = [c * d.energy / (math.pi * area) for c in d.color]
        peak = max(radiance)
        if peak <= 0:
            continue
        normal = (m.to_3x3() @ _vec(0, 0, -1.0)).normalized()
        # Blender (x, y, z) → glTF (x, z, −y), as the exporter writes.
        pos = [(v.x, v.z, -v.y) for v in world]
        nrm = (normal.x, normal.z, -normal.y)
        off_p = len(blob)
        for p in pos:
            blob += struct.pack("<3f", *p)
        off_n = len(blob)
        for _ in pos:
            blob += struct.pack("<3f", *nrm)
        off_i = len(blob)
        for t in tris:
            blob += struct.pack("<3I", *t)
        views = doc.setdefault("bufferViews", [])
        acc = doc.setdefault("accessors", [])
        base_v, base_a = len(views), len(acc)
        views += [{"buffer": buf, "byteOffset": off_p, "byteLength": off_n - off_p},
                  {"buffer": buf, "byteOffset": off_n, "byteLength": off_i - off_n},
                  {"buffer": buf, "byteOffset": off_i, "byteLength": 12 * len(tris)}]
        lo = [min(p[i] for p in pos) for i in range(3)]
        hi = [max(p[i] for p in pos) for i in range(3)]
        acc += [{"bufferView": base_v, "componentType": 5126, "count": len(pos),
                 "type": "VEC3", "min": lo, "max": hi},
                {"bufferView": base_v + 1, "componentType": 5126, "count": len(pos),
                 "type": "VEC3"},
                {"bufferView": base_v + 2, "componentType": 5125, "count": 3 * len(tris),
                 "type": "SCALAR"}]
        mats = doc.setdefault("materials", [])
        mats.append({"name": f"{o.name} (area light)", "doubleSided": False,
                     "pbrMetallicRoughness": {"baseColorFactor": [0, 0, 0, 1],
                                              "metallicFactor": 0},
                     "emissiveFactor": [c / peak for c in radiance],
                     # A light's surface: seen for its emission, passed by every ray, as
                     # Cycles' lights neither scatter nor block light.
                     "extras": {"snell_light": True},
                     "extensions": {"KHR_materials_emissive_strength":
                                    {"emissiveStrength": peak}}})
        meshes = doc.setdefault("meshes", [])
        meshes.append({"name": o.name, "primitives": [{
            "attributes": {"POSITION": base_a, "NORMAL": base_a + 1},
            "indices": base_a + 2, "material": len(mats) - 1}]})
        nodes = doc.setdefault("nodes", [])
        nodes.append({"name": o.name, "mesh": len(meshes) - 1})
        sc = doc["scenes"][doc.get("scene", 0)]
        sc.setdefault("nodes", []).append(len(nodes) - 1)
        names.append(o.name)
    if not names:
        return []
    bin_name = "area_lights.bin"
    doc["buffers"].append({"uri": bin_name, "byteLength": len(blob)})
    with open(os.path.join(os.path.dirname(gltf), bin_name), "wb") as f:
        f.write(blob)
    used = doc.setdefault("extensionsUsed", [])
    if "KHR_materials_emissive_strength" not in used:
        used.append("KHR_materials_emissive_strength")
    with open(gltf, "w") as f:
        json.dump(doc, f)
    return names


def _vec(x, y, z=0.0):
    from mathutils import Vector
    return Vector((x, y, z))


def unsupported(scene):
    """What the export or snell drops, one line each, with what snell renders instead."""
    out = []
    for o in scene.objects:
        if o.hide_render:
            continue
        if o.type == "LIGHT" and o.data.type == "AREA" and o.data.spread < math.pi - 1e-4:
            out.append(f"area light '{o.name}': spread {math.degrees(o.data.spread):.0f}° is "
                       "not supported; it emits over the whole hemisphere (180°)")
        if o.type == "LIGHT" and o.data.type in ("POINT", "SPOT") and \
                o.data.shadow_soft_size > 0:
            # The exporter writes no radius; Blender's default is 0.1 m.
            out.append(f"{o.data.type.lower()} light '{o.name}': radius "
                       f"{o.data.shadow_soft_size:g} m is not exported; rendered as a point "
                       "(radius 0, hard shadows)")
        if o.type == "LIGHT" and o.data.type == "SUN" and o.data.angle > 1e-6:
            out.append(f"sun '{o.name}': angle {math.degrees(o.data.angle):.2f}° is not "
                       "exported; rendered as a distant point (hard shadows)")
        ll = getattr(o, "light_linking", None)
        if ll is not None and (ll.receiver_collection or ll.blocker_collection):
            out.append(f"'{o.name}': light linking is not supported; every light lights "
                       "everything")
    mats = {s.material for o in scene.objects if not o.hide_render
            for s in getattr(o, "material_slots", []) if s.material}
    for m in sorted(mats, key=lambda m: m.name):
        nt = m.node_tree
        if nt is None:
            continue
        for n in nt.nodes:
            if n.bl_idname == "ShaderNodeOutputMaterial" and n.inputs["Volume"].is_linked:
                out.append(f"material '{m.name}': volume shaders are not exported; the "
                           "surface alone is rendered")
                break
        out += _unexported_nodes(m)
    w = scene.world
    if w is not None and w.node_tree is not None:
        for n in w.node_tree.nodes:
            if n.bl_idname == "ShaderNodeOutputWorld" and n.inputs["Volume"].is_linked:
                out.append("world: a volume is not supported; not rendered")
                break
    return out


# The nodes the stock glTF exporter reads in a material's surface tree: the Principled BSDF
# (or an Emission, Diffuse or Transparent BSDF mixed in), image textures through their
# coordinates and mappings, normal maps, colour separation for metallic-roughness, and the
# factor multiplications it folds into the material's factors.
_EXPORTED_NODES = {
    "ShaderNodeBsdfPrincipled", "ShaderNodeEmission", "ShaderNodeBsdfDiffuse",
    "ShaderNodeBsdfTransparent", "ShaderNodeMixShader", "ShaderNodeAddShader",
    "ShaderNodeTexImage", "ShaderNodeNormalMap", "ShaderNodeSeparateColor",
    "ShaderNodeSeparateRGB", "ShaderNodeUVMap", "ShaderNodeTexCoord", "ShaderNodeMapping",
    "ShaderNodeMix", "ShaderNodeMixRGB", "ShaderNodeMath", "ShaderNodeVertexColor",
    "ShaderNodeAttribute", "ShaderNodeGroup", "NodeReroute",
}


def _unexported_nodes(m):
    """One line per kind of node feeding `m`'s surface that the glTF exporter cannot
    express: it drops the node, and the socket it fed keeps its own value."""
    nt = m.node_tree
    out_node = next((n for n in nt.nodes if n.bl_idname == "ShaderNodeOutputMaterial"
                     and n.is_active_output), None) or next(
        (n for n in nt.nodes if n.bl_idname == "ShaderNodeOutputMaterial"), None)
    if out_node is None or not out_node.inputs["Surface"].is_linked:
        return []
    seen, found, stack = set(), {}, [out_node]
    while stack:
        n = stack.pop()
        for sock in n.inputs:
            for link in sock.links:
                up = link.from_node
                if up.name in seen:
                    continue
                seen.add(up.name)
                if up.bl_idname not in _EXPORTED_NODES:
                    found.setdefault(up.bl_idname, up.name)
                    continue  # what feeds it is lost with it
                stack.append(up)
    return [f"material '{m.name}': node '{name}' ({kind}) cannot be exported to glTF; the "
            "socket it feeds keeps its own value" for kind, name in sorted(found.items())]


def image_size(render):
    pct = render.resolution_percentage
    return (max(1, int(render.resolution_x * pct / 100)),
            max(1, int(render.resolution_y * pct / 100)))


def border_window(render):
    """The render border as snell's --crop X0,Y0,X1,Y1 (pixels, top-left origin, half-open),
    or None without one. Blender's border runs from the bottom left, in fractions."""
    if not render.use_border:
        return None
    w, h = image_size(render)
    x0, x1 = round(render.border_min_x * w), round(render.border_max_x * w)
    y0, y1 = h - round(render.border_max_y * h), h - round(render.border_min_y * h)
    x0, x1 = max(0, min(x0, w)), max(0, min(x1, w))
    y0, y1 = max(0, min(y0, h)), max(0, min(y1, h))
    if x1 <= x0 or y1 <= y0:
        return None
    return (x0, y0, x1, y1)


def render_args(scene, gltf, exr, directory, warnings):
    """The whole argument list after the executable."""
    s = scene.snell
    w, h = image_size(scene.render)
    args = ["render", gltf, "-o", exr, "--width", str(w), "--height", str(h),
            "--spp", str(s.samples), "--integrator", s.integrator, "--seed", str(s.seed),
            "--ggx", s.ggx, "--progress", "json", "--quiet"]
    if s.max_depth > 0:
        args += ["--max-depth", str(s.max_depth)]
    if s.threads > 0:
        args += ["--threads", str(s.threads)]
    if scene.camera is not None and scene.camera.type == "CAMERA":
        # snell names a glTF camera after the camera (data) the exporter names it after.
        args += ["--camera", scene.camera.data.name]
    warnings += unsupported(scene)
    args += world_args(scene.world, directory, warnings)
    if scene.render.film_transparent:
        args.append("--film-transparent")
    crop = border_window(scene.render)
    if crop:
        args += ["--crop", ",".join(str(v) for v in crop)]
    args += aov_args(scene, warnings)
    return args


def aov_args(scene, warnings):
    """`--aov` with the light-path passes and Cryptomatte types the view layer asks for
    besides snell's default layers; none when it asks for none."""
    vl = scene.view_layers[0]
    passes = light_passes(vl)
    if passes and scene.snell.integrator != "path":
        warnings.append("the light passes (Diffuse Direct …) need the path integrator: "
                        "they are not rendered with Whitted")
        passes = []
    kinds, ranks = cryptomattes(vl)
    if not passes and not kinds:
        return []
    names = ["albedo", "normal", "depth"] + [s for s, _ in passes] + [s for s, _ in kinds]
    args = ["--aov", ",".join(names)]
    if kinds:
        args += ["--cryptomatte-ranks", str(ranks)]
    return args
