//! BSDF evaluation and sampling for the closed set of [`Bsdf`] models.
//!
//! Mitsuba's contract: `sample` returns the direction, the weight f·cos/pdf, the pdf and
//! whether the lobe is a delta. Directions point away from the surface; the frame is the
//! shading normal turned to the side the ray came from.

use glam::Vec3;

use super::specular::{fresnel_dielectric, reflect, refract};
use crate::sampling::to_world;
use crate::scene::Bsdf;

/// The local geometry a BSDF needs at a hit, with both normals on the incident side.
#[derive(Clone, Copy, Debug)]
pub struct Frame {
    /// Direction towards where the ray came from (−ray.d).
    pub wo: Vec3,
    /// Shading normal on the side of `wo`.
    pub ns: Vec3,
    /// Geometric normal on the side of `wo`.
    pub ng: Vec3,
    /// Whether the ray arrived on the front (outside) of the surface.
    pub front: bool,
}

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

/// Keeps a direction derived from the shading normal on the intended side of the geometric
/// surface (`above` = the side of `ng`): reflecting it across the geometric plane otherwise.
/// Coarse smooth-shaded meshes would else send reflections into the surface.
#[inline]
pub fn keep_side(w: Vec3, ng: Vec3, above: bool) -> Vec3 {
    let c = w.dot(ng);
    if (c > 0.0) == above || c == 0.0 {
        w
    } else {
        (w - ng * (2.0 * c)).normalize()
    }
}

/// A reflected branch: direction and Fresnel weight.
pub type Branch = (Vec3, f32);
/// A transmitted branch: direction, 1 − F, and the radiance scale (n₁/n₂)².
pub type Transmission = (Vec3, f32, f32);

/// The two delta branches of a smooth dielectric: (reflected dir, F) and
/// (transmitted dir, 1 − F, radiance scale) — `None` for transmission under total internal
/// reflection. `ior` is the material's index; the ray is inside when `!front`.
#[inline(always)]
pub fn dielectric_branches(f: &Frame, ior: f32) -> (Branch, Option<Transmission>) {
    // When inside, the normal is already flipped towards the ray (Frame) and the indices swap.
    let (n1, n2) = if f.front { (1.0, ior) } else { (ior, 1.0) };
    let eta = n1 / n2;
    let i = -f.wo;
    let r = keep_side(reflect(i, f.ns), f.ng, true);
    if eta == 1.0 {
        // No interface: straight through, nothing reflected. Taken at face value, a smooth
        // mesh's shading normal facing away from the ray gives cos_i = 0 and so total
        // reflection (measured: pixels 0.45 off behind a 16×8 index-1 sphere).
        return ((r, 0.0), Some((i, 1.0, 1.0)));
    }
    let cos_i = f.wo.dot(f.ns).max(0.0);
    let fr = fresnel_dielectric(cos_i, eta);
    let t = if fr < 1.0 {
        refract(i, f.ns, eta).map(|t| {
            let t = keep_side(t, f.ng, false);
            // Radiance scales by (n₁/n₂)² across the interface (Mitsuba's convention for
            // radiance transport); it cancels for a ray that enters and leaves a closed object.
            (t, 1.0 - fr, eta * eta)
        })
    } else {
        None
    };
    ((r, fr), t)
}

impl Frame {
    /// Cosine of `w` with the shading normal, when `w` is on the incident side of both the
    /// shading and the geometric surface (otherwise 0: no light leaks through the surface).
    #[inline]
    pub fn cos_above(&self, w: Vec3) -> f32 {
        if w.dot(self.ng) <= 0.0 {
            return 0.0;
        }
        w.dot(self.ns).max(0.0)
    }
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

    fn frame(wo: Vec3, front: bool) -> Frame {
        Frame {
            wo,
            ns: Vec3::Y,
            ng: Vec3::Y,
            front,
        }
    }

    #[test]
    fn diffuse_weight_is_the_albedo_and_eval_matches_the_pdf() {
        let b = Bsdf::Diffuse {
            albedo: Vec3::splat(0.5),
        };
        let f = frame(Vec3::Y, true);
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

    #[test]
    fn dielectric_branches_conserve_energy_and_swap_indices_inside() {
        let wo = Vec3::new(0.3, 1.0, 0.0).normalize();
        let ((r, fr), t) = dielectric_branches(&frame(wo, true), 1.5);
        let (t, ft, scale) = t.unwrap();
        assert!((fr + ft - 1.0).abs() < 1e-6);
        assert!(r.y > 0.0 && t.y < 0.0);
        assert!((scale - 1.0 / 2.25).abs() < 1e-6);
        // From inside at a steep angle: total internal reflection.
        let wo = Vec3::new(0.9, 0.2, 0.0).normalize();
        let ((_, fr), t) = dielectric_branches(&frame(wo, false), 1.5);
        assert_eq!(fr, 1.0);
        assert!(t.is_none());
    }

    #[test]
    fn index_one_transmits_straight_through() {
        let wo = Vec3::new(0.4, 0.8, 0.1).normalize();
        let ((_, fr), t) = dielectric_branches(&frame(wo, true), 1.0);
        let (t, _, scale) = t.unwrap();
        assert!(fr < 1e-7);
        assert!((t + wo).length() < 1e-5);
        assert_eq!(scale, 1.0);
    }

    #[test]
    fn keep_side_folds_directions_back_above_the_surface() {
        let w = Vec3::new(1.0, -0.1, 0.0).normalize();
        assert!(keep_side(w, Vec3::Y, true).y > 0.0);
        assert!(keep_side(w, Vec3::Y, false).y < 0.0);
    }
}
