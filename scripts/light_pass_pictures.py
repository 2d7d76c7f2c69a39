"""Writes one PNG per light-path pass of a snell EXR rendered with `--aov light` (and the
beauty), for docs/output.md:

    PYTHON scripts/light_pass_pictures.py render.exr docs/images/passes [--half-size]
    PYTHON scripts/light_pass_pictures.py render.exr sheet.png --sheet [--blender]

PYTHON: one with numpy and OpenEXR (the test command's `.venv-bpy` has both). Each picture is
the linear value tone-mapped as the repository's previews are (per channel 1.25·x / (1 + x),
sRGB-encoded), so the light passes (not multiplied by their colour) and the colours share one
scale. `--sheet` writes one picture instead, a 4 × 3 grid in the order of docs/output.md's
table (Combined, DiffDir, DiffInd, DiffCol / GlossDir, GlossInd, GlossCol, Emit / TransDir,
TransInd, TransCol, Env); `--blender` reads a Blender 5 multilayer EXR of Cycles' passes
(`ViewLayer.Diffuse Direct.R`, …) instead of snell's.
"""

import os
import struct
import sys
import zlib

import numpy as np
import OpenEXR

PASSES = ["DiffDir", "DiffInd", "DiffCol", "GlossDir", "GlossInd", "GlossCol",
          "TransDir", "TransInd", "TransCol", "Emit", "Env"]
BLENDER = {"DiffDir": "Diffuse Direct", "DiffInd": "Diffuse Indirect", "DiffCol": "Diffuse Color",
           "GlossDir": "Glossy Direct", "GlossInd": "Glossy Indirect", "GlossCol": "Glossy Color",
           "TransDir": "Transmission Direct", "TransInd": "Transmission Indirect",
           "TransCol": "Transmission Color", "Emit": "Emission", "Env": "Environment",
           "Combined": "Combined"}
SHEET = [["Combined", "DiffDir", "DiffInd", "DiffCol"],
         ["GlossDir", "GlossInd", "GlossCol", "Emit"],
         ["TransDir", "TransInd", "TransCol", "Env"]]


def png(path, rgb8):
    h, w = rgb8.shape[:2]
    raw = b"".join(b"\x00" + rgb8[y].tobytes() for y in range(h))

    def chunk(t, d):
        return struct.pack(">I", len(d)) + t + d + struct.pack(">I", zlib.crc32(t + d))
    with open(path, "wb") as f:
        f.write(b"\x89PNG\r\n\x1a\n"
                + chunk(b"IHDR", struct.pack(">IIBBBBB", w, h, 8, 2, 0, 0, 0))
                + chunk(b"IDAT", zlib.compress(raw, 9)) + chunk(b"IEND", b""))


def tone(x):
    x = np.clip(x, 0, None)
    x = 1.25 * x / (1 + x)
    x = np.where(x <= 0.0031308, 12.92 * x, 1.055 * np.power(np.clip(x, 0, 1), 1 / 2.4) - 0.055)
    return (np.clip(x, 0, 1) * 255 + 0.5).astype(np.uint8)


def read(src, blender):
    """{pass: [R, G, B]} of the file's beauty and light passes."""
    ch = {}
    with OpenEXR.File(src, separate_channels=True) as f:
        for part in f.parts:  # Blender writes a part per pass
            for k, c in part.channels.items():
                ch[k] = np.asarray(c.pixels, np.float64)
    name = (lambda p: f"ViewLayer.{BLENDER[p]}.") if blender else \
        (lambda p: "" if p == "Combined" else f"{p}.")
    layers = {}
    for p in ["Combined"] + PASSES:
        if name(p) + "R" not in ch:
            sys.exit(f"{src} has no {p} layer: render it with --aov light")
        layers[p] = [ch[name(p) + c] for c in "RGB"]
    return layers


def main():
    args = [a for a in sys.argv[1:] if not a.startswith("--")]
    half = "--half-size" in sys.argv
    src, out = args
    layers = read(src, "--blender" in sys.argv)
    if "--sheet" in sys.argv:
        rows = [np.concatenate([tone(np.stack(layers[p], -1)) for p in row], 1) for row in SHEET]
        png(out, np.concatenate(rows, 0))
        return
    os.makedirs(out, exist_ok=True)
    for name, rgb in layers.items():
        img = np.stack(rgb, -1)
        if half:
            h, w = img.shape[0] // 2 * 2, img.shape[1] // 2 * 2
            img = img[:h, :w].reshape(h // 2, 2, w // 2, 2, 3).mean((1, 3))
        png(os.path.join(out, f"{name}.png"), tone(img))
        print(f"{name:9s} mean {img.mean():.4f}")


if __name__ == "__main__":
    main()
