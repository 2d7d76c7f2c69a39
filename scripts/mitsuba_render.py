#!/usr/bin/env python3
"""Render a Mitsuba 3 scene (e.g. from `snell export-mitsuba`) to a float32 EXR.

    python scripts/mitsuba_render.py SCENE.xml OUT.exr [--variant scalar_rgb|llvm_ad_rgb]
        [--spp N] [--seed S] [--variance OUT_VAR.exr] [--passes K] [--pass-images DIR]
        [-D NAME=VALUE ...]

Registers the `snell_whitted` integrator (scripts/snell_whitted.py) first, so exports of
`--integrator whitted` load too. Without `--spp` the scene's sampler decides.

`--passes K` renders K passes of ceil(N / K) samples each with distinct seeds (seed·K + k);
OUT.exr is their mean. `--variance OUT_VAR.exr` (K defaults to 8 then) also writes the
per-pixel, per-channel variance of that mean (sample variance of the passes / K), ready for a
Z-test; `--pass-images DIR` writes every pass as DIR/pass_k.exr.

`-D NAME=VALUE` sets a scene parameter (`<default name="NAME" .../>` / `$NAME` in the XML).

Prints one JSON line with the timing to stdout. Output files are written atomically.
`llvm_*` variants need an LLVM the JIT accepts (Debian's libllvm19, via DRJIT_LIBLLVM_PATH).
"""

import argparse
import json
import math
import os
import sys
import time


def write_exr(mi, array, path):
    """Writes a float32 (h, w, 3) array as an RGB EXR via a temporary file and a rename."""
    import numpy as np

    path = os.path.abspath(path)
    directory, name = os.path.split(path)
    tmp = os.path.join(directory, f".{name}.tmp-{os.getpid()}.exr")
    try:
        bitmap = mi.Bitmap(np.ascontiguousarray(array, dtype=np.float32))
        # Bitmap.write, not mi.util.write_bitmap: the latter writes asynchronously.
        bitmap.write(tmp)
        os.replace(tmp, path)
    finally:
        if os.path.exists(tmp):
            os.remove(tmp)


def peak_rss_bytes():
    """This process's peak resident set (Linux VmHWM), or None where /proc has none. Not
    getrusage's ru_maxrss: Linux carries the parent's peak into a child's."""
    try:
        with open("/proc/self/status") as f:
            for line in f:
                if line.startswith("VmHWM:"):
                    return int(line.split()[1]) * 1024
    except OSError:
        pass
    return None


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("scene")
    parser.add_argument("out")
    parser.add_argument("--variant", default="scalar_rgb")
    parser.add_argument("--spp", type=int)
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--variance", metavar="OUT_VAR.exr")
    parser.add_argument("--passes", type=int)
    parser.add_argument("--pass-images", metavar="DIR")
    parser.add_argument("-D", dest="defines", action="append", default=[], metavar="NAME=VALUE")
    args = parser.parse_args(argv)

    if args.spp is not None and args.spp < 1:
        parser.error("--spp must be at least 1")
    if args.passes is None:
        args.passes = 8 if args.variance else 1
    if args.passes < 1 or (args.passes < 2 and args.variance):
        parser.error("--passes must be at least 1, and at least 2 with --variance")

    defines = {}
    for d in args.defines:
        name, sep, value = d.partition("=")
        if not sep or not name:
            parser.error(f"-D expects NAME=VALUE, got {d!r}")
        defines[name] = value

    import mitsuba as mi
    import numpy as np

    try:
        mi.set_variant(args.variant)
    except Exception as e:  # an unknown or unavailable variant: say which, exit non-zero
        print(f"mitsuba_render: variant {args.variant!r} unavailable: {e}", file=sys.stderr)
        return 1

    sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
    import snell_whitted

    snell_whitted.register()

    t0 = time.perf_counter()
    scene = mi.load_file(args.scene, **defines)
    t_load = time.perf_counter() - t0
    sensor = scene.sensors()[0]
    spp = args.spp if args.spp is not None else sensor.sampler().sample_count()
    width, height = (int(v) for v in sensor.film().size())

    t1 = time.perf_counter()
    # CPU time of the whole process (every render thread): on a shared machine it measures the
    # work done, where the wall clock also measures the other users.
    c1 = time.process_time()
    var_of_mean = None
    if args.passes > 1:
        passes = args.passes
        per_pass = max(1, math.ceil(spp / passes))
        images = []
        for k in range(passes):
            img = mi.render(scene, spp=per_pass, seed=args.seed * passes + k)
            images.append(np.array(img, dtype=np.float64)[..., :3])
        stack = np.stack(images)
        mean = stack.mean(axis=0)
        if args.variance:
            var_of_mean = stack.var(axis=0, ddof=1) / passes
        spp_done = per_pass * passes
    else:
        img = mi.render(scene, spp=spp, seed=args.seed)
        images = [np.array(img, dtype=np.float64)[..., :3]]
        mean = images[0]
        spp_done = spp
    t_render = time.perf_counter() - t1
    c_render = time.process_time() - c1

    if args.pass_images:
        os.makedirs(args.pass_images, exist_ok=True)
        for k, img in enumerate(images):
            write_exr(mi, img, os.path.join(args.pass_images, f"pass_{k}.exr"))

    write_exr(mi, mean, args.out)
    if var_of_mean is not None:
        write_exr(mi, var_of_mean, args.variance)

    samples = width * height * spp_done
    print(
        json.dumps(
            {
                "variant": args.variant,
                "width": width,
                "height": height,
                "spp": spp_done,
                "load_seconds": round(t_load, 4),
                "peak_rss_bytes": peak_rss_bytes(),
                "render_seconds": round(t_render, 4),
                "render_cpu_seconds": round(c_render, 4),
                "samples_per_second": samples / t_render if t_render > 0 else None,
            }
        )
    )
    return 0


if __name__ == "__main__":
    sys.exit(main())
