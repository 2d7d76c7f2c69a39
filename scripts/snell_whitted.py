"""Mitsuba 3 integrator `snell_whitted`: what `snell render --integrator whitted` computes.

Registered by `scripts/mitsuba_render.py` before it loads a scene written by
`snell export-mitsuba --integrator whitted`. The light transport is:

* every surface hit shows its emission (area emitters emit from their front side, as in
  snell); rays that leave the scene see the environment emitter, if any;
* at a hit on a non-delta BSDF (diffuse): direct light with a shadow test from every punctual
  emitter (point, spot, directional) and one sample of every area emitter; no indirect light,
  and no direct light from the environment (snell's Whitted only shows the background);
* at a hit on a delta BSDF (mirror, glass): the path follows the BSDF's sampled direction.
  Mitsuba's dielectric picks reflection or refraction with the Fresnel probability, which in
  expectation equals snell's deterministic split into both branches.

`max_depth` has snell's Whitted meaning: the number of delta bounces after the camera ray
(0 = first hits only, which still get emission and direct light).

The code only uses masked array operations, so the same `sample` works in `scalar_*`
variants (called per ray) and in JIT variants (called once on wide arrays).
"""

import drjit as dr
import mitsuba as mi


def _not(mask):
    """Logical not that works for Python bools (scalar variants) and Dr.Jit masks."""
    if isinstance(mask, bool):
        return not mask
    return ~mask


def _emission(scene, si, active):
    """Radiance emitted towards the ray by whatever `si` hit (or the environment on a miss)."""
    emitter = si.emitter(scene, active)
    if dr.is_jit_v(mi.Float):
        return emitter.eval(si, active)
    if emitter is None or not active:
        return mi.Spectrum(0.0)
    return emitter.eval(si, active)


def _direct(scene, emitters, sampler, si, bsdf, ctx, active):
    """Direct light at `si` from `emitters`, one sample each, shadow-tested."""
    total = mi.Spectrum(0.0)
    for emitter in emitters:
        ds, weight = emitter.sample_direction(si, sampler.next_2d(active), active)
        ok = active & (ds.pdf != 0.0)
        if not dr.any(ok):
            continue
        ok = ok & _not(scene.ray_test(si.spawn_ray_to(ds.p), ok))
        f = bsdf.eval(ctx, si, si.to_local(ds.d), ok)
        total = dr.select(ok, total + f * weight, total)
    return total


class SnellWhitted(mi.SamplingIntegrator):
    """Whitted-style ray tracing: emission + direct light at diffuse hits + delta chains."""

    def __init__(self, props):
        super().__init__(props)
        self.max_depth = int(props.get("max_depth", 8))

    def sample(self, scene, sampler, ray, medium=None, active=True):
        ctx = mi.BSDFContext()
        ray = mi.Ray3f(ray)
        active = mi.Bool(active)
        throughput = mi.Spectrum(1.0)
        result = mi.Spectrum(0.0)
        valid = mi.Bool(False)
        flags = mi.EmitterFlags
        # Punctual and area emitters light diffuse hits; environments (infinite, not delta)
        # are only seen by escaping rays.
        lights = [
            e
            for e in scene.emitters()
            if mi.has_flag(e.flags(), flags.Delta) or mi.has_flag(e.flags(), flags.Surface)
        ]

        for depth in range(max(self.max_depth, 0) + 1):
            si = scene.ray_intersect(ray, active)
            result = dr.select(active, result + throughput * _emission(scene, si, active), result)
            if depth == 0:
                valid = active & si.is_valid()
            active = active & si.is_valid()
            if not dr.any(active):
                break

            bsdf = si.bsdf(ray)
            delta = mi.has_flag(bsdf.flags(), mi.BSDFFlags.Delta)

            # Direct light at non-delta hits, then the path ends there.
            diffuse = active & _not(delta)
            if dr.any(diffuse):
                direct = _direct(scene, lights, sampler, si, bsdf, ctx, diffuse)
                result = dr.select(diffuse, result + throughput * direct, result)

            # Delta hits continue along the sampled direction, up to max_depth bounces.
            active = active & delta
            if depth >= self.max_depth or not dr.any(active):
                break
            bs, weight = bsdf.sample(ctx, si, sampler.next_1d(active), sampler.next_2d(active), active)
            throughput = dr.select(active, throughput * weight, throughput)
            active = active & (dr.max(throughput) > 0.0)
            ray = dr.select(active, si.spawn_ray(si.to_world(bs.wo)), ray)

        return result, valid, []

    def aov_names(self):
        return []

    def to_string(self):
        return f"SnellWhitted[max_depth={self.max_depth}]"


def register():
    """Makes `<integrator type="snell_whitted">` loadable in the current variant."""
    mi.register_integrator("snell_whitted", lambda props: SnellWhitted(props))
