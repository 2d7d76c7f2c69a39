//! The GGX (Trowbridge–Reitz) microfacet distribution, isotropic, in a local frame whose z axis
//! is the shading normal: the normal distribution D, Smith's height-correlated masking–shadowing
//! G, and sampling of the normals visible from a direction (Heitz 2018) by the spherical-cap
//! construction of Dupuy & Benyoub 2023, which has the same pdf.
//!
//! α is glTF's and Blender's: roughness². (pbrt-v4's `RoughnessToAlpha` takes √roughness
//! instead; Mitsuba's rough BSDFs default to Beckmann: `../shared/notes/facts.md`.)

use std::f32::consts::PI;

use glam::{Vec2, Vec3};

use crate::sampling::sin_cos_turn;

/// Isotropic GGX of width `alpha`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Ggx {
    pub alpha: f32,
}

impl Ggx {
    /// Smallest α: below it D's peak overflows f32 and the lobe is a mirror for every purpose.
    pub const MIN_ALPHA: f32 = 1e-4;

    /// The distribution of a glTF / Blender `roughness` (α = roughness², at least
    /// [`Ggx::MIN_ALPHA`]).
    pub fn from_roughness(roughness: f32) -> Self {
        Ggx {
            alpha: (roughness * roughness).max(Self::MIN_ALPHA),
        }
    }

    /// D(m): the density of microfacet normals `m` (unit, local) per solid angle, projected:
    /// ∫ D(m) cos θ_m dω = 1.
    #[inline]
    pub fn d(&self, m: Vec3) -> f32 {
        if m.z <= 0.0 {
            return 0.0;
        }
        let a2 = self.alpha * self.alpha;
        // cos²θ (α² − 1) + 1 written as sin²θ + α² cos²θ: the textbook form rounds α² − 1
        // to −1 below α ≈ 2.4e-4, and D at the peak to infinity.
        let k = (m.x * m.x + m.y * m.y) + a2 * (m.z * m.z);
        a2 / (PI * k * k)
    }

    /// Smith's Λ(w) for the unit local direction `w`.
    #[inline]
    pub fn lambda(&self, w: Vec3) -> f32 {
        let c2 = w.z * w.z;
        if c2 <= 0.0 {
            return f32::INFINITY;
        }
        let tan2 = ((1.0 - c2) / c2).max(0.0);
        0.5 * ((1.0 + self.alpha * self.alpha * tan2).sqrt() - 1.0)
    }

    /// G1(w): the fraction of the microsurface visible from `w`.
    #[inline]
    pub fn g1(&self, w: Vec3) -> f32 {
        1.0 / (1.0 + self.lambda(w))
    }

    /// G2(wo, wi), height-correlated (Heitz 2014): the fraction visible from both.
    #[inline]
    pub fn g2(&self, wo: Vec3, wi: Vec3) -> f32 {
        1.0 / (1.0 + self.lambda(wo) + self.lambda(wi))
    }

    /// The density of the normals visible from `wo` (`wo.z > 0`), per solid angle of `m`:
    /// D_wo(m) = G1(wo) max(0, wo·m) D(m) / cos θ_o. It integrates to 1 over the sphere, and
    /// is the pdf of [`Ggx::sample_visible`].
    #[inline]
    pub fn pdf_visible(&self, wo: Vec3, m: Vec3) -> f32 {
        if wo.z <= 0.0 {
            return 0.0;
        }
        self.g1(wo) * wo.dot(m).max(0.0) * self.d(m) / wo.z
    }

    /// A normal `m` visible from `wo` (`wo.z > 0`), with density [`Ggx::pdf_visible`], from
    /// the uniform `u`: the direction is stretched to the unit-roughness configuration, a point
    /// is drawn on the spherical cap it sees there (Dupuy & Benyoub 2023), and the resulting
    /// normal is stretched back.
    #[inline]
    pub fn sample_visible(&self, wo: Vec3, u: Vec2) -> Vec3 {
        let a = self.alpha;
        let w = Vec3::new(wo.x * a, wo.y * a, wo.z).normalize();
        let z = (1.0 - u.y) * (1.0 + w.z) - w.z;
        let r = (1.0 - z * z).max(0.0).sqrt();
        let (s, c) = sin_cos_turn(u.x);
        let h = Vec3::new(r * c, r * s, z) + w;
        Vec3::new(h.x * a, h.y * a, h.z.max(0.0))
            .try_normalize()
            .unwrap_or(Vec3::Z)
    }
}

#[cfg(test)]
mod tests {
    /// At the narrowest lobe (glTF roughness 0) D stays finite at its peak, 1/(π α²).
    #[test]
    fn d_is_finite_at_the_narrowest_lobe() {
        let g = Ggx {
            alpha: Ggx::MIN_ALPHA,
        };
        let peak = 1.0 / (PI * Ggx::MIN_ALPHA * Ggx::MIN_ALPHA);
        assert!((g.d(Vec3::Z) - peak).abs() < 1e-4 * peak);
        assert!(g.d(Vec3::new(1e-3, 0.0, 1.0).normalize()).is_finite());
    }

    use super::*;
    use crate::sampling::Sampler;

    /// The unit direction at polar angle `theta`, azimuth `phi`.
    fn dir(theta: f64, phi: f64) -> Vec3 {
        Vec3::new(
            (theta.sin() * phi.cos()) as f32,
            (theta.sin() * phi.sin()) as f32,
            theta.cos() as f32,
        )
    }

    /// ∫ f dω over the sphere by the midpoint rule on an (θ, φ) grid, in f64.
    fn integrate(f: impl Fn(Vec3) -> f32, nt: usize, np: usize) -> f64 {
        let (dt, dp) = (
            std::f64::consts::PI / nt as f64,
            2.0 * std::f64::consts::PI / np as f64,
        );
        let mut sum = 0.0;
        for i in 0..nt {
            let t = (i as f64 + 0.5) * dt;
            let row: f64 = (0..np)
                .map(|j| f(dir(t, (j as f64 + 0.5) * dp)) as f64)
                .sum();
            sum += row * t.sin() * dt * dp;
        }
        sum
    }

    #[test]
    fn d_is_normalised_over_projected_solid_angle() {
        for alpha in [0.05f32, 0.25, 0.5, 1.0] {
            let g = Ggx { alpha };
            // Isotropic: 2π ∫ D(θ) cos θ sin θ dθ over the upper hemisphere, finely in θ.
            let n = 400_000;
            let dt = std::f64::consts::FRAC_PI_2 / n as f64;
            let total: f64 = (0..n)
                .map(|i| {
                    let t = (i as f64 + 0.5) * dt;
                    g.d(dir(t, 0.0)) as f64 * t.cos() * t.sin() * dt
                })
                .sum::<f64>()
                * 2.0
                * std::f64::consts::PI;
            assert!((total - 1.0).abs() < 2e-3, "α {alpha}: {total}");
        }
    }

    /// The visible normals' density integrates to one for every direction: this is the
    /// projected-area identity ∫ G1(wo) max(0, wo·m) D(m) dω = cos θo, which ties G1 to D.
    #[test]
    fn visible_normals_integrate_to_one() {
        for alpha in [0.25f32, 0.5, 1.0] {
            let g = Ggx { alpha };
            for theta_o in [0.0f64, 30.0, 60.0, 85.0] {
                let wo = dir(theta_o.to_radians(), 0.3);
                let total = integrate(|m| g.pdf_visible(wo, m), 1500, 600);
                assert!(
                    (total - 1.0).abs() < 5e-3,
                    "α {alpha}, θo {theta_o}: {total}"
                );
            }
        }
    }

    #[test]
    fn masking_is_one_at_normal_incidence_and_g2_is_below_each_g1() {
        let g = Ggx::from_roughness(0.5);
        assert_eq!(g.alpha, 0.25);
        assert!((g.g1(Vec3::Z) - 1.0).abs() < 1e-6);
        let (a, b) = (dir(1.2, 0.0), dir(0.7, 2.0));
        assert!(g.g2(a, b) <= g.g1(a).min(g.g1(b)));
        assert!(g.g2(a, b) > 0.0);
        assert_eq!(g.g1(Vec3::X), 0.0);
    }

    /// χ² goodness of fit of `sample_visible` against `pdf_visible` on a (cos θ, φ) grid, with
    /// the expected count of each cell integrated from the pdf.
    #[test]
    fn sampling_follows_the_visible_normal_density() {
        let (nt, np, n) = (16usize, 32usize, 400_000usize);
        for (alpha, theta_o) in [(0.1f32, 20.0f64), (0.5, 70.0), (1.0, 45.0)] {
            let g = Ggx { alpha };
            let wo = dir(theta_o.to_radians(), 1.0);
            let mut counts = vec![0f64; nt * np];
            let mut s = Sampler::new(3, 0, 11);
            for _ in 0..n {
                let m = g.sample_visible(wo, s.next_2d());
                assert!(m.z >= 0.0 && (m.length() - 1.0).abs() < 1e-4);
                let i = ((m.z as f64 * nt as f64) as usize).min(nt - 1);
                let phi = (m.y as f64)
                    .atan2(m.x as f64)
                    .rem_euclid(2.0 * std::f64::consts::PI);
                let j = ((phi / (2.0 * std::f64::consts::PI) * np as f64) as usize).min(np - 1);
                counts[i * np + j] += 1.0;
            }
            // Expected counts: the pdf over each cell, in (cos θ, φ), by a midpoint rule, fine in
            // cos θ where a narrow lobe peaks.
            let (kz, kp) = (256, 16);
            let (dz, dp) = (1.0 / nt as f64, 2.0 * std::f64::consts::PI / np as f64);
            let mut chi2 = 0.0;
            let mut cells = 0;
            let mut pooled = (0.0, 0.0);
            for i in 0..nt {
                for j in 0..np {
                    let mut e = 0.0;
                    for a in 0..kz {
                        for b in 0..kp {
                            let z = (i as f64 + (a as f64 + 0.5) / kz as f64) * dz;
                            let phi = (j as f64 + (b as f64 + 0.5) / kp as f64) * dp;
                            e += g.pdf_visible(wo, dir(z.acos(), phi)) as f64;
                        }
                    }
                    e *= dz * dp / (kz * kp) as f64 * n as f64;
                    let o = counts[i * np + j];
                    if e < 5.0 {
                        pooled.0 += e;
                        pooled.1 += o;
                    } else {
                        chi2 += (o - e) * (o - e) / e;
                        cells += 1;
                    }
                }
            }
            if pooled.0 > 0.0 {
                chi2 += (pooled.1 - pooled.0) * (pooled.1 - pooled.0) / pooled.0.max(1.0);
                cells += 1;
            }
            let dof = (cells - 1) as f64;
            let bound = dof + 5.0 * (2.0 * dof).sqrt();
            assert!(
                chi2 < bound,
                "α {alpha}, θo {theta_o}: χ² {chi2:.1} over {dof} dof"
            );
        }
    }
}
