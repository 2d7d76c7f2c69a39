//! BSDF evaluation and sampling for the closed set of [`Bsdf`] models.
//!
//! Mitsuba's contract: `sample` returns the direction, the weight f·cos/pdf, the pdf and
//! whether the lobe is a delta. Directions point away from the surface; the frame is the
//! shading normal turned to the side the ray came from.
//!
//! This file dispatches over the models; below it stand the smooth dielectric's two branches
//! (`dielectric`), the local frame at a hit (`frame`), the optics of a smooth interface
//! (`fresnel`: reflection, refraction, Fresnel reflectance) and the GGX microfacet distribution
//! that the rough models are built on (`microfacet`: D, G, visible-normal sampling), with the
//! first of them, the rough metal (`conductor`), and the rough glass (`rough_dielectric`:
//! Walter et al. 2007's microfacet refraction, radiance scaled across the interface as the
//! smooth dielectric does).

pub mod conductor;
mod dielectric;
mod frame;
mod fresnel;
pub mod microfacet;
pub mod rough_dielectric;

pub use dielectric::{dielectric_branches, Branch, Transmission};
pub use frame::{keep_side, Frame};
pub use fresnel::{fresnel_dielectric, reflect, refract};

use glam::Vec3;

use crate::sampling::to_world;
use crate::scene::Bsdf;

/// A sampled scattering direction.
#[derive(Clone, Copy, Debug)]
pub struct BsdfSample {
    pub wi: Vec3,
    /// f·|cos|/pdf (for a delta lobe: the lobe's weight divided by its selection probability).
    pub weight: Vec3,
    /// Solid-angle pdf (1 for delta lobes by convention; only meaningful when not delta).
    pub pdf: f32,
    pub delta: bool,
    /// Relative index of refraction crossed (n_t/n_i), 1 for reflection (Russian roulette
    /// uses it as Mitsuba does).
    pub eta: f32,
}

/// f(wo, wi)·cos for non-delta models, and its pdf; zero for delta models.
#[inline]
pub fn eval(bsdf: &Bsdf, f: &Frame, wi: Vec3) -> (Vec3, f32) {
    match bsdf {
        Bsdf::Diffuse { albedo } => {
            let c = f.cos_above(wi);
            (
                *albedo * (c * std::f32::consts::FRAC_1_PI),
                c * std::f32::consts::FRAC_1_PI,
            )
        }
        Bsdf::Mirror { .. } | Bsdf::Dielectric { .. } => (Vec3::ZERO, 0.0),
    }
}

/// Samples a direction. `u1` picks between reflection and refraction for dielectrics;
/// `cosine` is the direction a diffuse lobe takes, cosine-weighted about +z
/// (`sampling::cosine_local`, which callers may compute before the hit is known).
///
/// Always inlined into the integrators (one call site each): out of line, the `Option` of a
/// 40-byte sample went through memory on every bounce.
#[inline(always)]
pub fn sample(bsdf: &Bsdf, f: &Frame, u1: f32, cosine: Vec3) -> Option<BsdfSample> {
    match bsdf {
        Bsdf::Diffuse { albedo } => {
            let wi = to_world(f.ns, cosine);
            let c = f.cos_above(wi);
            if c <= 0.0 {
                return None;
            }
            Some(BsdfSample {
                wi,
                weight: *albedo,
                pdf: c * std::f32::consts::FRAC_1_PI,
                delta: false,
                eta: 1.0,
            })
        }
        Bsdf::Mirror { color } => Some(BsdfSample {
            wi: keep_side(reflect(-f.wo, f.ns), f.ng, true),
            weight: *color,
            pdf: 1.0,
            delta: true,
            eta: 1.0,
        }),
        Bsdf::Dielectric { ior, tint } => {
            let ((r, fr), t) = dielectric_branches(f, *ior);
            match t {
                Some((t, _, scale)) if u1 >= fr => Some(BsdfSample {
                    wi: t,
                    weight: *tint * scale,
                    pdf: 1.0,
                    delta: true,
                    eta: 1.0 / scale.sqrt(),
                }),
                _ => Some(BsdfSample {
                    wi: r,
                    weight: Vec3::ONE,
                    pdf: 1.0,
                    delta: true,
                    eta: 1.0,
                }),
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use glam::Vec2;

    #[test]
    fn diffuse_weight_is_the_albedo_and_eval_matches_the_pdf() {
        let b = Bsdf::Diffuse {
            albedo: Vec3::splat(0.5),
        };
        let f = Frame {
            wo: Vec3::Y,
            ns: Vec3::Y,
            ng: Vec3::Y,
            front: true,
        };
        let s = sample(
            &b,
            &f,
            0.3,
            crate::sampling::cosine_local(Vec2::new(0.2, 0.7)),
        )
        .unwrap();
        assert!((s.weight - Vec3::splat(0.5)).length() < 1e-6);
        let (fc, pdf) = eval(&b, &f, s.wi);
        assert!((fc / pdf - s.weight).length() < 1e-4);
        assert_eq!(eval(&b, &f, -Vec3::Y).0, Vec3::ZERO);
    }
}
