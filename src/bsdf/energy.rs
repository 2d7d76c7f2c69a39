//! Energy compensation for single-scattering GGX, as Cycles' Principled BSDF does it
//! ("Multiscatter GGX", its default distribution), and the directional albedo of the
//! Principled dielectric specular layer that weighs the diffuse base below it.
//!
//! # What Cycles computes (`intern/cycles/kernel/closure/bsdf_microfacet.h`)
//!
//! `microfacet_ggx_preserve_energy` scales the single-scatter lobe by `1 + Fms·(1 − E)/E`,
//! where E = E(r, μo) is the albedo of the white single-scatter GGX lobe at the *view*
//! direction (r = √α, μo = cos θo), E_avg(r) its cosine-weighted average, and
//! `Fms = Fss·E_avg / (1 − Fss·(1 − E_avg))` (Kulla & Conty 2017, with one Fss cancelled since
//! the single-scatter lobe already carries one bounce of Fresnel). Fss is the hemispherical
//! average ∫ 2μ F(μ) dμ of the lobe's Fresnel: `mix(F0, 1, 1/21)` for Schlick (the F82-tint
//! metal with a white tint, `fresnel_f82_Fss`), and for the Principled dielectric layer
//! `mix(F0, 1, s)` with `s = inverse_lerp(F0(η), 1, Fss_dielectric(η))`. Cycles applies the
//! factor in two pieces (`energy_scale = 1/E` inside eval, the rest in the closure weight); the
//! product is what [`multiscatter_factor`] returns. It depends on wo only, so it leaves the
//! sampling pdf alone, and it makes the lobe non-reciprocal.
//!
//! Rough glass gets the same treatment from its own tables, E(r, μ, η) of reflection and
//! transmission together (`ggx_glass_E`, and `ggx_glass_inv_E` for light leaving the denser
//! medium): [`glass_multiscatter`] is 1/E, and [`glass_multiscatter_tinted`] adds the tint's
//! saturation as Cycles does.
//!
//! The tables are Cycles' shape (`intern/cycles/app/cycles_precompute.cpp`): `ggx_E` 32×32 over
//! (r, μ), `ggx_Eavg` 32 over r, and `ggx_gen_schlick_ior_s` 16³ over (r, μ, z) with
//! η = `ior_from_F0(z⁴)`; nodes at i/(n − 1) clamped to ≥ 1e-4 (z ≤ 0.99), read by
//! (bi/tri)linear interpolation with the coordinates clamped to [0, 1] (`lookup_table_read*`).
//! The r = 0 column is the mirror limit (Cycles treats α² below a threshold as a delta).
//!
//! # What snell computes
//!
//! The same tables, integrated with snell's own [`Ggx`] (height-correlated G2, visible-normal
//! sampling) by a deterministic midpoint rule over the sampler's unit square rather than
//! Cycles' 2²³ Sobol samples per cell. They are committed below as constants and
//! `tables_regenerate` recomputes them and compares (`tables_print` writes them). The dielectric
//! Fss is integrated exactly ([`dielectric_fss`]) where Cycles uses Kulla–Conty's fit.

use glam::{Vec2, Vec3};

use super::microfacet::Ggx;
use super::rough_dielectric::RoughDielectric;
use super::{fresnel_dielectric, refract};

/// Resolution of the `ggx_E` (r × μ) and `ggx_Eavg` (r) tables.
pub const E_RES: usize = 32;
/// Resolution of each axis of the 16³ (r × μ × z) dielectric-layer table.
pub const S_RES: usize = 16;
/// Resolution of each axis of the 16³ (r × μ × z) glass tables and the 16² (r × z) averages.
pub const GLASS_RES: usize = 16;

/// Cycles' `BSDF_ROUGHNESS_SQ_THRESH`: at α² below it a microfacet lobe is a mirror.
const SINGULAR_ALPHA2: f32 = 2e-10;

/// Cycles' 1D table read: `x` clamped to [0, 1] spans the nodes 0 … n − 1 linearly.
#[inline]
fn lookup_1d(t: &[f32], x: f32) -> f32 {
    let n = t.len();
    let x = x.clamp(0.0, 1.0) * (n - 1) as f32;
    let i = (x as usize).min(n - 1);
    let j = (i + 1).min(n - 1);
    let f = x - i as f32;
    t[i] * (1.0 - f) + t[j] * f
}

/// Bilinear read of a table stored row-major in `y` (`t[y·nx + x]`), as Cycles lays them out.
#[inline]
fn lookup_2d(t: &[f32], x: f32, y: f32, nx: usize, ny: usize) -> f32 {
    let y = y.clamp(0.0, 1.0) * (ny - 1) as f32;
    let i = (y as usize).min(ny - 1);
    let j = (i + 1).min(ny - 1);
    let f = y - i as f32;
    let a = lookup_1d(&t[i * nx..(i + 1) * nx], x);
    let b = lookup_1d(&t[j * nx..(j + 1) * nx], x);
    a * (1.0 - f) + b * f
}

/// Trilinear read of an n³ table (`t[(z·n + y)·n + x]`).
#[inline]
fn lookup_3d(t: &[f32], x: f32, y: f32, z: f32, n: usize) -> f32 {
    let z = z.clamp(0.0, 1.0) * (n - 1) as f32;
    let i = (z as usize).min(n - 1);
    let j = (i + 1).min(n - 1);
    let f = z - i as f32;
    let a = lookup_2d(&t[i * n * n..(i + 1) * n * n], x, y, n, n);
    let b = lookup_2d(&t[j * n * n..(j + 1) * n * n], x, y, n, n);
    a * (1.0 - f) + b * f
}

/// E(μ, r): the directional albedo of the white single-scatter GGX reflection lobe of
/// roughness `roughness` (√α) seen from cos θo = `mu`. What single scattering keeps; 1 − E is
/// what it loses to inter-reflection between microfacets.
#[inline]
pub fn ggx_albedo(mu: f32, roughness: f32) -> f32 {
    lookup_2d(&GGX_E, roughness, mu, E_RES, E_RES)
}

/// E_avg(r) = ∫₀¹ 2μ E(μ, r) dμ: the albedo under uniform (cosine-weighted) illumination.
#[inline]
pub fn ggx_albedo_avg(roughness: f32) -> f32 {
    lookup_1d(&GGX_E_AVG, roughness)
}

/// The factor Cycles' `microfacet_ggx_preserve_energy` puts on a single-scatter GGX lobe seen
/// from cos θo = `mu`, for a Fresnel whose hemispherical average is `fss`:
/// `1 + Fms·(1 − E)/E`, `Fms = Fss·E_avg/(1 − Fss·(1 − E_avg))`. For `fss` = 1 it is 1/E, which
/// brings the white lobe's albedo to 1; a coloured Fresnel gets the saturation of its
/// repeated bounces.
#[inline]
pub fn multiscatter_factor(mu: f32, roughness: f32, fss: Vec3) -> Vec3 {
    kulla_conty(ggx_albedo(mu, roughness), ggx_albedo_avg(roughness), fss)
}

/// `1 + Fms·(1 − E)/E` with `Fms = Fss·E_avg/(1 − Fss·(1 − E_avg))`, for a lobe of directional
/// albedo `e` and average albedo `e_avg` (the tail of `microfacet_ggx_preserve_energy`).
#[inline]
fn kulla_conty(e: f32, e_avg: f32, fss: Vec3) -> Vec3 {
    let e = e.max(1e-4);
    let missing = (1.0 - e) / e;
    let fms = fss * e_avg / (Vec3::ONE - fss * (1.0 - e_avg));
    Vec3::ONE + fms * missing
}

/// Fss of Schlick's Fresnel of normal reflectance `f0`: ∫₀¹ 2μ (f0 + (1 − f0)(1 − μ)⁵) dμ =
/// f0 + (1 − f0)/21 (Cycles' `fresnel_f82_Fss` with no tint term).
#[inline]
pub fn schlick_fss(f0: Vec3) -> Vec3 {
    (f0 + (Vec3::ONE - f0) * (1.0 / 21.0)).clamp(Vec3::ZERO, Vec3::ONE)
}

/// The multiscatter factor of the rough Schlick conductor
/// ([`super::conductor::RoughConductor`], Cycles' F82-tint metal with a white tint): multiply
/// its `eval` value (not the pdf) and its sample weight by this, with `mu_o` = wo.z and
/// `roughness` = √α of its distribution.
#[inline]
pub fn conductor_multiscatter(mu_o: f32, roughness: f32, f0: Vec3) -> Vec3 {
    multiscatter_factor(mu_o, roughness, schlick_fss(f0))
}

/// Normal-incidence reflectance of a dielectric of relative index `ior`.
#[inline]
pub fn f0_from_ior(ior: f32) -> f32 {
    let r = (ior - 1.0) / (ior + 1.0);
    r * r
}

/// The index whose normal reflectance is `f0` (clamped to 0.99, as Cycles' `ior_from_F0`).
#[inline]
pub fn ior_from_f0(f0: f32) -> f32 {
    let s = f0.clamp(0.0, 0.99).sqrt();
    (1.0 + s) / (1.0 - s)
}

/// Fss of the real dielectric Fresnel of relative index `ior` (n_t/n_i):
/// ∫₀¹ 2μ F(μ) dμ, integrated here rather than fitted (Cycles' `fresnel_dielectric_Fss` uses
/// Kulla–Conty's rational fit). Below the critical cosine (ior < 1) F = 1 exactly; the rest is
/// smooth and 24-point Gauss–Legendre is exact to f32.
pub fn dielectric_fss(ior: f32) -> f32 {
    let eta = 1.0 / ior;
    let c0 = if ior < 1.0 {
        (1.0 - ior * ior).max(0.0).sqrt()
    } else {
        0.0
    };
    let (mid, half) = (0.5 * (1.0 + c0), 0.5 * (1.0 - c0));
    let mut sum = 0.0;
    for (x, w) in GAUSS_LEGENDRE_24 {
        for c in [mid - half * x, mid + half * x] {
            sum += w * 2.0 * c * fresnel_dielectric(c, eta);
        }
    }
    c0 * c0 + sum * half
}

/// The Principled dielectric layer's Fresnel at cos θ = `c` between the view (or light) and the
/// microfacet normal: the real dielectric curve of index `ior` remapped from F0(ior)…1 to
/// `f0`…1 (Cycles' generalized Schlick with a negative exponent). `f0` carries the specular
/// level and tint; with a white tint and f0 = F0(ior) this is the real Fresnel.
#[inline]
pub fn dielectric_layer_fresnel(c: f32, ior: f32, f0: Vec3) -> Vec3 {
    if ior == 1.0 {
        return Vec3::ZERO;
    }
    let f0_real = f0_from_ior(ior);
    let f = fresnel_dielectric(c, 1.0 / ior);
    let s = ((f - f0_real) / (1.0 - f0_real)).clamp(0.0, 1.0);
    f0 + (Vec3::ONE - f0) * s
}

/// The z coordinate of the dielectric tables: √|(η − 1)/(η + 1)| = F0(η)^¼.
#[inline]
fn ior_z(ior: f32) -> f32 {
    ((ior - 1.0) / (ior + 1.0)).abs().sqrt()
}

/// The `ggx_gen_schlick_ior_s` read: the interpolation weight s with which the layer's
/// directional albedo is `mix(f0, 1, s)` before energy compensation.
#[inline]
pub fn dielectric_layer_s(mu: f32, roughness: f32, ior: f32) -> f32 {
    lookup_3d(&GGX_GEN_SCHLICK_IOR_S, roughness, mu, ior_z(ior), S_RES)
}

/// Fss of [`dielectric_layer_fresnel`]: `mix(f0, 1, s)` with s the remapped average of the real
/// Fresnel (linear in f0, so the remap of the average is the average of the remap).
#[inline]
pub fn dielectric_layer_fss(ior: f32, f0: Vec3) -> Vec3 {
    let f0_real = f0_from_ior(ior);
    let s = ((dielectric_fss(ior) - f0_real) / (1.0 - f0_real)).clamp(0.0, 1.0);
    f0 + (Vec3::ONE - f0) * s
}

/// The multiscatter factor of the dielectric layer's specular lobe at cos θo = `mu`
/// (`bsdf_microfacet_setup_fresnel_generalized_schlick` → `microfacet_ggx_preserve_energy`).
#[inline]
pub fn dielectric_layer_multiscatter(mu: f32, roughness: f32, ior: f32, f0: Vec3) -> Vec3 {
    multiscatter_factor(mu, roughness, dielectric_layer_fss(ior, f0))
}

/// The layer's directional albedo at cos θo = `mu` as Cycles' Principled BSDF uses it to weigh
/// what lies below (`bsdf_albedo` → `bsdf_microfacet_estimate_albedo`, times the closure
/// weight): `mix(f0, 1, s(r, μ, η))`, times the "darkening" part of the multiscatter
/// compensation that Cycles folds into the closure weight, (1 + Fms·(1 − E)/E)·E, when
/// `multiscatter` is on. The base is then weighted by `1 − max over channels` of this
/// (`closure_layering_weight`).
#[inline]
pub fn dielectric_layer_albedo(
    mu: f32,
    roughness: f32,
    ior: f32,
    f0: Vec3,
    multiscatter: bool,
) -> Vec3 {
    if ior == 1.0 {
        return Vec3::ZERO;
    }
    let s = dielectric_layer_s(mu, roughness, ior);
    let a = f0 + (Vec3::ONE - f0) * s;
    if multiscatter {
        let e = ggx_albedo(mu, roughness).max(1e-4);
        a * dielectric_layer_multiscatter(mu, roughness, ior, f0) * e
    } else {
        a
    }
}

/// The interpolation weight s with which Cycles estimates the Schlick metal's albedo at
/// cos θo = `mu` as `mix(f0, 1, s)` (`bsdf_microfacet_estimate_albedo` for the F82-tint metal,
/// its `ggx_gen_schlick_s` table at exponent 5): the mean over the visible normals of the
/// Schlick weight (1 − wo·m)⁵. Only the colour passes read it (`--aov GlossCol`), so the
/// 16² slice is integrated on first use rather than committed.
pub fn schlick_s(mu: f32, roughness: f32) -> f32 {
    static TABLE: std::sync::OnceLock<Vec<f32>> = std::sync::OnceLock::new();
    let t = TABLE.get_or_init(|| {
        let n = S_RES;
        let mut t = vec![0.0; n * n];
        for y in 0..n {
            for x in 0..n {
                let (r, mu) = (node(x, n, 1.0), node(y, n, 1.0));
                let s = vndf_mean(r, mu, 32, |om, _| (1.0 - om.clamp(0.0, 1.0) as f64).powi(5));
                t[y * n + x] = s.clamp(0.0, 1.0) as f32;
            }
        }
        t
    });
    lookup_2d(t, roughness, mu, S_RES, S_RES)
}

/// The glass tables' index and z coordinate for a relative index `eta` (far over near): Cycles
/// keeps one pair of tables for η > 1 and one, `_inv_`, for η < 1 read at 1/η, so that both
/// sides of an interface are indexed by the same z = F0(η)^¼ of the material's ior.
#[inline]
fn glass_side(eta: f32) -> (bool, f32) {
    let inverted = eta < 1.0;
    let ior = if inverted { 1.0 / eta } else { eta };
    (inverted, ior_z(ior))
}

/// E(μ, r, η) of the white rough dielectric ([`super::rough_dielectric::RoughDielectric`]):
/// what single scattering keeps of light arriving at cos θo = `mu`, reflected and transmitted
/// together, through an interface of relative index `eta` (index beyond over index on `mu`'s
/// side; `ggx_glass_E`, or `ggx_glass_inv_E` for η < 1).
///
/// Transmission is counted as energy, as Cycles integrates it and as
/// [`super::rough_dielectric`] transmits it (no 1/η² radiance scaling, so the sample weight is
/// G2/G1 on both branches): 1/E brings a white interface to exactly 1.
#[inline]
pub fn glass_albedo(mu: f32, roughness: f32, eta: f32) -> f32 {
    let (inverted, z) = glass_side(eta);
    let t = if inverted {
        &GGX_GLASS_INV_E
    } else {
        &GGX_GLASS_E
    };
    lookup_3d(t, roughness, mu, z, GLASS_RES)
}

/// E_avg(r, η) = ∫₀¹ 2μ E(μ, r, η) dμ of [`glass_albedo`] (`ggx_glass_Eavg` / `_inv_Eavg`).
#[inline]
pub fn glass_albedo_avg(roughness: f32, eta: f32) -> f32 {
    let (inverted, z) = glass_side(eta);
    let t = if inverted {
        &GGX_GLASS_INV_E_AVG
    } else {
        &GGX_GLASS_E_AVG
    };
    lookup_2d(t, roughness, z, GLASS_RES, GLASS_RES)
}

/// The factor Cycles puts on its white GGX glass lobe (`microfacet_ggx_preserve_energy` for
/// `CLOSURE_BSDF_MICROFACET_GGX_GLASS_ID` with Fss = 1): 1/E(μo, r, η), on reflection and
/// transmission alike. Multiply the lobe's `eval` value (not its pdf) and its sample weight.
#[inline]
pub fn glass_multiscatter(mu: f32, roughness: f32, eta: f32) -> f32 {
    1.0 / glass_albedo(mu, roughness, eta).max(1e-4)
}

/// [`glass_multiscatter`] for glass whose transmission is tinted: Cycles takes the tint as the
/// multi-bounce Fresnel average (`bsdf_microfacet_setup_fresnel_generalized_schlick` and the
/// Glass BSDF's constant Fresnel: "assume that the transmissive tint makes up most of the
/// overall color"), Fss = `tint`, and scales the whole lobe, reflection included, by
/// `1 + Fms·(1 − E)/E` per channel. A white tint gives 1/E.
#[inline]
pub fn glass_multiscatter_tinted(mu: f32, roughness: f32, eta: f32, tint: Vec3) -> Vec3 {
    if tint == Vec3::ONE {
        return Vec3::splat(glass_multiscatter(mu, roughness, eta));
    }
    kulla_conty(
        glass_albedo(mu, roughness, eta),
        glass_albedo_avg(roughness, eta),
        tint,
    )
}

// ---------------------------------------------------------------------------------------------
// Table generation
// ---------------------------------------------------------------------------------------------

/// Cycles' table node i of n, clamped away from 0 (`cycles_precompute.cpp`).
fn node(i: usize, n: usize, hi: f32) -> f32 {
    (i as f32 / (n - 1) as f32).clamp(1e-4, hi)
}

/// The mean over a k×k midpoint grid (warped, below) of the sampler's unit square of `f(cos θ_om, w)` for the
/// reflections about visible normals m from `wo`, w being the reflection's weight G2/G1(wo) in
/// the white lobe's furnace; directions reflected below the horizon count as zero (they are
/// lost, as in Cycles' precompute). At the mirror limit the reflection is about +z, with w = 1.
fn vndf_mean(roughness: f32, mu: f32, k: usize, f: impl Fn(f32, f64) -> f64) -> f64 {
    vndf_grid(roughness, mu, k, f(mu, 1.0), |g, wo, m| {
        let om = wo.dot(m);
        let wi = m * (2.0 * om) - wo;
        if wi.z > 0.0 {
            f(om, (g.g2(wo, wi) / g.g1(wo)) as f64)
        } else {
            0.0
        }
    })
}

/// The mean of `f(ggx, wo, m)` over the visible normals m of the GGX of `roughness` seen from
/// cos θo = `mu`, by a k×k midpoint grid over the sampler's unit square; `mirror` below Cycles'
/// singular threshold, where there is no distribution.
fn vndf_grid(
    roughness: f32,
    mu: f32,
    k: usize,
    mirror: f64,
    f: impl Fn(&Ggx, Vec3, Vec3) -> f64,
) -> f64 {
    let wo = Vec3::new((1.0 - mu * mu).max(0.0).sqrt(), 0.0, mu);
    let alpha = roughness * roughness;
    if alpha * alpha <= SINGULAR_ALPHA2 {
        return mirror;
    }
    let g = Ggx {
        alpha: alpha.max(Ggx::MIN_ALPHA),
    };
    // GGX's heavy tail, the most tilted normals, lies in a sliver of u.y next to 1 (the cap's
    // rim): u.y = 1 − (1 − t)³ puts a third of the nodes there, with the Jacobian as weight.
    let mut sum = 0.0;
    for b in 0..k {
        let t = (b as f64 + 0.5) / k as f64;
        let (uy, jac) = (1.0 - (1.0 - t).powi(3), 3.0 * (1.0 - t).powi(2));
        for a in 0..k {
            let u = Vec2::new((a as f32 + 0.5) / k as f32, uy as f32);
            let m = g.sample_visible(wo, u);
            sum += jac * f(&g, wo, m);
        }
    }
    sum / (k * k) as f64
}

/// The white lobe's furnace weight.
fn white_weight(_om: f32, w: f64) -> f64 {
    w
}

/// `ggx_E`: E at every (r, μ) node, row-major in μ, with a k×k grid per cell.
pub fn generate_ggx_e(k: usize) -> Vec<f32> {
    let mut t = vec![0.0; E_RES * E_RES];
    for y in 0..E_RES {
        for x in 0..E_RES {
            let (r, mu) = (node(x, E_RES, 1.0), node(y, E_RES, 1.0));
            t[y * E_RES + x] = vndf_mean(r, mu, k, white_weight).clamp(0.0, 1.0) as f32;
        }
    }
    t
}

/// `ggx_Eavg`: ∫ 2μ E dμ at every r node, by the midpoint rule on `nmu` cosines with a k×k
/// grid at each.
pub fn generate_ggx_e_avg(nmu: usize, k: usize) -> Vec<f32> {
    (0..E_RES)
        .map(|x| {
            let r = node(x, E_RES, 1.0);
            let sum: f64 = (0..nmu)
                .map(|i| {
                    let mu = (i as f32 + 0.5) / nmu as f32;
                    2.0 * mu as f64 * vndf_mean(r, mu, k, white_weight)
                })
                .sum();
            (sum / nmu as f64).clamp(0.0, 1.0) as f32
        })
        .collect()
}

/// `ggx_gen_schlick_ior_s`: at every (r, μ, z) node with η = `ior_from_F0(z⁴)`, the mean
/// over the visible normals of the remap weight s = (F(wo·m) − F0(η))/(1 − F0(η)) of the
/// reflections that stay above the horizon, unweighted by G2/G1 as Cycles' precompute does
/// (its eval ratio of an f0 = 0 and an f0 = 1 channel): the albedo of an energy-preserved lobe.
pub fn generate_gen_schlick_ior_s(k: usize) -> Vec<f32> {
    let n = S_RES;
    let mut t = vec![0.0; n * n * n];
    for z in 0..n {
        let ior = ior_from_f0(node(z, n, 0.99).powi(4));
        for y in 0..n {
            for x in 0..n {
                let (r, mu) = (node(x, n, 1.0), node(y, n, 1.0));
                let s = vndf_mean(r, mu, k, |om, _| {
                    dielectric_layer_fresnel(om, ior, Vec3::ZERO).x as f64
                });
                t[(z * n + y) * n + x] = s.clamp(0.0, 1.0) as f32;
            }
        }
    }
    t
}

/// The white glass lobe's furnace weight at one visible normal m from `wo`, in energy (η² on
/// transmission undone): the expected weight of `RoughDielectric::sample`'s choice between
/// reflection (probability F(wo·m)) and refraction, G2/G1(wo) on either branch, zero where the
/// direction lands on the wrong side of the macro-surface. Both branches are taken with their
/// probabilities rather than drawn.
fn glass_weight(g: &Ggx, wo: Vec3, m: Vec3, eta: f32) -> f64 {
    let o = wo.dot(m);
    if o <= 0.0 {
        return 0.0;
    }
    let g1 = g.g1(wo);
    let f = fresnel_dielectric(o, 1.0 / eta);
    let mut w = 0.0;
    let wr = m * (2.0 * o) - wo;
    if wr.z > 0.0 {
        w += f as f64 * (g.g2(wo, wr) / g1) as f64;
    }
    if f < 1.0 {
        if let Some(wt) = refract(-wo, m, 1.0 / eta) {
            if wt.z < 0.0 {
                w += (1.0 - f) as f64 * (g.g2(wo, wt) / g1) as f64;
            }
        }
    }
    w
}

/// The glass albedo E(r, μ, η) by [`vndf_grid`]; 1 where there is no interface (a straight pass)
/// or no distribution (a mirror split by Fresnel, every sample kept).
fn glass_e(roughness: f32, mu: f32, eta: f32, k: usize) -> f64 {
    if (eta - 1.0).abs() < RoughDielectric::INDEX_MATCHED {
        return 1.0;
    }
    vndf_grid(roughness, mu, k, 1.0, |g, wo, m| {
        glass_weight(g, wo, m, eta)
    })
}

/// The index of the glass tables' z node: Cycles' `ior_from_F0(z⁴)` of the clamped node,
/// inverted for the `_inv_` tables.
fn glass_node_eta(z: usize, inverted: bool) -> f32 {
    let ior = ior_from_f0(node(z, GLASS_RES, 0.99).powi(4));
    if inverted {
        1.0 / ior
    } else {
        ior
    }
}

/// `ggx_glass_E` (or `_inv_E`): E at every (r, μ, z) node, `t[(z·n + μ)·n + r]`, with a k×k
/// grid per cell.
pub fn generate_glass_e(inverted: bool, k: usize) -> Vec<f32> {
    let n = GLASS_RES;
    let mut t = vec![0.0; n * n * n];
    for z in 0..n {
        let eta = glass_node_eta(z, inverted);
        for y in 0..n {
            for x in 0..n {
                let (r, mu) = (node(x, n, 1.0), node(y, n, 1.0));
                t[(z * n + y) * n + x] = glass_e(r, mu, eta, k).clamp(0.0, 1.0) as f32;
            }
        }
    }
    t
}

/// `ggx_glass_Eavg` (or `_inv_Eavg`): ∫ 2μ E dμ at every (r, z) node, `t[z·n + r]`, by the
/// midpoint rule on `nmu` cosines with a k×k grid at each.
pub fn generate_glass_e_avg(inverted: bool, nmu: usize, k: usize) -> Vec<f32> {
    let n = GLASS_RES;
    let mut t = vec![0.0; n * n];
    for z in 0..n {
        let eta = glass_node_eta(z, inverted);
        for x in 0..n {
            let r = node(x, n, 1.0);
            let sum: f64 = (0..nmu)
                .map(|i| {
                    let mu = (i as f32 + 0.5) / nmu as f32;
                    2.0 * mu as f64 * glass_e(r, mu, eta, k)
                })
                .sum();
            t[z * n + x] = (sum / nmu as f64).clamp(0.0, 1.0) as f32;
        }
    }
    t
}

/// 24-point Gauss–Legendre on [−1, 1], the positive half of the symmetric nodes (x, w).
const GAUSS_LEGENDRE_24: [(f32, f32); 12] = [
    (0.064_056_89, 0.127_938_2),
    (0.191_118_87, 0.125_837_46),
    (0.315_042_7, 0.121_670_47),
    (0.433_793_5, 0.115_505_67),
    (0.545_421_5, 0.107_444_27),
    (0.648_093_65, 0.097_618_65),
    (0.740_124_2, 0.086_190_16),
    (0.820_001_97, 0.073_346_48),
    (0.886_415_5, 0.059_298_585),
    (0.938_274_55, 0.044_277_44),
    (0.974_728_6, 0.028_531_39),
    (0.995_187_2, 0.012_341_23),
];

#[cfg(test)]
mod tests {
    use super::*;

    /// Samples per axis of a cell in the committed tables, and cosines of the E_avg integral.
    const GEN_K: usize = 64;
    const GEN_NMU: usize = 128;
    const GEN_K_AVG: usize = 32;
    /// The same for the glass tables, whose 16³ cells are four times as many as `ggx_E`'s.
    const GEN_K_GLASS: usize = 64;
    const GEN_NMU_GLASS: usize = 64;
    const GEN_K_GLASS_AVG: usize = 24;

    fn source(name: &str, t: &[f32]) -> String {
        let mut s = format!("pub static {name}: [f32; {}] = [\n", t.len());
        for row in t.chunks(8) {
            s.push_str("    ");
            for v in row {
                s.push_str(&format!("{v:.6}, "));
            }
            s.push('\n');
        }
        s.push_str("];\n");
        s
    }

    /// The committed tables are what the generator computes (to the 6 decimals written).
    #[test]
    fn tables_regenerate() {
        let check = |name: &str, got: &[f32], want: &[f32]| {
            let worst = got
                .iter()
                .zip(want)
                .map(|(a, b)| (a - b).abs())
                .fold(0.0, f32::max);
            assert!(worst < 2e-6, "{name}: off by {worst}: rerun tables_print");
        };
        check("ggx_E", &generate_ggx_e(GEN_K), &GGX_E);
        check(
            "ggx_Eavg",
            &generate_ggx_e_avg(GEN_NMU, GEN_K_AVG),
            &GGX_E_AVG,
        );
        let s = generate_gen_schlick_ior_s(GEN_K);
        check("ggx_gen_schlick_ior_s", &s, &GGX_GEN_SCHLICK_IOR_S);
        for (inverted, e, e_avg) in [
            (false, &GGX_GLASS_E, &GGX_GLASS_E_AVG),
            (true, &GGX_GLASS_INV_E, &GGX_GLASS_INV_E_AVG),
        ] {
            let name = if inverted {
                "ggx_glass_inv"
            } else {
                "ggx_glass"
            };
            check(name, &generate_glass_e(inverted, GEN_K_GLASS), e);
            let avg = generate_glass_e_avg(inverted, GEN_NMU_GLASS, GEN_K_GLASS_AVG);
            check(name, &avg, e_avg);
        }
    }

    /// Values read from Cycles' own `shader.tables` (as quoted by ports of it): ours are
    /// integrated independently, so they agree to the accuracy of Cycles' Monte Carlo.
    #[test]
    fn tables_agree_with_cycles_at_known_points() {
        let e = ggx_albedo(1.0, 0.5);
        assert!((e - 0.91528).abs() < 2e-3, "E(μ 1, r 0.5) = {e}");
        let e_avg = ggx_albedo_avg(1.0);
        assert!((e_avg - 0.40914).abs() < 2e-3, "E_avg(1) = {e_avg}");
        let s = dielectric_layer_s(0.4, 0.5, 1.5);
        assert!((s - 0.0639).abs() < 2e-3, "s(μ 0.4, r 0.5, 1.5) = {s}");
        // Glass: nodes of Cycles' `ggx_glass_E` and `ggx_glass_inv_E` (z node 3, η = 1.0833),
        // and the tables' means (Cycles' sums over 4096 and 256 cells).
        let ior = ior_from_f0((3.0f32 / 15.0).powi(4));
        let e = glass_albedo(8.0 / 15.0, 6.0 / 15.0, 1.0 / ior);
        assert!(
            (e - 0.932959).abs() < 2e-3,
            "inv E(μ 8/15, r 6/15, z 3/15) = {e}"
        );
        let e = glass_albedo(
            2.0 / 15.0,
            3.0 / 15.0,
            1.0 / ior_from_f0((1.0f32 / 15.0).powi(4)),
        );
        assert!(
            (e - 0.9049).abs() < 2e-3,
            "inv E(μ 2/15, r 3/15, z 1/15) = {e}"
        );
        let mean = |t: &[f32]| t.iter().map(|&v| v as f64).sum::<f64>() / t.len() as f64;
        assert!((mean(&GGX_GLASS_E) - 3758.66 / 4096.0).abs() < 1e-3);
        assert!((mean(&GGX_GLASS_E_AVG) - 235.911 / 256.0).abs() < 1e-3);
        // Leaving glass at grazing incidence (the μ = 1e-4 row, and the average that includes
        // it) Cycles keeps more than snell's lobe does: see docs/design/energy.md.
        assert!((mean(&GGX_GLASS_INV_E_AVG) - 216.090 / 256.0).abs() < 4e-3);
    }

    #[test]
    fn lookups_hit_the_nodes_and_interpolate_between() {
        let r = 10.0 / 31.0;
        assert_eq!(ggx_albedo(1.0, r), GGX_E[31 * E_RES + 10]);
        let mid = ggx_albedo(1.0, 10.5 / 31.0);
        let want = 0.5 * (GGX_E[31 * E_RES + 10] + GGX_E[31 * E_RES + 11]);
        assert!((mid - want).abs() < 1e-6);
        // Out-of-range coordinates clamp, as Cycles' reads do.
        assert_eq!(ggx_albedo(2.0, -1.0), GGX_E[31 * E_RES]);
        // The smooth limit keeps everything.
        assert!((ggx_albedo(0.5, 0.0) - 1.0).abs() < 1e-6);
        assert!((ggx_albedo_avg(0.0) - 1.0).abs() < 1e-6);
    }

    #[test]
    fn white_multiscatter_factor_is_one_over_e() {
        for (mu, r) in [(0.9f32, 0.3f32), (0.2, 0.8), (0.05, 1.0)] {
            let k = multiscatter_factor(mu, r, Vec3::ONE);
            let e = ggx_albedo(mu, r);
            assert!(
                (k - Vec3::splat(1.0 / e)).abs().max_element() < 1e-4 * k.x,
                "{k} {e}"
            );
            // A black Fresnel has no multiple bounces; a grey one is between.
            assert_eq!(multiscatter_factor(mu, r, Vec3::ZERO), Vec3::ONE);
            let g = multiscatter_factor(mu, r, Vec3::splat(0.5)).x;
            assert!(g > 1.0 && g < k.x, "{g}");
        }
    }

    /// ∫ 2μ F dμ by a fine midpoint rule, against the Gauss–Legendre evaluation (and its
    /// critical-angle split for ior < 1); and Schlick's closed form against quadrature.
    #[test]
    fn fss_against_brute_force() {
        let brute = |f: &dyn Fn(f32) -> f32| {
            let n = 200_000;
            (0..n)
                .map(|i| {
                    let mu = (i as f64 + 0.5) / n as f64;
                    2.0 * mu * f(mu as f32) as f64
                })
                .sum::<f64>()
                / n as f64
        };
        for ior in [1.01f32, 1.33, 1.5, 2.4, 1.0 / 1.5, 0.9] {
            let want = brute(&|mu| fresnel_dielectric(mu, 1.0 / ior));
            let got = dielectric_fss(ior) as f64;
            // Past the critical angle F has a square-root edge that Gauss–Legendre resolves to 2e-5.
            assert!((got - want).abs() < 5e-5, "ior {ior}: {got} vs {want}");
        }
        let f0 = Vec3::new(0.9, 0.5, 0.04);
        let want = brute(&|mu| f0.x + (1.0 - f0.x) * (1.0 - mu).powi(5));
        assert!((schlick_fss(f0).x as f64 - want).abs() < 1e-5);
        // The remapped layer Fresnel's average is the remap of the real average.
        let f0 = Vec3::splat(0.08);
        let want = brute(&|mu| dielectric_layer_fresnel(mu, 1.5, f0).x);
        assert!((dielectric_layer_fss(1.5, f0).x as f64 - want).abs() < 1e-5);
    }

    /// Writes the tables' source: `cargo test --lib energy::tests::tables_print -- --ignored`.
    #[test]
    #[ignore]
    fn tables_print() {
        let t0 = std::time::Instant::now();
        let mut out = String::new();
        out += &source("GGX_E", &generate_ggx_e(GEN_K));
        out += &source("GGX_E_AVG", &generate_ggx_e_avg(GEN_NMU, GEN_K_AVG));
        out += &source("GGX_GEN_SCHLICK_IOR_S", &generate_gen_schlick_ior_s(GEN_K));
        for (inverted, name) in [(false, "GGX_GLASS"), (true, "GGX_GLASS_INV")] {
            out += &source(
                &format!("{name}_E"),
                &generate_glass_e(inverted, GEN_K_GLASS),
            );
            let avg = generate_glass_e_avg(inverted, GEN_NMU_GLASS, GEN_K_GLASS_AVG);
            out += &source(&format!("{name}_E_AVG"), &avg);
        }
        let path = concat!(env!("CARGO_MANIFEST_DIR"), "/src/bsdf/energy.rs");
        let file = std::fs::read_to_string(path).unwrap();
        let (begin, end) = ("// BEGIN GENERATED TABLES\n", "// END GENERATED TABLES\n");
        let a = file.find(begin).unwrap() + begin.len();
        let b = file.find(end).unwrap();
        std::fs::write(path, format!("{}{out}{}", &file[..a], &file[b..])).unwrap();
        eprintln!("tables generated in {:?}", t0.elapsed());
    }
}

// The tables, written by `tables_print` from snell's own GGX and checked by `tables_regenerate`.
#[rustfmt::skip]
mod generated {
// BEGIN GENERATED TABLES
pub static GGX_E: [f32; 1024] = [
    1.000000, 0.980235, 0.995093, 0.997789, 0.998724, 0.999152, 0.999380, 0.999511, 
    0.999589, 0.999637, 0.999663, 0.999675, 0.999681, 0.999679, 0.999671, 0.999657, 
    0.999638, 0.999616, 0.999589, 0.999559, 0.999525, 0.999489, 0.999449, 0.999407, 
    0.999362, 0.999320, 0.999276, 0.999230, 0.999181, 0.999130, 0.999077, 0.999022, 
    1.000000, 0.999398, 0.990064, 0.954707, 0.911100, 0.891682, 0.893845, 0.904901, 
    0.917461, 0.928162, 0.936561, 0.943141, 0.947655, 0.950460, 0.951931, 0.952381, 
    0.951864, 0.950655, 0.948759, 0.946294, 0.943346, 0.939887, 0.936063, 0.931787, 
    0.927247, 0.922323, 0.917198, 0.911761, 0.906153, 0.900317, 0.894305, 0.888159, 
    1.000000, 0.999806, 0.997622, 0.987291, 0.962389, 0.929114, 0.902699, 0.890267, 
    0.888540, 0.893151, 0.899609, 0.906255, 0.911843, 0.915760, 0.918114, 0.919181, 
    0.918988, 0.917448, 0.914723, 0.910941, 0.906381, 0.901010, 0.894872, 0.888193, 
    0.880960, 0.873135, 0.865007, 0.856424, 0.847460, 0.838296, 0.828736, 0.819100, 
    1.000000, 0.999875, 0.998946, 0.994484, 0.982068, 0.959416, 0.931701, 0.907626, 
    0.892253, 0.885245, 0.883851, 0.885982, 0.888900, 0.891531, 0.893535, 0.894148, 
    0.893277, 0.891002, 0.887429, 0.882663, 0.876877, 0.870084, 0.862338, 0.853726, 
    0.844328, 0.834392, 0.823886, 0.812819, 0.801290, 0.789540, 0.777405, 0.764901, 
    1.000000, 0.999905, 0.999395, 0.996940, 0.989906, 0.975370, 0.953605, 0.929093, 
    0.907353, 0.891671, 0.882653, 0.878130, 0.876385, 0.876183, 0.875936, 0.874980, 
    0.873061, 0.870060, 0.865622, 0.859822, 0.852758, 0.844537, 0.835247, 0.824982, 
    0.813851, 0.802038, 0.789561, 0.776493, 0.762900, 0.748860, 0.734596, 0.720097, 
    1.000000, 0.999913, 0.999589, 0.998055, 0.993580, 0.983862, 0.967701, 0.946516, 
    0.923975, 0.904050, 0.888930, 0.878665, 0.872074, 0.867764, 0.864540, 0.861606, 
    0.858018, 0.853447, 0.847684, 0.840681, 0.832429, 0.822938, 0.812279, 0.800559, 
    0.787884, 0.774380, 0.760138, 0.745250, 0.729840, 0.713979, 0.697891, 0.681565, 
    1.000000, 0.999924, 0.999700, 0.998625, 0.995563, 0.988672, 0.976617, 0.959279, 
    0.938436, 0.917429, 0.898944, 0.883981, 0.872980, 0.864809, 0.858215, 0.852463, 
    0.846664, 0.840451, 0.833285, 0.824946, 0.815351, 0.804509, 0.792479, 0.779343, 
    0.765191, 0.750161, 0.734372, 0.717927, 0.700949, 0.683555, 0.665831, 0.647879, 
    1.000000, 0.999926, 0.999754, 0.998975, 0.996739, 0.991628, 0.982439, 0.968354, 
    0.949997, 0.929664, 0.909795, 0.892025, 0.877365, 0.865321, 0.855709, 0.847206, 
    0.839042, 0.830766, 0.821789, 0.811840, 0.800906, 0.788727, 0.775351, 0.760831, 
    0.745276, 0.728812, 0.711561, 0.693647, 0.675213, 0.656340, 0.637184, 0.617859, 
    1.000000, 0.999928, 0.999801, 0.999202, 0.997490, 0.993554, 0.986374, 0.974950, 
    0.959039, 0.940173, 0.920228, 0.901021, 0.883849, 0.868849, 0.856037, 0.844530, 
    0.834080, 0.823653, 0.812860, 0.801335, 0.788769, 0.775124, 0.760441, 0.744587, 
    0.727681, 0.709845, 0.691220, 0.672014, 0.652249, 0.632107, 0.611696, 0.591125, 
    1.000000, 0.999929, 0.999825, 0.999361, 0.998001, 0.994845, 0.989141, 0.979749, 
    0.966079, 0.948982, 0.929642, 0.909846, 0.891052, 0.873900, 0.858499, 0.844526, 
    0.831499, 0.818816, 0.806107, 0.792735, 0.778693, 0.763584, 0.747364, 0.730212, 
    0.712022, 0.692879, 0.672952, 0.652435, 0.631468, 0.610124, 0.588558, 0.566918, 
    1.000000, 0.999931, 0.999857, 0.999461, 0.998370, 0.995786, 0.991134, 0.983325, 
    0.971560, 0.956304, 0.938087, 0.918455, 0.898670, 0.879826, 0.862234, 0.846048, 
    0.830691, 0.815957, 0.801157, 0.786094, 0.770304, 0.753665, 0.736105, 0.717469, 
    0.697965, 0.677614, 0.656447, 0.634671, 0.612512, 0.590078, 0.567455, 0.544828, 
    1.000000, 0.999931, 0.999864, 0.999545, 0.998632, 0.996474, 0.992578, 0.985989, 
    0.975807, 0.962199, 0.945266, 0.926272, 0.906200, 0.886330, 0.867038, 0.848873, 
    0.831396, 0.814603, 0.797858, 0.780949, 0.763465, 0.745306, 0.726172, 0.706279, 
    0.685396, 0.663745, 0.641440, 0.618525, 0.595168, 0.571679, 0.548107, 0.524579, 
    1.000000, 0.999933, 0.999874, 0.999597, 0.998807, 0.996990, 0.993672, 0.988030, 
    0.979124, 0.967036, 0.951383, 0.933262, 0.913292, 0.892870, 0.872381, 0.852585, 
    0.833311, 0.814498, 0.795932, 0.777112, 0.758023, 0.738164, 0.717691, 0.696266, 
    0.674164, 0.651230, 0.627649, 0.603706, 0.579330, 0.554731, 0.530248, 0.505906, 
    1.000000, 0.999935, 0.999882, 0.999655, 0.998980, 0.997382, 0.994512, 0.989654, 
    0.981809, 0.971020, 0.956639, 0.939492, 0.919915, 0.899307, 0.878039, 0.856888, 
    0.836073, 0.815441, 0.795098, 0.774554, 0.753702, 0.732354, 0.710256, 0.687533, 
    0.663987, 0.639856, 0.615151, 0.589975, 0.564677, 0.539191, 0.513717, 0.488548, 
    1.000000, 0.999935, 0.999897, 0.999681, 0.999081, 0.997690, 0.995220, 0.990934, 
    0.983970, 0.974299, 0.961076, 0.944965, 0.926008, 0.905474, 0.883755, 0.861584, 
    0.839446, 0.817267, 0.795176, 0.773006, 0.750407, 0.727505, 0.703924, 0.679730, 
    0.654913, 0.629500, 0.603629, 0.577451, 0.551002, 0.524727, 0.498510, 0.472537, 
    1.000000, 0.999935, 0.999900, 0.999706, 0.999197, 0.997957, 0.995754, 0.991964, 
    0.985747, 0.977017, 0.964864, 0.949754, 0.931566, 0.911285, 0.889390, 0.866486, 
    0.843248, 0.819761, 0.796060, 0.772280, 0.748131, 0.723550, 0.698522, 0.672841, 
    0.646713, 0.620052, 0.593028, 0.565772, 0.538480, 0.511150, 0.484263, 0.457764, 
    1.000000, 0.999935, 0.999902, 0.999741, 0.999256, 0.998140, 0.996188, 0.992781, 
    0.987201, 0.979299, 0.968084, 0.953959, 0.936582, 0.916710, 0.894845, 0.871473, 
    0.847363, 0.822696, 0.797624, 0.772259, 0.746613, 0.720478, 0.693902, 0.666884, 
    0.639310, 0.611478, 0.583277, 0.554994, 0.526674, 0.498669, 0.470867, 0.443716, 
    1.000000, 0.999936, 0.999904, 0.999757, 0.999312, 0.998329, 0.996571, 0.993488, 
    0.988443, 0.981206, 0.970895, 0.957629, 0.941094, 0.921718, 0.900040, 0.876466, 
    0.851646, 0.826006, 0.799729, 0.772900, 0.745769, 0.718162, 0.690050, 0.661609, 
    0.632789, 0.603572, 0.574330, 0.544933, 0.515776, 0.486797, 0.458487, 0.430675, 
    1.000000, 0.999936, 0.999906, 0.999765, 0.999379, 0.998459, 0.996864, 0.994080, 
    0.989470, 0.982839, 0.973292, 0.960839, 0.945138, 0.926333, 0.904967, 0.881357, 
    0.856002, 0.829574, 0.802209, 0.774132, 0.745484, 0.716450, 0.686943, 0.657013, 
    0.626853, 0.596494, 0.565961, 0.535655, 0.505460, 0.475855, 0.446657, 0.418470, 
    1.000000, 0.999936, 0.999907, 0.999776, 0.999411, 0.998584, 0.997124, 0.994540, 
    0.990352, 0.984206, 0.975399, 0.963645, 0.948757, 0.930559, 0.909601, 0.886096, 
    0.860462, 0.833297, 0.805015, 0.775756, 0.745803, 0.715295, 0.684398, 0.653118, 
    0.621533, 0.589931, 0.558350, 0.526883, 0.495928, 0.465373, 0.435744, 0.406792, 
    1.000000, 0.999936, 0.999910, 0.999790, 0.999433, 0.998688, 0.997324, 0.994956, 
    0.991091, 0.985396, 0.977188, 0.966150, 0.951986, 0.934485, 0.913938, 0.890613, 
    0.864857, 0.837156, 0.808037, 0.777763, 0.746575, 0.714699, 0.682355, 0.649748, 
    0.616906, 0.583946, 0.551235, 0.518835, 0.486860, 0.455712, 0.425238, 0.396027, 
    1.000000, 0.999936, 0.999913, 0.999811, 0.999465, 0.998763, 0.997541, 0.995268, 
    0.991745, 0.986402, 0.978775, 0.968306, 0.954889, 0.938070, 0.917952, 0.894933, 
    0.869177, 0.841115, 0.811237, 0.780025, 0.747731, 0.714588, 0.680862, 0.646827, 
    0.612695, 0.578579, 0.544636, 0.511240, 0.478458, 0.446421, 0.415529, 0.385632, 
    1.000000, 0.999936, 0.999919, 0.999817, 0.999489, 0.998859, 0.997676, 0.995587, 
    0.992278, 0.987281, 0.980150, 0.970244, 0.957457, 0.941295, 0.921725, 0.899017, 
    0.873345, 0.845075, 0.814648, 0.782524, 0.749169, 0.714859, 0.679846, 0.644476, 
    0.608963, 0.573625, 0.538621, 0.504108, 0.470459, 0.437761, 0.406136, 0.375914, 
    1.000000, 0.999936, 0.999920, 0.999819, 0.999504, 0.998928, 0.997837, 0.995800, 
    0.992780, 0.988011, 0.981370, 0.971974, 0.959792, 0.944254, 0.925238, 0.902861, 
    0.877337, 0.848944, 0.818104, 0.785288, 0.750904, 0.715417, 0.679199, 0.642544, 
    0.605743, 0.569098, 0.532974, 0.497535, 0.462900, 0.429515, 0.397378, 0.366723, 
    1.000000, 0.999936, 0.999919, 0.999819, 0.999522, 0.998975, 0.997946, 0.996035, 
    0.993181, 0.988680, 0.982414, 0.973563, 0.961849, 0.946958, 0.928532, 0.906513, 
    0.881189, 0.852760, 0.821602, 0.788186, 0.752926, 0.716328, 0.678869, 0.640943, 
    0.602912, 0.565085, 0.527726, 0.491277, 0.455880, 0.421655, 0.389017, 0.357660, 
    1.000000, 0.999936, 0.999919, 0.999822, 0.999548, 0.999029, 0.998040, 0.996229, 
    0.993576, 0.989294, 0.983326, 0.974972, 0.963701, 0.949406, 0.931542, 0.910022, 
    0.884910, 0.856496, 0.825097, 0.791144, 0.755134, 0.717546, 0.678928, 0.639716, 
    0.600412, 0.561396, 0.522968, 0.485442, 0.449146, 0.414330, 0.380932, 0.349596, 
    1.000000, 0.999936, 0.999919, 0.999823, 0.999588, 0.999097, 0.998160, 0.996446, 
    0.993871, 0.989865, 0.984161, 0.976197, 0.965450, 0.951608, 0.934282, 0.913279, 
    0.888526, 0.860178, 0.828582, 0.794170, 0.757447, 0.718971, 0.679256, 0.638878, 
    0.598305, 0.558012, 0.518477, 0.480016, 0.442822, 0.407226, 0.373480, 0.341533, 
    1.000000, 0.999936, 0.999918, 0.999822, 0.999600, 0.999127, 0.998214, 0.996625, 
    0.994174, 0.990388, 0.984842, 0.977302, 0.967055, 0.953637, 0.936812, 0.916303, 
    0.891924, 0.863764, 0.832087, 0.797299, 0.759910, 0.720548, 0.679810, 0.638280, 
    0.596525, 0.555060, 0.514350, 0.474845, 0.436866, 0.400519, 0.366236, 0.333791, 
    1.000000, 0.999936, 0.999916, 0.999833, 0.999608, 0.999154, 0.998256, 0.996768, 
    0.994354, 0.990807, 0.985530, 0.978272, 0.968459, 0.955564, 0.939211, 0.919107, 
    0.895095, 0.867162, 0.835490, 0.800455, 0.762560, 0.722380, 0.680642, 0.637926, 
    0.594979, 0.552366, 0.510593, 0.470061, 0.431134, 0.394202, 0.359242, 0.326778, 
    1.000000, 0.999936, 0.999911, 0.999835, 0.999620, 0.999210, 0.998310, 0.996950, 
    0.994571, 0.991217, 0.986210, 0.979125, 0.969665, 0.957277, 0.941453, 0.921834, 
    0.898188, 0.870468, 0.838806, 0.803550, 0.765179, 0.724308, 0.681620, 0.637899, 
    0.593782, 0.549958, 0.507015, 0.465534, 0.425803, 0.388064, 0.352729, 0.319765, 
    1.000000, 0.999936, 0.999910, 0.999837, 0.999643, 0.999242, 0.998358, 0.997021, 
    0.994810, 0.991444, 0.986712, 0.979997, 0.970852, 0.958804, 0.943423, 0.924282, 
    0.901065, 0.873653, 0.842112, 0.806723, 0.767952, 0.726409, 0.682831, 0.638054, 
    0.592743, 0.547819, 0.503807, 0.461256, 0.420648, 0.382329, 0.346369, 0.312812, 
    1.000000, 0.999936, 0.999910, 0.999839, 0.999697, 0.999116, 0.998579, 0.997070, 
    0.994659, 0.991944, 0.987390, 0.980897, 0.972066, 0.960419, 0.945464, 0.926753, 
    0.903936, 0.876821, 0.845411, 0.809921, 0.770778, 0.728575, 0.684020, 0.638317, 
    0.592155, 0.545928, 0.500825, 0.457314, 0.415929, 0.376587, 0.340315, 0.306774, 
];
pub static GGX_E_AVG: [f32; 32] = [
    1.000000, 0.999748, 0.999645, 0.999318, 0.998462, 0.996968, 0.994487, 0.990640, 
    0.985560, 0.978761, 0.969939, 0.959028, 0.946014, 0.930709, 0.913025, 0.892979, 
    0.870637, 0.846105, 0.819538, 0.791111, 0.761080, 0.729720, 0.697364, 0.664268, 
    0.630780, 0.597219, 0.563861, 0.530958, 0.498832, 0.467648, 0.437489, 0.408688, 
];
pub static GGX_GEN_SCHLICK_IOR_S: [f32; 4096] = [
    0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 
    0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 
    0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 
    0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 
    0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 
    0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 
    0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 
    0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 
    0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 
    0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 
    0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 
    0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 
    0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 
    0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 
    0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 
    0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 
    0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 
    0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 
    0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 
    0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 
    0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 
    0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 
    0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 
    0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 
    0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 
    0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 
    0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 
    0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 
    0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 
    0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 
    0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 
    0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 
    0.996991, 0.702625, 0.395661, 0.213129, 0.116127, 0.065637, 0.038891, 0.024236, 
    0.015881, 0.010924, 0.007869, 0.005921, 0.004638, 0.003773, 0.003175, 0.002753, 
    0.144157, 0.142982, 0.128590, 0.094914, 0.061279, 0.038137, 0.023898, 0.015667, 
    0.010638, 0.007271, 0.005146, 0.003822, 0.002855, 0.002225, 0.001791, 0.001510, 
    0.028337, 0.028425, 0.028473, 0.026473, 0.021440, 0.015816, 0.011463, 0.007737, 
    0.005731, 0.003938, 0.002866, 0.002083, 0.001632, 0.001225, 0.000999, 0.000807, 
    0.007734, 0.007768, 0.007962, 0.008080, 0.007604, 0.006398, 0.005079, 0.003780, 
    0.002843, 0.002102, 0.001573, 0.001181, 0.000906, 0.000692, 0.000544, 0.000445, 
    0.002677, 0.002687, 0.002764, 0.002886, 0.002919, 0.002732, 0.002319, 0.001872, 
    0.001471, 0.001149, 0.000871, 0.000660, 0.000515, 0.000411, 0.000320, 0.000257, 
    0.001086, 0.001090, 0.001120, 0.001182, 0.001235, 0.001227, 0.001119, 0.000978, 
    0.000796, 0.000642, 0.000509, 0.000398, 0.000320, 0.000251, 0.000201, 0.000164, 
    0.000489, 0.000490, 0.000503, 0.000532, 0.000569, 0.000585, 0.000570, 0.000518, 
    0.000448, 0.000371, 0.000301, 0.000242, 0.000194, 0.000155, 0.000125, 0.000103, 
    0.000235, 0.000236, 0.000241, 0.000256, 0.000276, 0.000294, 0.000298, 0.000283, 
    0.000252, 0.000218, 0.000184, 0.000154, 0.000128, 0.000102, 0.000083, 0.000062, 
    0.000118, 0.000118, 0.000120, 0.000128, 0.000139, 0.000151, 0.000158, 0.000158, 
    0.000147, 0.000131, 0.000115, 0.000096, 0.000080, 0.000065, 0.000054, 0.000044, 
    0.000059, 0.000060, 0.000061, 0.000065, 0.000071, 0.000079, 0.000085, 0.000087, 
    0.000085, 0.000079, 0.000071, 0.000062, 0.000052, 0.000044, 0.000037, 0.000030, 
    0.000030, 0.000030, 0.000030, 0.000032, 0.000036, 0.000041, 0.000046, 0.000049, 
    0.000049, 0.000048, 0.000044, 0.000039, 0.000034, 0.000028, 0.000025, 0.000021, 
    0.000014, 0.000014, 0.000015, 0.000016, 0.000018, 0.000021, 0.000024, 0.000026, 
    0.000027, 0.000028, 0.000027, 0.000024, 0.000022, 0.000019, 0.000016, 0.000014, 
    0.000006, 0.000006, 0.000006, 0.000007, 0.000008, 0.000010, 0.000012, 0.000014, 
    0.000015, 0.000016, 0.000016, 0.000015, 0.000014, 0.000012, 0.000011, 0.000009, 
    0.000002, 0.000002, 0.000002, 0.000003, 0.000003, 0.000004, 0.000005, 0.000006, 
    0.000008, 0.000008, 0.000009, 0.000009, 0.000008, 0.000008, 0.000007, 0.000005, 
    0.000000, 0.000000, 0.000000, 0.000001, 0.000001, 0.000001, 0.000002, 0.000003, 
    0.000003, 0.000004, 0.000004, 0.000005, 0.000005, 0.000004, 0.000004, 0.000004, 
    0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000001, 
    0.000001, 0.000001, 0.000002, 0.000002, 0.000002, 0.000002, 0.000002, 0.000002, 
    0.998473, 0.807692, 0.556882, 0.364755, 0.235517, 0.153018, 0.101286, 0.068827, 
    0.048234, 0.034948, 0.026210, 0.020344, 0.016322, 0.013515, 0.011518, 0.010074, 
    0.364253, 0.360572, 0.326308, 0.253502, 0.178079, 0.120660, 0.081477, 0.056228, 
    0.039822, 0.028576, 0.021117, 0.016151, 0.012544, 0.010082, 0.008318, 0.007093, 
    0.138937, 0.138664, 0.134769, 0.120947, 0.097421, 0.073147, 0.053855, 0.038062, 
    0.028357, 0.020457, 0.015286, 0.011543, 0.009147, 0.007172, 0.005884, 0.004869, 
    0.056934, 0.056965, 0.056793, 0.054784, 0.049247, 0.040656, 0.032062, 0.024197, 
    0.018353, 0.013866, 0.010556, 0.008103, 0.006336, 0.004986, 0.003983, 0.003305, 
    0.025156, 0.025193, 0.025397, 0.025407, 0.024436, 0.022011, 0.018409, 0.014789, 
    0.011664, 0.009155, 0.007056, 0.005458, 0.004315, 0.003468, 0.002752, 0.002243, 
    0.011869, 0.011891, 0.012051, 0.012311, 0.012326, 0.011776, 0.010498, 0.009012, 
    0.007345, 0.005925, 0.004727, 0.003739, 0.003018, 0.002404, 0.001938, 0.001598, 
    0.005892, 0.005903, 0.005994, 0.006191, 0.006392, 0.006360, 0.006027, 0.005390, 
    0.004617, 0.003826, 0.003120, 0.002517, 0.002036, 0.001635, 0.001333, 0.001096, 
    0.003027, 0.003033, 0.003084, 0.003211, 0.003374, 0.003481, 0.003442, 0.003217, 
    0.002848, 0.002447, 0.002064, 0.001726, 0.001433, 0.001154, 0.000946, 0.000721, 
    0.001583, 0.001586, 0.001614, 0.001689, 0.001802, 0.001910, 0.001954, 0.001916, 
    0.001772, 0.001573, 0.001371, 0.001149, 0.000960, 0.000782, 0.000652, 0.000532, 
    0.000827, 0.000829, 0.000845, 0.000888, 0.000962, 0.001044, 0.001107, 0.001117, 
    0.001078, 0.000999, 0.000891, 0.000775, 0.000653, 0.000549, 0.000461, 0.000384, 
    0.000423, 0.000424, 0.000433, 0.000458, 0.000503, 0.000559, 0.000613, 0.000645, 
    0.000649, 0.000623, 0.000573, 0.000506, 0.000441, 0.000368, 0.000320, 0.000271, 
    0.000205, 0.000206, 0.000211, 0.000225, 0.000252, 0.000289, 0.000329, 0.000360, 
    0.000374, 0.000376, 0.000357, 0.000328, 0.000292, 0.000255, 0.000216, 0.000185, 
    0.000090, 0.000090, 0.000092, 0.000100, 0.000116, 0.000138, 0.000164, 0.000190, 
    0.000208, 0.000216, 0.000217, 0.000202, 0.000188, 0.000167, 0.000147, 0.000122, 
    0.000032, 0.000032, 0.000033, 0.000037, 0.000045, 0.000058, 0.000074, 0.000091, 
    0.000107, 0.000118, 0.000122, 0.000122, 0.000117, 0.000108, 0.000096, 0.000077, 
    0.000006, 0.000006, 0.000007, 0.000009, 0.000012, 0.000019, 0.000027, 0.000037, 
    0.000048, 0.000056, 0.000063, 0.000065, 0.000066, 0.000063, 0.000058, 0.000057, 
    0.000000, 0.000000, 0.000000, 0.000001, 0.000001, 0.000003, 0.000006, 0.000010, 
    0.000015, 0.000021, 0.000026, 0.000029, 0.000034, 0.000030, 0.000036, 0.000030, 
    0.998956, 0.852187, 0.639145, 0.457077, 0.320699, 0.224464, 0.158456, 0.113683, 
    0.083330, 0.062629, 0.048370, 0.038425, 0.031391, 0.026352, 0.022688, 0.019989, 
    0.499657, 0.495195, 0.454386, 0.367158, 0.272862, 0.195877, 0.139388, 0.100370, 
    0.073615, 0.054650, 0.041572, 0.032535, 0.025866, 0.021190, 0.017764, 0.015302, 
    0.252667, 0.251945, 0.243910, 0.219204, 0.179522, 0.138476, 0.104676, 0.076627, 
    0.058145, 0.043271, 0.033070, 0.025589, 0.020549, 0.016501, 0.013680, 0.011504, 
    0.130254, 0.130155, 0.128586, 0.122186, 0.108725, 0.089996, 0.071602, 0.054998, 
    0.042333, 0.032562, 0.025202, 0.019695, 0.015639, 0.012539, 0.010173, 0.008535, 
    0.068675, 0.068690, 0.068578, 0.067245, 0.063235, 0.056093, 0.046792, 0.037731, 
    0.029980, 0.023727, 0.018551, 0.014581, 0.011666, 0.009464, 0.007629, 0.006286, 
    0.036993, 0.037022, 0.037195, 0.037234, 0.036332, 0.033910, 0.029847, 0.025412, 
    0.020771, 0.016820, 0.013515, 0.010797, 0.008767, 0.007070, 0.005747, 0.004779, 
    0.020267, 0.020289, 0.020456, 0.020751, 0.020866, 0.020245, 0.018800, 0.016622, 
    0.014167, 0.011755, 0.009624, 0.007815, 0.006363, 0.005150, 0.004227, 0.003497, 
    0.011211, 0.011225, 0.011349, 0.011633, 0.011936, 0.012004, 0.011611, 0.010692, 
    0.009406, 0.008058, 0.006795, 0.005683, 0.004729, 0.003840, 0.003160, 0.002451, 
    0.006200, 0.006209, 0.006290, 0.006496, 0.006787, 0.007021, 0.007032, 0.006778, 
    0.006208, 0.005482, 0.004762, 0.004003, 0.003348, 0.002745, 0.002293, 0.001882, 
    0.003383, 0.003388, 0.003441, 0.003578, 0.003803, 0.004039, 0.004196, 0.004169, 
    0.003976, 0.003656, 0.003249, 0.002821, 0.002383, 0.002008, 0.001686, 0.001412, 
    0.001788, 0.001791, 0.001823, 0.001912, 0.002066, 0.002253, 0.002425, 0.002512, 
    0.002497, 0.002378, 0.002178, 0.001922, 0.001674, 0.001402, 0.001216, 0.001031, 
    0.000891, 0.000892, 0.000911, 0.000966, 0.001065, 0.001201, 0.001346, 0.001451, 
    0.001493, 0.001490, 0.001407, 0.001287, 0.001146, 0.001001, 0.000849, 0.000730, 
    0.000397, 0.000398, 0.000409, 0.000441, 0.000502, 0.000590, 0.000692, 0.000789, 
    0.000856, 0.000881, 0.000882, 0.000819, 0.000761, 0.000677, 0.000594, 0.000496, 
    0.000142, 0.000143, 0.000149, 0.000166, 0.000200, 0.000254, 0.000319, 0.000387, 
    0.000453, 0.000495, 0.000508, 0.000507, 0.000487, 0.000449, 0.000400, 0.000321, 
    0.000029, 0.000029, 0.000032, 0.000039, 0.000056, 0.000083, 0.000120, 0.000160, 
    0.000206, 0.000239, 0.000269, 0.000278, 0.000283, 0.000268, 0.000249, 0.000241, 
    0.000000, 0.000000, 0.000000, 0.000002, 0.000006, 0.000013, 0.000026, 0.000043, 
    0.000066, 0.000091, 0.000113, 0.000127, 0.000151, 0.000134, 0.000157, 0.000133, 
    0.999185, 0.876361, 0.688038, 0.517051, 0.380937, 0.279086, 0.205309, 0.152737, 
    0.115505, 0.089128, 0.070353, 0.056887, 0.047133, 0.040002, 0.034729, 0.030787, 
    0.581881, 0.577268, 0.534931, 0.443530, 0.341964, 0.255195, 0.188329, 0.139920, 
    0.105394, 0.080220, 0.062336, 0.049649, 0.040130, 0.033324, 0.028258, 0.024537, 
    0.340255, 0.339255, 0.328697, 0.297332, 0.247497, 0.195293, 0.151041, 0.113546, 
    0.087704, 0.066764, 0.051945, 0.040908, 0.033237, 0.027114, 0.022686, 0.019292, 
    0.200043, 0.199801, 0.196847, 0.186414, 0.166019, 0.138569, 0.111574, 0.087106, 
    0.068022, 0.053113, 0.041691, 0.033042, 0.026560, 0.021578, 0.017721, 0.014993, 
    0.118215, 0.118175, 0.117483, 0.114246, 0.106533, 0.094140, 0.078791, 0.063981, 
    0.051282, 0.040952, 0.032400, 0.025785, 0.020833, 0.017046, 0.013903, 0.011557, 
    0.070107, 0.070123, 0.070121, 0.069452, 0.066880, 0.061723, 0.054060, 0.045940, 
    0.037717, 0.030702, 0.024839, 0.020013, 0.016353, 0.013311, 0.010904, 0.009130, 
    0.041592, 0.041614, 0.041770, 0.041903, 0.041463, 0.039623, 0.036361, 0.031951, 
    0.027187, 0.022611, 0.018588, 0.015185, 0.012438, 0.010137, 0.008370, 0.006963, 
    0.024558, 0.024577, 0.024746, 0.025090, 0.025323, 0.025015, 0.023830, 0.021726, 
    0.019032, 0.016280, 0.013737, 0.011506, 0.009600, 0.007849, 0.006484, 0.005099, 
    0.014324, 0.014339, 0.014473, 0.014797, 0.015211, 0.015445, 0.015212, 0.014467, 
    0.013149, 0.011569, 0.010027, 0.008448, 0.007082, 0.005838, 0.004889, 0.004032, 
    0.008164, 0.008174, 0.008273, 0.008524, 0.008921, 0.009302, 0.009493, 0.009305, 
    0.008787, 0.008028, 0.007112, 0.006170, 0.005223, 0.004410, 0.003708, 0.003116, 
    0.004473, 0.004479, 0.004544, 0.004727, 0.005034, 0.005393, 0.005705, 0.005825, 
    0.005727, 0.005414, 0.004938, 0.004354, 0.003790, 0.003186, 0.002760, 0.002345, 
    0.002293, 0.002298, 0.002340, 0.002462, 0.002679, 0.002970, 0.003271, 0.003478, 
    0.003543, 0.003506, 0.003295, 0.003007, 0.002674, 0.002337, 0.001986, 0.001708, 
    0.001048, 0.001051, 0.001076, 0.001153, 0.001296, 0.001499, 0.001730, 0.001946, 
    0.002092, 0.002138, 0.002126, 0.001973, 0.001829, 0.001627, 0.001427, 0.001196, 
    0.000384, 0.000385, 0.000399, 0.000443, 0.000527, 0.000659, 0.000816, 0.000980, 
    0.001134, 0.001233, 0.001261, 0.001253, 0.001201, 0.001106, 0.000985, 0.000795, 
    0.000080, 0.000080, 0.000087, 0.000107, 0.000149, 0.000218, 0.000312, 0.000414, 
    0.000528, 0.000611, 0.000685, 0.000708, 0.000718, 0.000681, 0.000633, 0.000611, 
    0.000000, 0.000000, 0.000001, 0.000006, 0.000016, 0.000035, 0.000068, 0.000115, 
    0.000175, 0.000239, 0.000297, 0.000333, 0.000395, 0.000353, 0.000411, 0.000348, 
    0.999308, 0.890602, 0.718490, 0.556538, 0.422807, 0.319049, 0.241241, 0.183979, 
    0.142216, 0.111841, 0.089711, 0.073512, 0.061569, 0.052704, 0.046060, 0.041037, 
    0.632497, 0.627926, 0.585711, 0.493925, 0.390218, 0.298974, 0.226295, 0.171960, 
    0.132103, 0.102411, 0.080846, 0.065253, 0.053386, 0.044779, 0.038294, 0.033458, 
    0.401801, 0.400658, 0.388772, 0.353811, 0.298274, 0.239433, 0.188483, 0.144511, 
    0.113265, 0.087683, 0.069168, 0.055191, 0.045269, 0.037346, 0.031477, 0.026988, 
    0.255716, 0.255370, 0.251419, 0.238126, 0.212831, 0.179150, 0.145833, 0.115388, 
    0.091218, 0.072091, 0.057236, 0.045860, 0.037219, 0.030533, 0.025307, 0.021548, 
    0.162647, 0.162550, 0.161301, 0.156338, 0.145412, 0.128573, 0.108154, 0.088470, 
    0.071494, 0.057559, 0.045980, 0.036947, 0.030089, 0.024791, 0.020401, 0.017075, 
    0.103097, 0.103089, 0.102832, 0.101300, 0.096922, 0.089010, 0.077891, 0.066261, 
    0.054665, 0.044734, 0.036416, 0.029549, 0.024280, 0.019906, 0.016413, 0.013818, 
    0.064890, 0.064905, 0.064974, 0.064756, 0.063484, 0.060148, 0.054848, 0.048071, 
    0.040914, 0.034124, 0.028166, 0.023127, 0.019040, 0.015611, 0.012952, 0.010827, 
    0.040353, 0.040373, 0.040539, 0.040810, 0.040753, 0.039796, 0.037544, 0.034021, 
    0.029734, 0.025429, 0.021484, 0.018028, 0.015082, 0.012399, 0.010280, 0.008164, 
    0.024620, 0.024639, 0.024804, 0.025177, 0.025586, 0.025641, 0.024957, 0.023511, 
    0.021256, 0.018657, 0.016151, 0.013636, 0.011456, 0.009485, 0.007962, 0.006593, 
    0.014588, 0.014602, 0.014741, 0.015083, 0.015599, 0.016039, 0.016148, 0.015663, 
    0.014680, 0.013346, 0.011795, 0.010228, 0.008675, 0.007337, 0.006179, 0.005209, 
    0.008264, 0.008274, 0.008374, 0.008652, 0.009106, 0.009618, 0.010026, 0.010118, 
    0.009857, 0.009261, 0.008419, 0.007417, 0.006455, 0.005442, 0.004713, 0.004009, 
    0.004362, 0.004368, 0.004439, 0.004639, 0.004991, 0.005452, 0.005917, 0.006216, 
    0.006275, 0.006163, 0.005767, 0.005252, 0.004668, 0.004080, 0.003476, 0.002991, 
    0.002044, 0.002048, 0.002093, 0.002227, 0.002475, 0.002823, 0.003212, 0.003568, 
    0.003799, 0.003858, 0.003814, 0.003537, 0.003271, 0.002908, 0.002552, 0.002145, 
    0.000764, 0.000766, 0.000793, 0.000873, 0.001027, 0.001267, 0.001548, 0.001839, 
    0.002108, 0.002277, 0.002320, 0.002299, 0.002198, 0.002024, 0.001803, 0.001461, 
    0.000162, 0.000163, 0.000175, 0.000214, 0.000294, 0.000425, 0.000601, 0.000793, 
    0.001003, 0.001157, 0.001291, 0.001333, 0.001347, 0.001278, 0.001189, 0.001145, 
    0.000000, 0.000000, 0.000003, 0.000012, 0.000031, 0.000070, 0.000133, 0.000225, 
    0.000341, 0.000466, 0.000577, 0.000647, 0.000763, 0.000684, 0.000792, 0.000672, 
    0.999374, 0.898693, 0.736559, 0.580993, 0.449839, 0.345890, 0.266275, 0.206479, 
    0.162030, 0.129129, 0.104774, 0.086691, 0.073189, 0.063054, 0.055385, 0.049536, 
    0.661910, 0.657425, 0.615791, 0.524896, 0.421249, 0.328404, 0.252861, 0.195181, 
    0.152056, 0.119432, 0.095363, 0.077723, 0.064150, 0.054204, 0.046641, 0.040943, 
    0.441042, 0.439836, 0.427355, 0.390719, 0.332390, 0.270087, 0.215354, 0.167452, 
    0.132708, 0.103993, 0.082881, 0.066771, 0.055170, 0.045878, 0.038887, 0.033538, 
    0.294528, 0.294119, 0.289572, 0.274562, 0.246299, 0.208773, 0.171432, 0.137043, 
    0.109377, 0.087249, 0.069880, 0.056457, 0.046155, 0.038134, 0.031824, 0.027228, 
    0.196358, 0.196220, 0.194560, 0.188358, 0.175157, 0.155186, 0.131181, 0.107991, 
    0.087870, 0.071222, 0.057323, 0.046402, 0.038023, 0.031501, 0.026092, 0.021952, 
    0.130185, 0.130154, 0.129663, 0.127383, 0.121515, 0.111398, 0.097564, 0.083175, 
    0.068926, 0.056670, 0.046371, 0.037840, 0.031236, 0.025750, 0.021339, 0.018043, 
    0.085462, 0.085466, 0.085423, 0.084817, 0.082717, 0.078008, 0.070914, 0.062109, 
    0.052926, 0.044267, 0.036667, 0.030233, 0.024994, 0.020590, 0.017148, 0.014391, 
    0.055252, 0.055269, 0.055400, 0.055520, 0.055074, 0.053398, 0.050081, 0.045222, 
    0.039487, 0.033786, 0.028586, 0.024032, 0.020154, 0.016639, 0.013840, 0.011071, 
    0.034928, 0.034947, 0.035118, 0.035472, 0.035771, 0.035531, 0.034308, 0.032116, 
    0.028935, 0.025364, 0.021947, 0.018563, 0.015625, 0.012982, 0.010920, 0.009072, 
    0.021371, 0.021387, 0.021550, 0.021939, 0.022496, 0.022898, 0.022828, 0.021974, 
    0.020482, 0.018556, 0.016374, 0.014197, 0.012059, 0.010216, 0.008617, 0.007281, 
    0.012461, 0.012474, 0.012602, 0.012951, 0.013510, 0.014113, 0.014550, 0.014549, 
    0.014073, 0.013160, 0.011932, 0.010506, 0.009144, 0.007727, 0.006691, 0.005700, 
    0.006749, 0.006758, 0.006854, 0.007125, 0.007595, 0.008200, 0.008793, 0.009148, 
    0.009167, 0.008948, 0.008345, 0.007585, 0.006738, 0.005893, 0.005028, 0.004328, 
    0.003236, 0.003243, 0.003307, 0.003499, 0.003851, 0.004340, 0.004879, 0.005363, 
    0.005665, 0.005721, 0.005629, 0.005214, 0.004814, 0.004279, 0.003755, 0.003164, 
    0.001235, 0.001239, 0.001279, 0.001400, 0.001630, 0.001983, 0.002397, 0.002819, 
    0.003205, 0.003442, 0.003496, 0.003454, 0.003298, 0.003034, 0.002704, 0.002200, 
    0.000267, 0.000268, 0.000287, 0.000348, 0.000472, 0.000674, 0.000944, 0.001237, 
    0.001554, 0.001787, 0.001986, 0.002048, 0.002065, 0.001959, 0.001823, 0.001751, 
    0.000000, 0.000000, 0.000004, 0.000019, 0.000050, 0.000111, 0.000212, 0.000358, 
    0.000540, 0.000737, 0.000912, 0.001021, 0.001200, 0.001078, 0.001242, 0.001057, 
    0.999398, 0.902087, 0.744663, 0.592641, 0.463438, 0.360070, 0.280087, 0.219377, 
    0.173770, 0.139667, 0.114179, 0.095087, 0.080716, 0.069849, 0.061572, 0.055222, 
    0.674640, 0.670233, 0.629187, 0.539432, 0.436723, 0.343919, 0.267555, 0.208557, 
    0.163950, 0.129881, 0.104495, 0.085730, 0.071180, 0.060447, 0.052235, 0.046004, 
    0.460273, 0.459054, 0.446446, 0.409395, 0.350270, 0.286815, 0.230600, 0.180954, 
    0.144502, 0.114162, 0.091629, 0.074305, 0.061716, 0.051600, 0.043914, 0.038026, 
    0.315614, 0.315178, 0.310378, 0.294633, 0.265073, 0.225812, 0.186569, 0.150212, 
    0.120704, 0.096919, 0.078110, 0.063476, 0.052164, 0.043314, 0.036319, 0.031181, 
    0.216387, 0.216225, 0.214342, 0.207474, 0.193059, 0.171416, 0.145472, 0.120342, 
    0.098427, 0.080185, 0.064891, 0.052806, 0.043466, 0.036156, 0.030087, 0.025408, 
    0.147611, 0.147563, 0.146917, 0.144154, 0.137355, 0.125888, 0.110408, 0.094337, 
    0.078460, 0.064752, 0.053195, 0.043592, 0.036111, 0.029888, 0.024863, 0.021088, 
    0.099677, 0.099672, 0.099536, 0.098627, 0.095918, 0.090252, 0.081943, 0.071788, 
    0.061263, 0.051365, 0.042668, 0.035295, 0.029272, 0.024201, 0.020213, 0.017013, 
    0.066236, 0.066248, 0.066335, 0.066299, 0.065506, 0.063247, 0.059119, 0.053286, 
    0.046522, 0.039836, 0.033752, 0.028422, 0.023883, 0.019780, 0.016494, 0.013261, 
    0.042986, 0.043005, 0.043163, 0.043461, 0.043608, 0.043068, 0.041374, 0.038577, 
    0.034685, 0.030385, 0.026290, 0.022270, 0.018775, 0.015640, 0.013178, 0.010975, 
    0.026964, 0.026981, 0.027151, 0.027544, 0.028077, 0.028381, 0.028103, 0.026911, 
    0.024990, 0.022588, 0.019913, 0.017266, 0.014685, 0.012457, 0.010521, 0.008905, 
    0.016093, 0.016107, 0.016251, 0.016637, 0.017242, 0.017869, 0.018273, 0.018151, 
    0.017466, 0.016277, 0.014730, 0.012964, 0.011285, 0.009552, 0.008273, 0.007055, 
    0.008907, 0.008918, 0.009032, 0.009351, 0.009897, 0.010590, 0.011252, 0.011618, 
    0.011576, 0.011246, 0.010461, 0.009496, 0.008432, 0.007377, 0.006303, 0.005428, 
    0.004358, 0.004366, 0.004446, 0.004683, 0.005115, 0.005708, 0.006356, 0.006928, 
    0.007269, 0.007308, 0.007164, 0.006630, 0.006113, 0.005432, 0.004769, 0.004024, 
    0.001694, 0.001699, 0.001750, 0.001906, 0.002201, 0.002650, 0.003171, 0.003700, 
    0.004177, 0.004465, 0.004523, 0.004458, 0.004250, 0.003908, 0.003484, 0.002842, 
    0.000372, 0.000374, 0.000400, 0.000481, 0.000646, 0.000912, 0.001265, 0.001647, 
    0.002057, 0.002359, 0.002612, 0.002690, 0.002708, 0.002569, 0.002390, 0.002291, 
    0.000000, 0.000000, 0.000005, 0.000026, 0.000068, 0.000151, 0.000288, 0.000485, 
    0.000729, 0.000992, 0.001226, 0.001372, 0.001606, 0.001446, 0.001660, 0.001414, 
    0.999384, 0.901026, 0.743098, 0.591532, 0.463245, 0.360823, 0.281591, 0.221380, 
    0.176046, 0.142046, 0.116551, 0.097385, 0.082907, 0.071922, 0.063527, 0.057068, 
    0.671538, 0.667182, 0.626567, 0.537799, 0.436362, 0.344729, 0.269216, 0.210722, 
    0.166342, 0.132323, 0.106871, 0.087987, 0.073288, 0.062410, 0.054060, 0.047703, 
    0.459468, 0.458275, 0.445897, 0.409424, 0.351120, 0.288460, 0.232813, 0.183484, 
    0.147109, 0.116713, 0.094037, 0.076535, 0.063762, 0.053472, 0.045616, 0.039592, 
    0.317648, 0.317218, 0.312474, 0.296889, 0.267579, 0.228577, 0.189496, 0.153166, 
    0.123554, 0.099581, 0.080549, 0.065683, 0.054145, 0.045091, 0.037917, 0.032621, 
    0.220393, 0.220228, 0.218320, 0.211392, 0.196881, 0.175108, 0.148991, 0.123634, 
    0.101449, 0.082912, 0.067324, 0.054963, 0.045369, 0.037835, 0.031573, 0.026725, 
    0.152536, 0.152483, 0.151788, 0.148889, 0.141857, 0.130078, 0.114240, 0.097792, 
    0.081536, 0.067464, 0.055570, 0.045663, 0.037916, 0.031461, 0.026236, 0.022298, 
    0.104680, 0.104670, 0.104487, 0.103443, 0.100491, 0.094484, 0.085775, 0.075197, 
    0.064256, 0.053973, 0.044926, 0.037245, 0.030955, 0.025653, 0.021467, 0.018104, 
    0.070761, 0.070770, 0.070823, 0.070685, 0.069700, 0.067158, 0.062678, 0.056458, 
    0.049304, 0.042253, 0.035840, 0.030220, 0.025431, 0.021106, 0.017632, 0.014221, 
    0.046738, 0.046754, 0.046893, 0.047129, 0.047152, 0.046418, 0.044465, 0.041369, 
    0.037157, 0.032546, 0.028165, 0.023885, 0.020160, 0.016824, 0.014194, 0.011842, 
    0.029838, 0.029854, 0.030017, 0.030384, 0.030858, 0.031056, 0.030623, 0.029229, 
    0.027081, 0.024444, 0.021539, 0.018680, 0.015901, 0.013502, 0.011415, 0.009675, 
    0.018121, 0.018135, 0.018280, 0.018665, 0.019260, 0.019854, 0.020193, 0.019968, 
    0.019148, 0.017804, 0.016092, 0.014160, 0.012327, 0.010448, 0.009051, 0.007725, 
    0.010200, 0.010212, 0.010332, 0.010665, 0.011231, 0.011941, 0.012606, 0.012946, 
    0.012846, 0.012439, 0.011550, 0.010474, 0.009298, 0.008136, 0.006959, 0.005995, 
    0.005073, 0.005081, 0.005169, 0.005426, 0.005892, 0.006529, 0.007217, 0.007816, 
    0.008162, 0.008178, 0.007995, 0.007393, 0.006810, 0.006051, 0.005313, 0.004489, 
    0.002003, 0.002008, 0.002066, 0.002241, 0.002571, 0.003069, 0.003645, 0.004226, 
    0.004745, 0.005054, 0.005108, 0.005025, 0.004786, 0.004399, 0.003923, 0.003207, 
    0.000447, 0.000449, 0.000478, 0.000572, 0.000762, 0.001066, 0.001469, 0.001903, 
    0.002365, 0.002705, 0.002986, 0.003073, 0.003089, 0.002930, 0.002726, 0.002610, 
    0.000000, 0.000000, 0.000006, 0.000031, 0.000080, 0.000177, 0.000338, 0.000567, 
    0.000851, 0.001156, 0.001426, 0.001594, 0.001862, 0.001679, 0.001920, 0.001639, 
    0.999324, 0.894703, 0.730194, 0.575501, 0.446897, 0.345763, 0.268483, 0.210317, 
    0.166845, 0.134419, 0.110199, 0.092042, 0.078352, 0.067976, 0.060054, 0.053960, 
    0.650077, 0.645743, 0.605398, 0.517443, 0.417597, 0.328315, 0.255451, 0.199454, 
    0.157207, 0.124929, 0.100848, 0.083019, 0.069150, 0.058895, 0.051026, 0.045039, 
    0.435682, 0.434556, 0.422788, 0.387954, 0.332203, 0.272424, 0.219564, 0.172825, 
    0.138524, 0.109863, 0.088526, 0.072063, 0.060067, 0.050386, 0.043005, 0.037340, 
    0.297639, 0.297248, 0.292889, 0.278416, 0.251024, 0.214452, 0.177802, 0.143726, 
    0.115983, 0.093522, 0.075693, 0.061761, 0.050947, 0.042452, 0.035721, 0.030749, 
    0.205419, 0.205273, 0.203557, 0.197234, 0.183867, 0.163690, 0.139393, 0.115768, 
    0.095079, 0.077778, 0.063210, 0.051648, 0.042669, 0.035613, 0.029743, 0.025195, 
    0.142132, 0.142085, 0.141465, 0.138836, 0.132386, 0.121516, 0.106832, 0.091550, 
    0.076412, 0.063291, 0.052186, 0.042926, 0.035677, 0.029628, 0.024732, 0.021036, 
    0.097881, 0.097872, 0.097706, 0.096747, 0.094021, 0.088451, 0.080357, 0.070507, 
    0.060304, 0.050703, 0.042245, 0.035056, 0.029164, 0.024193, 0.020262, 0.017103, 
    0.066585, 0.066592, 0.066635, 0.066491, 0.065548, 0.063148, 0.058939, 0.053107, 
    0.046403, 0.039792, 0.033778, 0.028503, 0.024006, 0.019942, 0.016674, 0.013466, 
    0.044350, 0.044365, 0.044485, 0.044681, 0.044661, 0.043922, 0.042041, 0.039094, 
    0.035110, 0.030760, 0.026628, 0.022596, 0.019085, 0.015941, 0.013459, 0.011238, 
    0.028596, 0.028610, 0.028755, 0.029077, 0.029481, 0.029614, 0.029149, 0.027785, 
    0.025720, 0.023206, 0.020446, 0.017735, 0.015105, 0.012834, 0.010857, 0.009208, 
    0.017557, 0.017570, 0.017701, 0.018049, 0.018579, 0.019098, 0.019370, 0.019110, 
    0.018294, 0.016991, 0.015349, 0.013505, 0.011759, 0.009973, 0.008641, 0.007379, 
    0.009998, 0.010009, 0.010120, 0.010427, 0.010947, 0.011595, 0.012193, 0.012483, 
    0.012357, 0.011943, 0.011078, 0.010041, 0.008913, 0.007800, 0.006676, 0.005753, 
    0.005032, 0.005041, 0.005123, 0.005366, 0.005805, 0.006401, 0.007043, 0.007597, 
    0.007908, 0.007906, 0.007716, 0.007131, 0.006565, 0.005834, 0.005122, 0.004332, 
    0.002011, 0.002016, 0.002073, 0.002242, 0.002559, 0.003037, 0.003588, 0.004141, 
    0.004632, 0.004921, 0.004966, 0.004880, 0.004644, 0.004268, 0.003806, 0.003116, 
    0.000454, 0.000457, 0.000485, 0.000578, 0.000765, 0.001063, 0.001456, 0.001879, 
    0.002328, 0.002656, 0.002928, 0.003010, 0.003023, 0.002867, 0.002667, 0.002551, 
    0.000000, 0.000000, 0.000006, 0.000031, 0.000080, 0.000177, 0.000337, 0.000565, 
    0.000846, 0.001148, 0.001414, 0.001581, 0.001843, 0.001663, 0.001897, 0.001621, 
    0.999195, 0.880736, 0.701339, 0.539038, 0.408909, 0.309880, 0.236370, 0.182410, 
    0.142929, 0.114003, 0.092717, 0.076955, 0.065191, 0.056349, 0.049645, 0.044517, 
    0.602849, 0.598534, 0.558491, 0.471618, 0.374322, 0.289351, 0.221728, 0.170944, 
    0.133341, 0.104999, 0.084133, 0.068851, 0.057054, 0.048396, 0.041792, 0.036804, 
    0.381573, 0.380572, 0.369979, 0.338339, 0.287623, 0.233628, 0.186538, 0.145376, 
    0.115721, 0.091081, 0.072964, 0.059081, 0.049069, 0.040991, 0.034898, 0.030217, 
    0.249640, 0.249332, 0.245770, 0.233632, 0.210303, 0.178954, 0.147636, 0.118643, 
    0.095258, 0.076444, 0.061608, 0.050074, 0.041172, 0.034199, 0.028695, 0.024655, 
    0.166839, 0.166737, 0.165468, 0.160548, 0.149834, 0.133374, 0.113367, 0.093905, 
    0.076904, 0.062741, 0.050832, 0.041412, 0.034135, 0.028436, 0.023691, 0.020034, 
    0.112793, 0.112767, 0.112366, 0.110478, 0.105581, 0.097085, 0.085397, 0.073175, 
    0.060997, 0.050454, 0.041536, 0.034105, 0.028309, 0.023469, 0.019562, 0.016619, 
    0.076454, 0.076453, 0.076377, 0.075761, 0.073818, 0.069620, 0.063376, 0.055665, 
    0.047622, 0.040022, 0.033322, 0.027624, 0.022959, 0.019025, 0.015919, 0.013427, 
    0.051496, 0.051505, 0.051567, 0.051532, 0.050919, 0.049186, 0.046019, 0.041534, 
    0.036321, 0.031158, 0.026450, 0.022317, 0.018790, 0.015596, 0.013035, 0.010509, 
    0.034126, 0.034138, 0.034244, 0.034432, 0.034479, 0.033984, 0.032600, 0.030372, 
    0.027310, 0.023942, 0.020736, 0.017593, 0.014858, 0.012404, 0.010471, 0.008740, 
    0.021976, 0.021988, 0.022103, 0.022364, 0.022701, 0.022838, 0.022516, 0.021493, 
    0.019918, 0.017985, 0.015854, 0.013756, 0.011715, 0.009953, 0.008420, 0.007140, 
    0.013518, 0.013528, 0.013629, 0.013899, 0.014312, 0.014721, 0.014942, 0.014752, 
    0.014133, 0.013134, 0.011868, 0.010444, 0.009095, 0.007713, 0.006684, 0.005708, 
    0.007731, 0.007740, 0.007824, 0.008059, 0.008456, 0.008953, 0.009413, 0.009635, 
    0.009538, 0.009220, 0.008553, 0.007753, 0.006882, 0.006024, 0.005155, 0.004443, 
    0.003915, 0.003922, 0.003985, 0.004170, 0.004505, 0.004960, 0.005450, 0.005872, 
    0.006108, 0.006104, 0.005956, 0.005504, 0.005067, 0.004503, 0.003954, 0.003344, 
    0.001577, 0.001581, 0.001624, 0.001754, 0.001997, 0.002363, 0.002786, 0.003209, 
    0.003584, 0.003805, 0.003837, 0.003769, 0.003587, 0.003296, 0.002939, 0.002407, 
    0.000359, 0.000361, 0.000384, 0.000456, 0.000600, 0.000831, 0.001135, 0.001461, 
    0.001807, 0.002060, 0.002268, 0.002330, 0.002340, 0.002219, 0.002064, 0.001974, 
    0.000000, 0.000000, 0.000005, 0.000024, 0.000063, 0.000138, 0.000263, 0.000441, 
    0.000660, 0.000894, 0.001101, 0.001230, 0.001432, 0.001294, 0.001474, 0.001259, 
    0.998931, 0.853322, 0.645781, 0.469891, 0.337669, 0.243085, 0.176845, 0.130770, 
    0.098674, 0.076175, 0.060257, 0.048873, 0.040631, 0.034600, 0.030132, 0.026782, 
    0.512646, 0.508425, 0.469409, 0.385413, 0.293664, 0.217177, 0.159458, 0.118331, 
    0.089253, 0.068104, 0.053109, 0.042481, 0.034477, 0.028747, 0.024470, 0.021322, 
    0.281721, 0.280959, 0.272576, 0.246945, 0.205661, 0.162387, 0.125882, 0.094896, 
    0.073678, 0.056352, 0.044092, 0.034917, 0.028532, 0.023395, 0.019673, 0.016808, 
    0.162447, 0.162282, 0.160128, 0.152146, 0.136101, 0.114150, 0.092427, 0.072597, 
    0.057075, 0.044863, 0.035462, 0.028297, 0.022897, 0.018719, 0.015475, 0.013158, 
    0.096946, 0.096920, 0.096421, 0.093950, 0.087910, 0.078053, 0.065712, 0.053719, 
    0.043362, 0.034877, 0.027802, 0.022292, 0.018137, 0.014937, 0.012273, 0.010267, 
    0.059278, 0.059288, 0.059267, 0.058681, 0.056531, 0.052269, 0.045953, 0.039239, 
    0.032417, 0.026562, 0.021638, 0.017561, 0.014443, 0.011839, 0.009769, 0.008229, 
    0.036816, 0.036830, 0.036920, 0.036930, 0.036411, 0.034710, 0.031835, 0.028025, 
    0.023933, 0.020006, 0.016543, 0.013603, 0.011214, 0.009208, 0.007649, 0.006404, 
    0.023025, 0.023037, 0.023144, 0.023336, 0.023370, 0.022907, 0.021696, 0.019730, 
    0.017293, 0.014827, 0.012556, 0.010559, 0.008852, 0.007289, 0.006057, 0.004818, 
    0.014356, 0.014366, 0.014457, 0.014662, 0.014889, 0.014917, 0.014524, 0.013696, 
    0.012398, 0.010899, 0.009451, 0.007994, 0.006729, 0.005583, 0.004697, 0.003898, 
    0.008811, 0.008818, 0.008890, 0.009066, 0.009328, 0.009541, 0.009563, 0.009248, 
    0.008654, 0.007863, 0.006952, 0.006034, 0.005126, 0.004344, 0.003666, 0.003097, 
    0.005227, 0.005232, 0.005284, 0.005426, 0.005657, 0.005909, 0.006097, 0.006105, 
    0.005914, 0.005537, 0.005025, 0.004427, 0.003856, 0.003258, 0.002824, 0.002407, 
    0.002915, 0.002919, 0.002956, 0.003063, 0.003248, 0.003487, 0.003722, 0.003859, 
    0.003859, 0.003763, 0.003508, 0.003188, 0.002833, 0.002478, 0.002116, 0.001823, 
    0.001454, 0.001456, 0.001482, 0.001558, 0.001697, 0.001890, 0.002102, 0.002292, 
    0.002407, 0.002421, 0.002377, 0.002199, 0.002029, 0.001804, 0.001584, 0.001335, 
    0.000581, 0.000583, 0.000599, 0.000649, 0.000744, 0.000889, 0.001057, 0.001227, 
    0.001382, 0.001475, 0.001493, 0.001471, 0.001402, 0.001289, 0.001149, 0.000937, 
    0.000132, 0.000133, 0.000141, 0.000168, 0.000223, 0.000310, 0.000426, 0.000551, 
    0.000684, 0.000782, 0.000864, 0.000888, 0.000894, 0.000847, 0.000788, 0.000755, 
    0.000000, 0.000000, 0.000002, 0.000009, 0.000023, 0.000051, 0.000098, 0.000164, 
    0.000246, 0.000333, 0.000410, 0.000459, 0.000535, 0.000482, 0.000551, 0.000470, 
    0.998344, 0.797143, 0.537504, 0.341424, 0.211394, 0.130223, 0.081117, 0.051828, 
    0.034229, 0.023576, 0.016947, 0.012721, 0.009925, 0.008055, 0.006768, 0.005858, 
    0.337443, 0.333691, 0.298994, 0.225571, 0.150459, 0.095309, 0.059855, 0.038683, 
    0.025875, 0.017578, 0.012381, 0.009115, 0.006779, 0.005260, 0.004210, 0.003522, 
    0.103266, 0.102988, 0.099268, 0.086667, 0.066218, 0.046513, 0.032247, 0.021171, 
    0.015230, 0.010304, 0.007342, 0.005257, 0.004043, 0.002978, 0.002389, 0.001890, 
    0.014672, 0.014837, 0.016215, 0.018336, 0.018539, 0.015987, 0.012729, 0.009313, 
    0.006896, 0.005005, 0.003647, 0.002659, 0.001976, 0.001449, 0.001094, 0.000875, 
    0.000000, 0.000024, 0.000359, 0.001418, 0.002847, 0.003697, 0.003564, 0.003035, 
    0.002431, 0.001908, 0.001388, 0.000985, 0.000737, 0.000573, 0.000416, 0.000321, 
    0.000000, 0.000002, 0.000028, 0.000125, 0.000309, 0.000534, 0.000626, 0.000667, 
    0.000550, 0.000445, 0.000351, 0.000253, 0.000207, 0.000146, 0.000117, 0.000092, 
    0.000000, 0.000000, 0.000000, 0.000003, 0.000013, 0.000019, 0.000031, 0.000033, 
    0.000032, 0.000024, 0.000017, 0.000010, 0.000009, 0.000010, 0.000005, 0.000005, 
    0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 
    0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 
    0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 
    0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 
    0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 
    0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 
    0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 
    0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 
    0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 
    0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 
    0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 
    0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 
    0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 
    0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 
    0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 
    0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 
    0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 
    0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 
    0.996677, 0.667311, 0.327500, 0.142552, 0.061662, 0.028722, 0.014758, 0.008311, 
    0.005091, 0.003284, 0.002216, 0.001679, 0.001308, 0.001049, 0.000870, 0.000747, 
    0.000000, 0.002374, 0.013366, 0.014533, 0.009432, 0.005482, 0.003101, 0.002063, 
    0.001402, 0.000796, 0.000436, 0.000362, 0.000253, 0.000182, 0.000138, 0.000114, 
    0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 
    0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 
    0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 
    0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 
    0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 
    0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 
    0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 
    0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 
    0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 
    0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 
    0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 
    0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 
    0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 
    0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 
    0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 
    0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 
    0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 
    0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 
    0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 
    0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 
    0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 
    0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 
    0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 
    0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 
    0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 
    0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 
    0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 
    0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 
    0.987909, 0.306046, 0.047671, 0.010549, 0.003277, 0.001413, 0.000475, 0.000034, 
    0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 
    0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 
    0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 
    0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 
    0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 
    0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 
    0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 
    0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 
    0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 
    0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 
    0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 
    0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 
    0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 
    0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 
    0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 
    0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 
    0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 
    0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 
    0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 
    0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 
    0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 
    0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 
    0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 
    0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 
    0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 
    0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 
    0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 
    0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 
    0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 
    0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 
    0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 
    0.504789, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 
    0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 
    0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 
    0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 
    0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 
    0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 
    0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 
    0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 
    0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 
    0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 
    0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 
    0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 
    0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 
    0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 
    0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 
    0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 
    0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 
    0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 
    0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 
    0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 
    0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 
    0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 
    0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 
    0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 
    0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 
    0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 
    0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 
    0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 
    0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 
    0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 
    0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 
    0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 0.000000, 
];
pub static GGX_GLASS_E: [f32; 4096] = [
    1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 
    1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 
    1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 
    1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 
    1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 
    1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 
    1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 
    1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 
    1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 
    1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 
    1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 
    1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 
    1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 
    1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 
    1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 
    1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 
    1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 
    1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 
    1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 
    1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 
    1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 
    1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 
    1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 
    1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 
    1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 
    1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 
    1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 
    1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 
    1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 
    1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 
    1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 
    1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 
    1.000000, 0.995524, 0.998155, 0.997317, 0.995509, 0.993212, 0.990618, 0.987803, 
    0.984799, 0.981628, 0.978307, 0.974851, 0.971276, 0.967595, 0.963821, 0.959964, 
    1.000000, 0.998982, 0.984323, 0.951136, 0.908714, 0.850635, 0.787804, 0.732298, 
    0.688055, 0.653746, 0.627285, 0.606719, 0.590529, 0.577601, 0.567133, 0.558547, 
    1.000000, 0.999729, 0.996429, 0.982996, 0.954742, 0.911559, 0.857427, 0.801103, 
    0.749968, 0.707120, 0.672491, 0.644873, 0.622837, 0.605138, 0.590789, 0.579037, 
    1.000000, 0.999840, 0.998335, 0.991893, 0.975990, 0.947793, 0.907767, 0.860138, 
    0.811032, 0.765401, 0.725654, 0.692248, 0.664628, 0.641901, 0.623171, 0.607657, 
    1.000000, 0.999882, 0.999020, 0.995314, 0.985739, 0.967418, 0.939047, 0.901851, 
    0.859399, 0.816026, 0.775155, 0.738650, 0.707077, 0.680234, 0.657584, 0.638499, 
    1.000000, 0.999903, 0.999357, 0.997004, 0.990822, 0.978537, 0.958452, 0.930290, 
    0.895584, 0.857219, 0.818335, 0.781393, 0.747824, 0.718178, 0.692431, 0.670262, 
    1.000000, 0.999914, 0.999548, 0.997966, 0.993775, 0.985277, 0.970904, 0.949798, 
    0.922270, 0.889858, 0.854857, 0.819601, 0.785911, 0.754903, 0.727075, 0.702492, 
    1.000000, 0.999922, 0.999667, 0.998567, 0.995636, 0.989621, 0.979225, 0.963460, 
    0.942018, 0.915487, 0.885260, 0.853151, 0.820925, 0.789970, 0.761178, 0.734991, 
    1.000000, 0.999927, 0.999746, 0.998966, 0.996881, 0.992569, 0.985004, 0.973270, 
    0.956803, 0.935620, 0.910384, 0.882284, 0.852747, 0.823133, 0.794528, 0.767660, 
    1.000000, 0.999930, 0.999802, 0.999245, 0.997754, 0.994653, 0.989158, 0.980491, 
    0.968039, 0.951521, 0.931104, 0.907417, 0.881431, 0.854264, 0.826978, 0.800441, 
    1.000000, 0.999933, 0.999842, 0.999447, 0.998389, 0.996179, 0.992233, 0.985932, 
    0.976714, 0.964184, 0.948219, 0.929027, 0.907137, 0.883313, 0.858422, 0.833300, 
    1.000000, 0.999935, 0.999872, 0.999598, 0.998864, 0.997327, 0.994566, 0.990117, 
    0.983515, 0.974365, 0.962408, 0.947588, 0.930082, 0.910291, 0.888784, 0.866215, 
    1.000000, 0.999936, 0.999895, 0.999714, 0.999230, 0.998212, 0.996376, 0.993397, 
    0.988926, 0.982630, 0.974230, 0.963542, 0.950514, 0.935250, 0.918007, 0.899168, 
    1.000000, 0.999937, 0.999913, 0.999805, 0.999516, 0.998908, 0.997807, 0.996009, 
    0.993288, 0.989407, 0.984137, 0.977278, 0.968680, 0.958269, 0.946054, 0.932144, 
    1.000000, 0.999938, 0.999927, 0.999877, 0.999744, 0.999464, 0.998955, 0.998120, 
    0.996847, 0.995011, 0.992483, 0.989127, 0.984816, 0.979434, 0.972886, 0.965108, 
    1.000000, 0.999939, 0.999938, 0.999934, 0.999924, 0.999903, 0.999864, 0.999799, 
    0.999701, 0.999557, 0.999358, 0.999091, 0.998741, 0.998295, 0.997737, 0.997050, 
    1.000000, 0.995507, 0.998712, 0.998947, 0.998578, 0.997922, 0.997085, 0.996126, 
    0.995072, 0.993941, 0.992740, 0.991473, 0.990146, 0.988762, 0.987323, 0.985833, 
    1.000000, 0.998598, 0.978154, 0.943601, 0.926034, 0.904301, 0.868322, 0.824542, 
    0.781410, 0.742601, 0.709356, 0.681427, 0.658074, 0.638493, 0.621980, 0.607956, 
    1.000000, 0.999716, 0.995906, 0.981068, 0.957465, 0.930066, 0.894839, 0.851633, 
    0.805519, 0.761894, 0.723377, 0.690697, 0.663436, 0.640802, 0.621986, 0.606266, 
    1.000000, 0.999851, 0.998414, 0.992042, 0.977414, 0.954804, 0.924494, 0.886523, 
    0.843502, 0.799830, 0.758986, 0.722837, 0.691819, 0.665609, 0.643589, 0.625093, 
    1.000000, 0.999889, 0.999114, 0.995663, 0.986777, 0.970677, 0.946891, 0.915534, 
    0.878080, 0.837514, 0.797177, 0.759567, 0.725978, 0.696750, 0.671674, 0.650293, 
    1.000000, 0.999907, 0.999416, 0.997254, 0.991510, 0.980274, 0.962385, 0.937496, 
    0.906233, 0.870436, 0.832732, 0.795660, 0.761035, 0.729813, 0.702283, 0.678319, 
    1.000000, 0.999917, 0.999581, 0.998116, 0.994193, 0.986252, 0.972986, 0.953662, 
    0.928294, 0.897830, 0.864061, 0.829139, 0.794992, 0.762980, 0.733847, 0.707848, 
    1.000000, 0.999923, 0.999686, 0.998652, 0.995878, 0.990169, 0.980350, 0.965539, 
    0.945371, 0.920155, 0.890933, 0.859283, 0.826923, 0.795340, 0.765586, 0.738263, 
    1.000000, 0.999928, 0.999756, 0.999012, 0.997014, 0.992866, 0.985599, 0.974358, 
    0.958594, 0.938209, 0.913667, 0.885961, 0.856413, 0.826387, 0.797050, 0.769245, 
    1.000000, 0.999931, 0.999807, 0.999268, 0.997820, 0.994800, 0.989444, 0.981009, 
    0.968901, 0.952802, 0.932780, 0.909332, 0.883326, 0.855838, 0.827953, 0.800607, 
    1.000000, 0.999933, 0.999844, 0.999456, 0.998414, 0.996233, 0.992333, 0.986110, 
    0.977013, 0.964638, 0.948817, 0.929684, 0.907688, 0.883543, 0.858103, 0.832233, 
    1.000000, 0.999935, 0.999872, 0.999599, 0.998865, 0.997324, 0.994555, 0.990090, 
    0.983470, 0.974294, 0.962287, 0.947352, 0.929618, 0.909440, 0.887361, 0.864042, 
    1.000000, 0.999936, 0.999894, 0.999710, 0.999215, 0.998174, 0.996296, 0.993244, 
    0.988667, 0.982226, 0.973630, 0.962674, 0.949280, 0.933520, 0.915626, 0.895970, 
    1.000000, 0.999937, 0.999911, 0.999798, 0.999492, 0.998848, 0.997682, 0.995777, 
    0.992894, 0.988785, 0.983209, 0.975954, 0.966851, 0.955804, 0.942804, 0.927942, 
    1.000000, 0.999938, 0.999925, 0.999868, 0.999714, 0.999389, 0.998799, 0.997831, 
    0.996353, 0.994227, 0.991303, 0.987431, 0.982466, 0.976272, 0.968735, 0.959773, 
    1.000000, 0.999939, 0.999935, 0.999920, 0.999881, 0.999796, 0.999642, 0.999388, 
    0.998998, 0.998433, 0.997652, 0.996609, 0.995259, 0.993553, 0.991437, 0.988858, 
    1.000000, 0.995484, 0.998797, 0.999241, 0.999181, 0.998911, 0.998513, 0.998026, 
    0.997472, 0.996865, 0.996214, 0.995523, 0.994795, 0.994033, 0.993237, 0.992409, 
    1.000000, 0.998349, 0.974209, 0.935718, 0.925317, 0.920499, 0.903960, 0.875696, 
    0.841973, 0.807200, 0.774351, 0.744658, 0.718379, 0.695309, 0.675094, 0.657352, 
    1.000000, 0.999672, 0.995029, 0.977400, 0.953579, 0.934110, 0.912728, 0.883446, 
    0.847041, 0.808073, 0.770200, 0.735690, 0.705308, 0.679013, 0.656425, 0.637045, 
    1.000000, 0.999845, 0.998240, 0.991012, 0.975578, 0.955569, 0.932659, 0.904337, 
    0.869620, 0.830993, 0.791821, 0.754887, 0.721628, 0.692478, 0.667294, 0.645678, 
    1.000000, 0.999890, 0.999103, 0.995478, 0.986282, 0.971010, 0.950727, 0.925148, 
    0.893784, 0.857762, 0.819652, 0.782177, 0.747261, 0.715879, 0.688287, 0.664319, 
    1.000000, 0.999910, 0.999437, 0.997289, 0.991521, 0.980619, 0.964321, 0.942620, 
    0.915361, 0.883120, 0.847637, 0.811230, 0.775976, 0.743262, 0.713776, 0.687681, 
    1.000000, 0.999918, 0.999600, 0.998181, 0.994317, 0.986559, 0.974025, 0.956361, 
    0.933409, 0.905438, 0.873526, 0.839434, 0.805088, 0.772072, 0.741428, 0.713665, 
    1.000000, 0.999924, 0.999699, 0.998704, 0.995989, 0.990388, 0.980901, 0.966901, 
    0.948073, 0.924431, 0.896555, 0.865645, 0.833275, 0.801000, 0.770055, 0.741244, 
    1.000000, 0.999928, 0.999764, 0.999043, 0.997084, 0.992988, 0.985852, 0.974958, 
    0.959847, 0.940331, 0.916617, 0.889415, 0.859865, 0.829299, 0.798972, 0.769870, 
    1.000000, 0.999931, 0.999811, 0.999282, 0.997849, 0.994839, 0.989502, 0.981157, 
    0.969278, 0.953542, 0.933896, 0.910658, 0.884536, 0.856530, 0.827748, 0.799206, 
    1.000000, 0.999933, 0.999844, 0.999458, 0.998413, 0.996209, 0.992261, 0.985982, 
    0.976856, 0.964496, 0.948689, 0.929469, 0.907173, 0.882434, 0.856088, 0.829040, 
    1.000000, 0.999935, 0.999871, 0.999593, 0.998842, 0.997255, 0.994395, 0.989788, 
    0.982982, 0.973590, 0.961321, 0.946030, 0.927780, 0.906859, 0.883782, 0.859216, 
    1.000000, 0.999936, 0.999892, 0.999699, 0.999177, 0.998074, 0.996077, 0.992830, 
    0.987972, 0.981160, 0.972097, 0.960557, 0.946422, 0.929724, 0.910661, 0.889602, 
    1.000000, 0.999937, 0.999908, 0.999783, 0.999444, 0.998727, 0.997423, 0.995288, 
    0.992061, 0.987477, 0.981282, 0.973247, 0.963182, 0.950962, 0.936552, 0.920029, 
    1.000000, 0.999938, 0.999922, 0.999850, 0.999658, 0.999250, 0.998505, 0.997278, 
    0.995408, 0.992722, 0.989050, 0.984216, 0.978053, 0.970400, 0.961116, 0.950095, 
    1.000000, 0.999938, 0.999931, 0.999898, 0.999812, 0.999626, 0.999285, 0.998721, 
    0.997854, 0.996600, 0.994874, 0.992592, 0.989665, 0.986004, 0.981511, 0.976082, 
    1.000000, 0.995470, 0.998820, 0.999339, 0.999391, 0.999268, 0.999044, 0.998750, 
    0.998403, 0.998015, 0.997592, 0.997141, 0.996663, 0.996161, 0.995636, 0.995088, 
    1.000000, 0.998198, 0.971817, 0.930371, 0.922318, 0.925309, 0.919761, 0.902635, 
    0.877956, 0.849249, 0.819735, 0.791303, 0.764865, 0.740715, 0.718847, 0.699111, 
    1.000000, 0.999635, 0.994312, 0.974318, 0.949104, 0.933136, 0.919944, 0.900845, 
    0.873549, 0.840896, 0.806242, 0.772470, 0.741142, 0.712891, 0.687809, 0.665699, 
    1.000000, 0.999835, 0.998012, 0.989780, 0.972905, 0.953598, 0.935172, 0.914060, 
    0.886870, 0.854112, 0.818277, 0.782329, 0.748323, 0.717338, 0.689740, 0.665469, 
    1.000000, 0.999888, 0.999035, 0.995039, 0.985048, 0.969624, 0.951390, 0.930209, 
    0.904299, 0.873128, 0.838182, 0.801947, 0.766664, 0.733814, 0.704119, 0.677756, 
    1.000000, 0.999910, 0.999422, 0.997157, 0.991039, 0.979889, 0.964390, 0.945101, 
    0.921403, 0.892777, 0.859980, 0.824863, 0.789544, 0.755725, 0.724472, 0.696266, 
    1.000000, 0.999918, 0.999601, 0.998154, 0.994155, 0.986223, 0.973938, 0.957458, 
    0.936608, 0.911075, 0.881202, 0.848238, 0.813968, 0.780114, 0.747987, 0.718365, 
    1.000000, 0.999924, 0.999704, 0.998708, 0.995943, 0.990231, 0.980764, 0.967245, 
    0.949505, 0.927320, 0.900800, 0.870706, 0.838394, 0.805424, 0.773191, 0.742709, 
    1.000000, 0.999929, 0.999768, 0.999049, 0.997067, 0.992889, 0.985671, 0.974873, 
    0.960188, 0.941379, 0.918391, 0.891619, 0.861981, 0.830739, 0.799222, 0.768563, 
    1.000000, 0.999931, 0.999812, 0.999282, 0.997827, 0.994741, 0.989270, 0.980813, 
    0.968947, 0.953373, 0.933922, 0.910712, 0.884270, 0.855501, 0.825525, 0.795455, 
    1.000000, 0.999933, 0.999843, 0.999451, 0.998378, 0.996090, 0.991979, 0.985471, 
    0.976105, 0.963529, 0.947496, 0.927926, 0.905032, 0.879357, 0.851723, 0.823084, 
    1.000000, 0.999935, 0.999869, 0.999580, 0.998792, 0.997113, 0.994067, 0.989163, 
    0.981965, 0.972104, 0.959284, 0.943310, 0.924168, 0.902079, 0.877533, 0.851223, 
    1.000000, 0.999936, 0.999888, 0.999681, 0.999115, 0.997909, 0.995710, 0.992127, 
    0.986782, 0.979332, 0.969477, 0.956969, 0.941651, 0.923510, 0.902722, 0.879665, 
    1.000000, 0.999937, 0.999904, 0.999761, 0.999372, 0.998543, 0.997023, 0.994525, 
    0.990750, 0.985410, 0.978241, 0.968997, 0.957466, 0.943496, 0.927029, 0.908144, 
    1.000000, 0.999937, 0.999917, 0.999825, 0.999578, 0.999048, 0.998072, 0.996457, 
    0.993989, 0.990456, 0.985656, 0.979393, 0.971475, 0.961718, 0.949955, 0.936062, 
    1.000000, 0.999938, 0.999926, 0.999869, 0.999721, 0.999398, 0.998803, 0.997811, 
    0.996280, 0.994069, 0.991041, 0.987072, 0.982036, 0.975808, 0.968247, 0.959199, 
    1.000000, 0.995461, 0.998829, 0.999382, 0.999487, 0.999434, 0.999296, 0.999100, 
    0.998860, 0.998585, 0.998282, 0.997954, 0.997607, 0.997240, 0.996855, 0.996453, 
    1.000000, 0.998103, 0.970319, 0.926861, 0.919656, 0.926607, 0.927319, 0.917426, 
    0.899596, 0.876395, 0.850738, 0.824633, 0.799301, 0.775354, 0.753047, 0.732427, 
    1.000000, 0.999607, 0.993791, 0.972049, 0.945442, 0.931011, 0.922552, 0.910209, 
    0.889926, 0.863099, 0.832341, 0.800536, 0.769612, 0.740652, 0.714139, 0.690166, 
    1.000000, 0.999825, 0.997811, 0.988708, 0.970436, 0.951016, 0.935127, 0.918881, 
    0.897498, 0.870005, 0.837880, 0.803815, 0.770092, 0.738212, 0.708956, 0.682595, 
    1.000000, 0.999884, 0.998954, 0.994562, 0.983686, 0.967683, 0.950468, 0.932267, 
    0.910577, 0.883652, 0.851951, 0.817480, 0.782503, 0.748810, 0.717498, 0.689069, 
    1.000000, 0.999909, 0.999391, 0.996952, 0.990355, 0.978664, 0.963383, 0.945675, 
    0.924715, 0.899185, 0.868970, 0.835361, 0.800338, 0.765765, 0.733006, 0.702836, 
    1.000000, 0.999918, 0.999589, 0.998068, 0.993820, 0.985495, 0.973094, 0.957289, 
    0.937998, 0.914483, 0.886445, 0.854610, 0.820528, 0.785962, 0.752428, 0.720948, 
    1.000000, 0.999924, 0.999700, 0.998673, 0.995775, 0.989792, 0.980090, 0.966710, 
    0.949679, 0.928606, 0.903190, 0.873768, 0.841437, 0.807716, 0.774117, 0.741845, 
    1.000000, 0.999929, 0.999766, 0.999030, 0.996970, 0.992596, 0.985109, 0.974153, 
    0.959599, 0.941195, 0.918653, 0.892070, 0.862131, 0.830010, 0.797093, 0.764654, 
    1.000000, 0.999931, 0.999811, 0.999267, 0.997754, 0.994510, 0.988761, 0.979987, 
    0.967879, 0.952184, 0.932626, 0.909136, 0.882059, 0.852207, 0.820718, 0.788800, 
    1.000000, 0.999933, 0.999841, 0.999435, 0.998307, 0.995875, 0.991486, 0.984572, 
    0.974732, 0.961657, 0.945074, 0.924795, 0.900909, 0.873888, 0.844547, 0.813909, 
    1.000000, 0.999934, 0.999866, 0.999559, 0.998715, 0.996894, 0.993567, 0.988207, 
    0.980390, 0.969770, 0.956053, 0.938993, 0.918507, 0.894761, 0.868241, 0.839692, 
    1.000000, 0.999936, 0.999884, 0.999657, 0.999029, 0.997678, 0.995191, 0.991123, 
    0.985069, 0.976682, 0.965664, 0.951749, 0.934745, 0.914608, 0.891514, 0.865880, 
    1.000000, 0.999936, 0.999899, 0.999733, 0.999277, 0.998298, 0.996481, 0.993476, 
    0.988932, 0.982531, 0.973996, 0.963072, 0.949531, 0.933205, 0.914035, 0.892129, 
    1.000000, 0.999937, 0.999911, 0.999794, 0.999475, 0.998785, 0.997502, 0.995360, 
    0.992075, 0.987384, 0.981052, 0.972866, 0.962625, 0.950128, 0.935198, 0.917723, 
    1.000000, 0.999937, 0.999920, 0.999833, 0.999610, 0.999115, 0.998195, 0.996651, 
    0.994257, 0.990797, 0.986085, 0.979965, 0.972291, 0.962919, 0.951680, 0.938387, 
    1.000000, 0.995456, 0.998834, 0.999405, 0.999539, 0.999525, 0.999435, 0.999295, 
    0.999117, 0.998910, 0.998677, 0.998424, 0.998153, 0.997867, 0.997566, 0.997251, 
    1.000000, 0.998044, 0.969387, 0.924619, 0.917732, 0.926846, 0.931271, 0.926050, 
    0.913095, 0.894273, 0.872093, 0.848451, 0.824655, 0.801482, 0.779357, 0.758475, 
    1.000000, 0.999588, 0.993432, 0.970478, 0.942768, 0.929012, 0.923325, 0.915364, 
    0.900118, 0.877989, 0.850861, 0.821354, 0.791470, 0.762531, 0.735292, 0.710083, 
    1.000000, 0.999816, 0.997653, 0.987881, 0.968473, 0.948676, 0.934183, 0.921090, 
    0.903870, 0.880572, 0.851806, 0.819833, 0.786900, 0.754718, 0.724360, 0.696375, 
    1.000000, 0.999880, 0.998880, 0.994140, 0.982473, 0.965791, 0.948986, 0.932674, 
    0.913987, 0.890385, 0.861503, 0.828822, 0.794447, 0.760303, 0.727742, 0.697539, 
    1.000000, 0.999907, 0.999355, 0.996737, 0.989653, 0.977332, 0.961925, 0.945129, 
    0.926067, 0.902890, 0.874804, 0.842570, 0.807932, 0.772792, 0.738716, 0.706717, 
    1.000000, 0.999917, 0.999570, 0.997955, 0.993414, 0.984599, 0.971849, 0.956295, 
    0.937991, 0.915916, 0.889270, 0.858314, 0.824335, 0.789060, 0.754140, 0.720803, 
    1.000000, 0.999924, 0.999691, 0.998611, 0.995531, 0.989181, 0.979065, 0.965528, 
    0.948800, 0.928381, 0.903650, 0.874573, 0.841998, 0.807372, 0.772284, 0.738101, 
    1.000000, 0.999929, 0.999760, 0.998991, 0.996809, 0.992154, 0.984248, 0.972902, 
    0.958164, 0.939784, 0.917289, 0.890516, 0.859944, 0.826661, 0.792096, 0.757652, 
    1.000000, 0.999931, 0.999806, 0.999237, 0.997631, 0.994157, 0.988000, 0.978711, 
    0.966088, 0.949931, 0.929877, 0.905691, 0.877566, 0.846242, 0.812883, 0.778799, 
    1.000000, 0.999932, 0.999836, 0.999407, 0.998199, 0.995561, 0.990780, 0.983278, 
    0.972709, 0.958808, 0.941281, 0.919847, 0.894497, 0.865654, 0.834157, 0.801118, 
    1.000000, 0.999934, 0.999861, 0.999530, 0.998608, 0.996592, 0.992882, 0.986893, 
    0.978208, 0.966501, 0.951479, 0.932858, 0.910505, 0.884559, 0.855539, 0.824274, 
    1.000000, 0.999935, 0.999877, 0.999625, 0.998917, 0.997374, 0.994504, 0.989786, 
    0.982772, 0.973109, 0.960505, 0.944680, 0.925426, 0.902698, 0.876707, 0.847954, 
    1.000000, 0.999936, 0.999893, 0.999698, 0.999158, 0.997985, 0.995781, 0.992109, 
    0.986546, 0.978734, 0.968389, 0.955256, 0.939111, 0.919798, 0.897290, 0.871771, 
    1.000000, 0.999936, 0.999904, 0.999756, 0.999349, 0.998458, 0.996782, 0.993957, 
    0.989608, 0.983404, 0.975084, 0.964433, 0.951259, 0.935381, 0.916640, 0.894978, 
    1.000000, 0.999937, 0.999914, 0.999790, 0.999478, 0.998772, 0.997450, 0.995209, 
    0.991718, 0.986670, 0.979833, 0.971041, 0.960157, 0.947058, 0.931578, 0.913530, 
    1.000000, 0.995454, 0.998837, 0.999420, 0.999571, 0.999581, 0.999520, 0.999416, 
    0.999278, 0.999113, 0.998926, 0.998721, 0.998500, 0.998267, 0.998020, 0.997761, 
    1.000000, 0.998010, 0.968859, 0.923328, 0.916566, 0.926902, 0.933591, 0.931421, 
    0.921885, 0.906380, 0.887069, 0.865658, 0.843427, 0.821217, 0.799548, 0.778718, 
    1.000000, 0.999576, 0.993205, 0.969484, 0.941025, 0.927562, 0.923501, 0.918351, 
    0.906606, 0.888035, 0.863934, 0.836592, 0.807930, 0.779361, 0.751800, 0.725754, 
    1.000000, 0.999811, 0.997541, 0.987300, 0.967069, 0.946879, 0.933127, 0.922007, 
    0.907632, 0.887443, 0.861406, 0.831334, 0.799314, 0.767118, 0.735994, 0.706697, 
    1.000000, 0.999877, 0.998820, 0.993806, 0.981508, 0.964205, 0.947477, 0.932273, 
    0.915574, 0.894355, 0.867657, 0.836485, 0.802713, 0.768275, 0.734674, 0.702888, 
    1.000000, 0.999905, 0.999321, 0.996542, 0.989022, 0.976092, 0.960378, 0.943994, 
    0.926093, 0.904501, 0.877938, 0.846721, 0.812336, 0.776639, 0.741315, 0.707555, 
    1.000000, 0.999916, 0.999549, 0.997835, 0.992998, 0.983666, 0.970434, 0.954795, 
    0.936950, 0.915700, 0.889886, 0.859395, 0.825268, 0.789155, 0.752784, 0.717543, 
    1.000000, 0.999923, 0.999677, 0.998534, 0.995245, 0.988473, 0.977816, 0.963870, 
    0.947046, 0.926781, 0.902221, 0.873038, 0.839870, 0.804085, 0.767322, 0.731079, 
    1.000000, 0.999928, 0.999751, 0.998935, 0.996599, 0.991593, 0.983141, 0.971190, 
    0.955938, 0.937155, 0.914226, 0.886787, 0.855153, 0.820347, 0.783840, 0.747150, 
    1.000000, 0.999930, 0.999798, 0.999192, 0.997460, 0.993686, 0.986995, 0.976986, 
    0.963550, 0.946540, 0.925523, 0.900142, 0.870480, 0.837233, 0.801616, 0.765045, 
    1.000000, 0.999932, 0.999828, 0.999366, 0.998048, 0.995138, 0.989841, 0.981552, 
    0.969963, 0.954853, 0.935918, 0.912805, 0.885445, 0.854257, 0.820136, 0.784306, 
    1.000000, 0.999934, 0.999854, 0.999489, 0.998463, 0.996191, 0.991978, 0.985161, 
    0.975317, 0.962132, 0.945326, 0.924593, 0.899784, 0.871054, 0.839001, 0.804572, 
    1.000000, 0.999935, 0.999869, 0.999583, 0.998771, 0.996980, 0.993613, 0.988047, 
    0.979774, 0.968433, 0.953739, 0.935425, 0.913292, 0.887340, 0.857870, 0.825509, 
    1.000000, 0.999935, 0.999885, 0.999654, 0.999008, 0.997589, 0.994887, 0.990355, 
    0.983470, 0.973828, 0.961147, 0.945196, 0.925787, 0.902823, 0.876362, 0.846717, 
    1.000000, 0.999936, 0.999895, 0.999709, 0.999195, 0.998052, 0.995880, 0.992182, 
    0.986466, 0.978322, 0.967472, 0.953725, 0.936946, 0.917014, 0.893851, 0.867507, 
    1.000000, 0.999936, 0.999906, 0.999738, 0.999322, 0.998358, 0.996536, 0.993421, 
    0.988541, 0.981486, 0.971986, 0.959901, 0.945155, 0.927702, 0.907439, 0.884235, 
    1.000000, 0.995454, 0.998840, 0.999430, 0.999593, 0.999618, 0.999577, 0.999496, 
    0.999385, 0.999250, 0.999095, 0.998923, 0.998737, 0.998539, 0.998330, 0.998110, 
    1.000000, 0.997998, 0.968663, 0.922841, 0.916146, 0.927149, 0.935209, 0.935030, 
    0.927874, 0.914830, 0.897786, 0.878259, 0.857449, 0.836198, 0.815069, 0.794423, 
    1.000000, 0.999570, 0.993092, 0.968995, 0.940147, 0.926815, 0.923668, 0.920260, 
    0.910871, 0.894876, 0.873136, 0.847626, 0.820116, 0.792018, 0.764324, 0.737660, 
    1.000000, 0.999807, 0.997472, 0.986950, 0.966213, 0.945728, 0.932326, 0.922356, 
    0.909805, 0.891769, 0.867765, 0.839216, 0.807998, 0.775851, 0.744111, 0.713675, 
    1.000000, 0.999875, 0.998775, 0.993568, 0.980815, 0.963016, 0.946187, 0.931530, 
    0.916001, 0.896315, 0.871113, 0.841018, 0.807653, 0.772895, 0.738314, 0.705029, 
    1.000000, 0.999904, 0.999290, 0.996378, 0.988494, 0.975022, 0.958903, 0.942555, 
    0.925192, 0.904464, 0.878772, 0.848095, 0.813681, 0.777293, 0.740677, 0.705145, 
    1.000000, 0.999915, 0.999527, 0.997718, 0.992595, 0.982749, 0.968944, 0.952945, 
    0.935077, 0.914049, 0.888462, 0.857931, 0.823289, 0.786102, 0.748130, 0.710883, 
    1.000000, 0.999922, 0.999660, 0.998446, 0.994930, 0.987693, 0.976386, 0.961794, 
    0.944481, 0.923850, 0.898895, 0.869081, 0.834885, 0.797607, 0.758923, 0.720432, 
    1.000000, 0.999928, 0.999737, 0.998865, 0.996341, 0.990918, 0.981789, 0.969005, 
    0.952885, 0.933228, 0.909324, 0.880672, 0.847482, 0.810734, 0.771951, 0.732756, 
    1.000000, 0.999929, 0.999787, 0.999131, 0.997238, 0.993084, 0.985715, 0.974754, 
    0.960159, 0.941843, 0.919329, 0.892183, 0.860430, 0.824769, 0.786484, 0.747107, 
    1.000000, 0.999931, 0.999817, 0.999310, 0.997846, 0.994583, 0.988620, 0.979300, 
    0.966343, 0.949565, 0.928673, 0.903282, 0.873308, 0.839219, 0.802001, 0.763012, 
    1.000000, 0.999933, 0.999844, 0.999435, 0.998271, 0.995662, 0.990798, 0.982902, 
    0.971536, 0.956398, 0.937234, 0.913751, 0.885833, 0.853705, 0.818093, 0.780098, 
    1.000000, 0.999934, 0.999859, 0.999529, 0.998580, 0.996467, 0.992455, 0.985790, 
    0.975882, 0.962363, 0.944973, 0.923488, 0.897776, 0.867939, 0.834424, 0.798030, 
    1.000000, 0.999934, 0.999875, 0.999597, 0.998817, 0.997083, 0.993739, 0.988096, 
    0.979506, 0.967512, 0.951853, 0.932362, 0.908945, 0.881631, 0.850627, 0.816432, 
    1.000000, 0.999935, 0.999885, 0.999651, 0.999003, 0.997543, 0.994739, 0.989926, 
    0.982456, 0.971835, 0.957786, 0.940188, 0.919029, 0.894327, 0.866152, 0.834735, 
    1.000000, 0.999935, 0.999898, 0.999674, 0.999132, 0.997849, 0.995401, 0.991182, 
    0.984538, 0.974941, 0.962100, 0.945958, 0.926574, 0.904069, 0.878484, 0.849816, 
    1.000000, 0.995456, 0.998845, 0.999439, 0.999609, 0.999644, 0.999618, 0.999553, 
    0.999461, 0.999347, 0.999215, 0.999067, 0.998907, 0.998736, 0.998555, 0.998363, 
    1.000000, 0.998006, 0.968787, 0.923135, 0.916511, 0.927800, 0.936616, 0.937694, 
    0.932159, 0.920900, 0.905599, 0.887598, 0.867997, 0.847609, 0.827001, 0.806570, 
    1.000000, 0.999569, 0.993087, 0.968984, 0.940115, 0.926858, 0.924137, 0.921697, 
    0.913787, 0.899556, 0.879547, 0.855464, 0.828907, 0.801233, 0.773450, 0.746257, 
    1.000000, 0.999806, 0.997444, 0.986819, 0.965884, 0.945247, 0.931950, 0.922522, 
    0.910991, 0.894289, 0.871647, 0.844161, 0.813501, 0.781319, 0.748977, 0.717458, 
    1.000000, 0.999873, 0.998746, 0.993420, 0.980383, 0.962228, 0.945194, 0.930655, 
    0.915628, 0.896724, 0.872346, 0.842827, 0.809559, 0.774328, 0.738711, 0.703919, 
    1.000000, 0.999903, 0.999264, 0.996244, 0.988063, 0.974115, 0.957523, 0.940898, 
    0.923530, 0.903002, 0.877534, 0.846869, 0.812050, 0.774734, 0.736692, 0.699304, 
    1.000000, 0.999913, 0.999503, 0.997601, 0.992200, 0.981832, 0.967362, 0.950737, 
    0.932391, 0.910998, 0.885020, 0.853897, 0.818306, 0.779731, 0.739942, 0.700538, 
    1.000000, 0.999921, 0.999640, 0.998345, 0.994577, 0.986816, 0.974727, 0.959229, 
    0.941013, 0.919474, 0.893528, 0.862511, 0.826795, 0.787637, 0.746744, 0.705792, 
    1.000000, 0.999927, 0.999720, 0.998776, 0.996025, 0.990097, 0.980124, 0.966230, 
    0.948833, 0.927776, 0.902302, 0.871841, 0.836550, 0.797406, 0.755993, 0.714032, 
    1.000000, 0.999929, 0.999771, 0.999051, 0.996948, 0.992314, 0.984077, 0.971865, 
    0.955688, 0.935531, 0.910908, 0.881362, 0.846922, 0.808332, 0.766967, 0.724483, 
    1.000000, 0.999930, 0.999802, 0.999234, 0.997576, 0.993853, 0.987025, 0.976357, 
    0.961584, 0.942574, 0.919080, 0.890730, 0.857487, 0.819922, 0.779147, 0.736671, 
    1.000000, 0.999932, 0.999830, 0.999362, 0.998013, 0.994961, 0.989245, 0.979940, 
    0.966582, 0.948891, 0.926675, 0.899704, 0.867963, 0.831801, 0.792131, 0.750226, 
    1.000000, 0.999934, 0.999845, 0.999456, 0.998326, 0.995790, 0.990936, 0.982837, 
    0.970804, 0.954469, 0.933636, 0.908182, 0.878109, 0.843696, 0.805600, 0.764831, 
    1.000000, 0.999933, 0.999862, 0.999524, 0.998568, 0.996424, 0.992247, 0.985162, 
    0.974364, 0.959348, 0.939911, 0.916015, 0.887744, 0.855339, 0.819229, 0.780152, 
    1.000000, 0.999934, 0.999871, 0.999578, 0.998760, 0.996893, 0.993276, 0.987023, 
    0.977297, 0.963508, 0.945415, 0.923043, 0.896600, 0.866345, 0.832587, 0.795802, 
    1.000000, 0.999934, 0.999888, 0.999595, 0.998897, 0.997211, 0.993969, 0.988340, 
    0.979443, 0.966608, 0.949562, 0.928405, 0.903441, 0.875084, 0.843623, 0.809266, 
    1.000000, 0.995462, 0.998851, 0.999448, 0.999623, 0.999666, 0.999649, 0.999596, 
    0.999518, 0.999420, 0.999305, 0.999176, 0.999035, 0.998885, 0.998725, 0.998555, 
    1.000000, 0.998036, 0.969266, 0.924301, 0.917781, 0.929037, 0.938121, 0.939888, 
    0.935389, 0.925374, 0.911367, 0.894554, 0.875934, 0.856270, 0.836108, 0.815860, 
    1.000000, 0.999575, 0.993190, 0.969463, 0.940965, 0.927778, 0.925096, 0.923005, 
    0.915864, 0.902707, 0.883856, 0.860779, 0.834913, 0.807527, 0.779605, 0.751882, 
    1.000000, 0.999807, 0.997454, 0.986895, 0.966058, 0.945425, 0.932049, 0.922671, 
    0.911490, 0.895409, 0.873499, 0.846598, 0.816176, 0.783783, 0.750755, 0.718125, 
    1.000000, 0.999873, 0.998729, 0.993349, 0.980169, 0.961776, 0.944446, 0.929663, 
    0.914557, 0.895762, 0.871567, 0.842103, 0.808558, 0.772618, 0.735829, 0.699450, 
    1.000000, 0.999902, 0.999238, 0.996127, 0.987686, 0.973286, 0.956123, 0.938917, 
    0.921039, 0.900091, 0.874218, 0.843014, 0.807367, 0.768825, 0.729161, 0.689785, 
    1.000000, 0.999912, 0.999477, 0.997475, 0.991774, 0.980829, 0.965543, 0.947987, 
    0.928693, 0.906349, 0.879361, 0.847073, 0.810061, 0.769742, 0.727880, 0.686142, 
    1.000000, 0.999920, 0.999615, 0.998223, 0.994152, 0.985760, 0.972681, 0.955939, 
    0.936347, 0.913316, 0.885753, 0.852935, 0.815180, 0.773731, 0.730322, 0.686692, 
    1.000000, 0.999926, 0.999696, 0.998660, 0.995619, 0.989048, 0.977984, 0.962602, 
    0.943422, 0.920359, 0.892660, 0.859749, 0.821789, 0.779785, 0.735389, 0.690418, 
    1.000000, 0.999928, 0.999749, 0.998942, 0.996564, 0.991298, 0.981919, 0.968045, 
    0.949734, 0.927086, 0.899649, 0.867010, 0.829254, 0.787214, 0.742378, 0.696526, 
    1.000000, 0.999929, 0.999781, 0.999131, 0.997212, 0.992875, 0.984900, 0.972446, 
    0.955265, 0.933312, 0.906447, 0.874371, 0.837160, 0.795542, 0.750782, 0.704551, 
    1.000000, 0.999931, 0.999810, 0.999261, 0.997663, 0.994020, 0.987171, 0.976003, 
    0.960026, 0.939013, 0.912895, 0.881585, 0.845241, 0.804405, 0.760215, 0.714136, 
    1.000000, 0.999932, 0.999826, 0.999357, 0.997986, 0.994886, 0.988915, 0.978927, 
    0.964115, 0.944141, 0.918935, 0.888563, 0.853258, 0.813557, 0.770386, 0.724988, 
    1.000000, 0.999932, 0.999844, 0.999426, 0.998238, 0.995553, 0.990278, 0.981303, 
    0.967633, 0.948725, 0.924501, 0.895154, 0.861057, 0.822775, 0.781028, 0.736834, 
    1.000000, 0.999932, 0.999854, 0.999484, 0.998443, 0.996045, 0.991368, 0.983242, 
    0.970593, 0.952735, 0.929524, 0.901239, 0.868443, 0.831769, 0.791863, 0.749512, 
    1.000000, 0.999932, 0.999876, 0.999494, 0.998598, 0.996394, 0.992128, 0.984681, 
    0.972884, 0.955908, 0.933541, 0.906159, 0.874460, 0.839313, 0.801388, 0.761184, 
    1.000000, 0.995472, 0.998861, 0.999459, 0.999637, 0.999684, 0.999674, 0.999630, 
    0.999563, 0.999477, 0.999376, 0.999261, 0.999135, 0.999002, 0.998858, 0.998706, 
    1.000000, 0.998094, 0.970201, 0.926578, 0.920200, 0.931074, 0.939952, 0.941906, 
    0.937939, 0.928710, 0.915606, 0.899669, 0.881800, 0.862700, 0.842878, 0.822743, 
    1.000000, 0.999587, 0.993412, 0.970476, 0.942772, 0.929659, 0.926651, 0.924343, 
    0.917341, 0.904644, 0.886419, 0.863933, 0.838463, 0.811177, 0.783005, 0.754690, 
    1.000000, 0.999809, 0.997497, 0.987152, 0.966675, 0.946173, 0.932540, 0.922762, 
    0.911326, 0.895217, 0.873448, 0.846648, 0.816114, 0.783275, 0.749420, 0.715592, 
    1.000000, 0.999873, 0.998718, 0.993320, 0.980072, 0.961475, 0.943711, 0.928318, 
    0.912592, 0.893281, 0.868660, 0.838730, 0.804507, 0.767580, 0.729436, 0.691350, 
    1.000000, 0.999901, 0.999210, 0.995998, 0.987266, 0.972329, 0.954393, 0.936242, 
    0.917341, 0.895370, 0.868479, 0.836189, 0.799274, 0.759180, 0.717674, 0.676158, 
    1.000000, 0.999911, 0.999443, 0.997316, 0.991235, 0.979543, 0.963153, 0.944246, 
    0.923469, 0.899564, 0.870938, 0.836910, 0.797999, 0.755573, 0.711380, 0.667135, 
    1.000000, 0.999918, 0.999581, 0.998059, 0.993585, 0.984348, 0.969924, 0.951444, 
    0.929883, 0.904701, 0.874857, 0.839622, 0.799307, 0.755163, 0.708952, 0.662454, 
    1.000000, 0.999925, 0.999664, 0.998501, 0.995063, 0.987618, 0.975064, 0.957641, 
    0.936005, 0.910204, 0.879548, 0.843510, 0.802307, 0.756993, 0.709302, 0.661131, 
    1.000000, 0.999926, 0.999718, 0.998790, 0.996032, 0.989901, 0.978966, 0.962830, 
    0.941637, 0.915677, 0.884601, 0.848106, 0.806389, 0.760402, 0.711756, 0.662348, 
    1.000000, 0.999927, 0.999751, 0.998986, 0.996707, 0.991529, 0.981995, 0.967127, 
    0.946730, 0.920916, 0.889747, 0.853079, 0.811162, 0.764932, 0.715821, 0.665658, 
    1.000000, 0.999930, 0.999783, 0.999122, 0.997181, 0.992729, 0.984348, 0.970679, 
    0.951231, 0.925893, 0.894822, 0.858178, 0.816387, 0.770238, 0.721132, 0.670719, 
    1.000000, 0.999931, 0.999800, 0.999222, 0.997521, 0.993656, 0.986185, 0.973678, 
    0.955204, 0.930512, 0.899766, 0.863347, 0.821833, 0.776113, 0.727430, 0.677262, 
    1.000000, 0.999930, 0.999820, 0.999293, 0.997792, 0.994382, 0.987643, 0.976166, 
    0.958731, 0.934794, 0.904504, 0.868432, 0.827391, 0.782389, 0.734511, 0.685073, 
    1.000000, 0.999930, 0.999831, 0.999357, 0.998021, 0.994918, 0.988842, 0.978255, 
    0.961796, 0.938692, 0.908989, 0.873375, 0.832953, 0.788890, 0.742273, 0.694240, 
    1.000000, 0.999930, 0.999860, 0.999360, 0.998207, 0.995325, 0.989723, 0.979908, 
    0.964352, 0.942050, 0.912926, 0.877784, 0.837921, 0.794870, 0.749831, 0.703661, 
    1.000000, 0.995491, 0.998878, 0.999474, 0.999652, 0.999701, 0.999695, 0.999659, 
    0.999600, 0.999524, 0.999433, 0.999329, 0.999216, 0.999096, 0.998967, 0.998829, 
    1.000000, 0.998193, 0.971788, 0.930427, 0.924192, 0.934188, 0.942282, 0.943889, 
    0.939967, 0.931096, 0.918534, 0.903180, 0.885831, 0.867126, 0.847517, 0.827399, 
    1.000000, 0.999605, 0.993757, 0.972055, 0.945581, 0.932496, 0.928732, 0.925613, 
    0.918130, 0.905312, 0.887208, 0.864906, 0.839526, 0.812126, 0.783556, 0.754547, 
    1.000000, 0.999812, 0.997557, 0.987511, 0.967526, 0.947159, 0.933010, 0.922359, 
    0.910083, 0.893334, 0.871151, 0.843986, 0.812983, 0.779447, 0.744597, 0.709462, 
    1.000000, 0.999872, 0.998698, 0.993251, 0.979844, 0.960861, 0.942353, 0.925907, 
    0.909009, 0.888585, 0.862965, 0.832076, 0.796786, 0.758597, 0.718913, 0.679002, 
    1.000000, 0.999899, 0.999165, 0.995790, 0.986586, 0.970779, 0.951619, 0.931993, 
    0.911480, 0.887873, 0.859375, 0.825483, 0.786889, 0.744944, 0.701402, 0.657625, 
    1.000000, 0.999909, 0.999392, 0.997070, 0.990406, 0.977567, 0.959500, 0.938578, 
    0.915628, 0.889480, 0.858580, 0.822258, 0.781007, 0.736155, 0.689425, 0.642564, 
    1.000000, 0.999916, 0.999531, 0.997813, 0.992737, 0.982240, 0.965829, 0.944827, 
    0.920475, 0.892344, 0.859495, 0.821224, 0.777861, 0.730678, 0.681455, 0.631992, 
    1.000000, 0.999923, 0.999616, 0.998266, 0.994247, 0.985526, 0.970819, 0.950489, 
    0.925442, 0.895967, 0.861504, 0.821622, 0.776622, 0.727614, 0.676408, 0.624963, 
    1.000000, 0.999924, 0.999673, 0.998568, 0.995261, 0.987890, 0.974744, 0.955438, 
    0.930300, 0.899947, 0.864232, 0.823035, 0.776706, 0.726332, 0.673640, 0.620626, 
    1.000000, 0.999925, 0.999709, 0.998777, 0.995985, 0.989619, 0.977899, 0.959698, 
    0.934946, 0.904052, 0.867419, 0.825155, 0.777755, 0.726397, 0.672675, 0.618551, 
    1.000000, 0.999928, 0.999745, 0.998924, 0.996501, 0.990921, 0.980421, 0.963339, 
    0.939236, 0.908238, 0.870886, 0.827730, 0.779566, 0.727482, 0.673159, 0.618404, 
    1.000000, 0.999929, 0.999763, 0.999032, 0.996873, 0.991955, 0.982432, 0.966524, 
    0.943181, 0.912343, 0.874572, 0.830738, 0.781912, 0.729422, 0.674863, 0.619927, 
    1.000000, 0.999927, 0.999787, 0.999110, 0.997179, 0.992781, 0.984063, 0.969240, 
    0.946833, 0.916368, 0.878382, 0.834021, 0.784729, 0.732099, 0.677634, 0.622945, 
    1.000000, 0.999927, 0.999800, 0.999185, 0.997448, 0.993397, 0.985449, 0.971597, 
    0.950137, 0.920242, 0.882287, 0.837583, 0.788006, 0.735446, 0.681537, 0.627789, 
    1.000000, 0.999927, 0.999838, 0.999182, 0.997682, 0.993899, 0.986528, 0.973601, 
    0.953139, 0.923952, 0.886209, 0.841358, 0.791555, 0.739252, 0.686344, 0.634095, 
    1.000000, 0.995531, 0.998909, 0.999498, 0.999671, 0.999719, 0.999715, 0.999683, 
    0.999630, 0.999561, 0.999479, 0.999384, 0.999281, 0.999173, 0.999055, 0.998929, 
    1.000000, 0.998353, 0.974383, 0.936639, 0.930373, 0.938616, 0.945073, 0.945665, 
    0.941248, 0.932304, 0.919940, 0.904885, 0.887833, 0.869347, 0.849809, 0.829591, 
    1.000000, 0.999628, 0.994184, 0.974019, 0.948995, 0.935684, 0.930578, 0.925977, 
    0.917389, 0.903901, 0.885462, 0.862973, 0.837400, 0.809682, 0.780566, 0.750755, 
    1.000000, 0.999814, 0.997578, 0.987676, 0.967849, 0.947170, 0.931999, 0.919924, 
    0.906247, 0.888325, 0.865260, 0.837345, 0.805582, 0.771148, 0.735174, 0.698655, 
    1.000000, 0.999869, 0.998628, 0.992913, 0.978797, 0.958643, 0.938620, 0.920446, 
    0.901781, 0.879707, 0.852619, 0.820390, 0.783749, 0.744118, 0.702799, 0.661026, 
    1.000000, 0.999895, 0.999076, 0.995343, 0.985121, 0.967526, 0.946093, 0.924049, 
    0.901150, 0.875270, 0.844645, 0.808748, 0.768194, 0.724230, 0.678592, 0.632566, 
    1.000000, 0.999905, 0.999303, 0.996625, 0.988902, 0.974014, 0.953080, 0.928944, 
    0.902794, 0.873580, 0.839763, 0.800673, 0.756771, 0.709333, 0.660031, 0.610621, 
    1.000000, 0.999912, 0.999450, 0.997402, 0.991322, 0.978745, 0.959138, 0.934247, 
    0.905831, 0.873684, 0.837005, 0.795104, 0.748315, 0.697909, 0.645658, 0.593342, 
    1.000000, 0.999919, 0.999542, 0.997891, 0.992953, 0.982235, 0.964217, 0.939540, 
    0.909611, 0.875154, 0.835832, 0.791341, 0.742056, 0.689120, 0.634382, 0.579823, 
    1.000000, 0.999920, 0.999606, 0.998228, 0.994084, 0.984841, 0.968409, 0.944495, 
    0.913807, 0.877537, 0.835893, 0.789018, 0.737438, 0.682359, 0.625584, 0.569158, 
    1.000000, 0.999921, 0.999647, 0.998466, 0.994912, 0.986803, 0.971921, 0.948985, 
    0.918208, 0.880528, 0.836908, 0.787840, 0.734129, 0.677207, 0.618791, 0.560923, 
    1.000000, 0.999924, 0.999690, 0.998634, 0.995512, 0.988316, 0.974814, 0.952978, 
    0.922530, 0.884034, 0.838658, 0.787533, 0.731952, 0.673340, 0.613647, 0.554771, 
    1.000000, 0.999926, 0.999710, 0.998761, 0.995950, 0.989546, 0.977170, 0.956601, 
    0.926705, 0.887788, 0.841053, 0.788100, 0.730668, 0.670625, 0.609927, 0.550426, 
    1.000000, 0.999923, 0.999741, 0.998851, 0.996319, 0.990548, 0.979117, 0.959767, 
    0.930740, 0.891749, 0.843952, 0.789343, 0.730236, 0.668965, 0.607496, 0.547698, 
    1.000000, 0.999923, 0.999756, 0.998945, 0.996654, 0.991304, 0.980817, 0.962593, 
    0.934524, 0.895796, 0.847317, 0.791303, 0.730705, 0.668354, 0.606528, 0.547107, 
    1.000000, 0.999924, 0.999808, 0.998937, 0.996962, 0.991958, 0.982212, 0.965145, 
    0.938229, 0.900092, 0.851307, 0.794254, 0.732282, 0.669066, 0.607362, 0.548865, 
    1.000000, 0.995646, 0.998984, 0.999544, 0.999700, 0.999739, 0.999733, 0.999702, 
    0.999653, 0.999589, 0.999513, 0.999425, 0.999330, 0.999231, 0.999124, 0.999008, 
    1.000000, 0.998583, 0.978205, 0.945494, 0.938260, 0.943101, 0.946684, 0.945507, 
    0.940102, 0.930760, 0.918353, 0.903399, 0.886476, 0.868069, 0.848477, 0.828045, 
    1.000000, 0.999633, 0.994302, 0.974586, 0.949554, 0.934925, 0.927778, 0.921271, 
    0.911309, 0.896979, 0.878070, 0.855289, 0.829447, 0.801367, 0.771681, 0.741055, 
    1.000000, 0.999801, 0.997329, 0.986397, 0.964409, 0.941188, 0.923689, 0.909634, 
    0.894351, 0.875210, 0.851271, 0.822640, 0.790182, 0.754944, 0.717967, 0.680204, 
    1.000000, 0.999856, 0.998376, 0.991560, 0.974684, 0.950628, 0.926859, 0.905654, 
    0.884629, 0.860708, 0.832143, 0.798672, 0.760842, 0.719991, 0.677299, 0.633954, 
    1.000000, 0.999885, 0.998862, 0.994202, 0.981408, 0.959468, 0.933052, 0.906536, 
    0.880020, 0.851255, 0.818284, 0.780401, 0.738070, 0.692377, 0.645019, 0.597162, 
    1.000000, 0.999895, 0.999124, 0.995687, 0.985754, 0.966674, 0.940153, 0.910282, 
    0.879079, 0.845654, 0.808335, 0.766291, 0.719839, 0.670114, 0.618680, 0.567254, 
    1.000000, 0.999904, 0.999301, 0.996629, 0.988680, 0.972291, 0.946997, 0.915529, 
    0.880747, 0.842916, 0.801384, 0.755362, 0.705074, 0.651683, 0.596865, 0.542305, 
    1.000000, 0.999913, 0.999415, 0.997237, 0.990718, 0.976608, 0.953093, 0.921432, 
    0.884055, 0.842524, 0.796871, 0.746916, 0.693032, 0.636276, 0.578440, 0.521431, 
    1.000000, 0.999914, 0.999497, 0.997665, 0.992159, 0.979915, 0.958309, 0.927315, 
    0.888414, 0.843825, 0.794377, 0.740588, 0.683143, 0.623283, 0.562782, 0.503622, 
    1.000000, 0.999915, 0.999549, 0.997972, 0.993230, 0.982445, 0.962785, 0.932842, 
    0.893399, 0.846326, 0.793511, 0.736029, 0.675061, 0.612270, 0.549396, 0.488438, 
    1.000000, 0.999919, 0.999605, 0.998192, 0.994014, 0.984416, 0.966519, 0.937865, 
    0.898519, 0.849816, 0.793935, 0.732877, 0.668596, 0.602879, 0.537885, 0.475484, 
    1.000000, 0.999921, 0.999632, 0.998357, 0.994589, 0.986032, 0.969586, 0.942489, 
    0.903600, 0.853858, 0.795470, 0.731115, 0.663442, 0.594964, 0.527987, 0.464411, 
    1.000000, 0.999917, 0.999672, 0.998477, 0.995077, 0.987354, 0.972132, 0.946560, 
    0.908600, 0.858331, 0.797870, 0.730434, 0.659521, 0.588393, 0.519512, 0.454927, 
    1.000000, 0.999918, 0.999693, 0.998601, 0.995522, 0.988353, 0.974365, 0.950211, 
    0.913327, 0.863024, 0.801023, 0.730829, 0.656842, 0.583099, 0.512618, 0.447613, 
    1.000000, 0.999918, 0.999763, 0.998593, 0.995944, 0.989243, 0.976241, 0.953583, 
    0.918079, 0.868217, 0.805201, 0.732723, 0.655734, 0.579483, 0.507761, 0.442683, 
    1.000000, 0.996430, 0.999236, 0.999617, 0.999713, 0.999732, 0.999721, 0.999693, 
    0.999647, 0.999588, 0.999516, 0.999432, 0.999342, 0.999248, 0.999146, 0.999035, 
    1.000000, 0.998256, 0.972873, 0.931605, 0.920656, 0.925248, 0.930071, 0.930488, 
    0.926661, 0.918664, 0.907366, 0.893265, 0.876972, 0.858988, 0.839584, 0.819113, 
    1.000000, 0.999477, 0.991347, 0.961154, 0.923603, 0.903343, 0.896025, 0.891599, 
    0.884065, 0.872044, 0.854986, 0.833641, 0.808842, 0.781427, 0.752015, 0.721294, 
    1.000000, 0.999726, 0.995905, 0.978873, 0.944945, 0.910519, 0.887271, 0.871989, 
    0.857609, 0.840163, 0.817945, 0.790783, 0.759444, 0.724931, 0.688274, 0.650451, 
    1.000000, 0.999813, 0.997577, 0.987198, 0.961633, 0.925948, 0.892638, 0.866016, 
    0.842910, 0.818792, 0.790847, 0.758246, 0.721196, 0.680924, 0.638508, 0.595105, 
    1.000000, 0.999858, 0.998357, 0.991455, 0.972598, 0.940663, 0.903467, 0.868534, 
    0.836798, 0.805320, 0.771200, 0.733010, 0.690750, 0.645190, 0.597926, 0.549967, 
    1.000000, 0.999875, 0.998769, 0.993805, 0.979535, 0.952373, 0.915428, 0.875557, 
    0.836595, 0.797913, 0.757331, 0.713400, 0.665937, 0.615693, 0.563982, 0.512390, 
    1.000000, 0.999889, 0.999041, 0.995263, 0.984088, 0.961227, 0.926495, 0.884523, 
    0.840258, 0.794902, 0.747945, 0.698235, 0.645580, 0.590769, 0.535179, 0.480257, 
    1.000000, 0.999902, 0.999214, 0.996186, 0.987182, 0.967838, 0.936001, 0.894022, 
    0.846116, 0.795278, 0.742137, 0.686592, 0.628816, 0.569535, 0.510261, 0.452656, 
    1.000000, 0.999904, 0.999335, 0.996824, 0.989328, 0.972780, 0.943886, 0.903100, 
    0.853186, 0.797949, 0.739194, 0.677931, 0.614933, 0.551292, 0.488546, 0.428414, 
    1.000000, 0.999907, 0.999412, 0.997275, 0.990893, 0.976484, 0.950461, 0.911350, 
    0.860824, 0.802127, 0.738468, 0.671717, 0.603472, 0.535527, 0.469465, 0.407045, 
    1.000000, 0.999913, 0.999491, 0.997595, 0.992024, 0.979318, 0.955827, 0.918646, 
    0.868374, 0.807446, 0.739411, 0.667400, 0.594154, 0.521786, 0.452538, 0.388075, 
    1.000000, 0.999915, 0.999530, 0.997834, 0.992846, 0.981595, 0.960154, 0.925183, 
    0.875631, 0.813300, 0.741709, 0.664877, 0.586528, 0.509853, 0.437424, 0.371041, 
    1.000000, 0.999910, 0.999585, 0.998005, 0.993528, 0.983426, 0.963683, 0.930813, 
    0.882550, 0.819499, 0.744973, 0.663658, 0.580410, 0.499492, 0.423814, 0.355492, 
    1.000000, 0.999911, 0.999613, 0.998174, 0.994134, 0.984791, 0.966701, 0.935732, 
    0.888892, 0.825725, 0.748959, 0.663593, 0.575647, 0.490443, 0.411721, 0.341937, 
    1.000000, 0.999912, 0.999704, 0.998171, 0.994690, 0.985960, 0.969140, 0.940068, 
    0.894915, 0.832119, 0.753672, 0.664754, 0.572064, 0.482501, 0.400873, 0.329619, 
];
pub static GGX_GLASS_E_AVG: [f32; 256] = [
    1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 
    1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 
    1.000000, 0.999509, 0.999091, 0.997816, 0.994941, 0.989736, 0.981827, 0.971212, 
    0.958148, 0.943034, 0.926330, 0.908506, 0.890001, 0.871199, 0.852423, 0.833932, 
    1.000000, 0.999501, 0.999027, 0.997778, 0.995341, 0.991085, 0.984380, 0.974881, 
    0.962615, 0.947894, 0.931180, 0.912988, 0.893815, 0.874106, 0.854237, 0.834513, 
    1.000000, 0.999497, 0.998969, 0.997619, 0.995209, 0.991347, 0.985455, 0.977002, 
    0.965718, 0.951663, 0.935160, 0.916687, 0.896764, 0.875900, 0.854548, 0.833084, 
    1.000000, 0.999493, 0.998923, 0.997453, 0.994918, 0.991099, 0.985555, 0.977726, 
    0.967157, 0.953654, 0.937323, 0.918520, 0.897731, 0.875496, 0.852348, 0.828748, 
    1.000000, 0.999490, 0.998886, 0.997304, 0.994591, 0.990633, 0.985105, 0.977483, 
    0.967217, 0.953926, 0.937496, 0.918130, 0.896233, 0.872354, 0.847095, 0.821011, 
    1.000000, 0.999487, 0.998857, 0.997175, 0.994271, 0.990076, 0.984339, 0.976572, 
    0.966184, 0.952661, 0.935712, 0.915394, 0.892021, 0.866138, 0.838422, 0.809529, 
    1.000000, 0.999485, 0.998834, 0.997066, 0.993970, 0.989476, 0.983360, 0.975143, 
    0.964209, 0.949957, 0.931968, 0.910185, 0.884856, 0.856532, 0.825980, 0.793967, 
    1.000000, 0.999483, 0.998816, 0.996974, 0.993685, 0.988835, 0.982183, 0.973218, 
    0.961296, 0.945767, 0.926128, 0.902264, 0.874401, 0.843133, 0.809340, 0.773920, 
    1.000000, 0.999481, 0.998803, 0.996895, 0.993400, 0.988125, 0.980757, 0.970709, 
    0.957304, 0.939868, 0.917872, 0.891210, 0.860149, 0.825379, 0.787930, 0.748844, 
    1.000000, 0.999478, 0.998793, 0.996820, 0.993092, 0.987283, 0.978961, 0.967413, 
    0.951923, 0.931833, 0.906648, 0.876358, 0.841352, 0.802480, 0.760963, 0.717996, 
    1.000000, 0.999476, 0.998785, 0.996739, 0.992715, 0.986194, 0.976572, 0.962963, 
    0.944620, 0.920952, 0.891584, 0.856705, 0.816921, 0.773313, 0.727337, 0.680338, 
    1.000000, 0.999472, 0.998777, 0.996629, 0.992181, 0.984646, 0.973189, 0.956723, 
    0.934498, 0.906076, 0.871310, 0.830716, 0.785226, 0.736228, 0.685448, 0.634360, 
    1.000000, 0.999468, 0.998761, 0.996436, 0.991299, 0.982202, 0.968038, 0.947517, 
    0.919969, 0.885236, 0.843543, 0.795892, 0.743664, 0.688621, 0.632786, 0.577708, 
    1.000000, 0.999462, 0.998710, 0.995976, 0.989523, 0.977751, 0.959311, 0.932792, 
    0.897761, 0.854535, 0.803906, 0.747555, 0.687434, 0.625740, 0.564792, 0.506118, 
    1.000000, 0.999448, 0.998436, 0.994526, 0.985394, 0.969191, 0.944556, 0.910158, 
    0.865974, 0.812937, 0.752511, 0.687134, 0.619332, 0.551687, 0.486726, 0.425819, 
];
pub static GGX_GLASS_INV_E: [f32; 4096] = [
    1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 
    1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 
    1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 
    1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 
    1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 
    1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 
    1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 
    1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 
    1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 
    1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 
    1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 
    1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 
    1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 
    1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 
    1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 
    1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 
    1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 
    1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 
    1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 
    1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 
    1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 
    1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 
    1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 
    1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 
    1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 
    1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 
    1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 
    1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 
    1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 
    1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 
    1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 
    1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 
    1.000000, 0.964837, 0.875430, 0.730555, 0.555327, 0.390044, 0.262089, 0.173859, 
    0.115937, 0.081295, 0.058425, 0.046250, 0.037849, 0.031549, 0.027297, 0.024383, 
    1.000000, 0.996368, 0.940046, 0.804247, 0.667680, 0.573358, 0.527903, 0.505224, 
    0.498159, 0.495077, 0.493476, 0.494963, 0.495804, 0.495800, 0.496131, 0.496367, 
    1.000000, 0.996361, 0.971305, 0.904629, 0.818226, 0.748578, 0.697848, 0.661494, 
    0.632793, 0.610390, 0.592225, 0.578287, 0.566695, 0.557335, 0.549760, 0.543497, 
    1.000000, 0.999601, 0.994032, 0.969943, 0.920195, 0.860793, 0.806920, 0.761536, 
    0.722945, 0.689999, 0.662937, 0.639499, 0.620248, 0.604515, 0.591451, 0.580452, 
    1.000000, 0.999784, 0.997387, 0.987434, 0.964350, 0.927905, 0.884226, 0.840514, 
    0.797938, 0.759911, 0.725883, 0.696014, 0.670708, 0.649396, 0.631274, 0.615898, 
    1.000000, 0.999866, 0.998802, 0.994281, 0.982929, 0.962098, 0.932032, 0.895456, 
    0.856330, 0.818215, 0.781163, 0.747526, 0.717835, 0.692170, 0.669999, 0.650852, 
    1.000000, 0.999898, 0.999311, 0.996795, 0.990270, 0.977473, 0.957210, 0.929922, 
    0.897922, 0.862752, 0.827064, 0.792757, 0.761173, 0.732714, 0.707486, 0.685332, 
    1.000000, 0.999915, 0.999548, 0.997989, 0.993878, 0.985635, 0.971921, 0.952083, 
    0.926564, 0.896611, 0.864647, 0.832075, 0.800465, 0.770963, 0.743831, 0.719465, 
    1.000000, 0.999923, 0.999683, 0.998664, 0.995918, 0.990357, 0.980734, 0.966242, 
    0.946661, 0.922642, 0.895210, 0.865710, 0.835929, 0.806785, 0.779108, 0.753527, 
    1.000000, 0.999928, 0.999765, 0.999064, 0.997195, 0.993311, 0.986563, 0.976050, 
    0.961264, 0.942502, 0.919769, 0.894603, 0.867560, 0.840183, 0.813294, 0.787412, 
    1.000000, 0.999932, 0.999820, 0.999335, 0.998026, 0.995334, 0.990542, 0.982980, 
    0.972133, 0.957606, 0.939777, 0.918868, 0.895525, 0.870971, 0.845738, 0.820928, 
    1.000000, 0.999934, 0.999857, 0.999524, 0.998630, 0.996779, 0.993414, 0.988121, 
    0.980285, 0.969698, 0.956033, 0.939562, 0.920529, 0.899709, 0.877446, 0.854563, 
    1.000000, 0.999936, 0.999884, 0.999663, 0.999073, 0.997837, 0.995628, 0.992004, 
    0.986685, 0.979266, 0.969514, 0.957339, 0.942777, 0.926151, 0.907733, 0.888131, 
    1.000000, 0.999937, 0.999907, 0.999770, 0.999407, 0.998639, 0.997274, 0.995054, 
    0.991706, 0.986917, 0.980530, 0.972321, 0.962246, 0.950412, 0.936724, 0.921409, 
    1.000000, 0.999938, 0.999922, 0.999855, 0.999665, 0.999271, 0.998575, 0.997411, 
    0.995656, 0.993120, 0.989667, 0.985117, 0.979435, 0.972506, 0.964084, 0.954397, 
    1.000000, 0.999939, 0.999936, 0.999908, 0.999831, 0.999676, 0.999411, 0.998994, 
    0.998352, 0.997219, 0.995708, 0.994057, 0.991601, 0.988159, 0.984675, 0.979019, 
    1.000000, 0.980815, 0.939615, 0.866418, 0.768479, 0.652477, 0.532115, 0.422108, 
    0.325160, 0.250355, 0.194928, 0.154467, 0.127035, 0.103501, 0.089408, 0.078040, 
    1.000000, 0.996987, 0.952411, 0.861536, 0.777569, 0.684057, 0.584572, 0.499061, 
    0.439797, 0.404185, 0.385860, 0.381278, 0.383903, 0.389293, 0.398428, 0.407073, 
    1.000000, 0.999120, 0.984702, 0.926754, 0.830800, 0.730603, 0.646412, 0.582897, 
    0.546384, 0.522484, 0.511256, 0.503685, 0.498355, 0.496798, 0.495833, 0.494865, 
    1.000000, 0.999487, 0.991028, 0.952326, 0.874710, 0.789745, 0.720185, 0.674565, 
    0.636455, 0.612568, 0.592456, 0.577359, 0.565169, 0.555952, 0.547761, 0.540933, 
    1.000000, 0.998914, 0.990496, 0.966821, 0.920466, 0.859200, 0.799228, 0.749547, 
    0.711019, 0.680167, 0.654646, 0.633353, 0.615716, 0.601102, 0.588489, 0.577559, 
    1.000000, 0.999792, 0.997403, 0.986553, 0.958905, 0.913628, 0.861195, 0.812671, 
    0.771734, 0.737577, 0.708624, 0.682867, 0.661519, 0.642831, 0.626378, 0.612084, 
    1.000000, 0.999855, 0.998560, 0.992653, 0.976677, 0.946944, 0.907019, 0.864263, 
    0.824224, 0.789594, 0.757864, 0.729774, 0.705287, 0.683279, 0.663836, 0.646458, 
    1.000000, 0.999882, 0.999052, 0.995310, 0.985381, 0.966389, 0.938393, 0.904985, 
    0.870408, 0.836209, 0.804083, 0.774857, 0.747821, 0.723429, 0.701244, 0.681221, 
    1.000000, 0.999905, 0.999377, 0.997139, 0.991207, 0.979600, 0.961250, 0.936630, 
    0.907801, 0.877209, 0.846563, 0.816998, 0.788923, 0.762701, 0.738277, 0.715949, 
    1.000000, 0.999919, 0.999606, 0.998222, 0.994603, 0.987233, 0.974984, 0.957494, 
    0.935091, 0.909386, 0.881802, 0.853621, 0.826051, 0.799170, 0.773882, 0.750197, 
    1.000000, 0.999925, 0.999726, 0.998836, 0.996509, 0.991713, 0.983435, 0.971080, 
    0.954243, 0.933781, 0.910504, 0.885406, 0.859256, 0.833537, 0.808621, 0.784510, 
    1.000000, 0.999929, 0.999800, 0.999208, 0.997674, 0.994475, 0.988866, 0.980091, 
    0.967943, 0.952106, 0.933254, 0.912136, 0.889230, 0.865558, 0.841537, 0.818162, 
    1.000000, 0.999933, 0.999842, 0.999457, 0.998423, 0.996317, 0.992533, 0.986506, 
    0.977815, 0.966157, 0.951656, 0.934695, 0.915389, 0.894732, 0.873244, 0.851486, 
    1.000000, 0.999936, 0.999880, 0.999627, 0.998975, 0.997574, 0.995074, 0.991029, 
    0.985149, 0.976991, 0.966416, 0.953468, 0.938218, 0.921283, 0.902862, 0.883459, 
    1.000000, 0.999937, 0.999898, 0.999741, 0.999325, 0.998470, 0.996872, 0.994295, 
    0.990437, 0.984991, 0.977771, 0.968643, 0.957219, 0.944149, 0.929166, 0.912659, 
    1.000000, 0.999936, 0.999909, 0.999821, 0.999437, 0.998954, 0.997745, 0.995722, 
    0.992676, 0.988381, 0.982598, 0.975073, 0.965538, 0.953704, 0.939253, 0.921819, 
    1.000000, 0.986342, 0.961923, 0.916454, 0.853659, 0.775692, 0.686738, 0.593826, 
    0.505771, 0.419933, 0.352652, 0.293968, 0.249372, 0.213655, 0.187247, 0.166444, 
    1.000000, 0.997201, 0.955591, 0.877685, 0.822456, 0.766142, 0.694274, 0.612927, 
    0.534565, 0.464736, 0.416193, 0.379007, 0.354179, 0.344345, 0.339629, 0.340063, 
    1.000000, 0.999200, 0.986749, 0.938652, 0.865046, 0.790384, 0.714925, 0.638480, 
    0.571266, 0.517735, 0.484367, 0.459922, 0.446756, 0.441463, 0.439488, 0.440036, 
    1.000000, 0.999587, 0.993480, 0.965707, 0.904625, 0.824274, 0.743477, 0.673114, 
    0.617293, 0.575944, 0.546303, 0.528965, 0.515290, 0.507629, 0.501097, 0.496861, 
    1.000000, 0.999711, 0.995721, 0.976416, 0.927658, 0.854124, 0.778407, 0.714541, 
    0.666467, 0.633979, 0.605891, 0.585803, 0.569110, 0.556100, 0.545729, 0.536966, 
    1.000000, 0.999789, 0.996351, 0.979790, 0.940430, 0.882877, 0.819652, 0.765070, 
    0.718854, 0.682101, 0.654290, 0.631389, 0.612745, 0.595941, 0.582442, 0.570599, 
    1.000000, 0.999645, 0.995748, 0.983633, 0.958453, 0.917135, 0.865813, 0.813780, 
    0.767251, 0.729273, 0.698313, 0.672974, 0.651263, 0.632608, 0.616256, 0.601963, 
    1.000000, 0.999853, 0.998570, 0.992715, 0.976893, 0.946861, 0.904476, 0.857041, 
    0.811908, 0.772658, 0.739286, 0.712239, 0.688396, 0.667633, 0.649337, 0.633081, 
    1.000000, 0.999891, 0.999122, 0.995576, 0.985654, 0.965192, 0.933045, 0.893028, 
    0.851403, 0.812796, 0.779173, 0.750209, 0.724882, 0.702431, 0.682286, 0.664209, 
    1.000000, 0.999902, 0.999373, 0.996910, 0.990079, 0.975846, 0.952372, 0.920989, 
    0.885609, 0.850266, 0.817378, 0.787735, 0.761193, 0.737251, 0.715567, 0.695922, 
    1.000000, 0.999910, 0.999512, 0.997737, 0.992931, 0.982992, 0.966508, 0.943210, 
    0.914985, 0.884571, 0.853723, 0.824825, 0.797609, 0.772170, 0.749308, 0.727679, 
    1.000000, 0.999923, 0.999652, 0.998455, 0.995310, 0.988762, 0.977687, 0.961175, 
    0.939848, 0.914665, 0.887515, 0.859780, 0.832803, 0.806837, 0.782673, 0.760025, 
    1.000000, 0.999927, 0.999751, 0.998972, 0.996902, 0.992695, 0.985214, 0.973818, 
    0.958159, 0.938395, 0.915447, 0.890781, 0.864866, 0.839193, 0.814413, 0.790378, 
    1.000000, 0.999930, 0.999819, 0.999319, 0.997941, 0.995163, 0.990126, 0.982252, 
    0.970808, 0.955738, 0.937424, 0.916104, 0.892307, 0.867947, 0.842478, 0.817468, 
    1.000000, 0.999935, 0.999851, 0.999505, 0.998557, 0.996606, 0.993110, 0.987352, 
    0.978987, 0.967403, 0.952130, 0.933453, 0.911785, 0.887105, 0.859996, 0.831417, 
    1.000000, 0.999936, 0.999886, 0.999652, 0.998980, 0.997578, 0.994407, 0.990416, 
    0.984084, 0.974405, 0.960438, 0.945226, 0.923418, 0.895987, 0.868017, 0.831624, 
    1.000000, 0.989255, 0.973915, 0.943313, 0.900090, 0.845807, 0.782038, 0.711786, 
    0.638042, 0.565489, 0.498369, 0.434490, 0.384947, 0.341016, 0.304400, 0.276003, 
    1.000000, 0.997263, 0.957125, 0.885549, 0.845432, 0.811370, 0.763796, 0.703098, 
    0.634643, 0.566869, 0.507407, 0.451969, 0.414109, 0.382209, 0.357405, 0.341847, 
    1.000000, 0.999257, 0.987661, 0.943335, 0.879693, 0.823461, 0.768689, 0.708718, 
    0.643535, 0.581885, 0.528164, 0.485574, 0.454356, 0.434308, 0.418625, 0.412297, 
    1.000000, 0.999621, 0.994242, 0.969749, 0.917493, 0.852432, 0.787253, 0.722212, 
    0.659025, 0.603208, 0.555932, 0.525112, 0.498702, 0.481895, 0.470655, 0.463097, 
    1.000000, 0.999735, 0.996485, 0.981029, 0.941639, 0.879935, 0.809311, 0.740989, 
    0.680878, 0.631238, 0.590915, 0.564831, 0.542148, 0.523676, 0.511485, 0.502160, 
    1.000000, 0.999785, 0.997550, 0.986210, 0.955180, 0.900100, 0.831551, 0.764539, 
    0.708472, 0.660947, 0.628958, 0.597672, 0.577655, 0.560741, 0.545981, 0.534801, 
    1.000000, 0.999815, 0.997977, 0.988397, 0.961892, 0.914534, 0.854112, 0.793918, 
    0.739746, 0.700089, 0.662796, 0.634877, 0.611455, 0.592513, 0.575911, 0.562820, 
    1.000000, 0.999828, 0.997505, 0.987734, 0.965673, 0.928842, 0.880133, 0.828834, 
    0.778175, 0.734443, 0.697849, 0.668212, 0.643314, 0.622600, 0.604221, 0.588805, 
    1.000000, 0.999832, 0.998191, 0.991527, 0.976250, 0.949081, 0.909327, 0.861542, 
    0.813333, 0.769075, 0.731158, 0.699342, 0.673002, 0.650386, 0.631239, 0.614250, 
    1.000000, 0.999887, 0.999141, 0.995691, 0.986099, 0.966326, 0.934328, 0.892722, 
    0.847027, 0.803258, 0.764127, 0.730744, 0.702508, 0.678484, 0.657501, 0.639339, 
    1.000000, 0.999903, 0.999398, 0.997102, 0.990597, 0.976577, 0.952312, 0.918061, 
    0.877586, 0.835853, 0.796800, 0.762300, 0.732337, 0.706433, 0.684147, 0.664226, 
    1.000000, 0.999915, 0.999546, 0.997825, 0.993050, 0.982744, 0.964502, 0.937591, 
    0.903640, 0.866274, 0.828995, 0.794266, 0.762764, 0.734765, 0.710167, 0.688067, 
    1.000000, 0.999923, 0.999621, 0.998325, 0.994666, 0.987001, 0.973476, 0.953027, 
    0.926000, 0.894408, 0.860010, 0.826160, 0.793164, 0.763083, 0.735102, 0.709664, 
    1.000000, 0.999925, 0.999711, 0.998741, 0.996063, 0.990655, 0.980943, 0.965934, 
    0.945267, 0.919149, 0.888822, 0.855623, 0.821259, 0.787068, 0.753748, 0.722530, 
    1.000000, 0.999927, 0.999779, 0.999084, 0.997268, 0.993398, 0.986581, 0.975600, 
    0.959749, 0.938251, 0.911452, 0.879534, 0.843575, 0.804580, 0.763012, 0.722354, 
    1.000000, 0.999935, 0.999830, 0.999381, 0.997851, 0.995430, 0.990361, 0.982149, 
    0.969962, 0.952913, 0.930086, 0.900554, 0.863243, 0.818897, 0.774365, 0.723688, 
    1.000000, 0.991189, 0.981385, 0.960174, 0.930224, 0.891820, 0.845754, 0.792810, 
    0.736138, 0.677244, 0.619469, 0.563001, 0.510458, 0.465449, 0.427265, 0.392456, 
    1.000000, 0.997333, 0.958070, 0.890389, 0.859124, 0.839369, 0.810097, 0.767207, 
    0.714983, 0.657962, 0.600400, 0.544438, 0.493860, 0.455014, 0.422412, 0.394688, 
    1.000000, 0.999300, 0.988117, 0.945964, 0.888295, 0.843134, 0.804090, 0.759801, 
    0.708984, 0.653246, 0.597969, 0.548648, 0.503223, 0.470397, 0.443703, 0.423488, 
    1.000000, 0.999643, 0.994551, 0.971691, 0.924173, 0.868140, 0.815732, 0.764726, 
    0.711825, 0.657058, 0.605052, 0.560560, 0.521305, 0.495694, 0.472567, 0.456340, 
    1.000000, 0.999761, 0.996799, 0.982765, 0.947604, 0.894421, 0.834941, 0.776233, 
    0.718952, 0.665168, 0.616104, 0.574435, 0.543833, 0.518193, 0.499699, 0.483152, 
    1.000000, 0.999825, 0.997829, 0.988154, 0.961798, 0.914670, 0.853989, 0.791024, 
    0.731146, 0.678650, 0.633254, 0.594574, 0.567125, 0.542782, 0.523850, 0.509502, 
    1.000000, 0.999847, 0.998315, 0.991036, 0.969975, 0.928952, 0.871141, 0.807580, 
    0.747897, 0.695950, 0.651881, 0.618865, 0.591845, 0.567610, 0.548171, 0.532068, 
    1.000000, 0.999870, 0.998590, 0.992421, 0.974354, 0.938223, 0.885423, 0.825590, 
    0.769652, 0.717952, 0.676921, 0.642571, 0.614006, 0.589529, 0.569486, 0.552559, 
    1.000000, 0.999870, 0.998670, 0.992396, 0.975477, 0.944341, 0.899917, 0.847789, 
    0.793226, 0.746706, 0.703543, 0.666702, 0.636413, 0.610857, 0.589257, 0.571239, 
    1.000000, 0.999599, 0.997360, 0.990984, 0.977082, 0.954273, 0.918717, 0.872083, 
    0.821400, 0.772959, 0.727832, 0.690647, 0.658442, 0.630759, 0.607865, 0.588227, 
    1.000000, 0.999884, 0.999108, 0.995633, 0.986354, 0.967879, 0.938043, 0.897333, 
    0.849749, 0.800760, 0.754982, 0.714505, 0.679406, 0.650380, 0.625269, 0.603445, 
    1.000000, 0.999907, 0.999442, 0.997255, 0.991133, 0.977806, 0.954205, 0.919401, 
    0.875949, 0.828473, 0.781697, 0.738841, 0.700913, 0.667954, 0.639746, 0.615114, 
    1.000000, 0.999918, 0.999551, 0.997937, 0.993313, 0.983203, 0.964814, 0.936307, 
    0.898281, 0.853940, 0.807508, 0.762144, 0.720070, 0.682337, 0.648196, 0.617406, 
    1.000000, 0.999920, 0.999629, 0.998301, 0.994580, 0.986524, 0.971883, 0.948700, 
    0.916453, 0.876659, 0.831924, 0.784835, 0.737984, 0.692899, 0.649923, 0.609645, 
    1.000000, 0.999922, 0.999665, 0.998548, 0.995534, 0.989153, 0.977630, 0.959429, 
    0.933387, 0.899113, 0.857474, 0.811165, 0.761074, 0.708478, 0.655989, 0.604262, 
    1.000000, 0.999931, 0.999698, 0.998992, 0.996832, 0.992349, 0.983333, 0.970455, 
    0.948910, 0.923037, 0.885063, 0.842398, 0.786562, 0.729519, 0.666556, 0.598525, 
    1.000000, 0.992444, 0.986645, 0.971833, 0.950702, 0.923534, 0.891196, 0.853589, 
    0.811561, 0.767027, 0.721036, 0.674104, 0.630543, 0.589481, 0.548398, 0.515086, 
    1.000000, 0.997375, 0.958762, 0.893672, 0.868657, 0.858674, 0.841970, 0.812752, 
    0.774869, 0.729573, 0.680622, 0.631804, 0.584932, 0.541171, 0.501196, 0.468333, 
    1.000000, 0.999310, 0.988433, 0.947598, 0.893527, 0.855347, 0.827431, 0.796564, 
    0.757904, 0.713443, 0.664856, 0.616921, 0.570013, 0.527532, 0.491155, 0.465883, 
    1.000000, 0.999658, 0.994794, 0.972858, 0.928183, 0.877656, 0.834771, 0.794586, 
    0.752376, 0.705863, 0.658396, 0.609828, 0.568090, 0.527422, 0.499027, 0.471257, 
    1.000000, 0.999772, 0.996970, 0.983816, 0.951027, 0.902578, 0.851358, 0.802239, 
    0.754092, 0.704710, 0.656517, 0.611540, 0.570857, 0.534261, 0.510078, 0.484807, 
    1.000000, 0.999824, 0.997945, 0.989134, 0.964967, 0.922660, 0.869440, 0.813823, 
    0.760187, 0.707798, 0.658867, 0.614951, 0.576467, 0.546111, 0.521596, 0.499936, 
    1.000000, 0.999855, 0.998493, 0.991924, 0.973379, 0.937266, 0.885733, 0.827424, 
    0.769085, 0.714723, 0.665882, 0.625731, 0.587641, 0.560563, 0.532274, 0.511155, 
    1.000000, 0.999867, 0.998763, 0.993657, 0.978482, 0.947210, 0.898984, 0.840798, 
    0.781230, 0.725008, 0.676558, 0.633783, 0.599941, 0.573075, 0.546195, 0.524865, 
    1.000000, 0.999893, 0.998939, 0.994534, 0.981292, 0.953459, 0.909389, 0.853289, 
    0.794911, 0.740306, 0.690478, 0.651235, 0.615643, 0.582100, 0.556694, 0.534518, 
    1.000000, 0.999892, 0.998999, 0.994832, 0.982237, 0.956787, 0.917427, 0.867230, 
    0.811662, 0.756532, 0.711066, 0.665999, 0.625753, 0.594998, 0.567343, 0.543887, 
    1.000000, 0.999901, 0.998809, 0.993105, 0.981134, 0.960253, 0.927166, 0.883503, 
    0.832557, 0.779261, 0.725585, 0.680024, 0.638354, 0.604029, 0.573321, 0.546745, 
    1.000000, 0.999885, 0.999091, 0.995568, 0.986751, 0.969873, 0.942332, 0.903012, 
    0.853747, 0.799686, 0.745381, 0.694054, 0.648011, 0.607088, 0.571176, 0.539159, 
    1.000000, 0.999911, 0.999452, 0.997401, 0.991583, 0.978931, 0.956167, 0.921371, 
    0.875371, 0.821647, 0.764883, 0.708984, 0.656451, 0.608471, 0.564861, 0.525297, 
    1.000000, 0.999916, 0.999570, 0.998003, 0.993508, 0.983685, 0.965403, 0.935825, 
    0.894704, 0.843503, 0.785903, 0.726565, 0.668082, 0.612258, 0.560170, 0.511799, 
    1.000000, 0.999918, 0.999620, 0.998260, 0.994490, 0.986342, 0.971175, 0.946486, 
    0.910798, 0.863973, 0.808110, 0.746628, 0.682652, 0.618763, 0.556819, 0.498355, 
    1.000000, 0.999910, 0.999697, 0.998489, 0.994821, 0.988326, 0.975676, 0.955377, 
    0.925570, 0.884917, 0.833236, 0.770786, 0.702972, 0.626355, 0.556461, 0.486783, 
    1.000000, 0.993348, 0.990330, 0.980368, 0.965856, 0.947244, 0.923817, 0.897166, 
    0.867326, 0.834839, 0.800288, 0.764281, 0.728145, 0.692292, 0.659045, 0.627023, 
    1.000000, 0.997403, 0.959209, 0.895909, 0.874899, 0.871978, 0.864221, 0.846274, 
    0.819644, 0.785403, 0.747028, 0.705420, 0.663294, 0.622479, 0.583985, 0.547288, 
    1.000000, 0.999315, 0.988665, 0.948815, 0.897341, 0.864079, 0.843357, 0.822508, 
    0.794910, 0.760407, 0.720187, 0.677049, 0.633444, 0.591543, 0.553570, 0.515884, 
    1.000000, 0.999673, 0.994892, 0.973626, 0.930687, 0.884190, 0.847156, 0.815966, 
    0.783435, 0.745875, 0.704826, 0.661030, 0.615947, 0.575267, 0.538043, 0.505705, 
    1.000000, 0.999788, 0.997096, 0.984422, 0.953111, 0.907771, 0.862059, 0.820184, 
    0.780041, 0.738404, 0.694202, 0.649641, 0.606392, 0.569264, 0.528621, 0.502792, 
    1.000000, 0.999845, 0.998064, 0.989671, 0.966960, 0.927419, 0.878923, 0.830523, 
    0.783079, 0.735917, 0.689159, 0.644071, 0.601273, 0.564143, 0.529682, 0.504020, 
    1.000000, 0.999863, 0.998557, 0.992515, 0.975291, 0.941792, 0.894894, 0.842294, 
    0.788859, 0.737807, 0.687544, 0.642329, 0.599814, 0.560067, 0.531998, 0.506259, 
    1.000000, 0.999868, 0.998856, 0.994175, 0.980548, 0.952206, 0.908183, 0.854263, 
    0.796772, 0.741280, 0.688884, 0.642749, 0.601876, 0.563633, 0.535593, 0.504880, 
    1.000000, 0.999895, 0.999073, 0.995178, 0.983868, 0.959068, 0.918585, 0.865346, 
    0.805667, 0.747387, 0.694291, 0.645006, 0.600094, 0.567481, 0.535932, 0.506896, 
    1.000000, 0.999888, 0.999209, 0.995821, 0.985515, 0.963272, 0.925549, 0.874714, 
    0.815789, 0.756858, 0.699824, 0.649690, 0.605788, 0.568751, 0.530197, 0.502363, 
    1.000000, 0.999888, 0.999231, 0.995875, 0.986014, 0.965532, 0.930448, 0.883041, 
    0.826697, 0.767212, 0.707899, 0.655301, 0.607601, 0.559857, 0.523304, 0.488070, 
    1.000000, 0.999882, 0.999218, 0.995307, 0.984390, 0.965638, 0.936007, 0.893108, 
    0.840286, 0.782288, 0.721481, 0.661840, 0.606118, 0.556880, 0.510973, 0.469096, 
    1.000000, 0.999890, 0.999121, 0.995848, 0.987797, 0.972574, 0.946882, 0.908958, 
    0.858458, 0.798857, 0.734837, 0.670884, 0.609863, 0.551996, 0.499624, 0.452315, 
    1.000000, 0.999910, 0.999506, 0.997622, 0.992258, 0.980535, 0.959010, 0.924895, 
    0.877365, 0.818265, 0.751952, 0.683003, 0.614407, 0.550166, 0.490029, 0.434370, 
    1.000000, 0.999913, 0.999573, 0.998061, 0.993793, 0.984362, 0.966560, 0.937048, 
    0.894025, 0.837401, 0.770298, 0.697102, 0.622046, 0.548886, 0.479544, 0.416125, 
    1.000000, 0.999910, 0.999691, 0.998096, 0.994572, 0.985946, 0.970276, 0.944011, 
    0.905643, 0.852769, 0.785542, 0.710756, 0.628580, 0.546147, 0.467933, 0.392465, 
    1.000000, 0.994036, 0.993167, 0.986551, 0.976702, 0.964107, 0.948637, 0.930448, 
    0.909752, 0.886993, 0.862506, 0.836307, 0.809867, 0.783249, 0.755290, 0.729950, 
    1.000000, 0.997419, 0.959558, 0.897575, 0.879633, 0.881758, 0.880785, 0.870858, 
    0.852395, 0.827411, 0.798510, 0.764394, 0.729115, 0.693442, 0.656573, 0.621974, 
    1.000000, 0.999337, 0.988869, 0.949707, 0.899869, 0.870412, 0.854961, 0.841379, 
    0.822081, 0.795308, 0.762962, 0.727185, 0.688097, 0.648348, 0.611786, 0.576086, 
    1.000000, 0.999670, 0.995004, 0.974229, 0.932459, 0.888381, 0.855736, 0.830986, 
    0.805197, 0.775257, 0.741356, 0.701568, 0.661098, 0.620662, 0.581086, 0.544629, 
    1.000000, 0.999779, 0.997134, 0.984793, 0.954451, 0.911192, 0.869048, 0.832616, 
    0.798828, 0.763751, 0.724561, 0.684415, 0.641701, 0.599570, 0.562932, 0.523525, 
    1.000000, 0.999839, 0.998084, 0.990037, 0.968027, 0.930280, 0.885275, 0.840974, 
    0.799258, 0.757627, 0.714662, 0.670527, 0.626792, 0.586022, 0.547149, 0.511329, 
    1.000000, 0.999864, 0.998608, 0.992784, 0.976217, 0.944569, 0.900561, 0.851911, 
    0.803423, 0.755783, 0.707726, 0.660871, 0.616777, 0.575017, 0.534196, 0.503008, 
    1.000000, 0.999883, 0.998915, 0.994459, 0.981489, 0.954813, 0.913632, 0.863647, 
    0.809786, 0.756592, 0.704425, 0.654524, 0.607948, 0.567178, 0.525266, 0.494945, 
    1.000000, 0.999894, 0.999102, 0.995494, 0.984935, 0.961974, 0.924122, 0.873617, 
    0.816770, 0.758835, 0.702168, 0.648450, 0.599578, 0.553635, 0.515329, 0.483305, 
    1.000000, 0.999896, 0.999218, 0.996085, 0.987038, 0.966704, 0.931701, 0.882081, 
    0.823754, 0.762085, 0.700749, 0.643872, 0.591895, 0.539644, 0.500468, 0.460686, 
    1.000000, 0.999892, 0.999296, 0.996429, 0.988141, 0.969905, 0.936863, 0.888891, 
    0.830591, 0.766106, 0.701866, 0.641828, 0.582127, 0.531681, 0.484324, 0.437343, 
    1.000000, 0.999904, 0.999365, 0.996562, 0.988399, 0.970733, 0.939872, 0.895168, 
    0.838852, 0.775612, 0.709306, 0.641051, 0.580787, 0.522869, 0.465535, 0.419386, 
    1.000000, 0.999902, 0.999317, 0.995900, 0.986724, 0.970911, 0.943719, 0.903982, 
    0.849577, 0.786591, 0.718044, 0.648338, 0.578260, 0.513426, 0.454314, 0.399013, 
    1.000000, 0.999897, 0.999308, 0.996676, 0.989781, 0.976126, 0.952393, 0.915838, 
    0.865189, 0.801835, 0.729536, 0.653820, 0.578519, 0.506926, 0.440681, 0.379687, 
    1.000000, 0.999907, 0.999555, 0.997877, 0.993222, 0.982673, 0.962930, 0.930191, 
    0.882209, 0.819504, 0.745077, 0.663953, 0.580875, 0.501456, 0.427303, 0.360859, 
    1.000000, 0.999910, 0.999691, 0.998087, 0.994501, 0.985670, 0.969039, 0.940868, 
    0.897694, 0.837793, 0.763218, 0.677336, 0.587433, 0.497652, 0.416266, 0.341965, 
    1.000000, 0.994497, 0.995138, 0.991202, 0.984919, 0.976922, 0.966891, 0.955244, 
    0.941753, 0.926719, 0.910362, 0.892326, 0.874571, 0.855057, 0.836145, 0.816171, 
    1.000000, 0.997438, 0.959808, 0.898850, 0.882964, 0.888658, 0.892527, 0.888118, 
    0.877065, 0.858879, 0.836947, 0.810453, 0.781777, 0.751168, 0.719081, 0.687634, 
    1.000000, 0.999341, 0.988923, 0.950296, 0.901854, 0.874571, 0.863002, 0.854344, 
    0.841229, 0.821260, 0.795281, 0.765373, 0.731107, 0.695932, 0.660002, 0.623647, 
    1.000000, 0.999675, 0.995079, 0.974552, 0.933674, 0.891390, 0.861581, 0.840868, 
    0.821003, 0.796814, 0.768024, 0.733993, 0.695688, 0.658039, 0.618520, 0.581572, 
    1.000000, 0.999785, 0.997190, 0.985086, 0.955258, 0.913359, 0.873592, 0.840561, 
    0.811800, 0.781836, 0.747613, 0.710139, 0.669691, 0.628843, 0.588435, 0.550580, 
    1.000000, 0.999838, 0.998149, 0.990231, 0.968666, 0.932040, 0.888961, 0.847631, 
    0.809627, 0.772332, 0.733298, 0.692151, 0.649531, 0.605554, 0.566689, 0.526831, 
    1.000000, 0.999858, 0.998631, 0.992980, 0.976801, 0.946009, 0.903954, 0.858038, 
    0.813116, 0.768192, 0.723055, 0.677831, 0.631577, 0.586552, 0.542846, 0.503223, 
    1.000000, 0.999880, 0.998953, 0.994633, 0.981980, 0.956221, 0.916821, 0.868582, 
    0.817644, 0.766310, 0.714915, 0.664521, 0.614916, 0.567190, 0.522542, 0.479315, 
    1.000000, 0.999898, 0.999113, 0.995661, 0.985352, 0.963361, 0.926926, 0.878874, 
    0.824122, 0.766316, 0.708589, 0.651544, 0.597003, 0.543992, 0.497063, 0.452520, 
    1.000000, 0.999902, 0.999271, 0.996332, 0.987572, 0.968566, 0.935114, 0.887607, 
    0.830201, 0.768043, 0.704491, 0.642095, 0.584813, 0.528499, 0.474543, 0.429774, 
    1.000000, 0.999898, 0.999355, 0.996758, 0.989041, 0.971961, 0.941306, 0.895408, 
    0.837475, 0.772122, 0.704199, 0.638153, 0.572508, 0.510910, 0.457591, 0.408521, 
    1.000000, 0.999908, 0.999433, 0.996984, 0.989922, 0.974216, 0.944945, 0.900684, 
    0.843166, 0.777214, 0.707014, 0.633796, 0.564060, 0.500936, 0.442388, 0.386354, 
    1.000000, 0.999911, 0.999422, 0.997107, 0.989924, 0.974551, 0.947156, 0.905513, 
    0.850326, 0.784798, 0.711015, 0.634004, 0.561915, 0.491771, 0.426298, 0.364615, 
    1.000000, 0.999901, 0.999314, 0.996009, 0.988213, 0.973881, 0.950958, 0.911598, 
    0.861032, 0.795367, 0.720303, 0.640762, 0.559521, 0.481298, 0.411246, 0.348326, 
    1.000000, 0.999904, 0.999509, 0.997626, 0.992393, 0.980867, 0.959772, 0.925464, 
    0.875480, 0.810315, 0.732147, 0.647140, 0.560267, 0.476893, 0.400272, 0.332101, 
    1.000000, 0.999910, 0.999691, 0.998083, 0.994459, 0.985457, 0.968273, 0.938725, 
    0.893026, 0.829295, 0.749735, 0.659349, 0.564782, 0.473476, 0.389834, 0.317663, 
    1.000000, 0.994852, 0.996584, 0.994521, 0.990912, 0.985895, 0.980137, 0.972933, 
    0.964981, 0.955804, 0.945644, 0.935229, 0.923129, 0.911287, 0.897907, 0.885244, 
    1.000000, 0.997458, 0.959999, 0.899667, 0.885421, 0.893633, 0.900946, 0.900630, 
    0.893865, 0.881500, 0.864387, 0.843292, 0.819793, 0.794250, 0.766765, 0.739241, 
    1.000000, 0.999346, 0.989030, 0.950713, 0.902995, 0.877460, 0.868610, 0.863163, 
    0.854163, 0.839187, 0.818428, 0.792424, 0.762899, 0.730802, 0.697759, 0.663175, 
    1.000000, 0.999680, 0.995113, 0.974824, 0.934394, 0.893346, 0.865527, 0.847806, 
    0.831019, 0.811067, 0.786038, 0.755768, 0.721786, 0.685489, 0.647913, 0.610483, 
    1.000000, 0.999789, 0.997210, 0.985272, 0.955895, 0.914697, 0.876257, 0.845658, 
    0.819638, 0.792960, 0.762551, 0.728064, 0.690199, 0.650490, 0.610093, 0.569978, 
    1.000000, 0.999844, 0.998163, 0.990342, 0.969140, 0.933164, 0.891041, 0.851724, 
    0.816296, 0.781500, 0.745395, 0.706176, 0.663883, 0.620846, 0.577942, 0.534930, 
    1.000000, 0.999863, 0.998652, 0.993118, 0.977165, 0.946873, 0.905654, 0.860975, 
    0.817420, 0.774822, 0.731388, 0.685972, 0.639190, 0.591457, 0.545839, 0.499568, 
    1.000000, 0.999878, 0.998945, 0.994685, 0.982258, 0.956828, 0.918157, 0.871515, 
    0.822128, 0.771979, 0.721114, 0.668791, 0.616784, 0.565585, 0.514184, 0.468885, 
    1.000000, 0.999894, 0.999123, 0.995719, 0.985723, 0.964020, 0.928617, 0.881804, 
    0.828484, 0.772115, 0.714562, 0.656419, 0.598870, 0.543159, 0.487886, 0.436470, 
    1.000000, 0.999900, 0.999283, 0.996413, 0.987981, 0.969434, 0.937108, 0.891523, 
    0.835763, 0.774124, 0.710447, 0.646740, 0.584318, 0.522117, 0.466019, 0.409519, 
    1.000000, 0.999905, 0.999347, 0.996900, 0.989665, 0.973193, 0.943805, 0.899396, 
    0.842686, 0.777262, 0.708923, 0.639887, 0.572218, 0.506739, 0.444696, 0.387626, 
    1.000000, 0.999903, 0.999445, 0.997131, 0.990685, 0.975872, 0.948882, 0.906071, 
    0.849627, 0.782076, 0.710881, 0.634866, 0.564074, 0.494785, 0.425969, 0.369503, 
    1.000000, 0.999906, 0.999498, 0.997335, 0.991177, 0.977461, 0.951971, 0.911536, 
    0.855713, 0.787155, 0.712773, 0.633450, 0.558748, 0.480194, 0.413566, 0.351312, 
    1.000000, 0.999908, 0.999521, 0.997180, 0.990940, 0.977581, 0.953901, 0.915702, 
    0.863668, 0.795422, 0.719716, 0.635037, 0.553093, 0.474848, 0.400421, 0.334178, 
    1.000000, 0.999885, 0.999178, 0.996413, 0.990328, 0.978203, 0.957340, 0.923046, 
    0.872964, 0.806921, 0.727338, 0.639873, 0.550967, 0.466071, 0.388174, 0.319761, 
    1.000000, 0.999910, 0.999690, 0.998077, 0.994419, 0.985260, 0.967594, 0.937074, 
    0.889974, 0.823993, 0.742516, 0.650391, 0.554293, 0.462865, 0.379110, 0.307035, 
    1.000000, 0.995108, 0.997677, 0.996832, 0.994991, 0.992434, 0.989171, 0.985303, 
    0.980886, 0.976263, 0.970741, 0.964846, 0.958530, 0.951324, 0.944163, 0.936429, 
    1.000000, 0.997461, 0.960105, 0.900212, 0.886986, 0.896875, 0.906385, 0.908968, 
    0.905269, 0.896602, 0.882784, 0.865870, 0.846397, 0.824005, 0.801544, 0.777549, 
    1.000000, 0.999350, 0.989072, 0.950960, 0.903812, 0.879255, 0.872073, 0.868982, 
    0.862262, 0.850295, 0.832876, 0.809865, 0.783553, 0.754577, 0.724140, 0.692040, 
    1.000000, 0.999688, 0.995165, 0.974950, 0.934866, 0.894443, 0.867847, 0.851700, 
    0.836888, 0.819883, 0.797591, 0.769980, 0.738663, 0.704060, 0.667503, 0.631273, 
    1.000000, 0.999795, 0.997235, 0.985389, 0.956213, 0.915645, 0.878064, 0.848599, 
    0.824055, 0.799259, 0.771205, 0.738681, 0.702366, 0.663197, 0.622524, 0.581803, 
    1.000000, 0.999849, 0.998166, 0.990431, 0.969320, 0.933677, 0.892275, 0.853662, 
    0.819263, 0.786153, 0.750527, 0.711832, 0.670490, 0.626348, 0.581225, 0.534505, 
    1.000000, 0.999869, 0.998642, 0.993140, 0.977330, 0.947318, 0.906493, 0.862601, 
    0.819865, 0.778213, 0.735758, 0.690526, 0.643202, 0.594795, 0.543891, 0.494541, 
    1.000000, 0.999885, 0.998961, 0.994742, 0.982434, 0.957354, 0.919141, 0.873324, 
    0.824618, 0.775475, 0.725632, 0.674460, 0.621131, 0.567032, 0.512103, 0.461764, 
    1.000000, 0.999897, 0.999158, 0.995797, 0.985958, 0.964677, 0.929881, 0.884081, 
    0.831423, 0.776509, 0.719690, 0.661405, 0.602265, 0.543675, 0.486277, 0.430888, 
    1.000000, 0.999897, 0.999263, 0.996516, 0.988204, 0.970141, 0.938398, 0.893620, 
    0.838919, 0.779111, 0.715802, 0.652098, 0.587712, 0.524249, 0.463698, 0.406326, 
    1.000000, 0.999903, 0.999367, 0.997009, 0.989949, 0.974084, 0.945393, 0.902460, 
    0.847171, 0.783741, 0.715201, 0.646336, 0.574987, 0.507464, 0.442299, 0.381929, 
    1.000000, 0.999911, 0.999439, 0.997326, 0.991103, 0.976943, 0.950867, 0.910073, 
    0.854877, 0.789261, 0.716493, 0.640551, 0.565476, 0.494437, 0.428099, 0.362316, 
    1.000000, 0.999912, 0.999504, 0.997573, 0.991918, 0.979119, 0.955339, 0.916140, 
    0.861565, 0.794055, 0.718562, 0.638737, 0.558558, 0.482816, 0.408516, 0.345263, 
    1.000000, 0.999909, 0.999538, 0.997644, 0.992361, 0.980212, 0.957362, 0.920604, 
    0.867290, 0.800357, 0.723191, 0.637254, 0.555811, 0.471876, 0.398167, 0.331099, 
    1.000000, 0.999909, 0.999493, 0.997330, 0.991713, 0.979045, 0.958148, 0.923428, 
    0.875125, 0.807763, 0.729093, 0.641543, 0.552281, 0.465798, 0.386454, 0.316333, 
    1.000000, 0.999910, 0.999690, 0.998070, 0.994356, 0.985051, 0.967046, 0.935894, 
    0.887764, 0.821509, 0.739456, 0.646498, 0.552254, 0.460117, 0.371424, 0.303172, 
    1.000000, 0.995274, 0.998277, 0.998280, 0.997620, 0.996523, 0.995076, 0.993511, 
    0.991651, 0.989251, 0.986930, 0.984234, 0.981367, 0.978315, 0.975063, 0.971526, 
    1.000000, 0.997465, 0.960182, 0.900560, 0.887947, 0.898938, 0.909604, 0.913830, 
    0.912248, 0.905261, 0.893967, 0.879281, 0.862185, 0.843011, 0.822270, 0.800152, 
    1.000000, 0.999356, 0.989109, 0.951087, 0.904283, 0.880404, 0.874046, 0.872113, 
    0.866864, 0.856947, 0.840758, 0.820204, 0.795871, 0.768374, 0.738418, 0.708063, 
    1.000000, 0.999687, 0.995173, 0.975051, 0.935187, 0.895100, 0.869153, 0.853643, 
    0.840281, 0.824295, 0.803047, 0.777282, 0.746319, 0.712362, 0.676761, 0.639084, 
    1.000000, 0.999795, 0.997247, 0.985376, 0.956316, 0.915895, 0.878506, 0.849740, 
    0.825832, 0.801673, 0.774244, 0.741971, 0.706494, 0.666327, 0.624434, 0.581944, 
    1.000000, 0.999849, 0.998173, 0.990436, 0.969392, 0.933931, 0.892687, 0.854453, 
    0.820616, 0.788098, 0.753409, 0.715153, 0.673666, 0.627872, 0.581097, 0.533934, 
    1.000000, 0.999869, 0.998650, 0.993162, 0.977465, 0.947642, 0.907182, 0.863825, 
    0.822069, 0.781294, 0.738947, 0.694654, 0.646780, 0.596398, 0.544594, 0.494650, 
    1.000000, 0.999885, 0.998947, 0.994812, 0.982621, 0.957732, 0.919877, 0.874478, 
    0.826972, 0.778816, 0.729461, 0.678501, 0.624889, 0.569898, 0.514273, 0.460260, 
    1.000000, 0.999900, 0.999150, 0.995854, 0.986090, 0.965180, 0.930860, 0.885346, 
    0.834174, 0.779732, 0.724246, 0.666253, 0.607349, 0.546589, 0.488745, 0.432568, 
    1.000000, 0.999902, 0.999287, 0.996541, 0.988487, 0.970571, 0.939441, 0.895639, 
    0.842211, 0.783075, 0.720984, 0.657606, 0.591945, 0.527599, 0.465622, 0.406830, 
    1.000000, 0.999901, 0.999360, 0.997078, 0.990184, 0.974693, 0.946599, 0.904456, 
    0.850619, 0.787875, 0.720742, 0.650147, 0.580079, 0.511478, 0.445787, 0.384535, 
    1.000000, 0.999911, 0.999457, 0.997422, 0.991408, 0.977638, 0.952458, 0.912416, 
    0.858993, 0.793728, 0.721613, 0.646201, 0.570906, 0.498545, 0.428757, 0.365839, 
    1.000000, 0.999914, 0.999506, 0.997625, 0.992189, 0.979937, 0.956719, 0.919192, 
    0.866185, 0.799518, 0.724677, 0.644103, 0.563695, 0.486082, 0.412696, 0.345015, 
    1.000000, 0.999909, 0.999537, 0.997779, 0.992703, 0.981810, 0.959951, 0.924504, 
    0.872227, 0.805360, 0.726792, 0.642663, 0.558562, 0.475807, 0.398092, 0.330983, 
    1.000000, 0.999910, 0.999577, 0.997894, 0.993323, 0.982085, 0.961899, 0.928570, 
    0.879177, 0.810847, 0.731168, 0.645404, 0.552563, 0.466996, 0.386854, 0.317550, 
    1.000000, 0.999910, 0.999689, 0.998059, 0.994296, 0.984724, 0.966194, 0.934735, 
    0.885792, 0.819547, 0.737361, 0.648366, 0.553196, 0.457993, 0.378095, 0.304664, 
    1.000000, 0.995357, 0.998634, 0.999041, 0.998917, 0.998642, 0.998112, 0.997632, 
    0.996887, 0.996152, 0.995133, 0.994260, 0.993330, 0.992098, 0.990871, 0.989324, 
    1.000000, 0.997469, 0.960211, 0.900730, 0.888427, 0.899752, 0.911181, 0.916208, 
    0.915582, 0.909394, 0.899177, 0.885889, 0.869675, 0.852009, 0.832717, 0.812145, 
    1.000000, 0.999356, 0.989119, 0.951151, 0.904463, 0.880853, 0.874868, 0.873376, 
    0.868863, 0.859031, 0.843792, 0.823665, 0.799613, 0.773445, 0.743951, 0.713992, 
    1.000000, 0.999687, 0.995183, 0.975106, 0.935264, 0.895263, 0.869452, 0.854026, 
    0.840843, 0.824760, 0.804320, 0.777988, 0.747654, 0.713861, 0.678126, 0.640490, 
    1.000000, 0.999795, 0.997254, 0.985428, 0.956398, 0.916070, 0.878971, 0.850246, 
    0.826581, 0.802818, 0.775589, 0.743811, 0.707497, 0.667693, 0.625656, 0.582884, 
    1.000000, 0.999849, 0.998180, 0.990479, 0.969536, 0.934135, 0.893108, 0.855319, 
    0.821791, 0.789465, 0.755097, 0.716978, 0.675286, 0.630032, 0.583551, 0.535748, 
    1.000000, 0.999869, 0.998658, 0.993195, 0.977571, 0.947897, 0.907583, 0.864627, 
    0.823052, 0.782844, 0.741137, 0.696635, 0.649103, 0.599196, 0.547386, 0.496602, 
    1.000000, 0.999885, 0.998967, 0.994855, 0.982743, 0.957956, 0.920468, 0.875357, 
    0.828289, 0.780671, 0.731745, 0.681373, 0.628142, 0.573194, 0.518493, 0.463772, 
    1.000000, 0.999900, 0.999155, 0.995883, 0.986171, 0.965424, 0.931190, 0.886316, 
    0.835450, 0.781961, 0.726651, 0.669336, 0.610595, 0.551132, 0.491936, 0.435097, 
    1.000000, 0.999902, 0.999288, 0.996578, 0.988567, 0.970896, 0.939944, 0.896590, 
    0.843593, 0.785481, 0.724002, 0.660896, 0.596098, 0.532343, 0.469757, 0.408893, 
    1.000000, 0.999905, 0.999377, 0.997086, 0.990297, 0.974871, 0.947299, 0.905625, 
    0.852236, 0.790270, 0.723992, 0.655006, 0.584844, 0.515791, 0.449295, 0.386472, 
    1.000000, 0.999910, 0.999456, 0.997452, 0.991549, 0.977954, 0.953000, 0.913652, 
    0.860436, 0.796315, 0.725407, 0.650603, 0.575291, 0.501904, 0.431625, 0.367288, 
    1.000000, 0.999914, 0.999506, 0.997687, 0.992386, 0.980372, 0.957487, 0.920473, 
    0.868275, 0.802631, 0.728206, 0.648324, 0.566920, 0.488774, 0.415987, 0.349503, 
    1.000000, 0.999909, 0.999552, 0.997858, 0.993165, 0.982261, 0.961454, 0.926432, 
    0.875226, 0.809143, 0.730350, 0.646046, 0.561134, 0.478727, 0.401773, 0.331534, 
    1.000000, 0.999906, 0.999595, 0.998076, 0.993719, 0.983463, 0.964242, 0.931418, 
    0.881269, 0.815358, 0.734944, 0.647447, 0.556736, 0.469922, 0.388010, 0.318729, 
    1.000000, 0.999910, 0.999688, 0.998043, 0.994130, 0.984459, 0.966656, 0.935817, 
    0.886436, 0.822903, 0.741566, 0.650343, 0.553917, 0.460267, 0.372286, 0.306774, 
    1.000000, 0.995398, 0.998785, 0.999372, 0.999540, 0.999529, 0.999485, 0.999461, 
    0.999349, 0.999200, 0.999004, 0.998890, 0.998648, 0.998503, 0.998210, 0.998034, 
    1.000000, 0.997470, 0.960223, 0.900782, 0.888585, 0.900095, 0.911635, 0.916875, 
    0.916369, 0.910449, 0.900660, 0.887587, 0.872002, 0.854509, 0.835431, 0.815161, 
    1.000000, 0.999356, 0.989120, 0.951171, 0.904530, 0.880945, 0.874997, 0.873623, 
    0.869058, 0.859509, 0.844256, 0.824171, 0.800476, 0.773722, 0.744845, 0.714438, 
    1.000000, 0.999687, 0.995181, 0.975117, 0.935297, 0.895403, 0.869662, 0.854449, 
    0.841371, 0.825464, 0.804837, 0.779004, 0.748623, 0.714814, 0.678890, 0.641285, 
    1.000000, 0.999795, 0.997253, 0.985450, 0.956456, 0.916198, 0.879199, 0.850633, 
    0.827186, 0.803585, 0.776613, 0.744892, 0.708701, 0.669111, 0.627300, 0.584356, 
    1.000000, 0.999849, 0.998180, 0.990502, 0.969586, 0.934271, 0.893405, 0.855715, 
    0.822467, 0.790345, 0.756296, 0.718664, 0.676877, 0.631902, 0.585117, 0.537583, 
    1.000000, 0.999869, 0.998658, 0.993217, 0.977620, 0.947976, 0.907874, 0.864960, 
    0.823797, 0.783625, 0.742450, 0.698344, 0.650966, 0.601098, 0.549769, 0.498182, 
    1.000000, 0.999885, 0.998967, 0.994862, 0.982767, 0.958085, 0.920679, 0.875818, 
    0.828950, 0.781504, 0.733374, 0.682983, 0.630077, 0.575013, 0.519290, 0.464964, 
    1.000000, 0.999900, 0.999160, 0.995901, 0.986237, 0.965517, 0.931494, 0.886787, 
    0.836149, 0.782907, 0.728034, 0.671144, 0.612606, 0.553192, 0.493593, 0.435866, 
    1.000000, 0.999902, 0.999294, 0.996607, 0.988575, 0.970983, 0.940249, 0.897016, 
    0.844380, 0.786547, 0.725539, 0.662654, 0.598526, 0.533860, 0.471315, 0.411054, 
    1.000000, 0.999905, 0.999378, 0.997097, 0.990323, 0.975042, 0.947501, 0.906223, 
    0.852949, 0.791522, 0.725212, 0.656549, 0.586737, 0.517661, 0.451054, 0.388754, 
    1.000000, 0.999911, 0.999464, 0.997452, 0.991554, 0.978127, 0.953283, 0.914206, 
    0.861313, 0.797624, 0.726796, 0.652427, 0.577030, 0.503068, 0.433620, 0.368847, 
    1.000000, 0.999914, 0.999506, 0.997713, 0.992415, 0.980586, 0.958014, 0.921201, 
    0.869397, 0.804103, 0.729406, 0.650111, 0.569066, 0.490953, 0.417727, 0.351210, 
    1.000000, 0.999909, 0.999565, 0.997899, 0.993179, 0.982549, 0.961728, 0.927310, 
    0.876637, 0.810827, 0.733308, 0.648860, 0.563416, 0.480057, 0.403618, 0.334533, 
    1.000000, 0.999910, 0.999582, 0.998079, 0.993703, 0.984002, 0.964770, 0.932479, 
    0.883588, 0.817196, 0.737522, 0.649257, 0.558217, 0.470530, 0.390855, 0.319645, 
    1.000000, 0.999910, 0.999680, 0.997911, 0.993964, 0.983948, 0.964621, 0.936854, 
    0.889906, 0.824070, 0.733208, 0.650799, 0.554982, 0.462790, 0.379224, 0.306774, 
    1.000000, 0.995402, 0.998800, 0.999412, 0.999605, 0.999669, 0.999681, 0.999665, 
    0.999627, 0.999571, 0.999501, 0.999418, 0.999329, 0.999236, 0.999133, 0.999022, 
    1.000000, 0.997470, 0.960223, 0.900784, 0.888595, 0.900094, 0.911684, 0.916861, 
    0.916366, 0.910524, 0.900664, 0.887546, 0.871938, 0.854427, 0.835338, 0.815059, 
    1.000000, 0.999356, 0.989121, 0.951179, 0.904538, 0.880955, 0.875026, 0.873679, 
    0.869128, 0.859575, 0.844352, 0.824366, 0.800561, 0.773863, 0.744950, 0.714556, 
    1.000000, 0.999687, 0.995181, 0.975117, 0.935308, 0.895420, 0.869687, 0.854503, 
    0.841444, 0.825671, 0.804998, 0.779128, 0.748814, 0.715086, 0.679007, 0.641594, 
    1.000000, 0.999795, 0.997253, 0.985450, 0.956467, 0.916218, 0.879224, 0.850733, 
    0.827297, 0.803724, 0.776668, 0.745011, 0.708819, 0.669275, 0.627438, 0.584474, 
    1.000000, 0.999849, 0.998180, 0.990502, 0.969585, 0.934273, 0.893448, 0.855765, 
    0.822512, 0.790522, 0.756520, 0.718771, 0.677073, 0.632076, 0.585325, 0.537794, 
    1.000000, 0.999869, 0.998658, 0.993217, 0.977620, 0.948005, 0.907907, 0.865046, 
    0.823857, 0.783832, 0.742631, 0.698579, 0.651294, 0.601381, 0.550058, 0.498858, 
    1.000000, 0.999885, 0.998967, 0.994868, 0.982782, 0.958108, 0.920749, 0.875870, 
    0.829027, 0.781729, 0.733518, 0.683133, 0.630232, 0.575464, 0.520095, 0.465489, 
    1.000000, 0.999900, 0.999160, 0.995901, 0.986237, 0.965516, 0.931507, 0.886847, 
    0.836236, 0.783067, 0.728153, 0.671417, 0.612962, 0.553402, 0.494144, 0.436761, 
    1.000000, 0.999902, 0.999294, 0.996607, 0.988608, 0.970984, 0.940284, 0.897082, 
    0.844474, 0.786670, 0.725740, 0.662828, 0.598724, 0.534464, 0.471501, 0.411463, 
    1.000000, 0.999905, 0.999378, 0.997103, 0.990323, 0.975044, 0.947508, 0.906231, 
    0.853102, 0.791704, 0.725572, 0.656779, 0.587021, 0.518111, 0.451577, 0.389097, 
    1.000000, 0.999911, 0.999464, 0.997452, 0.991554, 0.978128, 0.953350, 0.914225, 
    0.861476, 0.797799, 0.727066, 0.652674, 0.577546, 0.503862, 0.433871, 0.369174, 
    1.000000, 0.999914, 0.999506, 0.997713, 0.992446, 0.980586, 0.958028, 0.921314, 
    0.869415, 0.804336, 0.729888, 0.650392, 0.569813, 0.491485, 0.418029, 0.351209, 
    1.000000, 0.999909, 0.999565, 0.997899, 0.993180, 0.982552, 0.961821, 0.927373, 
    0.876899, 0.811127, 0.733629, 0.649410, 0.563617, 0.480719, 0.403715, 0.334726, 
    1.000000, 0.999910, 0.999596, 0.998079, 0.993826, 0.984011, 0.965040, 0.932625, 
    0.883693, 0.817847, 0.738029, 0.649553, 0.558772, 0.471268, 0.390923, 0.320232, 
    1.000000, 0.999910, 0.999681, 0.998075, 0.994408, 0.985236, 0.967601, 0.937182, 
    0.890032, 0.824590, 0.743018, 0.650799, 0.554982, 0.462790, 0.379224, 0.306774, 
];
pub static GGX_GLASS_INV_E_AVG: [f32; 256] = [
    1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 
    1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 1.000000, 
    1.000000, 0.999429, 0.997985, 0.993848, 0.986992, 0.978430, 0.968343, 0.956507, 
    0.943175, 0.927765, 0.910893, 0.893121, 0.874711, 0.856149, 0.837628, 0.819384, 
    1.000000, 0.999421, 0.997853, 0.992620, 0.982321, 0.967723, 0.950628, 0.932604, 
    0.914381, 0.895719, 0.876484, 0.856869, 0.837386, 0.817871, 0.798354, 0.779283, 
    1.000000, 0.999422, 0.997799, 0.992195, 0.980392, 0.961953, 0.938225, 0.911698, 
    0.884589, 0.858093, 0.832760, 0.807678, 0.784555, 0.762015, 0.740106, 0.719099, 
    1.000000, 0.999417, 0.997809, 0.992096, 0.979814, 0.959442, 0.931490, 0.897969, 
    0.861936, 0.825743, 0.790710, 0.758168, 0.727900, 0.699718, 0.673301, 0.648688, 
    1.000000, 0.999409, 0.997864, 0.992238, 0.979766, 0.958586, 0.928525, 0.890659, 
    0.847614, 0.802736, 0.758423, 0.715612, 0.677406, 0.641971, 0.608923, 0.578336, 
    1.000000, 0.999413, 0.997869, 0.992377, 0.980042, 0.959044, 0.928108, 0.888057, 
    0.840751, 0.789023, 0.736713, 0.685532, 0.637588, 0.594039, 0.553979, 0.516978, 
    1.000000, 0.999416, 0.997929, 0.992608, 0.980687, 0.960110, 0.929325, 0.888193, 
    0.838744, 0.783459, 0.725162, 0.667058, 0.611108, 0.558893, 0.511505, 0.468894, 
    1.000000, 0.999415, 0.997972, 0.992858, 0.981180, 0.961223, 0.931060, 0.890533, 
    0.840633, 0.783258, 0.721359, 0.658351, 0.595847, 0.536538, 0.483102, 0.434715, 
    1.000000, 0.999410, 0.998028, 0.993051, 0.981749, 0.962404, 0.933100, 0.893321, 
    0.843511, 0.785775, 0.721931, 0.655658, 0.589695, 0.526226, 0.468005, 0.414927, 
    1.000000, 0.999413, 0.998083, 0.993276, 0.982450, 0.963614, 0.935304, 0.896577, 
    0.847672, 0.790159, 0.725815, 0.658321, 0.590517, 0.524537, 0.462542, 0.405623, 
    1.000000, 0.999414, 0.998105, 0.993432, 0.982903, 0.964397, 0.936844, 0.899288, 
    0.851361, 0.794646, 0.731175, 0.663573, 0.594645, 0.526464, 0.461971, 0.403234, 
    1.000000, 0.999412, 0.998131, 0.993540, 0.983291, 0.965414, 0.938518, 0.901530, 
    0.854349, 0.798064, 0.734876, 0.667186, 0.597362, 0.529084, 0.464225, 0.404243, 
    1.000000, 0.999413, 0.998148, 0.993615, 0.983470, 0.965771, 0.939497, 0.902947, 
    0.856188, 0.800985, 0.738365, 0.671204, 0.601687, 0.532991, 0.467349, 0.406702, 
    1.000000, 0.999413, 0.998160, 0.993665, 0.983625, 0.966160, 0.939900, 0.903689, 
    0.857379, 0.802220, 0.739600, 0.672406, 0.603072, 0.534528, 0.468851, 0.407844, 
    1.000000, 0.999413, 0.998160, 0.993684, 0.983643, 0.966200, 0.940018, 0.903798, 
    0.857604, 0.802498, 0.740079, 0.672937, 0.603705, 0.535030, 0.469467, 0.408335, 
];
// END GENERATED TABLES
}
use generated::{
    GGX_E, GGX_E_AVG, GGX_GEN_SCHLICK_IOR_S, GGX_GLASS_E, GGX_GLASS_E_AVG, GGX_GLASS_INV_E,
    GGX_GLASS_INV_E_AVG,
};
