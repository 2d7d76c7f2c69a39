//! The rough dielectric (`snell::bsdf::rough_dielectric`) through the statistical harness of
//! `support/bsdf_harness.rs`: its sampler fits its pdf over the whole sphere (χ²), white
//! furnaces lose only the single-scattering energy and tend to Fresnel's split as the surface
//! gets smooth, `sample` agrees with `eval`, and transmission is reciprocal in the adjoint
//! form of a radiance BSDF.
//!
//! The harness's grid covers both hemispheres, so reflection and transmission are fitted
//! together, as one density that integrates to the probability of not losing the sample.

use glam::{DVec3, Vec3};
use snell::bsdf::energy;
use snell::bsdf::fresnel_dielectric;
use snell::bsdf::microfacet::Ggx;
use snell::bsdf::rough_dielectric::RoughDielectric;
use snell::sampling::uniform_sphere;

#[path = "support/bsdf_harness.rs"]
mod harness;

use harness::*;

/// GGX widths (α = roughness²): a narrow lobe, a medium and a wide one.
const ALPHAS: [f32; 3] = [0.05, 0.3, 0.8];

/// Outgoing polar angles, up to nearly grazing.
const WO_THETAS: [f32; 4] = [0.0, 30.0, 60.0, 85.0];

/// Entering glass from air, and leaving it (where total internal reflection happens past
/// 41.8°).
const ETAS: [f32; 2] = [1.5, 1.0 / 1.5];

/// χ² tests in this file, sharing the family-wise α = 0.01 by Šidák's correction.
const CHI2_TESTS: usize = ALPHAS.len() * WO_THETAS.len() * ETAS.len();

/// An azimuth for `wo` off the grid's cell boundaries and axes.
const WO_PHI: f32 = 0.7;

fn glass(eta: f32, alpha: f32) -> RoughDielectric {
    RoughDielectric {
        eta,
        tint: Vec3::ONE,
        ggx: Ggx { alpha },
        multiscatter: false,
    }
}

fn dv(v: Vec3) -> DVec3 {
    DVec3::new(v.x as f64, v.y as f64, v.z as f64)
}

fn side(eta: f32) -> &'static str {
    if eta > 1.0 {
        "entering"
    } else {
        "leaving"
    }
}

#[test]
fn sampling_fits_its_pdf_over_the_sphere() {
    let mut ran = 0;
    for (a, &alpha) in ALPHAS.iter().enumerate() {
        for (k, &theta) in WO_THETAS.iter().enumerate() {
            for (e, &eta) in ETAS.iter().enumerate() {
                let b = glass(eta, alpha);
                let wo = dir(theta, WO_PHI);
                // Fine quadrature of the pdf over each cell: a narrow lobe at 85° is a few
                // degrees wide and cut by the horizon, and every lobe is discontinuous along
                // the directions refracted through facets at the horizon (GGX's D does not
                // vanish there); at 12 intervals the cells that curve crosses were off by 3×.
                let quad = 64;
                let cfg = Chi2Config {
                    quad,
                    tests: CHI2_TESTS,
                    seed: 100 + 20 * a as u64 + 2 * k as u64 + e as u64,
                    ..Default::default()
                };
                let r = chi2_test(
                    |u2, u1| b.sample(wo, u1, u2).map(|s| (s.wi, s.pdf, s.delta)),
                    |w| b.eval(wo, w).1,
                    &cfg,
                );
                let ctx = format!("α {alpha}, θo {theta}°, {} (η {eta}):\n{r}", side(eta));
                println!("{ctx}");
                assert!(r.passed, "{ctx}");
                assert_eq!(r.delta, 0, "{ctx}");
                // Samples refracted or reflected to the wrong side are lost: the pdf
                // integrates to what remains.
                let kept = 1.0 - r.failed as f64 / r.samples as f64;
                assert!((r.pdf_integral - kept).abs() < 3e-3, "{ctx}");
                ran += 1;
            }
        }
    }
    assert_eq!(ran, CHI2_TESTS);
}

/// White furnace: the energy (the sample weight, transmitted light unscaled by the indices)
/// never exceeds 1, is nearly
/// 1 for a nearly smooth interface, and at high roughness loses what single scattering
/// loses, printed here; the loss grows with roughness.
///
/// Measured (200k samples, 1 − E at θo = 0, 30, 60, 85°):
/// entering α 0.05: 0.000 0.001 0.002 0.070; α 0.3: 0.012 0.017 0.052 0.090;
/// α 0.8: 0.075 0.10 0.20 0.21; α 1: 0.11 0.15 0.26 0.25.
/// Leaving α 0.05: 0.003 0.003 0.009 0.10; α 0.3: 0.10 0.13 0.22 0.21;
/// α 0.8: 0.47 0.46 0.44 0.43; α 1: 0.58 0.55 0.49 0.49.
/// Light leaving glass loses far more: each facet transmits only within 41.8° of its normal,
/// and the rest is totally reflected, much of it into directions below the macro-surface
/// that only a second bounce would bring back: the deficit that multiple-scattering models
/// (Heitz et al. 2016, "Multiple-Scattering Microfacet BSDFs with the Smith Model") restore.
#[test]
fn furnace_loses_only_single_scattering_energy() {
    const ALPHAS: [f32; 4] = [0.05, 0.3, 0.8, 1.0];
    // Lower bounds on the energy kept, per α (rows) for θo ≤ 60° and at 85°, entering and
    // leaving: the measured values less a margin.
    const FLOOR_ENTERING: [(f64, f64); 4] = [(0.99, 0.9), (0.93, 0.87), (0.75, 0.75), (0.7, 0.7)];
    const FLOOR_LEAVING: [(f64, f64); 4] = [(0.98, 0.85), (0.75, 0.75), (0.5, 0.5), (0.38, 0.45)];
    println!("single-scattering loss 1 − E[weight]:");
    for &eta in &ETAS {
        let mut previous = [0.0f64; WO_THETAS.len()];
        for (a, &alpha) in ALPHAS.iter().enumerate() {
            let mut line = format!("  α {alpha:4}, {:8}:", side(eta));
            for (k, &theta) in WO_THETAS.iter().enumerate() {
                let b = glass(eta, alpha);
                let wo = dir(theta, WO_PHI);
                let fu = furnace(
                    |u2, u1| b.sample(wo, u1, u2),
                    200_000,
                    300 + 10 * a as u64 + k as u64,
                );
                let ctx = format!("α {alpha}, θo {theta}°, {}:\n{fu}", side(eta));
                let e = fu.energy.mean().x;
                let err = fu.energy.stderr().x;
                line += &format!("  θo {theta:2}° {:.4}", 1.0 - e);
                assert!(fu.malformed == 0 && fu.delta == 0.0, "{ctx}");
                assert!(e <= 1.0 + 4.0 * err, "gains energy: {ctx}");
                let floors = if eta > 1.0 {
                    FLOOR_ENTERING[a]
                } else {
                    FLOOR_LEAVING[a]
                };
                let floor = if theta > 80.0 { floors.1 } else { floors.0 };
                assert!(e > floor, "loses too much: {ctx}");
                if alpha >= 0.8 {
                    assert!(e < 0.95, "a rough interface must lose some energy: {ctx}");
                }
                let loss = 1.0 - e;
                assert!(loss > previous[k] - 4.0 * err, "rougher loses less: {ctx}");
                previous[k] = loss;
            }
            println!("{line}");
        }
    }
}

/// The sampler's mean weight equals ∫ f·|cos| estimated without it, and every sample's weight
/// and pdf are eval's.
#[test]
fn sample_agrees_with_eval() {
    for (a, &alpha) in ALPHAS.iter().enumerate() {
        for (k, &theta) in WO_THETAS.iter().enumerate() {
            for &eta in &ETAS {
                let seed = 500 + 10 * a as u64 + k as u64;
                let mut b = glass(eta, alpha);
                b.tint = Vec3::new(0.9, 0.6, 0.3);
                let wo = dir(theta, WO_PHI);
                let fu = furnace(|u2, u1| b.sample(wo, u1, u2), 100_000, seed);
                let ctx = format!("α {alpha}, θo {theta}°, {}:\n{fu}", side(eta));
                let ei = eval_integral(|w| b.eval(wo, w).0, 600, seed + 50);
                // A narrow transmitted lobe is a spike for uniform sampling: its estimate is
                // noisy, which its standard error reports.
                assert!(
                    ei.agrees(fu.weight_non_delta.mean(), 4.0, 2e-3),
                    "∫eval = {ei}; {ctx}"
                );
                let m = sample_matches_eval(
                    |u2, u1| b.sample(wo, u1, u2),
                    |w| b.eval(wo, w),
                    20_000,
                    seed,
                );
                assert!(m.checked > 10_000, "{m:?}");
                assert!(m.weight_rel < 1e-4 && m.pdf_rel < 1e-4, "{m:?}; {ctx}");
            }
        }
    }
}

/// f evaluated with the frame built on `wo`'s side: for a `wo` below the surface, both
/// directions mirrored in z and the index inverted.
fn f_cos(b: RoughDielectric) -> impl Fn(Vec3, Vec3) -> Vec3 {
    move |wo, wi| {
        if wo.z >= 0.0 {
            b.eval(wo, wi).0
        } else {
            let m = Vec3::new(1.0, 1.0, -1.0);
            let inside = RoughDielectric {
                eta: 1.0 / b.eta,
                ..b
            };
            inside.eval(wo * m, wi * m).0
        }
    }
}

/// The harness's reciprocity check over `pairs` pairs, with the error relative to
/// max(|a|, |b|, 1e-6) rather than max(|a|, |b|): where f nearly vanishes (a facet seen at
/// grazing, o·|i| ≈ 0, or D's far tail) the two calls' rounding differs by a large fraction
/// of a value 1e-9 of the lobe's, which says nothing of reciprocity. Returns the pairs
/// checked, those non-zero, and the worst (error, wo, wi, a, b).
fn mixed_reciprocity(
    f_cos: impl Fn(Vec3, Vec3) -> Vec3,
    expected_ratio: impl Fn(Vec3, Vec3) -> f32,
    pairs: usize,
    seed: u64,
) -> (usize, usize, (f32, Vec3, Vec3, f32, f32)) {
    let mut r = rng(seed);
    let (mut checked, mut nonzero) = (0, 0);
    let mut worst = (0.0f32, Vec3::ZERO, Vec3::ZERO, 0.0, 0.0);
    for _ in 0..pairs {
        let mut wo = uniform_sphere(r.next_2d());
        wo.z = wo.z.abs();
        let wi = uniform_sphere(r.next_2d());
        if wo.z < 1e-3 || wi.z.abs() < 1e-3 {
            continue;
        }
        checked += 1;
        let a = f_cos(wo, wi) / wi.z.abs();
        let b = f_cos(wi, wo) / wo.z.abs() * expected_ratio(wo, wi);
        if a.max_element() > 0.0 || b.max_element() > 0.0 {
            nonzero += 1;
        }
        for k in 0..3 {
            let e = (a[k] - b[k]).abs() / a[k].abs().max(b[k].abs()).max(1e-6);
            if e > worst.0 {
                worst = (e, wo, wi, a[k], b[k]);
            }
        }
    }
    (checked, nonzero, worst)
}

/// Without radiance scaling across the interface (Cycles' convention, `docs/design/
/// thin-glass.md`) the BTDF is Walter's, symmetric in the form f(wo, wi) / n_wi² =
/// f(wi, wo) / n_wo²: f(wo, wi) / f(wi, wo) = η² across the interface, 1 for reflection. The
/// harness always draws `wo` above, on the side of index 1 here, η the far one's.
#[test]
fn reciprocal_in_the_adjoint_form() {
    for (a, &alpha) in ALPHAS.iter().enumerate() {
        for &eta in &ETAS {
            let mut b = glass(eta, alpha);
            b.tint = Vec3::new(0.9, 0.6, 0.3);
            let ratio = move |_: Vec3, wi: Vec3| if wi.z < 0.0 { eta * eta } else { 1.0 };
            let (checked, nonzero, worst) =
                mixed_reciprocity(f_cos(b), ratio, 50_000, 700 + a as u64);
            let ctx = format!(
                "α {alpha}, {}: {checked} pairs, {nonzero} non-zero, worst {worst:?}",
                side(eta)
            );
            println!("{ctx}");
            assert!(nonzero > 10_000, "{ctx}");
            assert!(worst.0 < 1e-3, "{ctx}");

            // The radiance-mode relation, f(wo, wi) / n_wo² = f(wi, wo) / n_wi², fails: the
            // test tells the two apart.
            let r = reciprocity(
                f_cos(glass(eta, alpha)),
                move |_, wi| if wi.z < 0.0 { 1.0 / (eta * eta) } else { 1.0 },
                20_000,
                750 + a as u64,
            );
            assert!(r.worst_rel > 0.5, "the inverse form holds too: {r:?}");
        }
    }
}

/// At small roughness the interface reflects Fresnel's share of the energy and transmits the
/// rest, entering and leaving, across the critical angle.
#[test]
fn smooth_limit_is_fresnel() {
    for alpha in [Ggx::MIN_ALPHA, 1e-3] {
        for &eta in &ETAS {
            for (k, &theta) in [0.0f32, 30.0, 40.0, 44.0, 60.0, 80.0].iter().enumerate() {
                let b = glass(eta, alpha);
                let wo = dir(theta, WO_PHI);
                let fu = furnace(|u2, u1| b.sample(wo, u1, u2), 100_000, 900 + k as u64);
                let fr = fresnel_dielectric(wo.z, 1.0 / eta) as f64;
                let ctx = format!("α {alpha}, θo {theta}°, {}, F = {fr:.5}:\n{fu}", side(eta));
                assert!(
                    (fu.energy_reflected.mean().x - fr).abs() < 1e-2,
                    "reflected: {ctx}"
                );
                assert!(
                    (fu.energy_transmitted.mean().x - (1.0 - fr)).abs() < 1e-2,
                    "transmitted: {ctx}"
                );
                assert!((fu.reflected - fr).abs() < 1e-2, "chosen: {ctx}");
            }
        }
    }
}

/// The tint scales transmitted energy per channel and leaves the reflection white.
#[test]
fn tint_colours_transmission_only() {
    let tint = Vec3::new(0.9, 0.5, 0.1);
    for &eta in &ETAS {
        let b = RoughDielectric {
            eta,
            tint,
            ggx: Ggx { alpha: 0.3 },
            multiscatter: false,
        };
        let wo = dir(30.0, WO_PHI);
        let fu = furnace(|u2, u1| b.sample(wo, u1, u2), 100_000, 1000);
        let white = furnace(|u2, u1| glass(eta, 0.3).sample(wo, u1, u2), 100_000, 1000);
        let ctx = format!("{}:\n{fu}\nwhite:\n{white}", side(eta));
        let r = fu.energy_reflected.mean();
        assert!((r - DVec3::splat(r.x)).abs().max_element() < 1e-12, "{ctx}");
        assert!(
            (r.x - white.energy_reflected.mean().x).abs() < 1e-12,
            "{ctx}"
        );
        let t = fu.energy_transmitted.mean();
        let expect = white.energy_transmitted.mean().x * dv(tint);
        assert!((t - expect).abs().max_element() < 1e-6, "{ctx}");
    }
}

/// Index 1 is no interface: a delta pass straight through with the tint as weight.
#[test]
fn index_one_passes_straight_through() {
    let tint = Vec3::new(0.9, 0.5, 0.1);
    for alpha in [Ggx::MIN_ALPHA, 0.3, 1.0] {
        for &theta in &WO_THETAS {
            let b = RoughDielectric {
                eta: 1.0,
                tint,
                ggx: Ggx { alpha },
                multiscatter: false,
            };
            let wo = dir(theta, WO_PHI);
            let fu = furnace(|u2, u1| b.sample(wo, u1, u2), 1_000, 1100);
            assert_eq!((fu.delta, fu.transmitted), (1.0, 1.0), "{fu}");
            assert!(fu.energy.agrees(dv(tint), 0.0, 1e-7), "{fu}");
            let s = b.sample(wo, 0.5, glam::Vec2::splat(0.5)).unwrap();
            assert_eq!(s.wi, -wo);
            assert_eq!(b.eval(wo, -wo), (Vec3::ZERO, 0.0));
        }
    }
}

/// With Cycles' multiscatter compensation the white furnace (the sample weight, as above)
/// keeps all the energy, entering and leaving, at every roughness, up to the
/// interpolation of the 16³ table (see `docs/design/energy.md` for the numbers).
#[test]
fn multiscatter_furnace_keeps_the_energy() {
    println!("multiscatter 1 − E[weight]:");
    let mut worst = (0.0f64, String::new());
    for &eta in &ETAS {
        for step in 0..=10 {
            let roughness = step as f32 / 10.0;
            let mut b = glass(eta, 0.0);
            b.ggx = Ggx::from_roughness(roughness);
            b.multiscatter = true;
            let mut line = format!("  r {roughness:3.1}, {:8}:", side(eta));
            for (k, &theta) in WO_THETAS.iter().enumerate() {
                let wo = dir(theta, WO_PHI);
                let fu = furnace(
                    |u2, u1| b.sample(wo, u1, u2),
                    200_000,
                    1200 + 10 * step as u64 + k as u64,
                );
                let ctx = format!("r {roughness}, θo {theta}°, {}:\n{fu}", side(eta));
                assert!(fu.malformed == 0, "{ctx}");
                let e = fu.energy.mean().x;
                line += &format!("  θo {theta:2}° {:+.4}", 1.0 - e);
                if (e - 1.0).abs() > worst.0 {
                    worst = ((e - 1.0).abs(), ctx.clone());
                }
                assert!((e - 1.0).abs() < 0.01, "{ctx}");
            }
            println!("{line}");
        }
    }
    println!("worst |1 − E| = {:.4} at {}", worst.0, worst.1);
}

/// The glass table at its nodes is the single-scatter lobe's furnace energy, measured here by
/// plain Monte Carlo through `RoughDielectric::sample` (independent of the table generator's
/// quadrature), entering and leaving, from normal incidence to grazing.
#[test]
fn glass_albedo_table_matches_brute_force() {
    // (roughness node, μ node, z node) of the 16-node axes.
    let cells = [
        (3, 15, 7),
        (6, 8, 7),
        (12, 4, 7),
        (15, 1, 7),
        (9, 12, 3),
        (15, 15, 11),
        (5, 0, 7),
    ];
    let node = |i: usize, hi: f32| (i as f32 / 15.0).clamp(1e-4, hi);
    for (n, &(x, y, z)) in cells.iter().enumerate() {
        let ior = energy::ior_from_f0(node(z, 0.99).powi(4));
        for eta in [ior, 1.0 / ior] {
            let (r, mu) = (node(x, 1.0), node(y, 1.0));
            let table = energy::glass_albedo(mu, r, eta) as f64;
            let mut b = glass(eta, 0.0);
            b.ggx = Ggx::from_roughness(r);
            let wo = Vec3::new((1.0 - mu * mu).sqrt(), 0.0, mu);
            let fu = furnace(|u2, u1| b.sample(wo, u1, u2), 400_000, 1400 + n as u64);
            let (e, err) = (fu.energy.mean().x, fu.energy.stderr().x);
            let ctx = format!("r {r}, μ {mu}, η {eta}: table {table:.5}, MC {e:.5} ± {err:.5}");
            println!("{ctx}");
            assert!((e - table).abs() < 4.0 * err + 3e-3, "{ctx}");
        }
    }
}

/// The compensation scales `eval` and the sample weight by the same factor and leaves the
/// pdf alone, so `sample` still agrees with `eval`; it is 1/E for a white tint and between 1
/// and 1/E per channel for a coloured one (Cycles' multi-bounce saturation, Fss = tint).
#[test]
fn multiscatter_scales_eval_and_weight_not_pdf() {
    for (a, &alpha) in ALPHAS.iter().enumerate() {
        for &eta in &ETAS {
            let mut single = glass(eta, alpha);
            single.tint = Vec3::new(0.9, 0.6, 0.3);
            let multi = RoughDielectric {
                multiscatter: true,
                ..single
            };
            let wo = dir(60.0, WO_PHI);
            let k = multi.energy_scale(wo);
            let e = energy::glass_albedo(wo.z, alpha.sqrt(), eta);
            let ctx = format!("α {alpha}, {}: factor {k}, E {e}", side(eta));
            assert!(
                k.min_element() >= 1.0 && k.max_element() <= 1.0 / e + 1e-5,
                "{ctx}"
            );
            let white = RoughDielectric {
                tint: Vec3::ONE,
                ..multi
            };
            let kw = white.energy_scale(wo);
            assert!(
                (kw - Vec3::splat(1.0 / e)).abs().max_element() < 1e-5,
                "{ctx}"
            );
            let mut r = rng(1500 + a as u64);
            for _ in 0..2000 {
                let (u2, u1) = (r.next_2d(), r.next_f32());
                let (Some(s1), Some(s2)) = (single.sample(wo, u1, u2), multi.sample(wo, u1, u2))
                else {
                    continue;
                };
                assert_eq!((s1.wi, s1.pdf, s1.eta), (s2.wi, s2.pdf, s2.eta), "{ctx}");
                assert!(
                    (s2.weight - s1.weight * k).abs().max_element() < 1e-6,
                    "{ctx}"
                );
                let ((f1, p1), (f2, p2)) = (single.eval(wo, s1.wi), multi.eval(wo, s1.wi));
                assert_eq!(p1, p2, "{ctx}");
                assert!(
                    (f2 - f1 * k).abs().max_element() <= 1e-6 * f2.max_element(),
                    "{ctx}"
                );
            }
            let m = sample_matches_eval(
                |u2, u1| multi.sample(wo, u1, u2),
                |w| multi.eval(wo, w),
                20_000,
                1550 + a as u64,
            );
            assert!(m.weight_rel < 1e-4 && m.pdf_rel < 1e-4, "{m:?}; {ctx}");
        }
    }
}
