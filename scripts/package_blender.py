#!/usr/bin/env python3
"""Packages the Blender extension (blender/snell_render) into the zip that Blender's
Preferences ▸ Get Extensions ▸ Install from Disk takes:

    python3 scripts/package_blender.py [OUT.zip]     # default: target/snell-blender.zip

The manifest sits at the zip's root, as `blender --command extension build` lays it out.
Plain Python 3, no Blender needed.
"""

import os
import sys
import zipfile

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
SRC = os.path.join(ROOT, "blender", "snell_render")


def main():
    out = os.path.abspath(sys.argv[1] if len(sys.argv) > 1
                          else os.path.join(ROOT, "target", "snell-blender.zip"))
    if not os.path.isfile(os.path.join(SRC, "blender_manifest.toml")):
        sys.exit(f"package_blender: no blender_manifest.toml in {SRC}")
    os.makedirs(os.path.dirname(out), exist_ok=True)
    tmp = out + ".part"
    n = 0
    with zipfile.ZipFile(tmp, "w", zipfile.ZIP_DEFLATED) as z:
        for d, dirs, files in os.walk(SRC):
            dirs[:] = sorted(x for x in dirs if x != "__pycache__")
            for f in sorted(files):
                if f.endswith((".pyc", ".pyo")):
                    continue
                path = os.path.join(d, f)
                z.write(path, os.path.relpath(path, SRC))
                n += 1
    os.replace(tmp, out)
    print(f"{out}: {n} files")


if __name__ == "__main__":
    main()
