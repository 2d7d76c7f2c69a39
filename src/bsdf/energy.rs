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

use super::fresnel_dielectric;
use super::microfacet::Ggx;

/// Resolution of the `ggx_E` (r × μ) and `ggx_Eavg` (r) tables.
pub const E_RES: usize = 32;
/// Resolution of each axis of the 16³ (r × μ × z) dielectric-layer table.
pub const S_RES: usize = 16;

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
    let e = ggx_albedo(mu, roughness).max(1e-4);
    let e_avg = ggx_albedo_avg(roughness);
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
    let wo = Vec3::new((1.0 - mu * mu).max(0.0).sqrt(), 0.0, mu);
    let alpha = roughness * roughness;
    if alpha * alpha <= SINGULAR_ALPHA2 {
        return f(mu, 1.0);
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
            let om = wo.dot(m);
            let wi = m * (2.0 * om) - wo;
            if wi.z > 0.0 {
                sum += jac * f(om, (g.g2(wo, wi) / g.g1(wo)) as f64);
            }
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
// END GENERATED TABLES
}
use generated::{GGX_E, GGX_E_AVG, GGX_GEN_SCHLICK_IOR_S};
