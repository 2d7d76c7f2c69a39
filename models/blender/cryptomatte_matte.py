"""Pulls one Cryptomatte matte out of a snell EXR with Blender's compositor Cryptomatte node.

    python cryptomatte_matte.py SHOT.exr TYPENAME NAME OUT.exr WIDTH HEIGHT

(the Python of `pip install bpy`, Blender 5). Loads SHOT.exr into a Cryptomatte node (source
Image), selects NAME in the layer TYPENAME (`CryptoObject`, `CryptoMaterial`), and renders the
compositor, whose output is the node's Matte, to OUT.exr (float32 RGBA, the matte in R, G and
B). tests/blender_cryptomatte.rs compares it with the matte built from the file's manifest.
"""

import os
import sys

import bpy


def main():
    shot, typename, name, out, width, height = sys.argv[-6:]
    bpy.ops.wm.read_factory_settings(use_empty=True)
    scene = bpy.context.scene
    img = bpy.data.images.load(os.path.abspath(shot))
    # The compositor runs as part of a render, which needs a camera; the Workbench engine
    # renders the (empty) scene fastest, and nothing of it reaches the output.
    cam = bpy.data.objects.new("camera", bpy.data.cameras.new("camera"))
    scene.collection.objects.link(cam)
    scene.camera = cam
    scene.render.engine = "BLENDER_WORKBENCH"
    scene.render.resolution_x = int(width)
    scene.render.resolution_y = int(height)
    scene.render.resolution_percentage = 100
    tree = bpy.data.node_groups.new("cryptomatte", "CompositorNodeTree")
    scene.compositing_node_group = tree
    node = tree.nodes.new("CompositorNodeCryptomatteV2")
    node.source = "IMAGE"
    node.image = img
    node.layer_name = typename
    node.matte_id = name
    tree.interface.new_socket("Image", in_out="OUTPUT", socket_type="NodeSocketColor")
    group_out = tree.nodes.new("NodeGroupOutput")
    tree.links.new(node.outputs["Matte"], group_out.inputs[0])
    settings = scene.render.image_settings
    settings.file_format = "OPEN_EXR"
    settings.color_depth = "32"
    scene.render.filepath = os.path.abspath(out)
    bpy.ops.render.render(write_still=True)
    print(f"{os.path.basename(shot)}: {typename} '{name}' → {out}")


if __name__ == "__main__":
    main()
