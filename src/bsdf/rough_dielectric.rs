//! A rough interface between two dielectrics (frosted glass): GGX microfacets
//! ([`super::microfacet`]) that each reflect or refract as a smooth interface does, after
//! Walter et al. 2007, "Microfacet Models for Refraction through Rough Surfaces", with the
//! normals visible from `wo` sampled as in Heitz 2018, "Sampling the GGX Distribution of
//! Visible Normals". Single scattering: light that would bounce between microfacets is lost,
//! as in the rough conductor, unless [`RoughDielectric::multiscatter`] puts it back the way
//! Cycles' default "Multiscatter GGX" does (a factor of wo on the whole lobe).
//!
//! # Conventions
//!
//! In the local frame (z = shading normal turned to `wo`'s side, so `wo.z > 0`), with
//! η = n_far / n_wo, the index beyond the surface over the index on `wo`'s side. A direction
//! `wi` with `wi.z > 0` is reflected, with `wi.z < 0` transmitted.
//!
//! Radiance follows the smooth dielectric ([`super::dielectric_branches`], Cycles'
//! convention): light crossing the interface is not scaled by the ratio of the indices
//! squared, so a lossless interface has ∫ f_r cos + ∫ f_t cos = 1 (Mitsuba's radiance mode
//! scales it by 1/η², which gives the same image for closed objects only:
//! `docs/design/thin-glass.md`). With a microfacet `m` on
//! `wo`'s side, `o = wo·m > 0`, `i = wi·m`, `F = F(o)` the exact dielectric Fresnel term and
//! G2 height-correlated Smith masking–shadowing:
//!
//! - reflection, m = (wo + wi)/|wo + wi|:
//!   f_r cos θi = F D G2 / (4 cos θo), pdf = F · D_wo(m) / (4 o);
//! - transmission, Walter's generalised half-vector m ∝ ±(wo + η wi), the sign that puts m on
//!   `wo`'s side, valid when i < 0 (the side test χ⁺ in Walter's G1: wi is behind the facet
//!   that wo sees):
//!   f_t cos θi = tint (1 − F) D G2 o |i| η² / (cos θo (o + η i)²),
//!   pdf = (1 − F) · D_wo(m) · η² |i| / (o + η i)²,
//!   the last factor being the Jacobian dω_m/dω_i of the half-vector map (Walter's eq. 17).
//!   The sample weight f cos / pdf is tint · G2 / G1(wo), as on the reflected branch.
//!
//! f_t is then symmetric in the form f(wo, wi) / n_far² = f(wi, wo) / n_wo², i.e.
//! f(wo, wi) = f(wi, wo) · η² (evaluating f(wi, wo) means a frame on `wi`'s side and index
//! 1/η): Walter's eq. 21 as written, without the radiance-mode division by η².
//!
//! G2 = 1 / (1 + Λ(wo) + Λ(wi)) for both branches, Λ taking |cos θ| (as pbrt-v4 and Mitsuba
//! do; Heitz 2014's exactly height-correlated term for transmission is instead a Beta
//! function of the two Λ). F is the same from either side of a refracting pair; `eval`
//! takes it at the cosine on the rarer side (see there).
//!
//! # No interface
//!
//! Within [`RoughDielectric::INDEX_MATCHED`] of η = 1 there is no interface: every facet
//! refracts light straight on, F vanishes and the transmission lobe collapses to a delta
//! (the generalised half-vector is undefined there). Such a surface passes light straight
//! through with weight `tint`: `sample` returns wi = −wo as a *delta* sample, and `eval`
//! returns zero, as the smooth dielectric at index 1 does.

use glam::{Vec2, Vec3};

use super::fresnel::{fresnel_dielectric, refract};
use super::microfacet::Ggx;
use super::{energy, BsdfSample};

/// A rough interface between two dielectrics. Local frame: z is the shading normal turned to
/// the side `wo` is on, so `wo.z > 0` always; `eta` = index on the far side / index on wo's side
/// (the material's ior when the ray arrives from outside, 1/ior when from inside).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RoughDielectric {
    pub eta: f32,
    /// Multiplies transmitted light only (glTF's transmission colour): reflection off a
    /// dielectric is white.
    pub tint: Vec3,
    pub ggx: Ggx,
    /// Cycles' energy compensation for its GGX glass ([`energy::glass_multiscatter_tinted`]):
    /// `eval`'s value and `sample`'s weight, reflection and transmission alike, are scaled by
    /// a factor of wo alone (1/E(μo, r, η) for a white tint), so that a white interface loses
    /// nothing in a furnace. The pdf is untouched, and the lobe is no longer reciprocal.
    pub multiscatter: bool,
}

impl RoughDielectric {
    /// |η − 1| below this is no interface (see the module documentation): the transmission
    /// Jacobian grows as 1/(η − 1)², and below it the half-vector is mostly rounding.
    pub const INDEX_MATCHED: f32 = 1e-4;

    /// Whether the two media have the same index, so that light passes straight through.
    #[inline]
    pub fn index_matched(&self) -> bool {
        (self.eta - 1.0).abs() < Self::INDEX_MATCHED
    }

    /// The factor on the single-scatter lobe seen from `wo` (1 without multiscatter).
    #[inline]
    pub fn energy_scale(&self, wo: Vec3) -> Vec3 {
        if !self.multiscatter {
            return Vec3::ONE;
        }
        let roughness = self.ggx.alpha.sqrt();
        energy::glass_multiscatter_tinted(wo.z, roughness, self.eta, self.tint)
    }

    /// f(wo, wi)·|cos θi| and the solid-angle pdf of `sample` choosing wi; wi.z > 0 is
    /// reflection, wi.z < 0 transmission. (0, 0) where f is 0.
    #[inline]
    pub fn eval(&self, wo: Vec3, wi: Vec3) -> (Vec3, f32) {
        let (f, pdf) = self.eval_single(wo, wi);
        if self.multiscatter && pdf > 0.0 {
            (f * self.energy_scale(wo), pdf)
        } else {
            (f, pdf)
        }
    }

    /// `eval` of the single-scatter lobe, before any energy compensation.
    #[inline]
    fn eval_single(&self, wo: Vec3, wi: Vec3) -> (Vec3, f32) {
        if wo.z <= 0.0 || wi.z == 0.0 || self.index_matched() {
            return (Vec3::ZERO, 0.0);
        }
        let g = &self.ggx;
        let eta = self.eta;
        if wi.z > 0.0 {
            let Some(m) = (wo + wi).try_normalize() else {
                return (Vec3::ZERO, 0.0);
            };
            let o = wo.dot(m);
            if o <= 0.0 || m.z <= 0.0 {
                return (Vec3::ZERO, 0.0);
            }
            let f = fresnel_dielectric(o, 1.0 / eta);
            let fc = f * g.d(m) * g.g2(wo, wi) / (4.0 * wo.z);
            let pdf = f * g.pdf_visible(wo, m) / (4.0 * o);
            return (Vec3::splat(fc), pdf);
        }
        let Some(m) = half_vector_transmission(wo, wi, eta) else {
            return (Vec3::ZERO, 0.0);
        };
        let (o, i) = (wo.dot(m), wi.dot(m));
        if o <= 0.0 || i >= 0.0 {
            return (Vec3::ZERO, 0.0);
        }
        // Fresnel's reflectance is the same from either side of a refracting pair; taken at
        // the cosine on the rarer side, it never meets total internal reflection by rounding,
        // which would otherwise zero one of f(wo, wi) and f(wi, wo) and not the other for a
        // facet near grazing.
        let f = if eta > 1.0 {
            fresnel_dielectric(o, 1.0 / eta)
        } else {
            fresnel_dielectric(-i, eta)
        };
        if f >= 1.0 {
            return (Vec3::ZERO, 0.0);
        }
        let denom = o + eta * i;
        let denom2 = denom * denom;
        if !(denom2 > 0.0) {
            return (Vec3::ZERO, 0.0);
        }
        let t = 1.0 - f;
        let fc = t * g.d(m) * g.g2(wo, wi) * o * -i * (eta * eta) / (wo.z * denom2);
        let pdf = t * g.pdf_visible(wo, m) * eta * eta * -i / denom2;
        if !(pdf > 0.0) || !pdf.is_finite() {
            return (Vec3::ZERO, 0.0);
        }
        (self.tint * fc, pdf)
    }

    /// u1 picks reflection (u1 < F(wo·m)) or transmission, u the visible normal.
    ///
    /// The pdf is `eval`'s, recomputed from the direction as the rough conductor does (MIS
    /// weighs a sample with both); the weight is f cos / pdf in closed form, G2/G1(wo) for
    /// reflection and tint · G2 / G1(wo) for transmission, F, D and the Jacobian
    /// cancelling. `None` where the sampled direction falls on the wrong side of the
    /// macro-surface (the single-scattering loss).
    #[inline]
    pub fn sample(&self, wo: Vec3, u1: f32, u: Vec2) -> Option<BsdfSample> {
        if wo.z <= 0.0 {
            return None;
        }
        if self.index_matched() {
            return Some(BsdfSample {
                wi: -wo,
                weight: self.tint,
                pdf: 1.0,
                delta: true,
                eta: 1.0,
            });
        }
        let g = &self.ggx;
        let m = g.sample_visible(wo, u);
        let o = wo.dot(m);
        if o <= 0.0 {
            return None;
        }
        let f = fresnel_dielectric(o, 1.0 / self.eta);
        let reflected = u1 < f;
        let wi = if reflected {
            m * (2.0 * o) - wo
        } else {
            // Under total internal reflection F = 1, so this branch is not taken.
            refract(-wo, m, 1.0 / self.eta)?
        };
        if (wi.z > 0.0) != reflected || wi.z == 0.0 {
            return None;
        }
        let (_, pdf) = self.eval_single(wo, wi);
        if !(pdf > 0.0) {
            return None;
        }
        let ratio = g.g2(wo, wi) / g.g1(wo);
        let (weight, eta) = if reflected {
            (Vec3::splat(ratio), 1.0)
        } else {
            (self.tint * ratio, self.eta)
        };
        let weight = weight * self.energy_scale(wo);
        Some(BsdfSample {
            wi,
            weight,
            pdf,
            delta: false,
            eta,
        })
    }
}

/// Walter's generalised half-vector of a transmitted pair, ∝ ±(wo + η wi), turned to the side
/// of the macro-normal (microfacets face up). `None` if degenerate.
#[inline]
fn half_vector_transmission(wo: Vec3, wi: Vec3, eta: f32) -> Option<Vec3> {
    let m = (wo + wi * eta).try_normalize()?;
    let m = if m.z < 0.0 { -m } else { m };
    (m.z > 0.0).then_some(m)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sampling::Sampler;

    fn dir(theta_deg: f32, phi: f32) -> Vec3 {
        let t = theta_deg.to_radians();
        Vec3::new(t.sin() * phi.cos(), t.sin() * phi.sin(), t.cos())
    }

    fn glass(eta: f32, alpha: f32) -> RoughDielectric {
        RoughDielectric {
            eta,
            tint: Vec3::ONE,
            ggx: Ggx { alpha },
            multiscatter: false,
        }
    }

    /// The generalised half-vector of a refracted pair is the microfacet it was refracted
    /// through, entering and leaving.
    #[test]
    fn half_vector_recovers_the_refracting_facet() {
        for eta in [1.5f32, 1.0 / 1.5, 2.4, 1.0 / 1.33] {
            for (t, p) in [(0.0, 0.0), (20.0, 1.0), (35.0, 2.5)] {
                let m = dir(t, p);
                let wo = dir(25.0, 0.4);
                let Some(wi) = refract(-wo, m, 1.0 / eta) else {
                    continue;
                };
                let h = half_vector_transmission(wo, wi, eta).unwrap();
                assert!((h - m).length() < 1e-5, "η {eta}: {h} vs {m}");
                assert!(wo.dot(h) > 0.0 && wi.dot(h) < 0.0);
            }
        }
    }

    /// The sampled weight in closed form is eval's f·cos over eval's pdf.
    #[test]
    fn closed_form_weight_is_eval_over_pdf() {
        let mut s = Sampler::new(1, 0, 5);
        for eta in [1.5f32, 1.0 / 1.5] {
            let mut b = glass(eta, 0.3);
            b.tint = Vec3::new(0.9, 0.5, 0.2);
            let wo = dir(40.0, 0.3);
            let mut n = [0usize; 2];
            for _ in 0..2000 {
                let Some(x) = b.sample(wo, s.next_f32(), s.next_2d()) else {
                    continue;
                };
                n[(x.wi.z < 0.0) as usize] += 1;
                let (fc, pdf) = b.eval(wo, x.wi);
                assert!((x.pdf - pdf).abs() <= 1e-6 * pdf);
                let w = fc / pdf;
                assert!((x.weight - w).abs().max_element() < 1e-5 * w.max_element());
                assert_eq!(x.eta, if x.wi.z > 0.0 { 1.0 } else { eta });
            }
            assert!(n[0] > 50 && n[1] > 500, "{n:?}");
        }
    }

    #[test]
    fn index_one_passes_straight_through() {
        let mut b = glass(1.0, 0.5);
        b.tint = Vec3::new(0.9, 0.5, 0.2);
        let wo = dir(50.0, 1.0);
        let s = b.sample(wo, 0.01, Vec2::new(0.3, 0.7)).unwrap();
        assert!(s.delta && s.wi == -wo && s.weight == b.tint && s.eta == 1.0);
        assert_eq!(b.eval(wo, -wo), (Vec3::ZERO, 0.0));
        assert_eq!(b.eval(wo, dir(30.0, 2.0)), (Vec3::ZERO, 0.0));
        // Just outside the threshold the lobe is a narrow but finite one.
        let b = glass(1.0 + 2.0 * RoughDielectric::INDEX_MATCHED, 0.5);
        let s = b.sample(wo, 0.5, Vec2::new(0.3, 0.7)).unwrap();
        assert!(!s.delta && s.wi.z < 0.0 && s.pdf.is_finite() && s.weight.is_finite());
        assert!((s.wi + wo).length() < 1e-2);
    }

    /// Past the critical angle from inside, a nearly smooth interface reflects everything.
    #[test]
    fn total_internal_reflection() {
        let b = glass(1.0 / 1.5, Ggx::MIN_ALPHA);
        let wo = dir(60.0, 0.2);
        let mut s = Sampler::new(2, 0, 9);
        for _ in 0..1000 {
            let x = b.sample(wo, s.next_f32(), s.next_2d()).unwrap();
            assert!(x.wi.z > 0.0 && x.eta == 1.0);
        }
        // Only the far tail of the distribution still has facets steep enough to refract.
        let (fc, pdf) = b.eval(wo, dir(120.0, 3.3));
        assert!(fc.max_element() < 1e-6 && pdf < 1e-6, "{fc} {pdf}");
    }

    /// No NaN or infinity for grazing `wo` and the extreme widths, in sample or eval.
    #[test]
    fn finite_everywhere() {
        let mut s = Sampler::new(3, 0, 1);
        for alpha in [Ggx::MIN_ALPHA, 0.05, 1.0] {
            for eta in [1.5f32, 1.0 / 1.5, 1.00011, 0.99989] {
                for wz in [1e-4f32, 0.01, 0.5, 1.0] {
                    let b = glass(eta, alpha);
                    let wo = Vec3::new((1.0 - wz * wz).sqrt(), 0.0, wz);
                    for _ in 0..2000 {
                        if let Some(x) = b.sample(wo, s.next_f32(), s.next_2d()) {
                            assert!(
                                x.weight.is_finite() && x.pdf.is_finite() && x.pdf > 0.0,
                                "α {alpha} η {eta} wo.z {wz}: {x:?}"
                            );
                            assert!((x.wi.length() - 1.0).abs() < 1e-4);
                            let (fc, pdf) = b.eval(wo, x.wi);
                            assert!(fc.is_finite() && pdf.is_finite());
                        }
                        let u = s.next_2d();
                        let z = 2.0 * u.x - 1.0;
                        let r = (1.0 - z * z).max(0.0).sqrt();
                        let p = std::f32::consts::TAU * u.y;
                        let wi = Vec3::new(r * p.cos(), r * p.sin(), z);
                        let (fc, pdf) = b.eval(wo, wi);
                        assert!(
                            fc.is_finite() && pdf.is_finite() && fc.min_element() >= 0.0,
                            "α {alpha} η {eta} wo.z {wz} wi {wi}: {fc} {pdf}"
                        );
                    }
                }
            }
        }
    }
}
