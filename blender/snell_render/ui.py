"""Render Properties panels, and the stock panels that apply to snell too."""

import bpy


class SNELL_PT_sampling(bpy.types.Panel):
    bl_label = "snell"
    bl_space_type = "PROPERTIES"
    bl_region_type = "WINDOW"
    bl_context = "render"
    COMPAT_ENGINES = {"SNELL"}

    @classmethod
    def poll(cls, context):
        return context.engine in cls.COMPAT_ENGINES

    def draw(self, context):
        s = context.scene.snell
        layout = self.layout
        layout.use_property_split = True
        layout.use_property_decorate = False
        col = layout.column()
        col.prop(s, "samples")
        col.prop(s, "integrator")
        col.prop(s, "max_depth")
        col.prop(s, "ggx")
        col.prop(s, "seed")
        col.prop(s, "threads")


class SNELL_PT_passes(bpy.types.Panel):
    """The light-path passes and Cryptomatte snell renders, with Cycles' names and meaning (the
    view layer's own switches, so that a scene set up for Cycles keeps its passes)."""
    bl_label = "Passes"
    bl_space_type = "PROPERTIES"
    bl_region_type = "WINDOW"
    bl_context = "view_layer"
    COMPAT_ENGINES = {"SNELL"}

    @classmethod
    def poll(cls, context):
        return context.engine in cls.COMPAT_ENGINES

    def draw(self, context):
        from .command import LIGHT_PASSES
        vl = context.view_layer
        layout = self.layout
        layout.use_property_split = True
        layout.use_property_decorate = False
        col = layout.column(heading="Light", align=True)
        # Whitted has no indirect light to split: the light passes need the path integrator.
        col.active = context.scene.snell.integrator == "path"
        for _, name, prop in LIGHT_PASSES:
            col.prop(vl, prop, text=name)
        col = layout.column(heading="Cryptomatte", align=True)
        col.prop(vl, "use_pass_cryptomatte_object", text="Object")
        col.prop(vl, "use_pass_cryptomatte_material", text="Material")
        layout.prop(vl, "pass_cryptomatte_depth", text="Levels")


# Stock panels (dimensions, output, film, light and material settings…) declare the engines they
# serve; snell reads what Eevee's panels show, except the view layer's pass list (Eevee's
# passes, which snell does not make; snell's light passes have their own panel above).
_EXCLUDE = {"VIEWLAYER_PT_filter", "VIEWLAYER_PT_layer_passes"}


def _stock_panels():
    for p in bpy.types.Panel.__subclasses__():
        engines = getattr(p, "COMPAT_ENGINES", None)
        if engines is not None and "BLENDER_RENDER" in engines and p.__name__ not in _EXCLUDE:
            yield p


def register():
    bpy.utils.register_class(SNELL_PT_sampling)
    bpy.utils.register_class(SNELL_PT_passes)
    for p in _stock_panels():
        p.COMPAT_ENGINES.add("SNELL")


def unregister():
    for p in _stock_panels():
        p.COMPAT_ENGINES.discard("SNELL")
    bpy.utils.unregister_class(SNELL_PT_passes)
    bpy.utils.unregister_class(SNELL_PT_sampling)
