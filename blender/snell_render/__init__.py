"""snell as a Blender render engine: F12 exports the scene with the stock glTF exporter, runs
`snell render` on it and loads the EXR back (Combined, Depth, Normal).

Registered as an extension (blender_manifest.toml) or, for tests, as a plain package on
sys.path (`import snell_render; snell_render.register()`).
"""

import bpy

from . import engine, props, ui


def register():
    props.register()
    bpy.utils.register_class(engine.SnellRenderEngine)
    ui.register()


def unregister():
    ui.unregister()
    bpy.utils.unregister_class(engine.SnellRenderEngine)
    props.unregister()
