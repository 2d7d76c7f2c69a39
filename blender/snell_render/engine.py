"""The render engine: export, run snell with JSON progress, load its EXR into the result."""

import json
import os
import queue
import shutil
import signal
import subprocess
import tempfile
import threading
import time

import bpy
import numpy as np

from . import command, props

# What the last render ran, for tests and bug reports: {"dir", "argv", "exr", "cancelled",
# "warnings" (reported before the render), "passes" (the render result's passes filled)}.
# With the environment variable SNELL_ADDON_KEEP=DIR the export and the EXR are written into
# DIR and kept; otherwise into a temporary directory that is removed after the render.
LAST_RUN = {}
# The last error reported to Blender (the same text as in the report area), or None.
LAST_ERROR = None

# Cancellation is checked this often while snell runs.
POLL_SECONDS = 0.05


class SnellRenderEngine(bpy.types.RenderEngine):
    bl_idname = "SNELL"
    bl_label = "snell"
    bl_use_preview = False
    bl_use_postprocess = True

    def update_render_passes(self, scene=None, renderlayer=None):
        # The passes snell fills, so that the compositor offers their sockets.
        self.register_pass(scene, renderlayer, "Combined", 4, "RGBA", "COLOR")
        self.register_pass(scene, renderlayer, "Depth", 1, "Z", "VALUE")
        self.register_pass(scene, renderlayer, "Normal", 3, "XYZ", "VECTOR")
        self.register_pass(scene, renderlayer, "Albedo", 3, "RGB", "COLOR")
        if scene.snell.integrator == "path":
            for _, name in command.light_passes(renderlayer):
                self.register_pass(scene, renderlayer, name, 3, "RGB", "COLOR")
        for name in command.cryptomatte_pass_names(renderlayer):
            self.register_pass(scene, renderlayer, name, 4, "RGBA", "COLOR")

    def render(self, depsgraph):
        global LAST_ERROR
        LAST_ERROR = None
        try:
            self._render(depsgraph)
        except command.SnellError as e:
            LAST_ERROR = str(e)
            self.report({"ERROR"}, str(e))

    def _render(self, depsgraph):
        scene = depsgraph.scene
        exe = props.find_executable(props.executable_setting(bpy.context))
        command.check_executable(exe)
        if scene.camera is None:
            raise command.SnellError("the scene has no active camera")

        keep = os.environ.get("SNELL_ADDON_KEEP")
        if keep:
            directory = os.path.abspath(keep)
            os.makedirs(directory, exist_ok=True)
        else:
            directory = tempfile.mkdtemp(prefix="snell-")
        try:
            self.update_stats("snell", "exporting glTF")
            # The exporter reads the scene through the view layer's depsgraph, which Render
            # Animation does not evaluate at the frame it renders (the render has its own):
            # frame_set evaluates it (measured: without it a frame exported its predecessor's
            # or the last keyframe's state).
            frame = depsgraph.scene.frame_current
            bpy.context.scene.frame_set(frame)
            gltf = command.export_gltf(scene, directory)
            command.add_area_lights(gltf, scene)
            exr = os.path.join(directory, "render.exr")
            if os.path.exists(exr):
                os.remove(exr)
            warnings = []
            argv = [exe] + command.render_args(scene, gltf, exr, directory, warnings)
            for w in warnings:
                self.report({"WARNING"}, w)
            LAST_RUN.clear()
            LAST_RUN.update(dir=directory, argv=argv, exr=exr, cancelled=False,
                            warnings=list(warnings))
            cancelled, log = self._run(argv)
            LAST_RUN["cancelled"] = cancelled
            if cancelled and not os.path.isfile(exr):
                return
            if not os.path.isfile(exr):
                tail = "; ".join(log[-3:]) or "no message"
                raise command.SnellError(f"snell wrote no image ({tail})")
            self._load(exr, command.camera_yfov(gltf, scene.camera.data.name),
                       command.image_size(scene.render), command.border_window(scene.render))
            for line in log:
                if line.startswith("warning: "):
                    self.report({"WARNING"}, "snell: " + line[len("warning: "):])
        finally:
            if not keep:
                shutil.rmtree(directory, ignore_errors=True)

    def _run(self, argv):
        """Runs snell, showing its progress; Esc sends SIGTERM, after which snell finishes
        its sample pass and writes the partial EXR. Returns (cancelled, non-JSON stderr lines)."""
        self.update_stats("snell", "rendering")
        proc = subprocess.Popen(argv, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE,
                                text=True, bufsize=1)
        lines = queue.Queue()

        def read():
            for line in proc.stderr:
                lines.put(line.rstrip("\n"))

        reader = threading.Thread(target=read, daemon=True)
        reader.start()
        log, cancelled, signalled = [], False, False
        self._started = False
        while True:
            running = proc.poll() is None
            if running and not cancelled and self.should_stop():
                cancelled = True
                self.update_stats("snell", "cancelled: writing the samples taken")
            while True:
                try:
                    line = lines.get_nowait()
                except queue.Empty:
                    break
                self._line(line, log)
            # snell catches SIGTERM once it has loaded the scene, just before its first
            # progress line; a signal sent earlier would end it without an image.
            if cancelled and not signalled and running and self._started:
                proc.send_signal(signal.SIGTERM)
                signalled = True
            if not running:
                break
            time.sleep(POLL_SECONDS)
        reader.join(timeout=5)
        while not lines.empty():
            self._line(lines.get_nowait(), log)
        if proc.returncode != 0 and not cancelled:
            tail = "; ".join(log[-3:]) or f"exit code {proc.returncode}"
            raise command.SnellError(f"snell failed: {tail}")
        return cancelled, log

    def should_stop(self):
        """Esc pressed (a separate method so that the headless test can press it)."""
        return self.test_break()

    def _line(self, line, log):
        if line.startswith("{"):
            try:
                ev = json.loads(line)
            except ValueError:
                ev = None
            if isinstance(ev, dict):
                self._started = True
                if ev.get("event") == "progress" and ev.get("total"):
                    self.update_progress(ev["done"] / ev["total"])
                    self.update_stats("snell", f"{ev.get('spp_done', 0)}/{ev.get('spp', 0)} "
                                      "samples")
                return
        if line.strip():
            log.append(line.strip())

    def _load(self, exr, yfov, size, window):
        layers = read_exr(exr, yfov, size, window)
        rgba = layers["Combined"]
        h, w = rgba.shape[:2]
        for name, arr in layers.items():
            if name != "Combined":
                self.add_pass(name, arr.shape[2], _CHAN_IDS.get(name, "RGBA" if name.startswith("Crypto") else "RGB"))
        result = self.begin_result(0, 0, w, h)
        try:
            layer = result.layers[0]
            filled = []
            for name, arr in layers.items():
                p = layer.passes.find_by_name(name, "") if hasattr(
                    layer.passes, "find_by_name") else None
                if p is None:
                    p = next((q for q in layer.passes if q.name == name), None)
                if p is None:
                    continue
                # EXR rows run top to bottom, Blender's from the bottom up.
                p.rect.foreach_set(np.ascontiguousarray(arr[::-1], np.float32).ravel())
                filled.append(name)
            LAST_RUN["passes"] = filled
            # Cryptomatte's manifest goes into the result's metadata under the view layer's
            # name, as Cycles stamps it, so that the compositor's Cryptomatte node (source
            # Render) finds the names.
            for key, fields in read_cryptomatte_header(exr).items():
                for field, value in fields.items():
                    if field == "name":
                        value = f"{layer.name}.{value}"
                    result.stamp_data_add_field(f"cryptomatte/{key}/{field}", value)
        finally:
            self.end_result(result)


_CHAN_IDS = {"Depth": "Z", "Normal": "XYZ", "Albedo": "RGB"}


def read_cryptomatte_header(path):
    """{key: {"name", "hash", "conversion", "manifest"}} from the `cryptomatte/<key>/<field>`
    attributes of snell's EXR (empty without Cryptomatte)."""
    out = {}
    try:
        import OpenEXR
        with OpenEXR.File(path, header_only=True) as f:
            # Copied while the file is open: the module empties the header on closing.
            header = {k: v for k, v in f.header().items() if k.startswith("cryptomatte/")}
    except ImportError:
        import OpenImageIO as oiio
        inp = oiio.ImageInput.open(path)
        if inp is None:
            return out
        try:
            header = {a.name: a.value for a in inp.spec().extra_attribs}
        finally:
            inp.close()
    for k, v in header.items():
        parts = k.split("/")
        if len(parts) == 3 and parts[0] == "cryptomatte":
            out.setdefault(parts[1], {})[parts[2]] = v.decode() if isinstance(v, bytes) else str(v)
    return out


# Cycles' Depth where a camera ray hits nothing.
NO_HIT_DEPTH = 1e10


def read_exr(path, yfov=None, size=None, window=None):
    """{"Combined": h×w×4, "Depth": h×w×1, "Normal": h×w×3 (Blender's Z-up world frame),
    "Albedo": h×w×3, and the light-path passes under Blender's names ("Diffuse Direct": h×w×3,
    …) when the file has them} from snell's EXR. Uses the OpenEXR module when present, else OpenImageIO
    (which Blender bundles). With the camera's vertical field of view `yfov` (radians) the
    depth becomes Blender's: along the view axis, not along the ray (`size`, the whole image's
    width and height, and `window`, snell's --crop, place a cropped image in it)."""
    chans = _read_channels(path)
    out = {"Combined": np.stack([chans[c] for c in ("R", "G", "B", "A")], -1)}
    if "depth.Z" in chans:
        d = chans["depth.Z"].astype(np.float64)
        if yfov is not None:
            d = d * _view_axis_cosine(d.shape, yfov, size, window)
        out["Depth"] = np.where(np.isfinite(d), d, NO_HIT_DEPTH).astype(np.float32)[..., None]
    if all(f"normal.{c}" in chans for c in "XYZ"):
        # glTF's Y-up frame back to Blender's Z-up one: Blender (x, y, z) = glTF (x, −z, y).
        x, y, z = (chans[f"normal.{c}"] for c in "XYZ")
        out["Normal"] = np.stack([x, -z, y], -1)
    if all(f"albedo.{c}" in chans for c in "RGB"):
        out["Albedo"] = np.stack([chans[f"albedo.{c}"] for c in "RGB"], -1)
    for layer, name, _ in command.LIGHT_PASSES:
        if all(f"{layer}.{c}" in chans for c in "RGB"):
            out[name] = np.stack([chans[f"{layer}.{c}"] for c in "RGB"], -1)
    for _, typename, _ in command.CRYPTOMATTES:
        i = 0
        while all(f"{typename}{i:02d}.{c}" in chans for c in "RGBA"):
            out[f"{typename}{i:02d}"] = np.stack(
                [chans[f"{typename}{i:02d}.{c}"] for c in "RGBA"], -1)
            i += 1
    return out


def _view_axis_cosine(shape, yfov, size=None, window=None):
    """Per pixel centre, the cosine between snell's camera ray and the view axis (its film is
    the glTF camera's: tan(yfov/2) up, the same times width/height across)."""
    h, w = shape
    fw, fh = size or (w, h)
    x0, y0 = window[:2] if window else (0, 0)
    ty = np.tan(yfov / 2)
    a = ((x0 + np.arange(w) + 0.5) * 2 / fw - 1) * ty * fw / fh
    b = (1 - (y0 + np.arange(h) + 0.5) * 2 / fh) * ty
    return 1 / np.sqrt(1 + a[None, :] ** 2 + b[:, None] ** 2)


def _read_channels(path):
    try:
        import OpenEXR
    except ImportError:
        OpenEXR = None
    if OpenEXR is not None:
        chans = {}
        with OpenEXR.File(path, separate_channels=True) as f:
            for name, c in f.channels().items():
                chans[name] = np.asarray(c.pixels, np.float32)
        return chans
    import OpenImageIO as oiio
    inp = oiio.ImageInput.open(path)
    if inp is None:
        raise command.SnellError(f"cannot read {path}: {oiio.geterror()}")
    try:
        spec = inp.spec()
        data = inp.read_image(0, 0, 0, spec.nchannels, oiio.FLOAT)
    finally:
        inp.close()
    return {name: np.asarray(data[..., i], np.float32)
            for i, name in enumerate(spec.channelnames)}
