"""The engine's settings (Render Properties) and the add-on preferences (the executable)."""

import os
import shutil

import bpy
from bpy.props import EnumProperty, IntProperty, PointerProperty, StringProperty

# The preferences' key: the package name Blender registered this add-on under
# (`bl_ext.<repository>.snell` as an extension, `snell_render` on sys.path).
ADDON_ID = __package__


class SnellRenderSettings(bpy.types.PropertyGroup):
    samples: IntProperty(name="Samples", description="Samples per pixel (--spp)",
                         default=64, min=1, soft_max=4096)
    max_depth: IntProperty(
        name="Max Depth",
        description="Path: longest path in segments; Whitted: specular bounces "
        "(--max-depth; 0 = snell's default, 16 for path, 8 for Whitted)",
        default=0, min=0, soft_max=64)
    integrator: EnumProperty(
        name="Integrator",
        items=[("path", "Path", "Path tracing with multiple importance sampling"),
               ("whitted", "Whitted", "Whitted ray tracing: specular bounces, direct light")],
        default="path")
    ggx: EnumProperty(
        name="GGX",
        description="Rough materials (--ggx): Multiscatter is Cycles' default",
        items=[("multiscatter", "Multiscatter GGX", "Adds back the energy single scattering loses"),
               ("single", "GGX", "Plain single-scattering GGX (Blender's 'GGX')")],
        default="multiscatter")
    seed: IntProperty(name="Seed", description="Seed of the sample streams (--seed)",
                      default=0, min=0)
    threads: IntProperty(name="Threads", description="Worker threads (0 = all cores); "
                         "the image does not depend on it", default=0, min=0, soft_max=256)


class SnellPreferences(bpy.types.AddonPreferences):
    bl_idname = ADDON_ID

    executable: StringProperty(
        name="snell executable",
        description="Path of the snell program (empty: 'snell' on PATH, else ~/.cargo/bin/snell)",
        subtype="FILE_PATH", default="")

    def draw(self, context):
        col = self.layout.column()
        col.prop(self, "executable")
        col.label(text=f"Uses: {find_executable(self.executable) or 'not found'}")


def find_executable(setting):
    """The executable to run: the preference when set, else `snell` on PATH, else
    ~/.cargo/bin/snell (where `cargo install --path .` puts it). None when nothing is found.
    A set preference is returned as is, existing or not, so that a wrong path is reported
    as wrong rather than silently replaced."""
    if setting:
        return bpy.path.abspath(setting)
    found = shutil.which("snell")
    if found:
        return found
    cargo = os.path.expanduser("~/.cargo/bin/snell")
    return cargo if os.path.isfile(cargo) else None


def executable_setting(context):
    addon = context.preferences.addons.get(ADDON_ID)
    return addon.preferences.executable if addon and addon.preferences else ""


classes = (SnellRenderSettings, SnellPreferences)


def register():
    for c in classes:
        bpy.utils.register_class(c)
    bpy.types.Scene.snell = PointerProperty(type=SnellRenderSettings)


def unregister():
    del bpy.types.Scene.snell
    for c in reversed(classes):
        bpy.utils.unregister_class(c)
