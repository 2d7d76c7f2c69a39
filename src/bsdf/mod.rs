//! BSDF evaluation and sampling for the closed set of [`Bsdf`] models.
//!
//! Mitsuba's contract: `sample` returns the direction, the weight f·cos/pdf, the pdf and
//! whether the lobe is a delta. Directions point away from the surface; the frame is the
//! shading normal turned to the side the ray came from.
//!
//! This file dispatches over the models; below it stand the smooth dielectric's two branches
//! (`dielectric`), the local frame at a hit (`frame`), the optics of a smooth interface
//! (`fresnel`: reflection, refraction, Fresnel reflectance) and the GGX microfacet distribution
//! that the rough models are built on (`microfacet`: D, G, visible-normal sampling), and the
//! rough models built on it: the rough metal (`conductor`), the rough glass
//! (`rough_dielectric`: Walter et al. 2007's microfacet refraction, radiance scaled across the
//! interface as the smooth dielectric does) and the Principled BSDF's dielectric specular
//! layer over a diffuse base (`layered`), with Cycles' Multiscatter GGX compensation tables
//! (`energy`).

pub mod conductor;
mod dielectric;
pub mod energy;
mod frame;
mod fresnel;
pub mod layered;
pub mod microfacet;
pub mod rough_dielectric;

pub use dielectric::{dielectric_branches, Branch, Transmission};
pub use frame::{keep_side, valid_normal, Frame};
pub use fresnel::{fresnel_dielectric, reflect, refract};

use glam::{Vec2, Vec3};

use crate::sampling::to_world;
use crate::scene::{Bsdf, Coat, GgxMode, RoughGlass, SMOOTH_ROUGHNESS};
use conductor::RoughConductor;
use layered::Layered;
use microfacet::Ggx;
use rough_dielectric::RoughDielectric;

/// A sampled scattering direction.
#[derive(Clone, Copy, Debug)]
pub struct BsdfSample {
    pub wi: Vec3,
    /// f·|cos|/pdf (for a delta lobe: the lobe's weight divided by its selection probability).
    pub weight: Vec3,
    /// Solid-angle pdf (1 for delta lobes by convention; only meaningful when not delta).
    pub pdf: f32,
    pub delta: bool,
    /// Relative index of refraction crossed (n_t/n_i), 1 for reflection (Mitsuba's
    /// `BSDFSample3f::eta`). Radiance is not scaled by it (`docs/design/thin-glass.md`).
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
        _ => rough_eval(bsdf, f, wi),
    }
}

/// [`eval`] of the rough models, out of line: inlined, their code made the smooth scenes'
/// render loop 11 % slower (`farm-bench` on the emissive room, 256², 64 spp), which never
/// runs it.
#[inline(never)]
fn rough_eval(bsdf: &Bsdf, f: &Frame, wi: Vec3) -> (Vec3, f32) {
    let tb = f.basis();
    let (wo, wl) = (f.to_local(tb, f.wo), f.to_local(tb, wi));
    if !f.same_side(wi, wl.z > 0.0) {
        return (Vec3::ZERO, 0.0);
    }
    Rough::at(bsdf, f, tb, wo).eval(wo, wl)
}

/// [`sample`] of the rough models, out of line as [`rough_eval`].
#[inline(never)]
fn rough_sample(bsdf: &Bsdf, f: &Frame, u1: f32, u2: Vec2) -> Option<BsdfSample> {
    let tb = f.basis();
    let wo = f.to_local(tb, f.wo);
    let s = Rough::at(bsdf, f, tb, wo).sample(wo, u1, u2)?;
    let wi = f.to_world(tb, s.wi);
    f.same_side(wi, s.wi.z > 0.0)
        .then_some(BsdfSample { wi, ..s })
}

/// A rough model at a hit, in the local frame: its base lobe and, if any, its clear coat.
struct Rough {
    base: Lobe,
    coat: Option<CoatLobe>,
}

/// The base lobe of a rough model.
enum Lobe {
    /// The metal, the factor that multiplies it (Cycles' multiscatter, or 1) and whether that
    /// factor is the multiscatter one.
    Conductor(RoughConductor, Vec3, bool),
    Dielectric(RoughDielectric),
    Layered(Layered),
}

/// A clear coat: a dielectric layer of index 1.5 over a black base (so [`Layered`] is its
/// specular lobe alone), of coverage `weight`. The base below sees `below` = 1 − weight × the
/// coat's albedo at wo (Cycles' `closure_layering_weight`), and is sampled with probability
/// 1 − `p_coat`. A coat with its own normal (`Frame::nc`) works in that normal's frame,
/// `frame` = its (t, b, n) in the base's local frame.
///
/// The coat is always energy-compensated, whatever `--ggx` says: Cycles' Principled sets its
/// coat up with `bsdf_microfacet_setup_fresnel_dielectric`, which applies the multiscatter
/// factor unconditionally, also when the distribution is "GGX".
struct CoatLobe {
    layer: Layered,
    weight: f32,
    below: f32,
    p_coat: f32,
    frame: Option<[Vec3; 3]>,
}

impl CoatLobe {
    #[inline]
    fn new(c: Coat, wo: Vec3, frame: Option<[Vec3; 3]>) -> CoatLobe {
        let mu = to_frame(frame, wo).z;
        let layer = Layered::principled(
            Vec3::ZERO,
            1.5,
            1.0,
            Vec3::ONE,
            c.roughness.max(SMOOTH_ROUGHNESS),
            true,
        );
        let weight = c.weight.clamp(0.0, 1.0);
        let e = weight * layer.layer_albedo(mu).max_element();
        let below = (1.0 - e).clamp(0.0, 1.0);
        // The coat's share of the energy, against a base assumed to reflect half of what
        // reaches it: MIS keeps any split unbiased, this one draws each about as often as it
        // contributes.
        let p_coat = if e > 0.0 { e / (e + 0.5 * below) } else { 0.0 };
        CoatLobe {
            layer,
            weight,
            below,
            p_coat,
            frame,
        }
    }

    #[inline]
    fn eval(&self, wo: Vec3, wi: Vec3) -> (Vec3, f32) {
        let to = |w| to_frame(self.frame, w);
        self.layer.eval(to(wo), to(wi))
    }

    #[inline]
    fn sample(&self, wo: Vec3, u1: f32, u2: Vec2) -> Option<BsdfSample> {
        let s = self.layer.sample(to_frame(self.frame, wo), u1, u2)?;
        Some(match self.frame {
            None => s,
            Some([t, b, n]) => BsdfSample {
                wi: t * s.wi.x + b * s.wi.y + n * s.wi.z,
                ..s
            },
        })
    }
}

/// `w` in `frame` (rows t, b, n), or `w` itself without one.
#[inline]
fn to_frame(frame: Option<[Vec3; 3]>, w: Vec3) -> Vec3 {
    match frame {
        None => w,
        Some([t, b, n]) => Vec3::new(w.dot(t), w.dot(b), w.dot(n)),
    }
}

impl Rough {
    /// The rough model `bsdf` seen from the local direction `wo`.
    #[inline]
    fn at(bsdf: &Bsdf, f: &Frame, tb: (Vec3, Vec3), wo: Vec3) -> Rough {
        let (base, coat) = match *bsdf {
            Bsdf::Conductor(c) => {
                let scale = match c.ggx {
                    GgxMode::Multiscatter => {
                        energy::conductor_multiscatter(wo.z, c.roughness, c.f0)
                    }
                    GgxMode::Single => Vec3::ONE,
                };
                let lobe = RoughConductor {
                    f0: c.f0,
                    ggx: Ggx::from_roughness(c.roughness),
                };
                (
                    Lobe::Conductor(lobe, scale, c.ggx == GgxMode::Multiscatter),
                    c.coat,
                )
            }
            Bsdf::RoughDielectric(RoughGlass {
                ior,
                tint,
                roughness,
                ggx,
            }) => (
                Lobe::Dielectric(RoughDielectric {
                    eta: if f.front { ior } else { 1.0 / ior },
                    tint,
                    ggx: Ggx::from_roughness(roughness),
                    multiscatter: ggx == GgxMode::Multiscatter,
                }),
                Coat::NONE,
            ),
            Bsdf::Layered(p) => (
                Lobe::Layered(Layered::principled(
                    p.base,
                    p.ior,
                    p.specular,
                    p.specular_color,
                    p.roughness,
                    p.ggx == GgxMode::Multiscatter,
                )),
                p.coat,
            ),
            Bsdf::Diffuse { .. } | Bsdf::Mirror { .. } | Bsdf::Dielectric { .. } => {
                unreachable!("not a rough model")
            }
        };
        let coat = coat.is_some().then(|| {
            let frame = (f.nc != f.ns).then(|| {
                let n = f.to_local(tb, f.nc);
                let (t, b) = crate::sampling::basis(n);
                [t, b, n]
            });
            CoatLobe::new(coat, wo, frame)
        });
        Rough { base, coat }
    }

    #[inline]
    fn eval(&self, wo: Vec3, wi: Vec3) -> (Vec3, f32) {
        let (fb, pb) = self.base.eval(wo, wi);
        match &self.coat {
            None => (fb, pb),
            Some(c) => {
                let (fc, pc) = c.eval(wo, wi);
                (
                    fc * c.weight + fb * c.below,
                    c.p_coat * pc + (1.0 - c.p_coat) * pb,
                )
            }
        }
    }

    #[inline]
    fn sample(&self, wo: Vec3, u1: f32, u2: Vec2) -> Option<BsdfSample> {
        let Some(c) = &self.coat else {
            return self.base.sample(wo, u1, u2);
        };
        // `u1` picks the coat or the base, and is stretched back to [0, 1) for the base's
        // own choice between its lobes.
        let s = if u1 < c.p_coat {
            c.sample(wo, u1 / c.p_coat, u2)
        } else {
            let u = ((u1 - c.p_coat) / (1.0 - c.p_coat)).min(1.0 - f32::EPSILON);
            self.base.sample(wo, u, u2)
        }?;
        let (f, pdf) = self.eval(wo, s.wi);
        (pdf > 0.0).then(|| BsdfSample {
            weight: f / pdf,
            pdf,
            ..s
        })
    }
}

impl Lobe {
    #[inline]
    fn eval(&self, wo: Vec3, wi: Vec3) -> (Vec3, f32) {
        match self {
            Lobe::Conductor(c, k, _) => {
                let (f, pdf) = c.eval(wo, wi);
                (f * *k, pdf)
            }
            Lobe::Dielectric(d) => d.eval(wo, wi),
            Lobe::Layered(l) => l.eval(wo, wi),
        }
    }

    #[inline]
    fn sample(&self, wo: Vec3, u1: f32, u2: Vec2) -> Option<BsdfSample> {
        match self {
            Lobe::Conductor(c, k, _) => c.sample(wo, u2).map(|s| BsdfSample {
                weight: s.weight * *k,
                ..s
            }),
            Lobe::Dielectric(d) => d.sample(wo, u1, u2),
            Lobe::Layered(l) => l.sample(wo, u1, u2),
        }
    }
}

/// Samples a direction. `u1` picks between lobes (reflection or refraction for dielectrics);
/// `u2` draws the direction of a rough lobe; `cosine` is the direction a diffuse lobe takes,
/// cosine-weighted about +z (`sampling::cosine_local(u2)`, which callers may compute before
/// the hit is known).
///
/// Always inlined into the integrators (one call site each): out of line, the `Option` of a
/// 40-byte sample went through memory on every bounce.
#[inline(always)]
pub fn sample(bsdf: &Bsdf, f: &Frame, u1: f32, u2: Vec2, cosine: Vec3) -> Option<BsdfSample> {
    match bsdf {
        Bsdf::Conductor(..) | Bsdf::RoughDielectric(..) | Bsdf::Layered(..) => {
            rough_sample(bsdf, f, u1, u2)
        }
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
                Some((t, _)) if u1 >= fr => Some(BsdfSample {
                    wi: t,
                    weight: *tint,
                    pdf: 1.0,
                    delta: true,
                    eta: if f.front { *ior } else { 1.0 / *ior },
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

/// The lobes the light-path passes tell apart, as Cycles labels its closures: indices into
/// the arrays of [`eval_lobes`], [`lobe_colors`] and [`sample_lobes`].
pub const DIFFUSE: usize = 0;
pub const GLOSSY: usize = 1;
pub const TRANSMISSION: usize = 2;

/// [`eval`]'s value split by lobe (diffuse, glossy, transmission); the three sum to it.
pub fn eval_lobes(bsdf: &Bsdf, f: &Frame, wi: Vec3) -> [Vec3; 3] {
    match bsdf {
        Bsdf::Diffuse { .. } => [eval(bsdf, f, wi).0, Vec3::ZERO, Vec3::ZERO],
        Bsdf::Mirror { .. } | Bsdf::Dielectric { .. } => [Vec3::ZERO; 3],
        _ => {
            let tb = f.basis();
            let (wo, wl) = (f.to_local(tb, f.wo), f.to_local(tb, wi));
            if !f.same_side(wi, wl.z > 0.0) {
                return [Vec3::ZERO; 3];
            }
            Rough::at(bsdf, f, tb, wo).eval_lobes(wo, wl)
        }
    }
}

/// The share of each lobe in light arriving along a sampled direction, per channel: Cycles'
/// `bsdf_eval_pass_*_weight`, the ratio of each lobe's value to the whole at that direction.
/// A delta sample belongs wholly to the glossy lobe if it reflects, to transmission if not.
pub fn sample_lobes(bsdf: &Bsdf, f: &Frame, wi: Vec3, delta: bool) -> [Vec3; 3] {
    if delta {
        let mut w = [Vec3::ZERO; 3];
        let reflected = wi.dot(f.ng) * f.wo.dot(f.ng) > 0.0;
        w[if reflected { GLOSSY } else { TRANSMISSION }] = Vec3::ONE;
        return w;
    }
    lobe_shares(eval_lobes(bsdf, f, wi))
}

/// Each part's share of their sum, per channel (0 where the sum is 0).
pub fn lobe_shares(parts: [Vec3; 3]) -> [Vec3; 3] {
    let sum = parts[0] + parts[1] + parts[2];
    let share = |p: Vec3| {
        Vec3::select(
            sum.cmpgt(Vec3::ZERO),
            p / sum.max(Vec3::splat(f32::MIN_POSITIVE)),
            Vec3::ZERO,
        )
    };
    parts.map(share)
}

/// The colour of each lobe seen from `f.wo` (diffuse, glossy, transmission), as Cycles writes
/// its colour passes: the closures' weights times `bsdf_albedo`'s estimate of their albedo
/// (a microfacet lobe's Fresnel averaged over its visible normals, with the darkening of its
/// multiscatter compensation), the layers below a coat or a specular layer weighted by what
/// it leaves them.
pub fn lobe_colors(bsdf: &Bsdf, f: &Frame) -> [Vec3; 3] {
    match *bsdf {
        Bsdf::Diffuse { albedo } => [albedo, Vec3::ZERO, Vec3::ZERO],
        Bsdf::Mirror { color } => [Vec3::ZERO, color, Vec3::ZERO],
        Bsdf::Dielectric { ior, tint } => {
            let mu = f.wo.dot(f.ns).clamp(0.0, 1.0);
            let fr = fresnel_dielectric(mu, if f.front { 1.0 / ior } else { ior });
            [Vec3::ZERO, Vec3::splat(fr), tint * (1.0 - fr)]
        }
        _ => {
            let tb = f.basis();
            let wo = f.to_local(tb, f.wo);
            Rough::at(bsdf, f, tb, wo).colors(wo)
        }
    }
}

impl Rough {
    fn eval_lobes(&self, wo: Vec3, wi: Vec3) -> [Vec3; 3] {
        let mut l = self.base.eval_lobes(wo, wi);
        if let Some(c) = &self.coat {
            l = l.map(|v| v * c.below);
            l[GLOSSY] += c.eval(wo, wi).0 * c.weight;
        }
        l
    }

    fn colors(&self, wo: Vec3) -> [Vec3; 3] {
        let mut l = self.base.colors(wo);
        if let Some(c) = &self.coat {
            l = l.map(|v| v * c.below);
            l[GLOSSY] += c.layer.layer_albedo(to_frame(c.frame, wo).z.max(0.0)) * c.weight;
        }
        l
    }
}

impl Lobe {
    fn eval_lobes(&self, wo: Vec3, wi: Vec3) -> [Vec3; 3] {
        let mut l = [Vec3::ZERO; 3];
        match self {
            Lobe::Conductor(..) => l[GLOSSY] = self.eval(wo, wi).0,
            Lobe::Dielectric(_) => {
                l[if wi.z > 0.0 { GLOSSY } else { TRANSMISSION }] = self.eval(wo, wi).0
            }
            Lobe::Layered(layer) => {
                let (d, s, _) = layer.eval_parts(wo, wi);
                (l[DIFFUSE], l[GLOSSY]) = (d, s);
            }
        }
        l
    }

    fn colors(&self, wo: Vec3) -> [Vec3; 3] {
        let mu = wo.z.max(0.0);
        match self {
            Lobe::Conductor(c, k, multiscatter) => {
                let r = c.ggx.alpha.sqrt();
                let a = c.f0 + (Vec3::ONE - c.f0) * energy::schlick_s(mu, r);
                let darkening = if *multiscatter {
                    *k * energy::ggx_albedo(mu, r).max(1e-4)
                } else {
                    Vec3::ONE
                };
                [Vec3::ZERO, a * darkening, Vec3::ZERO]
            }
            Lobe::Dielectric(d) => {
                let r = d.ggx.alpha.sqrt();
                let fr = if d.eta > 1.0 {
                    let f0 = energy::f0_from_ior(d.eta);
                    f0 + (1.0 - f0) * energy::dielectric_layer_s(mu, r, d.eta)
                } else {
                    fresnel_dielectric(mu, 1.0 / d.eta)
                };
                let darkening = if d.multiscatter && d.tint != Vec3::ONE {
                    d.energy_scale(wo) * energy::glass_albedo(mu, r, d.eta).max(1e-4)
                } else {
                    Vec3::ONE
                };
                [Vec3::ZERO, darkening * fr, darkening * d.tint * (1.0 - fr)]
            }
            Lobe::Layered(l) => [l.base * l.base_weight(mu), l.layer_albedo(mu), Vec3::ZERO],
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn diffuse_weight_is_the_albedo_and_eval_matches_the_pdf() {
        let b = Bsdf::Diffuse {
            albedo: Vec3::splat(0.5),
        };
        let f = Frame::new(Vec3::Y, Vec3::Y, Vec3::Y, true);
        let s = sample(
            &b,
            &f,
            0.3,
            Vec2::new(0.2, 0.7),
            crate::sampling::cosine_local(Vec2::new(0.2, 0.7)),
        )
        .unwrap();
        assert!((s.weight - Vec3::splat(0.5)).length() < 1e-6);
        let (fc, pdf) = eval(&b, &f, s.wi);
        assert!((fc / pdf - s.weight).length() < 1e-4);
        assert_eq!(eval(&b, &f, -Vec3::Y).0, Vec3::ZERO);
    }
}
