//! Whitted ray tracing, physically consistent: direct light at diffuse hits with hard shadows
//! from punctual lights (and one sample of the area lights), delta BSDFs followed recursively
//! with exact Fresnel splitting for glass, no indirect diffuse light.
//!
//! It equals, in expectation, a Mitsuba path tracer that stops at the first diffuse hit after
//! taking its direct light (see `scripts/snell_whitted.py`).

use glam::Vec3;

use super::{bsdf, first_hit, frame, scatters_from, Context, SampleResult};
use crate::accel::Ray;
use crate::sampling::Sampler;
use crate::scene::Bsdf;

/// Branches whose weight falls below this are not traced: a glass ball splits every ray in
/// two at each interface, so the tree would otherwise grow as 2^depth.
const MIN_BRANCH_WEIGHT: f32 = 1e-5;

/// One camera sample.
#[inline(always)]
pub fn sample(ctx: &Context, ray: Ray, sampler: &mut Sampler) -> SampleResult {
    let mut res = SampleResult {
        depth: f32::INFINITY,
        ..Default::default()
    };
    res.radiance = trace_dispatch(ctx, ray, sampler, &mut res);
    res
}

/// The radiance along a camera ray, from the copy of [`trace`] compiled for the render loop's
/// instruction set (`render::simd_level`).
///
/// `trace` recurses, so unlike the path tracer it cannot be inlined into the render loop's
/// copies. Compiled once for the portable baseline, it would call the small-scene index's
/// eight- and sixteen-lane tests one intrinsic at a time (`accel::flat`): that made Whitted 7×
/// slower on an AVX2 CPU. So it is compiled once per instruction set, as the loop is.
#[inline(always)]
fn trace_dispatch(
    ctx: &Context,
    ray: Ray,
    sampler: &mut Sampler,
    first: &mut SampleResult,
) -> Vec3 {
    #[cfg(target_arch = "x86_64")]
    match crate::render::simd_level() {
        // SAFETY: the CPU supports every feature the copy is compiled with.
        crate::render::SimdLevel::V4 => {
            return unsafe { trace_v4(ctx, ray, 0, 1.0, sampler, Some(first)) }
        }
        crate::render::SimdLevel::V3 => {
            return unsafe { trace_v3(ctx, ray, 0, 1.0, sampler, Some(first)) }
        }
        crate::render::SimdLevel::Baseline => {}
    }
    // SAFETY: the portable copy has no requirement.
    unsafe { trace(ctx, ray, 0, 1.0, sampler, Some(first)) }
}

/// A copy of the recursion, with the attributes given (target features for the wider copies;
/// their callers check that the CPU has them), recursing into itself.
macro_rules! trace_copy {
    ($(#[$attr:meta])* $name:ident) => {
        $(#[$attr])*
        unsafe fn $name(
            ctx: &Context,
            ray: Ray,
            depth: u32,
            weight: f32,
            sampler: &mut Sampler,
            first: Option<&mut SampleResult>,
        ) -> Vec3 {
            trace_body(ctx, ray, depth, weight, sampler, first, |ray, depth, weight, s| {
                // SAFETY: as for this copy.
                unsafe { $name(ctx, ray, depth, weight, s, None) }
            })
        }
    };
}

trace_copy!(
    /// The portable copy. (Unsafe only to share the macro: it has no requirement.)
    trace
);
trace_copy!(
    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx,avx2,bmi1,bmi2,fma,lzcnt,movbe,popcnt")]
    trace_v3
);
trace_copy!(
    #[cfg(target_arch = "x86_64")]
    #[target_feature(
        enable = "avx,avx2,bmi1,bmi2,fma,lzcnt,movbe,popcnt,avx512f,avx512bw,avx512cd,avx512dq,avx512vl"
    )]
    trace_v4
);

/// The radiance along `ray`, at recursion depth `depth` with path weight `weight`; branches
/// are traced with `recurse(ray, depth, weight, sampler)`.
#[inline(always)]
fn trace_body(
    ctx: &Context,
    ray: Ray,
    depth: u32,
    weight: f32,
    sampler: &mut Sampler,
    first: Option<&mut SampleResult>,
    recurse: impl Fn(Ray, u32, f32, &mut Sampler) -> Vec3,
) -> Vec3 {
    let Some(hit) = ctx.accel.intersect(&ray) else {
        return ctx.scene.background;
    };
    let m = ctx.material(&hit);
    let b = ctx.scene.bsdf_at(m, hit.uv);
    if let Some(res) = first {
        first_hit(res, &hit, &b);
    }
    // Area emitters emit from their front side, double-sided ones from both (glTF's
    // `doubleSided` lights the back face too; Cycles emits from both sides).
    let mut l = if hit.front || m.double_sided {
        ctx.scene.emission_at(m, hit.uv)
    } else {
        Vec3::ZERO
    };
    if !scatters_from(m, hit.front) {
        return l;
    }
    let f = frame(&hit, ray.d);
    match b {
        Bsdf::Diffuse { albedo } => {
            // ---- direct light: every punctual light exactly, one sample of the area lights ----
            for light in &ctx.scene.lights {
                let Some((ls, _)) = super::lights::sample_punctual(light, hit.p, 0.0) else {
                    continue;
                };
                let c = f.cos_above(ls.wi);
                if c > 0.0 && ctx.visible(&hit, ls.target, ls.wi) {
                    l += albedo * std::f32::consts::FRAC_1_PI * c * ls.weight;
                }
            }
            if !ctx.area_lights.is_empty() {
                let u = sampler.next_f32();
                if let Some(ls) = ctx
                    .area_lights
                    .sample(ctx.scene, hit.p, u, sampler.next_2d())
                {
                    let c = f.cos_above(ls.wi);
                    if c > 0.0 && ctx.visible(&hit, ls.target, ls.wi) {
                        l += albedo * std::f32::consts::FRAC_1_PI * c * ls.weight;
                    }
                }
            }
        }
        Bsdf::Mirror { color } => {
            if depth < ctx.max_depth && weight * color.max_element() > MIN_BRANCH_WEIGHT {
                if let Some(s) = bsdf::sample(&b, &f, 0.0, glam::Vec3::Z) {
                    let w = weight * color.max_element();
                    l += color * recurse(hit.spawn(s.wi, ctx.offset), depth + 1, w, sampler);
                }
            }
        }
        Bsdf::Dielectric { ior, tint } => {
            if depth < ctx.max_depth {
                // Real glass reflects and refracts: trace both branches, weighted by Fresnel.
                let ((r, fr), t) = bsdf::dielectric_branches(&f, ior);
                if weight * fr > MIN_BRANCH_WEIGHT {
                    l += fr * recurse(hit.spawn(r, ctx.offset), depth + 1, weight * fr, sampler);
                }
                if let Some((t, ft, scale)) = t {
                    let w = weight * ft * tint.max_element();
                    if w > MIN_BRANCH_WEIGHT {
                        l += tint
                            * (ft * scale)
                            * recurse(hit.spawn(t, ctx.offset), depth + 1, w, sampler);
                    }
                }
            }
        }
    }
    l
}
