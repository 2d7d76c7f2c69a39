"""What the Blender scripts under models/ (blender/, blender-pbr/, blender-env/) share, so that
every Cycles reference is rendered with the same settings: a scene from factory settings, the
Cycles settings that make Cycles compute what snell computes, and the EXR render.

Each make_scene.py puts this folder on sys.path and imports it; run them as their READMEs say.
"""

import os
import time

import bpy


def new_scene(width, height):
    """An empty scene from factory settings (so that every run starts alike), width × height."""
    bpy.ops.wm.read_factory_settings(use_empty=True)
    scene = bpy.context.scene
    set_resolution(scene, width, height)
    return scene


def set_resolution(scene, width, height):
    scene.render.resolution_x = width
    scene.render.resolution_y = height
    scene.render.resolution_percentage = 100


def black_world(scene):
    world = bpy.data.worlds.new("black")
    world.use_nodes = True
    world.node_tree.nodes["Background"].inputs["Color"].default_value = (0, 0, 0, 1)
    scene.world = world
    return world


def setup_cycles(scene, samples, seed):
    """The reference settings: CPU, no adaptive sampling, no denoising, no clamping, no glossy
    blur, caustics on, box filter of 1 px, Standard view transform, opaque film."""
    scene.render.engine = "CYCLES"
    cy = scene.cycles
    cy.device = "CPU"
    cy.samples = samples
    cy.use_adaptive_sampling = False
    cy.use_denoising = False
    cy.sample_clamp_direct = 0.0
    cy.sample_clamp_indirect = 0.0
    cy.blur_glossy = 0.0
    cy.caustics_reflective = True
    cy.caustics_refractive = True
    # snell's path tracer: max depth 16 path segments for every kind of bounce.
    cy.max_bounces = 16
    cy.diffuse_bounces = 16
    cy.glossy_bounces = 16
    cy.transmission_bounces = 16
    cy.volume_bounces = 16
    cy.transparent_max_bounces = 16
    cy.pixel_filter_type = "BOX"
    cy.filter_width = 1.0
    cy.seed = seed
    cy.use_animated_seed = False
    # Cycles moves shadow-ray origins of smooth meshes off the surface by default; snell's
    # terminator fix is a different one, so the reference renders the plain geometry.
    for o in scene.objects:
        if hasattr(o, "shadow_terminator_geometry_offset"):
            o.shadow_terminator_geometry_offset = 0.0
    scene.view_settings.view_transform = "Standard"
    scene.view_settings.look = "None"
    scene.view_settings.exposure = 0.0
    scene.view_settings.gamma = 1.0
    scene.render.film_transparent = False


def render_exr(scene, path):
    """Renders the still to `path` as float32 RGBA OpenEXR (ZIP); returns the seconds taken."""
    s = scene.render.image_settings
    s.media_type = "IMAGE"
    s.file_format = "OPEN_EXR"
    s.color_depth = "32"
    s.color_mode = "RGBA"
    s.exr_codec = "ZIP"
    scene.render.filepath = path
    t0 = time.time()
    bpy.ops.render.render(write_still=True)
    return time.time() - t0


def principled(name, base=None, **inputs):
    """A new material with the default Principled BSDF, base colour `base` (RGB) and the
    inputs named in `inputs` set; returns (material, BSDF node)."""
    m = bpy.data.materials.new(name)
    m.use_nodes = True
    b = m.node_tree.nodes["Principled BSDF"]
    if base is not None:
        b.inputs["Base Color"].default_value = (*base, 1.0)
    for k, v in inputs.items():
        b.inputs[k].default_value = v
    return m, b


def export_gltf(out):
    """The stock glTF exporter's export of the scene to `out`/scene.gltf (+ .bin), with
    cameras, lights (SPEC units), extras and modifiers applied, Y up."""
    bpy.ops.export_scene.gltf(filepath=os.path.join(out, "scene.gltf"),
                              export_format="GLTF_SEPARATE",
                              export_import_convert_lighting_mode="SPEC",
                              export_cameras=True, export_lights=True, export_extras=True,
                              export_yup=True, export_apply=True)
