//! Unbiased path tracing with next-event estimation, multiple importance sampling for area
//! lights (power heuristic) and Russian roulette, structured as Mitsuba 3's `path` so the two
//! agree in expectation: same depth convention, Russian roulette from the same depth. Unlike
//! Mitsuba, radiance is not scaled by 1/η² inside glass (Cycles' convention, which gives the
//! same image for closed objects: `docs/design/thin-glass.md`), and a path survives Russian
//! roulette with min(max(β)/[`RR_WEIGHT`], 0.95) rather than min(max(β), 0.95)
//! (`docs/design/russian-roulette.md`).

use glam::Vec3;

use super::{first_hit, frame, mis, scatters_from, Context, Features, LightPaths, SampleResult};
use crate::accel::{Hit, Ray};
use crate::bsdf;
use crate::sampling::{cosine_local, Sampler};
use crate::scene::Material;
use crate::simd::Isa;

/// The throughput below which Russian roulette starts to end paths: a path survives with
/// probability min(max(β)/`RR_WEIGHT`, 0.95), so the survivors carry at least about this
/// weight. Mitsuba's rule is `RR_WEIGHT` = 1, which ended three quarters of the paths in a
/// white room at the fifth bounce; 0.5 reaches the same error in 0.79× the time on the
/// emissive room (depth 8) and 0.87× on the point-lit room (depth 16)
/// (`docs/design/russian-roulette.md`).
pub const RR_WEIGHT: f32 = 0.5;

/// One camera sample in a scene with the features `feat` (a constant where the caller knows
/// them, so that the checks of absent ones fold away). (Always inlined: see
/// `render::accumulate`.)
///
/// With `PASSES` it also splits the radiance into `lp` as Cycles' light-path passes do
/// (`light_passes.h`): what the camera ray meets is Emit or Env; what arrives after the first
/// scattering event goes to that event's lobes in the shares of each lobe's value at the
/// direction taken ([`bsdf::sample_lobes`]), as direct light if it arrives by the light sample
/// at the first hit or by the BSDF sample that leaves it, as indirect light otherwise. Without
/// it `lp` is never touched and the bookkeeping compiles away.
#[inline(always)]
pub fn sample<I: Isa, const PASSES: bool>(
    ctx: &Context,
    feat: Features,
    mut ray: Ray,
    sampler: &mut Sampler,
    lp: &mut LightPaths,
) -> SampleResult {
    let mut res = SampleResult {
        depth: f32::INFINITY,
        ..Default::default()
    };
    let mut l = Vec3::ZERO;
    let mut throughput = Vec3::ONE;
    // The previous vertex and its BSDF sample, for MIS on emitters hit by BSDF sampling.
    let mut prev_p = ray.o;
    let mut prev_pdf = 1.0f32;
    let mut prev_delta = true;
    // The absorption of the medium the ray travels in (a closed transmissive mesh's inside;
    // media do not nest).
    let mut sigma = Vec3::ZERO;
    // Passes: the first event's lobe shares along the direction it sent the path on, and the
    // radiance at the two marks between which that path's light counts as direct (after the
    // first hit's light sample, after the second hit's emission).
    let mut shares = [Vec3::ZERO; 3];
    let (mut mark0, mut mark1) = (Vec3::ZERO, None);

    'path: for depth in 0.. {
        // ---- this bounce's random numbers: the light sample's, then the BSDF's, drawn for
        // every material so that each keeps its place in the stream: the first bounce's are
        // Sobol' requests (`sampling::SOBOL_REQUESTS`), stratified across a pixel's samples
        // only if every sample uses them for the same thing. They are drawn before the
        // intersection, which consumes none (the stream's order is unchanged). The diffuse
        // direction is made from `u2` only after it: made before, it and `u2` (which the rough
        // lobes take) were both held across the traversal, for 1.3 % more instructions
        // (callgrind on the emissive room, as in `Context::sample`) and no gain in wall time
        // (`farm-bench -n 9` on the emissive room, 256², 64 spp: 0.99×). ----
        let u_light = sampler.next_f32();
        let u2_light = sampler.next_2d();
        let u1 = sampler.next_f32();
        let u2 = sampler.next_2d();

        // ---- intersect; escaped rays see the environment. A light's surface adds its
        // emission and lets the ray on: Cycles' lights neither scatter nor block light
        // (docs/design/light-surfaces.md). ----
        let mut hit = loop {
            let Some(hit) = ctx.intersect::<I>(feat, &ray) else {
                if feat.environment && (depth > 0 || !ctx.scene.film_transparent) {
                    let e = throughput * escaped(ctx, ray.d, depth == 0 || prev_delta, prev_pdf);
                    l += e;
                    if PASSES && depth == 0 {
                        lp.env += e;
                    }
                }
                if PASSES && depth == 1 {
                    mark1 = Some(l);
                }
                break 'path;
            };
            if feat.media && sigma != Vec3::ZERO {
                throughput *= (-sigma * hit.t).exp();
            }
            if !ctx.is_light_surface(feat, &hit) {
                break hit;
            }
            let m = ctx.material(&hit);
            if let Some(e) = emitted(ctx, m, &hit, depth == 0 || prev_delta, prev_p, prev_pdf) {
                l += throughput * e;
                if PASSES && depth == 0 {
                    lp.emit += throughput * e;
                }
            }
            ray = Ray {
                tmax: ray.tmax - hit.t,
                ..hit.spawn(ray.d, ctx.offset)
            };
        };
        let m = ctx.material(&hit);
        let coat_normal = super::normal_mapped(ctx, feat, m, &mut hit, ray.d);
        let b = ctx.bsdf_at(feat, m, hit.uv);
        if depth == 0 {
            first_hit(&mut res, &hit, &b);
        }

        // ---- emission found by BSDF sampling, MIS-weighted against light sampling ----
        if let Some(e) = emitted(ctx, m, &hit, depth == 0 || prev_delta, prev_p, prev_pdf) {
            l += throughput * e;
            if PASSES && depth == 0 {
                lp.emit += throughput * e;
            }
        }
        if PASSES && depth == 1 {
            mark1 = Some(l);
        }
        if PASSES && depth == 0 && scatters_from(m, hit.front) {
            let f = frame(&hit, ray.d, coat_normal);
            lp.color = bsdf::lobe_colors(&b, &f).map(|c| c * throughput);
        }
        if depth + 1 >= ctx.max_depth || !scatters_from(m, hit.front) {
            break;
        }
        let f = frame(&hit, ray.d, coat_normal);
        let is_delta = b.is_delta();

        // ---- BSDF sampling, before the light sample that it does not depend on: the next
        // ray's serial chain (sample, spawn, intersect) then starts while the shadow ray's
        // square roots and divisions are still in flight ----
        let bs = bsdf::sample(&b, &f, u1, u2, cosine_local(u2));

        // ---- next-event estimation ----
        if !is_delta && !ctx.lights.is_empty() {
            if let Some(ls) = ctx.lights.sample(ctx.scene, hit.p, u_light, u2_light) {
                let (fc, pdf_b) = bsdf::eval(&b, &f, ls.wi);
                if fc.max_element() > 0.0 && ctx.visible::<I>(feat, &hit, ls.target, ls.wi) {
                    let w = if ls.pdf == 0.0 {
                        1.0
                    } else {
                        mis(ls.pdf, pdf_b)
                    };
                    l += throughput * fc * ls.weight * w;
                    if PASSES && depth == 0 {
                        let c = throughput * fc * ls.weight * w;
                        let s = bsdf::lobe_shares(bsdf::eval_lobes(&b, &f, ls.wi));
                        for (d, s) in lp.direct.iter_mut().zip(s) {
                            *d += c * s;
                        }
                    }
                }
            }
        }

        if PASSES && depth == 0 {
            mark0 = l;
        }
        let Some(bs) = bs else {
            break;
        };
        if PASSES && depth == 0 {
            shares = bsdf::sample_lobes(&b, &f, bs.wi, bs.delta);
        }
        throughput *= bs.weight;
        if feat.media && bs.wi.dot(hit.ng) * ray.d.dot(hit.ng) > 0.0 {
            // Transmitted: into the material's medium through a front face, out of it through
            // a back face.
            sigma = if hit.front { m.absorption } else { Vec3::ZERO };
        }
        prev_p = hit.p;
        prev_pdf = bs.pdf;
        prev_delta = bs.delta;
        ray = hit.spawn(bs.wi, ctx.offset);

        // ---- Russian roulette: from rr_depth on, survive with min(max(β)/RR_WEIGHT, 0.95).
        // (Mitsuba's max(β)·η² is snell's max(β): its β carries the 1/η² radiance scaling
        // inside glass that snell's does not, `docs/design/thin-glass.md`.) ----
        if depth + 1 >= ctx.rr_depth {
            let q = (throughput.max_element() * (1.0 / RR_WEIGHT)).min(0.95);
            if !(sampler.next_f32() < q) {
                break;
            }
            throughput /= q;
        }
        if throughput.max_element() <= 0.0 {
            break;
        }
    }
    if PASSES {
        // Before the first event's sample is taken nothing is added (`shares` is 0 then).
        let m1 = mark1.unwrap_or(l);
        for (k, s) in shares.into_iter().enumerate() {
            lp.direct[k] += (m1 - mark0) * s;
            lp.indirect[k] += (l - m1) * s;
        }
    }
    res.radiance = l;
    res
}

/// The radiance `m` emits at `hit` towards the ray's origin (from its front side, from both for
/// two-sided emitters), MIS-weighted against light sampling from `prev_p` unless `unweighted`
/// (camera rays and delta bounces); `None` where it emits nothing.
#[inline(always)]
fn emitted(
    ctx: &Context,
    m: &Material,
    hit: &Hit,
    unweighted: bool,
    prev_p: Vec3,
    prev_pdf: f32,
) -> Option<Vec3> {
    if !((hit.front || m.two_sided_emission) && m.is_emissive()) {
        return None;
    }
    let w = if unweighted {
        1.0
    } else {
        mis(prev_pdf, ctx.lights.pdf_hit(ctx.scene, prev_p, hit))
    };
    Some(ctx.scene.emission_at(m, hit.uv) * w)
}

/// What a ray that leaves the scene along `d` brings back from the environment (not black),
/// MIS-weighted against light sampling unless it was a camera ray or followed a delta lobe.
/// Out of line: it runs once per path.
#[inline(never)]
fn escaped(ctx: &Context, d: Vec3, unweighted: bool, prev_pdf: f32) -> Vec3 {
    if unweighted {
        return ctx.scene.environment.radiance(d);
    }
    let (le, pdf) = ctx.lights.env_seen(ctx.scene, d);
    le * mis(prev_pdf, pdf)
}
