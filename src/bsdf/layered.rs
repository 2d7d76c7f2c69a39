//! The Principled BSDF's dielectric half as Cycles builds it (`intern/cycles/kernel/svm/
//! closure.h`, `CLOSURE_BSDF_PRINCIPLED_ID`): a GGX specular layer with the real dielectric
//! Fresnel remapped to F0…1, over a Lambertian base whose weight is what the layer's
//! directional albedo at the view direction leaves (`closure_layering_weight`).
//!
//! This is not glTF's `fresnel_mix` (f = F(v·h)·f_spec + (1 − F(v·h))·f_diffuse per
//! microfacet, no energy compensation): Cycles scales the whole diffuse lobe by one number per
//! shading point, 1 − max over channels of the layer's albedo at wo, and with Multiscatter GGX
//! also brightens the specular lobe by [`energy::dielectric_layer_multiscatter`].
//!
//! **Not reciprocal.** Both the base weight and the multiscatter factor depend on wo alone
//! (Cycles evaluates them once, at the view direction, when it sets the closures up), so
//! f(wo, wi) ≠ f(wi, wo) for the base and for a compensated layer. The single-scatter layer
//! (`multiscatter: false`) over a black base is reciprocal.
//!
//! In the local frame (z = shading normal), with `wo` above the surface; Mitsuba's contract as
//! in [`super::conductor`].

use std::f32::consts::FRAC_1_PI;

use glam::{Vec2, Vec3};

use super::energy;
use super::microfacet::Ggx;
use super::BsdfSample;
use crate::sampling::cosine_local;

/// A dielectric GGX layer of normal reflectance `f0` and index `ior` over a Lambertian base of
/// albedo `base`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Layered {
    /// The diffuse albedo below the layer.
    pub base: Vec3,
    /// The layer's reflectance at normal incidence, specular level and tint included.
    pub f0: Vec3,
    /// The index (n_t/n_i) of the real Fresnel curve that is remapped onto `f0`…1; what Cycles
    /// derives from the specular level (see [`Layered::principled`]). 1: no layer.
    pub ior: f32,
    pub ggx: Ggx,
    /// Cycles' "Multiscatter GGX" (its default) rather than "GGX": energy compensation of the
    /// layer, which also darkens the base accordingly.
    pub multiscatter: bool,
}

/// What [`Layered::split`] reads for one outgoing direction.
#[derive(Clone, Copy)]
struct Split {
    /// The base's weight.
    base: f32,
    /// The probability of sampling the specular lobe.
    specular: f32,
    /// The specular lobe's multiscatter factor (1 without multiscatter).
    scale: Vec3,
}

impl Layered {
    /// The Principled BSDF's dielectric part from glTF / Blender inputs.
    ///
    /// - `base`: base colour (glTF `baseColorFactor` × texture), the diffuse albedo.
    /// - `ior`: glTF `KHR_materials_ior` (default 1.5), Blender's IOR.
    /// - `specular_factor`: glTF `KHR_materials_specular.specularFactor` (default 1), which is
    ///   2 × Blender's Specular IOR Level (default 0.5).
    /// - `specular_color`: glTF `specularColorFactor`, Blender's Specular Tint (default white).
    /// - `roughness`: glTF / Blender roughness (α = roughness²).
    ///
    /// As Cycles does: F0 = F0(ior) × specular_factor, and when that differs from F0(ior) the
    /// Fresnel curve is that of the index with this F0 (inverted for ior < 1); the tint then
    /// multiplies F0 only, so a tinted layer still goes to white at grazing angles.
    pub fn principled(
        base: Vec3,
        ior: f32,
        specular_factor: f32,
        specular_color: Vec3,
        roughness: f32,
        multiscatter: bool,
    ) -> Self {
        let specular_factor = specular_factor.max(0.0);
        let mut f0 = energy::f0_from_ior(ior);
        let mut eta = ior;
        if specular_factor != 1.0 {
            f0 *= specular_factor;
            eta = energy::ior_from_f0(f0);
            if ior < 1.0 {
                eta = 1.0 / eta;
            }
        }
        Layered {
            base,
            f0: (specular_color.max(Vec3::ZERO) * f0).min(Vec3::ONE),
            ior: eta,
            ggx: Ggx::from_roughness(roughness.clamp(0.0, 1.0)),
            multiscatter,
        }
    }

    /// √α, the tables' roughness coordinate.
    #[inline]
    fn roughness(&self) -> f32 {
        self.ggx.alpha.sqrt()
    }

    /// The layer's directional albedo at cos θo = `mu`, as Cycles uses it for layering
    /// ([`energy::dielectric_layer_albedo`]).
    #[inline]
    pub fn layer_albedo(&self, mu: f32) -> Vec3 {
        energy::dielectric_layer_albedo(mu, self.roughness(), self.ior, self.f0, self.multiscatter)
    }

    /// The weight of the base seen from cos θo = `mu`: 1 − the largest channel of the
    /// layer's albedo, clamped to [0, 1].
    #[inline]
    pub fn base_weight(&self, mu: f32) -> f32 {
        self.split(mu).base
    }

    /// The base's weight ([`Layered::base_weight`]), the probability of sampling the specular
    /// lobe and the lobe's multiscatter factor, from cos θo = `mu` and one read of the layer's
    /// albedo ([`energy::dielectric_layer_albedo_and_scale`]). The probability is the lobe's
    /// share of the two lobes' albedos (as Cycles picks closures by their sample weights), so
    /// that each lobe is drawn about as often as it contributes. Without a layer (index 1) it
    /// is 0, as [`Layered::eval`]'s pdf has no specular part then: a layer of factor 0 over a
    /// black base reflects nothing, but under a clear coat its pdf weighs the coat's samples.
    #[inline]
    fn split(&self, mu: f32) -> Split {
        if self.ior == 1.0 {
            return Split {
                base: 1.0,
                specular: 0.0,
                scale: Vec3::ONE,
            };
        }
        let (a, scale) = energy::dielectric_layer_albedo_and_scale(
            mu,
            self.roughness(),
            self.ior,
            self.f0,
            self.multiscatter,
        );
        let w = (1.0 - a.max_element()).clamp(0.0, 1.0);
        let a_s = a.element_sum();
        let a_d = self.base.max(Vec3::ZERO).element_sum() * w;
        let p = if a_s + a_d > 0.0 {
            a_s / (a_s + a_d)
        } else {
            0.5
        };
        Split {
            base: w,
            specular: p,
            scale,
        }
    }

    /// f(wo, wi)·cos θi and the pdf of [`Layered::sample`] choosing `wi` (local, unit): the
    /// mixture of the specular lobe's visible-normal pdf and the cosine pdf.
    #[inline]
    pub fn eval(&self, wo: Vec3, wi: Vec3) -> (Vec3, f32) {
        let (diffuse, specular, pdf) = self.eval_parts(wo, wi);
        (diffuse + specular, pdf)
    }

    /// [`Layered::eval`] with its value split into the diffuse base's part and the specular
    /// layer's (for the light-path passes), and the pdf.
    #[inline]
    pub fn eval_parts(&self, wo: Vec3, wi: Vec3) -> (Vec3, Vec3, f32) {
        if wo.z <= 0.0 || wi.z <= 0.0 {
            return (Vec3::ZERO, Vec3::ZERO, 0.0);
        }
        self.eval_split(wo, wi, self.split(wo.z))
    }

    /// [`Layered::eval_parts`] for `wo`, `wi` above the surface, given [`Layered::split`] at
    /// `wo`.
    #[inline]
    fn eval_split(&self, wo: Vec3, wi: Vec3, split: Split) -> (Vec3, Vec3, f32) {
        let (w, p) = (split.base, split.specular);
        let cos_pdf = wi.z * FRAC_1_PI;
        let diffuse = self.base * (w * cos_pdf);
        let mut specular = Vec3::ZERO;
        let mut pdf = (1.0 - p) * cos_pdf;
        if let Some(m) = (wo + wi).try_normalize() {
            let om = wo.dot(m);
            if om > 0.0 && self.ior != 1.0 {
                let g = &self.ggx;
                let fr = energy::dielectric_layer_fresnel(om, self.ior, self.f0);
                specular = fr * split.scale * (g.d(m) * g.g2(wo, wi) / (4.0 * wo.z));
                pdf += p * g.pdf_visible(wo, m) / (4.0 * om);
            }
        }
        (diffuse, specular, pdf)
    }

    /// A direction from the specular lobe (a reflection about a visible normal drawn from `u`)
    /// when `u1` falls below the specular probability, else from the cosine lobe (`u` warped by
    /// `sampling::cosine_local`). The weight is the whole BSDF over the mixture pdf, both from
    /// [`Layered::eval`], so that sample and eval agree exactly.
    #[inline]
    pub fn sample(&self, wo: Vec3, u1: f32, u: Vec2) -> Option<BsdfSample> {
        if wo.z <= 0.0 {
            return None;
        }
        let split = self.split(wo.z);
        let wi = if u1 < split.specular {
            let m = self.ggx.sample_visible(wo, u);
            m * (2.0 * wo.dot(m)) - wo
        } else {
            cosine_local(u)
        };
        if wi.z <= 0.0 {
            return None;
        }
        let (diffuse, specular, pdf) = self.eval_split(wo, wi, split);
        let f = diffuse + specular;
        if !(pdf > 0.0) {
            return None;
        }
        Some(BsdfSample {
            wi,
            weight: f / pdf,
            pdf,
            delta: false,
            eta: 1.0,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn default_principled_is_the_real_fresnel_of_ior_1_5() {
        let l = Layered::principled(Vec3::splat(0.8), 1.5, 1.0, Vec3::ONE, 0.5, true);
        assert_eq!(l.ior, 1.5);
        assert!((l.f0 - Vec3::splat(0.04)).abs().max_element() < 1e-6);
        // With a white tint and f0 = F0(ior) the remap is the identity.
        for c in [1.0f32, 0.7, 0.3, 0.05] {
            let f = energy::dielectric_layer_fresnel(c, l.ior, l.f0);
            let real = crate::bsdf::fresnel_dielectric(c, 1.0 / 1.5);
            assert!(
                (f - Vec3::splat(real)).abs().max_element() < 1e-5,
                "{c}: {f}"
            );
        }
    }

    #[test]
    fn specular_level_moves_the_index_and_zero_removes_the_layer() {
        // Blender Specular IOR Level 1 (glTF factor 2) doubles F0 and raises the index with it.
        let l = Layered::principled(Vec3::ONE, 1.5, 2.0, Vec3::ONE, 0.3, true);
        assert!((l.f0.x - 0.08).abs() < 1e-6);
        assert!(
            (energy::f0_from_ior(l.ior) - 0.08).abs() < 1e-5,
            "{}",
            l.ior
        );
        let l = Layered::principled(Vec3::ONE, 1.5, 0.0, Vec3::ONE, 0.3, true);
        assert_eq!((l.f0, l.ior), (Vec3::ZERO, 1.0));
        assert_eq!(l.layer_albedo(0.5), Vec3::ZERO);
        assert_eq!(l.base_weight(0.5), 1.0);
    }

    #[test]
    fn sample_weight_is_eval_over_pdf() {
        let l = Layered::principled(Vec3::new(0.8, 0.4, 0.1), 1.5, 1.0, Vec3::ONE, 0.4, true);
        let wo = Vec3::new(0.6, 0.0, 0.8);
        for (u1, u) in [(0.01, Vec2::new(0.3, 0.6)), (0.9, Vec2::new(0.7, 0.2))] {
            let s = l.sample(wo, u1, u).unwrap();
            let (f, pdf) = l.eval(wo, s.wi);
            assert_eq!(pdf, s.pdf);
            assert!((f / pdf - s.weight).abs().max_element() < 1e-6);
        }
    }
}
