//! Whitted ray tracing, physically consistent: direct light at diffuse hits with hard shadows
//! from punctual lights (and one sample of the area lights), delta BSDFs followed recursively
//! with exact Fresnel splitting for glass, no indirect diffuse light.
//!
//! It equals, in expectation, a Mitsuba path tracer that stops at the first diffuse hit after
//! taking its direct light (see `scripts/snell_whitted.py`).

use glam::Vec3;

use arrayvec::ArrayVec;

use super::{first_hit, frame, scatters_from, Context, Features, SampleResult};
use crate::accel::Ray;
use crate::bsdf;
use crate::sampling::Sampler;
use crate::scene::Bsdf;
use crate::simd::Isa;

/// Branches whose weight falls below this are not traced: a glass ball splits every ray in
/// two at each interface, so the tree would otherwise grow as 2^depth.
const MIN_BRANCH_WEIGHT: f32 = 1e-5;

/// One camera sample in a scene with the features `feat` (a constant where the caller knows
/// the scene has none, so that their checks fold away, as in the path loop). (Always inlined,
/// with the whole branch tree: the tree is walked with an explicit stack rather than by
/// recursion, so that it is compiled into each copy of the render loop, see `crate::simd`.)
#[inline(always)]
pub fn sample<I: Isa>(
    ctx: &Context,
    feat: Features,
    ray: Ray,
    sampler: &mut Sampler,
) -> SampleResult {
    let mut res = SampleResult {
        depth: f32::INFINITY,
        ..Default::default()
    };
    let mut stack = Stack::default();
    let root = Branch {
        ray,
        depth: 0,
        weight: 1.0,
        throughput: Vec3::ONE,
        sigma: Vec3::ZERO,
        primary: true,
    };
    // The camera ray's branch is shaded without a trip through the stack: most samples have
    // no other.
    let mut l = shade::<I>(ctx, feat, root, sampler, Some(&mut res), &mut stack);
    // Last in, first out, with the reflected branch pushed last: depth first, reflection
    // before transmission, as a recursion would visit them.
    while let Some(b) = stack.pop() {
        let first = b.primary.then_some(&mut res);
        l += b.throughput * shade::<I>(ctx, feat, b, sampler, first, &mut stack);
    }
    res.radiance = l;
    res
}

/// A branch of the tree to trace: its ray, recursion depth, path weight (for the cut-off) and
/// the colour its radiance is multiplied by.
#[derive(Clone, Copy, Debug)]
struct Branch {
    ray: Ray,
    depth: u32,
    weight: f32,
    throughput: Vec3,
    /// The absorption of the medium the ray travels in (`Material::absorption`).
    sigma: Vec3,
    /// The camera ray, also once it has passed lights' surfaces: it fills the first-hit
    /// layers.
    primary: bool,
}

/// Branches waiting to be traced: a few inline (the tree of a glass ball at the default depth
/// needs at most depth + 1), the rest on the heap, which only deep mirror or total-internal-
/// reflection chains reach. The inline slots are left unwritten until pushed (an array of
/// `Option`s cost every sample their initialisation).
#[derive(Default)]
struct Stack {
    inline: ArrayVec<Branch, 12>,
    spill: Vec<Branch>,
}

impl Stack {
    #[inline(always)]
    fn push(&mut self, b: Branch) {
        if let Err(full) = self.inline.try_push(b) {
            self.spill.push(full.element());
        }
    }

    /// The last pushed branch: the spill holds the newest ones once the inline part is full.
    #[inline(always)]
    fn pop(&mut self) -> Option<Branch> {
        self.spill.pop().or_else(|| self.inline.pop())
    }
}

/// The radiance leaving the first surface along the branch's ray, without what its child
/// branches bring (they are pushed on `stack`, weighted by the branch's throughput).
#[inline(always)]
fn shade<I: Isa>(
    ctx: &Context,
    feat: Features,
    br: Branch,
    sampler: &mut Sampler,
    first: Option<&mut SampleResult>,
    stack: &mut Stack,
) -> Vec3 {
    let Branch {
        ray,
        depth,
        weight,
        throughput,
        sigma,
        primary,
    } = br;
    let Some(mut hit) = ctx.intersect::<I>(feat, &ray) else {
        // The camera ray (the only branch that fills `first`) sees no environment on a
        // transparent film.
        if first.is_some() && ctx.scene.film_transparent {
            return Vec3::ZERO;
        }
        return ctx.scene.environment.radiance(ray.d);
    };
    // Beer–Lambert along the ray: it scales this surface's radiance and every child branch.
    let att = if !feat.media || sigma == Vec3::ZERO {
        Vec3::ONE
    } else {
        (-sigma * hit.t).exp()
    };
    let throughput = throughput * att;
    let m = ctx.material(&hit);
    if ctx.is_light_surface(feat, &hit) {
        // A light's surface (`Alpha::Light`): its emission, and the ray goes on through it.
        stack.push(Branch {
            ray: Ray {
                tmax: ray.tmax - hit.t,
                ..hit.spawn(ray.d, ctx.offset)
            },
            depth,
            weight,
            throughput,
            sigma,
            primary,
        });
        return if hit.front || m.two_sided_emission {
            ctx.scene.emission_at(m, hit.uv) * att
        } else {
            Vec3::ZERO
        };
    }
    let coat_normal = super::normal_mapped(ctx, feat, m, &mut hit, ray.d);
    let b = ctx.bsdf_at(feat, m, hit.uv);
    if let Some(res) = first {
        first_hit(res, &hit, &b);
    }
    // Area emitters emit from their front side, double-sided ones from both (glTF's
    // `doubleSided` lights the back face too; Cycles emits from both sides).
    let mut l = if hit.front || m.two_sided_emission {
        ctx.scene.emission_at(m, hit.uv)
    } else {
        Vec3::ZERO
    };
    if !scatters_from(m, hit.front) {
        return l * att;
    }
    let f = frame(&hit, ray.d, coat_normal);
    match b {
        Bsdf::Diffuse { .. }
        | Bsdf::Conductor(..)
        | Bsdf::RoughDielectric(..)
        | Bsdf::Layered(..) => {
            // ---- direct light: every punctual light exactly, one sample of the area lights.
            // Rough lobes get direct light only: Whitted follows delta lobes alone. ----
            for light in &ctx.scene.lights {
                let Some((ls, _)) = crate::light::sample_punctual(light, hit.p, 0.0) else {
                    continue;
                };
                let (fc, _) = bsdf::eval(&b, &f, ls.wi);
                if fc.max_element() > 0.0 && ctx.visible::<I>(feat, &hit, ls.target, ls.wi) {
                    l += fc * ls.weight;
                }
            }
            if !ctx.area_lights.is_empty() {
                let u = sampler.next_f32();
                if let Some(ls) = ctx
                    .area_lights
                    .sample(ctx.scene, hit.p, u, sampler.next_2d())
                {
                    let (fc, _) = bsdf::eval(&b, &f, ls.wi);
                    if fc.max_element() > 0.0 && ctx.visible::<I>(feat, &hit, ls.target, ls.wi) {
                        l += fc * ls.weight;
                    }
                }
            }
        }
        Bsdf::Mirror { color } => {
            if depth < ctx.max_depth && weight * color.max_element() > MIN_BRANCH_WEIGHT {
                if let Some(s) = bsdf::sample(&b, &f, 0.0, glam::Vec2::ZERO, glam::Vec3::Z) {
                    stack.push(Branch {
                        ray: hit.spawn(s.wi, ctx.offset),
                        depth: depth + 1,
                        weight: weight * color.max_element(),
                        throughput: throughput * color,
                        sigma,
                        primary: false,
                    });
                }
            }
        }
        Bsdf::Dielectric { ior, tint } => {
            if depth < ctx.max_depth {
                // Real glass reflects and refracts: trace both branches, weighted by Fresnel.
                let ((r, fr), t) = bsdf::dielectric_branches(&f, ior);
                if let Some((t, ft)) = t {
                    let w = weight * ft * tint.max_element();
                    if w > MIN_BRANCH_WEIGHT {
                        stack.push(Branch {
                            ray: hit.spawn(t, ctx.offset),
                            depth: depth + 1,
                            weight: w,
                            throughput: throughput * tint * ft,
                            sigma: if feat.media && hit.front {
                                m.absorption
                            } else {
                                Vec3::ZERO
                            },
                            primary: false,
                        });
                    }
                }
                if weight * fr > MIN_BRANCH_WEIGHT {
                    stack.push(Branch {
                        ray: hit.spawn(r, ctx.offset),
                        depth: depth + 1,
                        weight: weight * fr,
                        throughput: throughput * fr,
                        sigma,
                        primary: false,
                    });
                }
            }
        }
    }
    l * att
}
