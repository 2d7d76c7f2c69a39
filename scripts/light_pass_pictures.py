"""Writes one PNG per light-path pass of a snell EXR rendered with `--aov light` (and the
beauty), for docs/output.md:

    PYTHON scripts/light_pass_pictures.py render.exr docs/images/passes [--half-size]

PYTHON: one with numpy and OpenEXR (the test command's `.venv-bpy` has both). Each picture is
the linear value tone-mapped as the repository's previews are (per channel 1.25·x / (1 + x),
sRGB-encoded), so the light passes (not multiplied by their colour) and the colours share one
scale.
"""

import os
import struct
import sys
import zlib

import numpy as np
import OpenEXR

PASSES = ["DiffDir", "DiffInd", "DiffCol", "GlossDir", "GlossInd", "GlossCol",
          "TransDir", "TransInd", "TransCol", "Emit", "Env"]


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


def main():
    args = [a for a in sys.argv[1:] if not a.startswith("--")]
    half = "--half-size" in sys.argv
    src, out = args
    os.makedirs(out, exist_ok=True)
    with OpenEXR.File(src, separate_channels=True) as f:
        ch = {k: np.asarray(c.pixels, np.float64) for k, c in f.channels().items()}
    layers = {"Combined": [ch[c] for c in "RGB"]}
    for p in PASSES:
        if f"{p}.R" not in ch:
            sys.exit(f"{src} has no {p} layer: render it with --aov light")
        layers[p] = [ch[f"{p}.{c}"] for c in "RGB"]
    for name, rgb in layers.items():
        img = np.stack(rgb, -1)
        if half:
            h, w = img.shape[0] // 2 * 2, img.shape[1] // 2 * 2
            img = img[:h, :w].reshape(h // 2, 2, w // 2, 2, 3).mean((1, 3))
        png(os.path.join(out, f"{name}.png"), tone(img))
        print(f"{name:9s} mean {img.mean():.4f}")


if __name__ == "__main__":
    main()
