//! A rough metal: GGX microfacet reflection ([`super::microfacet`]) with Schlick's Fresnel of
//! normal-incidence reflectance F0 (Cycles' F82-tint model with a white tint; glTF's metal with
//! F0 = base colour). Single scattering: the energy lost to inter-reflection between
//! microfacets is not added back.
//!
//! In the local frame (z = shading normal), with `wo` above the surface. Mitsuba's contract:
//! `eval` gives f·cos and the pdf, `sample` the direction, f·cos/pdf, the pdf.

use glam::{Vec2, Vec3};

use super::microfacet::Ggx;
use super::BsdfSample;

/// A GGX conductor of reflectance `f0` at normal incidence.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RoughConductor {
    pub f0: Vec3,
    pub ggx: Ggx,
}

/// Schlick's approximation of the Fresnel reflectance at cos θ = `c` for reflectance `f0`
/// at normal incidence.
#[inline]
pub fn schlick(f0: Vec3, c: f32) -> Vec3 {
    let k = (1.0 - c.clamp(0.0, 1.0)).powi(5);
    f0 + (Vec3::ONE - f0) * k
}

impl RoughConductor {
    /// f(wo, wi)·cos θi and the pdf of [`RoughConductor::sample`] choosing `wi` (local, unit).
    #[inline]
    pub fn eval(&self, wo: Vec3, wi: Vec3) -> (Vec3, f32) {
        if wo.z <= 0.0 || wi.z <= 0.0 {
            return (Vec3::ZERO, 0.0);
        }
        let Some(m) = (wo + wi).try_normalize() else {
            return (Vec3::ZERO, 0.0);
        };
        let om = wo.dot(m);
        if om <= 0.0 {
            return (Vec3::ZERO, 0.0);
        }
        let g = &self.ggx;
        let d = g.d(m);
        let f = schlick(self.f0, om) * (d * g.g2(wo, wi) / (4.0 * wo.z));
        (f, g.pdf_visible(wo, m) / (4.0 * om))
    }

    /// A reflected direction about a visible normal drawn from `u`. The weight f·cos/pdf
    /// reduces to F · G2/G1(wo).
    #[inline]
    pub fn sample(&self, wo: Vec3, u: Vec2) -> Option<BsdfSample> {
        if wo.z <= 0.0 {
            return None;
        }
        let g = &self.ggx;
        let m = g.sample_visible(wo, u);
        let om = wo.dot(m);
        if om <= 0.0 {
            return None;
        }
        let wi = m * (2.0 * om) - wo;
        if wi.z <= 0.0 {
            return None;
        }
        // The pdf of the half-vector `eval` recomputes from (wo, wi), not of `m` itself: on a
        // narrow lobe the two differ by rounding enough to move the pdf by 3e-4, and MIS
        // weighs a sample with both.
        let h = (wo + wi).normalize();
        let pdf = g.pdf_visible(wo, h) / (4.0 * wo.dot(h));
        if !(pdf > 0.0) {
            return None;
        }
        Some(BsdfSample {
            wi,
            weight: schlick(self.f0, om) * (g.g2(wo, wi) / g.g1(wo)),
            pdf,
            delta: false,
            eta: 1.0,
        })
    }
}
