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
//! Cycles' 2²³ Sobol samples per cell. They are committed as data files in `energy_tables/`;
//! `tables_regenerate` recomputes them and compares (`tables_print` writes them). The dielectric
//! Fss is integrated ([`dielectric_fss`], tabulated on first use) where Cycles uses Kulla–Conty's
//! fit.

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

/// Where `x` clamped to [0, 1] falls among `n` nodes spanning it linearly: the two nodes
/// around it and the fraction of the way from the first to the second (Cycles'
/// `lookup_table_read`).
#[inline]
fn cell(x: f32, n: usize) -> (usize, usize, f32) {
    let x = x.clamp(0.0, 1.0) * (n - 1) as f32;
    let i = (x as usize).min(n - 1);
    (i, (i + 1).min(n - 1), x - i as f32)
}

/// Cycles' 1D table read: `x` clamped to [0, 1] spans the nodes 0 … n − 1 linearly.
#[inline]
fn lookup_1d(t: &[f32], x: f32) -> f32 {
    let (i, j, f) = cell(x, t.len());
    t[i] * (1.0 - f) + t[j] * f
}

/// Bilinear read of a table stored row-major in `y` (`t[y·nx + x]`), as Cycles lays them out.
#[inline]
fn lookup_2d(t: &[f32], x: f32, y: f32, nx: usize, ny: usize) -> f32 {
    let (i, j, f) = cell(y, ny);
    let a = lookup_1d(&t[i * nx..(i + 1) * nx], x);
    let b = lookup_1d(&t[j * nx..(j + 1) * nx], x);
    a * (1.0 - f) + b * f
}

/// Trilinear read of an n³ table (`t[(z·n + y)·n + x]`).
#[inline]
fn lookup_3d(t: &[f32], x: f32, y: f32, z: f32, n: usize) -> f32 {
    let (i, j, f) = cell(z, n);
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

/// Fss of the real dielectric Fresnel of relative index `ior` (n_t/n_i): ∫₀¹ 2μ F(μ) dμ, read
/// from a table of [`fss_quadrature`] over z = F0(ior)^¼ (Cycles' `fresnel_dielectric_Fss` uses
/// Kulla–Conty's rational fit instead). A function of the material's index alone, it was
/// integrated on every evaluation of the Principled layer: a third of the interior's render
/// time (`docs/performance.md`, "What limits speed now"). Below 1 the index is read at 1/ior
/// through reciprocity: the transmitted averages of the two sides differ by ior²,
/// 1 − Fss(ior) = ior² (1 − Fss(1/ior)).
#[inline]
pub fn dielectric_fss(ior: f32) -> f32 {
    static TABLE: std::sync::OnceLock<Vec<f32>> = std::sync::OnceLock::new();
    let t = TABLE.get_or_init(|| {
        // z = 1 is ior = ∞, where F = 1 at every angle.
        (0..FSS_RES)
            .map(|i| {
                let z = i as f32 / (FSS_RES - 1) as f32;
                if i + 1 == FSS_RES {
                    1.0
                } else {
                    fss_quadrature((1.0 + z * z) / (1.0 - z * z))
                }
            })
            .collect()
    });
    if ior >= 1.0 {
        lookup_1d(t, ior_z(ior))
    } else {
        1.0 - ior * ior * (1.0 - lookup_1d(t, ior_z(ior)))
    }
}

/// Nodes of [`dielectric_fss`]'s table; linear reads between them stay within 1e-6 of
/// [`fss_quadrature`] (`fss_table_against_quadrature`).
const FSS_RES: usize = 1024;

/// ∫₀¹ 2μ F(μ) dμ by quadrature. Below the critical cosine (ior < 1) F = 1 exactly; the rest
/// is smooth and 24-point Gauss–Legendre is exact to f32.
fn fss_quadrature(ior: f32) -> f32 {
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
    dielectric_layer_albedo_and_scale(mu, roughness, ior, f0, multiscatter).0
}

/// [`dielectric_layer_albedo`] and the multiscatter factor on the layer's specular lobe
/// ([`dielectric_layer_multiscatter`]; 1 without multiscatter or without a layer), which the
/// albedo folds in: both from one read of the tables.
#[inline]
pub fn dielectric_layer_albedo_and_scale(
    mu: f32,
    roughness: f32,
    ior: f32,
    f0: Vec3,
    multiscatter: bool,
) -> (Vec3, Vec3) {
    if ior == 1.0 {
        return (Vec3::ZERO, Vec3::ONE);
    }
    let s = dielectric_layer_s(mu, roughness, ior);
    let a = f0 + (Vec3::ONE - f0) * s;
    if multiscatter {
        let e = ggx_albedo(mu, roughness).max(1e-4);
        let k = dielectric_layer_multiscatter(mu, roughness, ior, f0);
        (a * k * e, k)
    } else {
        (a, Vec3::ONE)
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

/// The glass tables and the z coordinate for a relative index `eta` (far over near): Cycles
/// keeps one pair of tables for η > 1 and one, `_inv_`, for η < 1 read at 1/η, so that both
/// sides of an interface are indexed by the same z = F0(η)^¼ of the material's ior.
#[inline]
fn glass_side(eta: f32) -> (&'static GlassTables, f32) {
    let (t, ior) = if eta < 1.0 {
        (&GLASS_INV, 1.0 / eta)
    } else {
        (&GLASS, eta)
    };
    (t, ior_z(ior))
}

/// One side's E(r, μ, z) and its average E_avg(r, z).
struct GlassTables {
    e: &'static [f32],
    e_avg: &'static [f32],
}

static GLASS: GlassTables = GlassTables {
    e: &GGX_GLASS_E,
    e_avg: &GGX_GLASS_E_AVG,
};
static GLASS_INV: GlassTables = GlassTables {
    e: &GGX_GLASS_INV_E,
    e_avg: &GGX_GLASS_INV_E_AVG,
};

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
    let (t, z) = glass_side(eta);
    lookup_3d(t.e, roughness, mu, z, GLASS_RES)
}

/// E_avg(r, η) = ∫₀¹ 2μ E(μ, r, η) dμ of [`glass_albedo`] (`ggx_glass_Eavg` / `_inv_Eavg`).
#[inline]
pub fn glass_albedo_avg(roughness: f32, eta: f32) -> f32 {
    let (t, z) = glass_side(eta);
    lookup_2d(t.e_avg, roughness, z, GLASS_RES, GLASS_RES)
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

/// ∫₀¹ 2μ E(μ) dμ by the midpoint rule on `nmu` cosines, clamped to [0, 1].
fn cosine_average(nmu: usize, e: impl Fn(f32) -> f64) -> f32 {
    let sum: f64 = (0..nmu)
        .map(|i| {
            let mu = (i as f32 + 0.5) / nmu as f32;
            2.0 * mu as f64 * e(mu)
        })
        .sum();
    (sum / nmu as f64).clamp(0.0, 1.0) as f32
}

/// `ggx_Eavg`: ∫ 2μ E dμ at every r node, by the midpoint rule on `nmu` cosines with a k×k
/// grid at each.
pub fn generate_ggx_e_avg(nmu: usize, k: usize) -> Vec<f32> {
    (0..E_RES)
        .map(|x| {
            let r = node(x, E_RES, 1.0);
            cosine_average(nmu, |mu| vndf_mean(r, mu, k, white_weight))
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
            t[z * n + x] = cosine_average(nmu, |mu| glass_e(r, mu, eta, k));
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

// The tables, written by `tables_print` from snell's own GGX and checked by
// `tables_regenerate`: little-endian f32s in `energy_tables/`, one file per table (data, not
// source: 17 k numbers a text diff cannot review anyway), decoded when snell compiles.
static GGX_E: [f32; E_RES * E_RES] = table(include_bytes!("energy_tables/ggx_e.f32"));
static GGX_E_AVG: [f32; E_RES] = table(include_bytes!("energy_tables/ggx_e_avg.f32"));
static GGX_GEN_SCHLICK_IOR_S: [f32; S_RES * S_RES * S_RES] =
    table(include_bytes!("energy_tables/ggx_gen_schlick_ior_s.f32"));
static GGX_GLASS_E: [f32; GLASS_RES * GLASS_RES * GLASS_RES] =
    table(include_bytes!("energy_tables/ggx_glass_e.f32"));
static GGX_GLASS_E_AVG: [f32; GLASS_RES * GLASS_RES] =
    table(include_bytes!("energy_tables/ggx_glass_e_avg.f32"));
static GGX_GLASS_INV_E: [f32; GLASS_RES * GLASS_RES * GLASS_RES] =
    table(include_bytes!("energy_tables/ggx_glass_inv_e.f32"));
static GGX_GLASS_INV_E_AVG: [f32; GLASS_RES * GLASS_RES] =
    table(include_bytes!("energy_tables/ggx_glass_inv_e_avg.f32"));

/// `N` little-endian f32s; a file of another length fails the build.
const fn table<const N: usize>(bytes: &[u8]) -> [f32; N] {
    assert!(bytes.len() == 4 * N, "energy table of the wrong length");
    let mut t = [0.0; N];
    let mut i = 0;
    while i < N {
        let b = [
            bytes[4 * i],
            bytes[4 * i + 1],
            bytes[4 * i + 2],
            bytes[4 * i + 3],
        ];
        t[i] = f32::from_bits(u32::from_le_bytes(b));
        i += 1;
    }
    t
}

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

    /// The committed tables are what the generator computes (within 2e-6: they hold its values
    /// rounded to 6 decimals).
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

    /// The table behind `dielectric_fss` against the quadrature it was filled from, and below
    /// 1 (read through reciprocity) against a fine midpoint rule: the quadrature's own error at
    /// the critical angle's square-root edge is 2e-5 there.
    #[test]
    fn fss_table_against_quadrature() {
        let mut worst = (0.0f32, 0.0f32);
        for i in 0..=4000 {
            let ior = 1.0 + i as f32 * 1e-3;
            let d = (dielectric_fss(ior) - fss_quadrature(ior)).abs();
            if d > worst.0 {
                worst = (d, ior);
            }
        }
        assert!(worst.0 < 2e-6, "ior {}: off by {}", worst.1, worst.0);
        for i in 1..=40 {
            let ior = 1.0 / (1.0 + i as f32 * 0.05);
            let n = 400_000;
            let want = (0..n)
                .map(|k| {
                    let mu = (k as f64 + 0.5) / n as f64;
                    2.0 * mu * fresnel_dielectric(mu as f32, 1.0 / ior) as f64
                })
                .sum::<f64>()
                / n as f64;
            let got = dielectric_fss(ior) as f64;
            assert!((got - want).abs() < 1e-5, "ior {ior}: {got} vs {want}");
        }
        assert!(dielectric_fss(1.0).abs() < 1e-9);
    }

    /// Writes the tables' files: `cargo test --lib energy::tests::tables_print -- --ignored`.
    #[test]
    #[ignore]
    fn tables_print() {
        let t0 = std::time::Instant::now();
        let dir = concat!(env!("CARGO_MANIFEST_DIR"), "/src/bsdf/energy_tables");
        let write = |name: &str, t: &[f32]| {
            let bytes: Vec<u8> = t.iter().flat_map(|v| v.to_le_bytes()).collect();
            std::fs::write(format!("{dir}/{name}.f32"), bytes).unwrap();
        };
        write("ggx_e", &generate_ggx_e(GEN_K));
        write("ggx_e_avg", &generate_ggx_e_avg(GEN_NMU, GEN_K_AVG));
        write("ggx_gen_schlick_ior_s", &generate_gen_schlick_ior_s(GEN_K));
        for (inverted, name) in [(false, "ggx_glass"), (true, "ggx_glass_inv")] {
            write(
                &format!("{name}_e"),
                &generate_glass_e(inverted, GEN_K_GLASS),
            );
            let avg = generate_glass_e_avg(inverted, GEN_NMU_GLASS, GEN_K_GLASS_AVG);
            write(&format!("{name}_e_avg"), &avg);
        }
        eprintln!("tables generated in {:?}", t0.elapsed());
    }
}
