"""Headless test of the Blender add-on (blender/snell_render), run by tests/blender_addon.rs:

    PYTHON tests/blender_addon.py SNELL_BIN [SCRATCH_DIR] [--zip target/snell-blender.zip]
                                  [--shot docs/images/blender-room.png]

with a Python that has Blender 5 as a module (`pip install bpy`), numpy and OpenEXR.
Registers the add-on from the repository's blender/ folder (or, with --zip, installs the
packaged extension as Install from Disk does), builds a box room (default
Principled materials, a point light, an HDRI world made here), renders it with engine SNELL
through bpy.ops.render.render and checks that
  (a) the render result equals the CLI render of the add-on's own export, bit for bit;
  (b) the passes Depth and Normal are present in the result;
  (c) a wrong executable path gives the documented error and no traceback;
  (d) Esc (test_break) ends snell with SIGTERM and its partial image is loaded;
  (e) Render Animation of 3 frames with a moving cube gives 3 different images;
  (f) the render border becomes --crop, with and without Crop to Render Region, and Film ▸
      Transparent --film-transparent;
  (g) an area light (the exporter drops them) is rendered as an emitter as bright as Cycles';
  (h) the room with a point, an area and a spot light and the HDRI is as bright as Cycles';
  (i) the compositor's Denoise node, fed snell's Albedo and Normal passes, denoises;
  (j) the view layer's light passes (Diffuse Direct … Environment) switched on become snell's
      `--aov` passes in the render result and the Render Layers node's sockets, adding up to
      Combined; with Whitted they are reported as not rendered;
  (k) the view layer's Cryptomatte switches become snell's Cryptomatte layers as render passes
      with the manifest in the result's metadata: the compositor's Cryptomatte node (source
      Render) selects the cube by name and gets the matte built from snell's EXR.
With --zip only (a) and (b) run: the rest tests the same code.
Exits non-zero with a message on the first failure.
"""

import importlib
import json
import math
import os
import subprocess
import sys
import tempfile

import bpy
import numpy as np
import OpenEXR

REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(REPO, "models"))
import blender_common  # noqa: E402  (the Cycles reference settings)
W, H = 64, 48
SPP = 8
SEED = 7


def fail(msg):
    print(f"FAIL: {msg}", flush=True)
    sys.exit(1)


def write_exr(path, rgb):
    hdr = {"compression": OpenEXR.ZIP_COMPRESSION, "type": OpenEXR.scanlineimage}
    with OpenEXR.File(hdr, {"RGB": np.ascontiguousarray(rgb, dtype=np.float32)}) as f:
        f.write(path)


def read_channels(path):
    with OpenEXR.File(path, separate_channels=True) as f:
        return {k: np.asarray(v.pixels, np.float32) for k, v in f.channels().items()}


def rgba(chans, prefix=""):
    return np.stack([chans[prefix + c] for c in "RGBA"], -1)


def cli_render(argv, exr):
    """Runs the add-on's snell command line `argv` from the shell instead, without the JSON
    progress, writing `exr`; returns `exr`."""
    argv = list(argv)
    argv[argv.index("-o") + 1] = exr
    argv.remove("--progress")
    argv.remove("json")
    p = subprocess.run(argv, capture_output=True, text=True)
    if p.returncode != 0:
        fail(f"the CLI render {' '.join(argv)} failed: {p.stderr}")
    return exr


def hdri(path):
    """A 64 × 32 sky: blue above, brown below, a bright patch off every axis."""
    j, i = np.mgrid[0:32, 0:64]
    m = np.where((j < 16)[..., None], [0.3, 0.5, 1.0], [0.2, 0.15, 0.1]).astype(np.float32)
    m[6:9, 20:23] = 40.0
    write_exr(path, m)


def build_scene(scratch):
    bpy.ops.wm.read_factory_settings(use_empty=True)
    scene = bpy.context.scene
    mat = bpy.data.materials.new("default")  # default Principled
    if mat.node_tree is None:
        mat.use_nodes = True
    # A box room 4 × 4 × 3 seen from inside, open towards the camera so the HDRI shows.
    for name, loc, rot, size in [
        ("floor", (0, 0, 0), (0, 0, 0), 4),
        ("ceiling", (0, 0, 3), (math.pi, 0, 0), 4),
        ("back", (0, 2, 1.5), (math.pi / 2, 0, 0), 4),
        ("left", (-2, 0, 1.5), (0, math.pi / 2, 0), 4),
    ]:
        bpy.ops.mesh.primitive_plane_add(size=size, location=loc, rotation=rot)
        o = bpy.context.object
        o.name = name
        o.data.materials.append(mat)
    bpy.ops.mesh.primitive_cube_add(size=0.8, location=(0.5, 0.6, 0.4))
    bpy.context.object.data.materials.append(mat)
    bpy.ops.object.light_add(type="POINT", location=(0.0, 0.0, 2.5))
    light = bpy.context.object
    light.data.energy = 200.0
    light.data.shadow_soft_size = 0.0
    bpy.ops.object.camera_add(location=(1.2, -3.5, 1.6), rotation=(math.radians(80), 0,
                                                                     math.radians(15)))
    scene.camera = bpy.context.object
    # World: Environment Texture turned by a Mapping node, Background strength 1.5.
    env_path = os.path.join(scratch, "sky.exr")
    hdri(env_path)
    w = bpy.data.worlds.new("sky")
    if w.node_tree is None:
        w.use_nodes = True
    nt = w.node_tree
    bg = nt.nodes["Background"]
    bg.inputs["Strength"].default_value = 1.5
    env = nt.nodes.new("ShaderNodeTexEnvironment")
    env.image = bpy.data.images.load(env_path)
    mapping = nt.nodes.new("ShaderNodeMapping")
    mapping.inputs["Rotation"].default_value[2] = math.radians(30.0)
    coords = nt.nodes.new("ShaderNodeTexCoord")
    nt.links.new(coords.outputs["Generated"], mapping.inputs["Vector"])
    nt.links.new(mapping.outputs["Vector"], env.inputs["Vector"])
    nt.links.new(env.outputs["Color"], bg.inputs["Color"])
    scene.world = w

    r = scene.render
    r.resolution_x, r.resolution_y, r.resolution_percentage = W * 2, H * 2, 50
    # Multilayer: every pass of the render result is written, named View Layer.Pass.Channel.
    if hasattr(r.image_settings, "media_type"):  # Blender 5 chooses the kind first
        r.image_settings.media_type = "MULTI_LAYER_IMAGE"
    r.image_settings.file_format = "OPEN_EXR_MULTILAYER"
    r.image_settings.color_depth = "32"
    r.image_settings.exr_codec = "ZIP"
    return scene


ZIP = None
# The add-on's module path: the source folder's or the installed extension's.
MODULE = None


def command_module():
    return importlib.import_module(MODULE + ".command")
# --shot PNG: renders the picture of docs/blender.md after (h) instead of the last checks.
SHOT = None
# Samples per pixel of the whole-room comparison with Cycles (h).
FULL_SPP = 128


def add_spot():
    """A 1 kW spot light with a soft blend, aimed down at the cube and the floor before it."""
    from mathutils import Vector
    at, target = Vector((-1.0, -0.8, 2.6)), Vector((0.3, 0.2, 0.0))
    bpy.ops.object.light_add(type="SPOT", location=at)
    spot = bpy.context.object
    spot.name = "spot"
    # A light shines along its local −Z.
    spot.rotation_euler = (target - at).to_track_quat("-Z", "Y").to_euler()
    d = spot.data
    d.energy, d.spot_size, d.spot_blend, d.shadow_soft_size = 1000.0, math.radians(50), 0.5, 0.0
    d.color = (1.0, 0.85, 0.6)
    return spot


def main():
    global ZIP, SHOT, MODULE
    args = sys.argv[1:]
    if "--shot" in args:
        i = args.index("--shot")
        SHOT = os.path.abspath(args[i + 1])
        del args[i:i + 2]
    if "--zip" in args:
        i = args.index("--zip")
        ZIP = os.path.abspath(args[i + 1])
        del args[i:i + 2]
    if not args:
        fail("usage: blender_addon.py SNELL_BIN [SCRATCH_DIR] [--zip snell-blender.zip]")
    snell = os.path.abspath(args[0])
    scratch = os.path.abspath(args[1]) if len(args) > 1 else tempfile.mkdtemp()
    os.makedirs(scratch, exist_ok=True)

    # Factory settings first: reading them unregisters add-ons and resets the preferences.
    scene = build_scene(scratch)
    if ZIP:
        # The packaged extension, installed as Install from Disk does, into the user
        # repository (BLENDER_USER_RESOURCES points it into the test's scratch directory).
        r = bpy.ops.extensions.package_install_files(filepath=ZIP, repo="user_default",
                                                     enable_on_install=True)
        if r != {"FINISHED"}:
            fail(f"installing {ZIP} failed: {r}")
        module = "bl_ext.user_default.snell"
    else:
        sys.path.insert(0, os.path.join(REPO, "blender"))
        import addon_utils
        addon_utils.enable("snell_render", default_set=True, handle_error=None)
        module = "snell_render"
    MODULE = module
    engine = importlib.import_module(module + ".engine")
    addon = bpy.context.preferences.addons.get(module)
    if addon is None:
        fail(f"the add-on did not register ({module})")
    print("registered", module, "from", engine.__file__)
    scene.render.engine = "SNELL"
    scene.snell.samples = SPP
    scene.snell.seed = SEED
    addon.preferences.executable = snell

    keep = os.path.join(scratch, "addon-run")
    os.environ["SNELL_ADDON_KEEP"] = keep
    out = os.path.join(scratch, "blender_result.exr")
    scene.render.filepath = out
    bpy.ops.render.render(write_still=True)
    if engine.LAST_ERROR:
        fail(f"render reported an error: {engine.LAST_ERROR}")
    run = dict(engine.LAST_RUN)
    print("add-on ran:", " ".join(run["argv"]))
    for flag in ("--env", "--env-strength", "--env-rotate", "--camera", "--progress"):
        if flag not in run["argv"]:
            fail(f"the command line lacks {flag}: {run['argv']}")
    if not os.path.isfile(out):
        fail(f"Blender wrote no render result at {out}")

    # (a) the CLI on the add-on's own export, same flags and seed, another output.
    cli_exr = cli_render(run["argv"], os.path.join(scratch, "cli.exr"))
    result = read_channels(out)
    combined = [k for k in result if k.endswith(".Combined.R")]
    if len(combined) != 1:
        fail(f"no single Combined pass in Blender's result: {sorted(result)}")
    layer = combined[0][: -len("Combined.R")]
    a, b = rgba(result, layer + "Combined."), rgba(read_channels(cli_exr))
    if a.shape != b.shape:
        fail(f"sizes differ: Blender {a.shape}, CLI {b.shape}")
    if a.shape[:2] != (H, W):
        fail(f"resolution × percentage not honoured: {a.shape[:2]} != {(H, W)}")
    if not np.array_equal(a, b):
        d = np.abs(a - b)
        fail(f"Blender's result differs from the CLI render: max |Δ| {d.max()}, "
             f"{int((d > 0).any(-1).sum())} pixels")
    if not a[..., :3].mean() > 0:
        fail("the render is black")
    print(f"OK bit-identical to the CLI render ({W}×{H}, {SPP} spp, seed {SEED}), "
          f"mean {a[..., :3].mean():.4f}")

    # (b) snell's layers as passes of the render result. Blender 5 saves only Combined in a
    # multilayer EXR written by render(write_still=True), Cycles' passes too: the passes are
    # checked as the engine filled them.
    want = ["Combined", "Depth", "Normal", "Albedo"]
    if sorted(run.get("passes", [])) != sorted(want):
        fail(f"passes filled {run.get('passes')}, expected {want}")
    command = command_module()
    yfov = command.camera_yfov(os.path.join(run["dir"], "scene.gltf"), scene.camera.data.name)
    if yfov is None:
        fail("no perspective camera named after the active camera in the export")
    layers = engine.read_exr(run["exr"], yfov)
    cli = read_channels(cli_exr)
    # Blender's depth runs along the view axis: snell's ray length times the cosine to it,
    # 1 at the centre, less towards the corners; no hit is Cycles' 1e10.
    z, t = layers["Depth"][..., 0], cli["depth.Z"]
    hit = np.isfinite(t)
    ratio = z[hit] / t[hit]
    if not (hit.any() and ratio.max() <= 1 and ratio.min() > 0.8 and (z[~hit] == 1e10).all()):
        fail(f"the Depth pass is not snell's depth along the view axis: {ratio.min()}..{ratio.max()}")
    # snell's normals are in glTF's Y-up frame: Blender (x, y, z) = glTF (x, −z, y).
    if not np.array_equal(layers["Normal"][..., 1], -cli["normal.Z"]):
        fail("the Normal pass is not snell's normal layer in Blender's frame")
    print("OK passes", run["passes"])
    if ZIP:
        # The packaged files are the source folder's: what follows tests the add-on's code,
        # once, in the run on the source folder.
        print("PASS")
        return

    # (d) Esc: should_stop (test_break) answers yes from the start; snell gets SIGTERM, finishes its
    # current sample pass and the partial EXR is loaded.
    scene.snell.samples = 4096
    engine.SnellRenderEngine.should_stop = lambda self: True
    try:
        bpy.ops.render.render()
    finally:
        engine.SnellRenderEngine.should_stop = lambda self: self.test_break()
    part = dict(engine.LAST_RUN)
    if not part.get("cancelled") or engine.LAST_ERROR:
        fail(f"cancel: not cancelled or an error: {part.get('cancelled')}, {engine.LAST_ERROR}")
    with OpenEXR.File(part["exr"]) as f:
        spp = int(f.header()["snell.spp"])
    if not 0 < spp < 4096 or part.get("passes", [])[:1] != ["Combined"]:
        fail(f"cancel: expected a partial image loaded, got {spp} spp, passes {part.get('passes')}")
    print(f"OK cancel: partial image of {spp} of 4096 spp loaded")
    scene.snell.samples = SPP

    # (c) a wrong executable: the documented error, no traceback.
    addon.preferences.executable = os.path.join(scratch, "no-such-snell")
    want = "snell executable not found at"
    # An operator that reports an error raises RuntimeError with the report's text in a
    # script; in Blender's window the text goes to the report area.
    try:
        bpy.ops.render.render()
        raised = ""
    except RuntimeError as e:
        raised = str(e)
    if want not in raised or "Traceback" in raised:
        fail(f"wrong path: expected the error '{want}…', got {raised!r}")
    if not engine.LAST_ERROR or want not in engine.LAST_ERROR:
        fail(f"wrong path: expected an error with '{want}', got {engine.LAST_ERROR!r}")
    print("OK wrong path:", engine.LAST_ERROR)

    # A material node the exporter cannot express is reported with what snell renders.
    noisy = bpy.data.materials.new("noisy")
    if noisy.node_tree is None:
        noisy.use_nodes = True
    noise = noisy.node_tree.nodes.new("ShaderNodeTexNoise")
    noisy.node_tree.links.new(noise.outputs["Color"],
                              noisy.node_tree.nodes["Principled BSDF"].inputs["Base Color"])
    bpy.data.objects["Cube"].data.materials.append(noisy)
    lines = command_module().unsupported(scene)
    bpy.data.objects["Cube"].data.materials.pop()
    if not any("'noisy'" in w and "ShaderNodeTexNoise" in w for w in lines):
        fail(f"a Noise Texture in a material is not reported: {lines}")
    if any("'default'" in w for w in lines):
        fail(f"the default Principled material is reported: {lines}")
    print("OK unsupported nodes reported:", lines[0])

    # A program that is not a snell with `--progress json` (here `true`): "too old".
    addon.preferences.executable = "/bin/true"
    try:
        bpy.ops.render.render()
    except RuntimeError:
        pass
    if not engine.LAST_ERROR or "too old" not in engine.LAST_ERROR:
        fail(f"old executable: expected 'too old', got {engine.LAST_ERROR!r}")
    print("OK old executable:", engine.LAST_ERROR)

    # (f) the render border, cropped and not: snell renders the window (--crop), which lands
    # at its place; and Film ▸ Transparent becomes the flag (what it renders is snell's own
    # test; this camera sees no sky).
    addon.preferences.executable = snell
    r = scene.render
    r.use_border = True
    r.border_min_x, r.border_max_x, r.border_min_y, r.border_max_y = 0.25, 0.75, 0.125, 0.5
    r.film_transparent = True
    for crop in (True, False):
        r.use_crop_to_border = crop
        r.filepath = os.path.join(scratch, f"border_{crop}.exr")
        bpy.ops.render.render(write_still=True)
        argv = engine.LAST_RUN["argv"]
        if "--crop" not in argv or "--film-transparent" not in argv:
            fail(f"border: no --crop or --film-transparent in {argv}")
        x0, y0, x1, y1 = map(int, argv[argv.index("--crop") + 1].split(","))
        if (x0, y0, x1, y1) != (W // 4, H // 2, 3 * W // 4, H - H // 8):
            fail(f"border: --crop {x0},{y0},{x1},{y1}")
        ch = read_channels(r.filepath)
        key = next(k for k in ch if k.endswith("Combined.R"))
        img = rgba(ch, key[: -len("R")])
        part = rgba(read_channels(engine.LAST_RUN["exr"]))
        got = img if crop else img[y0:y1, x0:x1]
        if not np.array_equal(got, part):
            fail(f"border (crop to border {crop}): the window is not snell's crop")
        if not crop and (img[:y0].any() or img[y1:].any()):
            fail("border: pixels outside the border are not empty")
    r.use_border = False
    r.film_transparent = False
    print("OK border (cropped and in place) and film transparent")

    # (e) Render Animation, 3 frames of a moving cube: 3 different images, each exported at
    # its own frame (a stale export would repeat one position).
    cube = bpy.data.objects["Cube"]
    for f, x in ((1, -0.8), (2, 0.0), (3, 0.8)):
        cube.location.x = x
        cube.keyframe_insert("location", frame=f)
    scene.frame_start, scene.frame_end = 1, 3
    scene.render.filepath = os.path.join(scratch, "frame_")
    bpy.ops.render.render(animation=True)
    frames = []
    for f in (1, 2, 3):
        path = os.path.join(scratch, f"frame_{f:04d}.exr")
        if not os.path.isfile(path):
            fail(f"animation: no {path}")
        ch = read_channels(path)
        key = next(k for k in ch if k.endswith("Combined.R"))
        frames.append(rgba(ch, key[: -len("R")]))
    for i, j in ((0, 1), (1, 2), (0, 2)):
        if np.array_equal(frames[i], frames[j]):
            fail(f"animation: frames {i + 1} and {j + 1} are the same image")
    print("OK animation: 3 different frames")

    # (g) an area light (the exporter drops them) becomes a one-sided emitter of its shape with
    # Cycles' radiance P / (π A); lit by it alone on an open floor, snell's image is as bright
    # as Cycles' in this process (measured 1.0000 at 128 × 96, 128 spp, rectangle and
    # ellipse).
    room = ("Point", "ceiling", "back", "left")
    for n in room:
        bpy.data.objects[n].hide_render = True
    world = scene.world
    scene.world = None
    bpy.ops.object.light_add(type="AREA", location=(0.3, 0.2, 2.6), rotation=(0.3, 0.2, 0))
    area = bpy.context.object
    area.name = "panel"
    area.data.energy, area.data.shape = 150.0, "RECTANGLE"
    area.data.size, area.data.size_y = 0.8, 0.4
    area.scale = (1.2, 1.0, 1.0)
    r = scene.render
    r.image_settings.media_type = "IMAGE"
    r.image_settings.file_format = "OPEN_EXR"
    r.image_settings.color_depth = "32"
    scene.snell.samples = 64
    r.filepath = os.path.join(scratch, "area_snell.exr")
    bpy.ops.render.render(write_still=True)
    if engine.LAST_ERROR or engine.LAST_RUN.get("warnings"):
        fail(f"area light: {engine.LAST_ERROR} {engine.LAST_RUN.get('warnings')}")
    with open(os.path.join(engine.LAST_RUN["dir"], "scene.gltf")) as f:
        mats = [m for m in json.load(f)["materials"] if m["name"] == "panel (area light)"]
    want = 150.0 / (math.pi * 0.8 * 1.2 * 0.4)
    got = mats[0]["extensions"]["KHR_materials_emissive_strength"]["emissiveStrength"] if mats \
        else None
    if got is None or abs(got - want) > 1e-4 * want or mats[0]["doubleSided"]:
        fail(f"area light: emitter {mats}, expected one-sided radiance {want}")
    # The reference settings every Cycles render of the repository uses (no glossy blur, no
    # clamping, snell's bounces: measured, the default Filter Glossy 1 alone made Cycles 2 %
    # darker than snell in the room below).
    blender_common.setup_cycles(scene, 64, SEED)
    c = scene.cycles
    r.filepath = os.path.join(scratch, "area_cycles.exr")
    bpy.ops.render.render(write_still=True)
    a = rgba(read_channels(os.path.join(scratch, "area_snell.exr")))[..., :3].mean()
    b = rgba(read_channels(os.path.join(scratch, "area_cycles.exr")))[..., :3].mean()
    if not abs(a / b - 1) < 0.02:
        fail(f"area light: snell / Cycles mean brightness {a / b:.4f}, not within 2 %")
    print(f"OK area light: emitter radiance {got:.3f}, snell / Cycles mean {a / b:.4f}")
    r.engine = "SNELL"
    scene.world = world

    # (h) the whole room as the issue describes it: default Principled materials, a point
    # light, the area light, a spot light with a soft blend and the HDRI world, rendered by
    # snell through the add-on and by Cycles in this process: mean brightness within 2 %.
    for n in room:
        bpy.data.objects[n].hide_render = False
    # The point light stays 10 cm below the panel: Cycles' area light does not block its
    # light, and snell's light surface must not either (as an opaque emitter: 0.946, with
    # Cycles' Filter Glossy still at 1).
    add_spot()
    scene.snell.samples = c.samples = FULL_SPP
    means = {}
    for eng in ("SNELL", "CYCLES"):
        r.engine = eng
        r.filepath = os.path.join(scratch, f"room_{eng.lower()}.exr")
        bpy.ops.render.render(write_still=True)
        if eng == "SNELL" and (engine.LAST_ERROR or engine.LAST_RUN.get("warnings")):
            fail(f"room: {engine.LAST_ERROR} {engine.LAST_RUN.get('warnings')}")
        means[eng] = rgba(read_channels(r.filepath))[..., :3].reshape(-1, 3).mean(0)
        if eng == "SNELL":
            # This room too equals the CLI render of the add-on's own export, bit for bit.
            cli_exr = cli_render(engine.LAST_RUN["argv"], os.path.join(scratch, "room_cli.exr"))
            if not np.array_equal(rgba(read_channels(r.filepath)), rgba(read_channels(cli_exr))):
                fail("room: Blender's result differs from the CLI render of its export")
    ratio = means["SNELL"] / means["CYCLES"]
    total = means["SNELL"].sum() / means["CYCLES"].sum()
    print(f"room: snell / Cycles mean brightness {total:.4f} (R, G, B {np.round(ratio, 4)})")
    if not abs(total - 1) < 0.02:
        fail(f"room: snell / Cycles mean brightness {total:.4f}, not within 2 %")
    print(f"OK room (point, area, spot, HDRI): bit-identical to the CLI; snell / Cycles mean "
          f"{total:.4f}")
    r.engine = "SNELL"

    if SHOT:
        # The picture in docs/blender.md: this room as Blender saves snell's render result.
        r.resolution_x, r.resolution_y, r.resolution_percentage = 640, 480, 100
        scene.snell.samples = 256
        r.image_settings.media_type = "IMAGE"
        r.image_settings.file_format = "PNG"
        r.image_settings.color_depth = "8"
        # The room is lit for the checks above (mean radiance about 4): exposed down for
        # the eye.
        scene.view_settings.view_transform = "AgX"
        scene.view_settings.exposure = -2.5
        r.filepath = SHOT
        bpy.ops.render.render(write_still=True)
        print("wrote", SHOT)
        return

    # (i) the Denoise node set-up of docs/blender.md: Render Layers' Image, Albedo and Normal
    # into Denoise, its Image to the group output. At 8 spp it brings the image far closer
    # to a 512-spp render than the raw 8 spp (measured: relMSE 0.13 → 0.004).
    tree = bpy.data.node_groups.new("snell denoise", "CompositorNodeTree")
    tree.interface.new_socket("Image", in_out="OUTPUT", socket_type="NodeSocketColor")
    layers, denoise = tree.nodes.new("CompositorNodeRLayers"), tree.nodes.new(
        "CompositorNodeDenoise")
    group_out = tree.nodes.new("NodeGroupOutput")
    for a, b in (("Image", "Image"), ("Albedo", "Albedo"), ("Normal", "Normal")):
        tree.links.new(layers.outputs[a], denoise.inputs[b])
    tree.links.new(denoise.outputs["Image"], group_out.inputs["Image"])
    scene.compositing_node_group = tree
    images = {}
    for name, spp, compose in (("raw", 8, False), ("denoised", 8, True), ("ref", 512, False)):
        scene.snell.samples = spp
        r.use_compositing = compose
        r.filepath = os.path.join(scratch, f"denoise_{name}.exr")
        bpy.ops.render.render(write_still=True)
        images[name] = rgba(read_channels(r.filepath))[..., :3]
    ref = images["ref"]

    def rel_mse(a):
        return float(np.mean((a - ref) ** 2 / (ref ** 2 + 1e-2)))

    raw, den = rel_mse(images["raw"]), rel_mse(images["denoised"])
    if not den < raw / 5:
        fail(f"denoise: relMSE {raw:.4f} raw, {den:.4f} denoised: not 5× lower")
    print(f"OK denoise node with snell's Albedo and Normal: relMSE {raw:.4f} → {den:.4f}")

    # (j) the light passes.
    r.use_compositing = False
    scene.snell.samples = SPP
    vl = scene.view_layers[0]
    for _, _, prop in command.LIGHT_PASSES:
        setattr(vl, prop, True)
    r.filepath = os.path.join(scratch, "passes.exr")
    bpy.ops.render.render(write_still=True)
    if engine.LAST_ERROR:
        fail(f"light passes: render reported an error: {engine.LAST_ERROR}")
    run = dict(engine.LAST_RUN)
    names = [b for _, b, _ in command.LIGHT_PASSES]
    missing = [n for n in names if n not in run.get("passes", [])]
    if missing:
        fail(f"light passes not in the render result: {missing} (filled {run.get('passes')})")
    sockets = [o.name for o in tree.nodes.new("CompositorNodeRLayers").outputs]
    if any(n not in sockets for n in names):
        fail(f"the Render Layers node lacks light-pass sockets: {sockets}")
    p = engine.read_exr(run["exr"])

    def lobe(l):
        return (p[f"{l} Direct"] + p[f"{l} Indirect"]) * p[f"{l} Color"]

    total = lobe("Diffuse") + lobe("Glossy") + lobe("Transmission") + p["Emission"] \
        + p["Environment"]
    err = float(np.max(np.abs(total - p["Combined"][..., :3]) / np.maximum(1, p["Combined"][..., :3])))
    if not err < 1e-5:
        fail(f"light passes do not add up to Combined: {err}")
    # The room is closed: the camera sees no sky, so Environment is black.
    if not all(p[n].mean() > 0 for n in ("Diffuse Direct", "Diffuse Indirect", "Glossy Direct",
                                         "Glossy Indirect", "Diffuse Color", "Glossy Color")):
        fail("light passes: a pass the room has is black")
    scene.snell.integrator = "whitted"
    bpy.ops.render.render(write_still=True)
    if not any("light passes" in w for w in engine.LAST_RUN["warnings"]):
        fail(f"Whitted with light passes: no warning ({engine.LAST_RUN['warnings']})")
    scene.snell.integrator = "path"
    for _, _, prop in command.LIGHT_PASSES:
        setattr(vl, prop, False)
    print(f"OK light passes as render passes and sockets, adding up to Combined ({err:.1e})")

    # (k) Cryptomatte from the render result.
    vl.use_pass_cryptomatte_object = True
    vl.use_pass_cryptomatte_material = True
    vl.pass_cryptomatte_depth = 4
    r.filepath = os.path.join(scratch, "crypto.exr")
    bpy.ops.render.render(write_still=True)
    if engine.LAST_ERROR:
        fail(f"Cryptomatte: render reported an error: {engine.LAST_ERROR}")
    run = dict(engine.LAST_RUN)
    want = ["CryptoObject00", "CryptoObject01", "CryptoMaterial00", "CryptoMaterial01"]
    if any(n not in run.get("passes", []) for n in want):
        fail(f"Cryptomatte passes not in the render result: {run.get('passes')}")
    chans = read_channels(run["exr"])
    header = engine.read_cryptomatte_header(run["exr"])
    key = next(k for k, f in header.items() if f["name"] == "CryptoObject")
    bits = int(json.loads(header[key]["manifest"])["Cube"], 16)
    cube = np.array([bits], np.uint32).view(np.float32)[0]
    ours = np.zeros((H, W), np.float32)
    for i in range(2):
        c = {ch: chans[f"CryptoObject{i:02d}.{ch}"] for ch in "RGBA"}
        ours += np.where(c["R"] == cube, c["G"], 0) + np.where(c["B"] == cube, c["A"], 0)
    if not (ours.max() == 1.0 and (ours == 0).any()):
        fail(f"Cryptomatte: the cube's matte from snell's EXR is not a matte: {ours.min()}..{ours.max()}")
    ctree = bpy.data.node_groups.new("snell cryptomatte", "CompositorNodeTree")
    ctree.interface.new_socket("Image", in_out="OUTPUT", socket_type="NodeSocketColor")
    node = ctree.nodes.new("CompositorNodeCryptomatteV2")
    node.source = "RENDER"
    node.scene = scene
    node.layer_name = f"{vl.name}.CryptoObject"
    node.matte_id = "Cube"
    ctree.links.new(node.outputs["Matte"], ctree.nodes.new("NodeGroupOutput").inputs[0])
    scene.compositing_node_group = ctree
    r.use_compositing = True
    r.filepath = os.path.join(scratch, "crypto_matte.exr")
    bpy.ops.render.render(write_still=True)
    out_chans = read_channels(r.filepath)
    red = [k for k in out_chans if k == "R" or k.endswith("Combined.R")]
    if not red:
        fail(f"Cryptomatte: no image in the compositor's output: {sorted(out_chans)}")
    theirs = out_chans[red[0]]
    if theirs.shape != ours.shape or not np.allclose(theirs, ours, atol=1e-6):
        d = np.abs(theirs - ours) if theirs.shape == ours.shape else None
        fail(f"Cryptomatte node (source Render) differs from the manifest matte: "
             f"{theirs.shape} vs {ours.shape}, max |Δ| {None if d is None else d.max()}")
    r.use_compositing = False
    vl.use_pass_cryptomatte_object = False
    vl.use_pass_cryptomatte_material = False
    print(f"OK Cryptomatte passes: the compositor's node selects 'Cube' from the render result "
          f"({int((ours > 0).sum())} pixels, {int(((ours > 0) & (ours < 1)).sum())} on its edge)")

    print("PASS")


if __name__ == "__main__":
    main()
