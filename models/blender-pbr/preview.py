"""EXR → PNG preview (and reference-noise measurement), run with the bpy venv's python
(needs numpy and OpenEXR, `pip install OpenEXR`).

    python preview.py cycles.exr preview.png [--exposure E]
    python preview.py --noise a.exr b.exr [--mask mask.png]
    python preview.py --average out.exr a.exr b.exr [...]

Preview tonemap: linear × 2^E, then x / (1 + x) per channel scaled so that 1 stays ~0.8, then sRGB.
Noise: the mean 8×8-block relative error |A − B| / (|B| + ε) of snell's compare (block mean over
pixels and RGB channels, ε = 0.01 × the image mean of B), overall and per mask region.
"""
import json
import sys
import zlib
import struct

import numpy as np
import OpenEXR


def read_rgb(path):
    with OpenEXR.File(path) as f:
        ch = f.channels()
        if "RGBA" in ch:
            px = ch["RGBA"].pixels[..., :3]
        elif "RGB" in ch:
            px = ch["RGB"].pixels
        else:
            px = np.stack([ch[c].pixels for c in "RGB"], -1)
    return np.asarray(px, dtype=np.float64)


def write_png(path, arr):
    h, w = arr.shape[:2]
    ch = 1 if arr.ndim == 2 else arr.shape[2]
    raw = b"".join(b"\x00" + arr[y].tobytes() for y in range(h))
    def chunk(t, d):
        return struct.pack(">I", len(d)) + t + d + struct.pack(">I", zlib.crc32(t + d))
    png = (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", w, h, 8, {1: 0, 3: 2}[ch], 0, 0, 0))
           + chunk(b"IDAT", zlib.compress(raw, 9)) + chunk(b"IEND", b""))
    open(path, "wb").write(png)


def read_png_grey(path):
    d = open(path, "rb").read()
    pos, idat, w, h = 8, b"", 0, 0
    while pos < len(d):
        n, = struct.unpack(">I", d[pos:pos + 4]); t = d[pos + 4:pos + 8]; body = d[pos + 8:pos + 8 + n]
        if t == b"IHDR":
            w, h = struct.unpack(">II", body[:8])
        elif t == b"IDAT":
            idat += body
        pos += 12 + n
    raw = zlib.decompress(idat)
    rows = [raw[y * (w + 1):(y + 1) * (w + 1)] for y in range(h)]
    assert all(r[0] == 0 for r in rows), "filter type 0 only (as written by make_scene.py)"
    return np.array([list(r[1:]) for r in rows], dtype=np.uint8)


def preview(src, dst, exposure=0.0):
    x = read_rgb(src) * 2.0 ** exposure
    x = np.clip(x * 1.25 / (1.0 + x), 0, 1)  # soft shoulder, 1 → 0.625
    s = np.where(x <= 0.0031308, 12.92 * x, 1.055 * x ** (1 / 2.4) - 0.055)
    write_png(dst, np.rint(s * 255).astype(np.uint8))


def block_errors(a, b, eps, bs=8):
    h, w = b.shape[:2]
    ea = a.reshape(h // bs, bs, w // bs, bs, 3).mean(axis=(1, 3, 4))
    eb = b.reshape(h // bs, bs, w // bs, bs, 3).mean(axis=(1, 3, 4))
    return np.abs(ea - eb) / (np.abs(eb) + eps)


def noise(pa, pb, mask=None, legend=None):
    a, b = read_rgb(pa), read_rgb(pb)
    eps = 0.01 * abs(b.mean())
    e = block_errors(a, b, eps)
    res = {"block_rel_error": float(e.mean()), "brightness_ratio": float(a.mean() / b.mean())}
    if mask is not None:
        m = read_png_grey(mask)
        per = {}
        for k in np.unique(m):
            sel = m == k
            # region metric: pixels of the region only, 8×8 blocks wholly... use mean of blocks
            # weighted by the region's share of each block (exact region mean comparison below)
            A, B = a[sel].mean(), b[sel].mean()
            # per-block error restricted to blocks where the region covers ≥ 50 %
            cover = sel.reshape(sel.shape[0] // 8, 8, sel.shape[1] // 8, 8).mean(axis=(1, 3))
            name = legend.get(str(int(k)), str(k)) if legend else str(k)
            per[name] = {"region_mean_rel": float(abs(A - B) / B),
                         "blocks_ge_50pct": int((cover >= 0.5).sum()),
                         "block_rel_error": float(e[cover >= 0.5].mean()) if (cover >= 0.5).any() else None}
        res["regions"] = per
    return res


def average(dst, srcs):
    """Pixel mean of equal-spp renders with different seeds: one render of their total spp.
    Writes float32 RGBA, ZIP, like Cycles' own EXR."""
    acc = None
    for p in srcs:
        with OpenEXR.File(p) as f:
            px = np.asarray(f.channels()["RGBA"].pixels, dtype=np.float64)
        acc = px if acc is None else acc + px
    out = (acc / len(srcs)).astype(np.float32)
    hdr = {"compression": OpenEXR.ZIP_COMPRESSION, "type": OpenEXR.scanlineimage}
    with OpenEXR.File(hdr, {"RGBA": out}) as f:
        f.write(dst)


if __name__ == "__main__":
    args = sys.argv[1:]
    if args[0] == "--average":
        average(args[1], args[2:])
    elif args[0] == "--noise":
        mask = args[args.index("--mask") + 1] if "--mask" in args else None
        legend = None
        if mask:
            legend = json.load(open(mask.replace(".png", ".json")))["legend"]
        print(json.dumps(noise(args[1], args[2], mask, legend), indent=2))
    else:
        e = float(args[args.index("--exposure") + 1]) if "--exposure" in args else 0.0
        preview(args[0], args[1], e)
