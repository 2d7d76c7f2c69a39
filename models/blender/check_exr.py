"""Opens a snell EXR in Blender's compositor and checks its layers come through.

    python check_exr.py shot.exr            # Python with `pip install bpy` (Blender 5)

Loads the file into a compositor Image node and prints the node's output sockets (the passes
Blender found: `Combined` and `Alpha` for the beauty, then one per layer). Exits non-zero
unless Blender reads the file as a multilayer image with `albedo`, `normal` and `depth`.
"""

import os
import sys

import bpy

LAYERS = ["Combined", "Alpha", "albedo", "normal", "depth"]


def main():
    path = os.path.abspath(sys.argv[-1])
    bpy.ops.wm.read_factory_settings(use_empty=True)
    scene = bpy.context.scene
    img = bpy.data.images.load(path)
    tree = bpy.data.node_groups.new("check", "CompositorNodeTree")
    scene.compositing_node_group = tree
    node = tree.nodes.new("CompositorNodeImage")
    node.image = img
    sockets = [s.name for s in node.outputs]
    print(f"{os.path.basename(path)}: {img.type}, sockets {', '.join(sockets)}")
    missing = [k for k in LAYERS if k not in sockets]
    if img.type != "MULTILAYER" or missing:
        print(f"FAIL: missing {missing}")
        sys.exit(1)

    print("ok: beauty and the albedo, normal and depth layers open in the compositor")


if __name__ == "__main__":
    main()
