//! Cycles' energy behaviour through the BSDF harness: the Multiscatter GGX compensation of a
//! white metal (a furnace at 1), what single scattering loses (1 − E), the Principled
//! dielectric layer over a diffuse base (χ² fit of its lobe mixture, furnaces with white and
//! black bases, sample against eval, reciprocity of what is reciprocal), the clear coat over
//! a layer and over a metal (χ² fit through `bsdf::sample`, furnaces, a coat over nothing
//! against its table albedo), and the committed tables against independent Monte Carlo
//! estimates.

use glam::{Vec2, Vec3};
use snell::bsdf::conductor::RoughConductor;
use snell::bsdf::energy;
use snell::bsdf::layered::Layered;
use snell::bsdf::microfacet::Ggx;
use snell::bsdf::{self, BsdfSample, Frame};
use snell::sampling::cosine_local;
use snell::scene::{Bsdf, Coat, GgxMode, Metal, NonMetal};

#[path = "support/bsdf_harness.rs"]
mod harness;
use harness::*;

/// Roughnesses and outgoing polar angles of the χ² fits.
const ROUGHNESSES: [f32; 3] = [0.2, 0.5, 0.9];
const WO_THETAS: [f32; 4] = [0.0, 30.0, 60.0, 85.0];
/// χ² tests in this file, sharing the family-wise α = 0.01 by Šidák's correction.
const CHI2_TESTS: usize = ROUGHNESSES.len() * WO_THETAS.len() + COATED.len() * COAT_THETAS.len();

/// The coated models of the coat tests: a red layer under a full coat and under half a coat,
/// and gold under a full coat.
const COATED: [(&str, Bsdf); 3] = [
    ("layer under coat 0.2", coated_layer(1.0, 0.2)),
    ("layer under half a coat 0.5", coated_layer(0.5, 0.5)),
    (
        "gold under coat 0.2",
        Bsdf::Conductor(Metal {
            f0: Vec3::new(1.0, 0.766, 0.336),
            roughness: 0.35,
            ggx: GgxMode::Multiscatter,
            coat: Coat {
                weight: 1.0,
                roughness: 0.2,
            },
        }),
    ),
];
/// Outgoing polar angles of the coat tests.
const COAT_THETAS: [f32; 3] = [0.0, 60.0, 85.0];

/// A red Principled layer of roughness 0.5 under a coat.
const fn coated_layer(weight: f32, roughness: f32) -> Bsdf {
    Bsdf::Layered(NonMetal {
        base: Vec3::new(0.8, 0.05, 0.04),
        ior: 1.5,
        specular: 1.0,
        specular_color: Vec3::ONE,
        roughness: 0.5,
        ggx: GgxMode::Multiscatter,
        coat: Coat { weight, roughness },
    })
}
/// An azimuth for `wo` off the grid's cell boundaries.
const WO_PHI: f32 = 0.7;

/// A white metal with Cycles' compensation applied as the lead would: the factor of wo
/// multiplies the sample weight (and `eval`'s value), never the pdf.
fn compensated(c: RoughConductor, wo: Vec3) -> impl Fn(Vec2, f32) -> Option<BsdfSample> {
    let k = energy::conductor_multiscatter(wo.z, c.ggx.alpha.sqrt(), c.f0);
    move |u2, _| {
        c.sample(wo, u2).map(|mut s| {
            s.weight *= k;
            s
        })
    }
}

#[test]
fn multiscatter_white_metal_keeps_its_energy_and_single_scatter_loses_one_minus_e() {
    let mut worst: (f64, f32, f32) = (0.0, 0.0, 0.0);
    let mut report = String::new();
    for i in 0..=10 {
        let r = i as f32 / 10.0;
        let c = RoughConductor {
            f0: Vec3::ONE,
            ggx: Ggx::from_roughness(r),
        };
        let rough = c.ggx.alpha.sqrt();
        report += &format!("r {r:.1}:");
        for (k, theta) in [0.0f32, 30.0, 60.0, 75.0, 85.0].into_iter().enumerate() {
            let wo = dir(theta, WO_PHI);
            let seed = 100 * i as u64 + k as u64;
            let ms = furnace(compensated(c, wo), 200_000, seed).energy.mean().x;
            let ss = furnace(|u2, _| c.sample(wo, u2), 200_000, seed).energy;
            report += &format!("  {theta}° {ms:.4}");
            let dev = (ms - 1.0).abs();
            if dev > worst.0 {
                worst = (dev, r, theta);
            }
            // Single scattering keeps E, the table's value at wo (up to its interpolation).
            let e = energy::ggx_albedo(wo.z, rough) as f64;
            assert!(
                (ss.mean().x - e).abs() < 0.01 + 4.0 * ss.stderr().x,
                "r {r}, θo {theta}°: single scatter {} against E {e}",
                ss.mean().x
            );
        }
        report += "\n";
    }
    println!("multiscatter white-metal furnace:\n{report}worst {worst:?}");
    assert!(
        worst.0 < 0.01,
        "furnace off 1 by {:.4} at r {}, θo {}°:\n{report}",
        worst.0,
        worst.1,
        worst.2
    );
}

#[test]
fn coloured_metal_gains_less_than_white() {
    // Kulla–Conty's Fms saturates a coloured metal's extra bounces: a 0.5 metal gains less
    // than the 1/E of a white one, and never exceeds its own albedo bound of 1.
    for r in [0.3f32, 0.7, 1.0] {
        let g = Ggx::from_roughness(r);
        let wo = dir(60.0, WO_PHI);
        let grey = RoughConductor {
            f0: Vec3::splat(0.5),
            ggx: g,
        };
        let e = furnace(compensated(grey, wo), 100_000, 7).energy.mean().x;
        let single = furnace(|u2, _| grey.sample(wo, u2), 100_000, 7)
            .energy
            .mean()
            .x;
        let white = energy::conductor_multiscatter(wo.z, r, Vec3::ONE).x as f64;
        assert!(e > single && e < 1.0, "r {r}: {single} → {e}");
        assert!(e / single < white, "r {r}: gain {} vs {white}", e / single);
    }
}

fn layered(base: Vec3, roughness: f32, multiscatter: bool) -> Layered {
    Layered::principled(base, 1.5, 1.0, Vec3::ONE, roughness, multiscatter)
}

#[test]
fn layered_sampling_fits_its_pdf() {
    for (a, &r) in ROUGHNESSES.iter().enumerate() {
        for (k, &theta) in WO_THETAS.iter().enumerate() {
            let l = layered(Vec3::new(0.8, 0.5, 0.2), r, true);
            let wo = dir(theta, WO_PHI);
            let res = chi2_test(
                |u2, u1| l.sample(wo, u1, u2).map(|s| (s.wi, s.pdf, s.delta)),
                |w| l.eval(wo, w).1,
                &Chi2Config {
                    // A narrow lobe pressed against the horizon needs a finer grid and more
                    // quadrature per cell than the default's for its pdf's integrals.
                    quad: if r < 0.3 { 48 } else { 12 },
                    theta_res: if r < 0.3 && theta > 80.0 { 60 } else { 20 },
                    phi_res: if r < 0.3 && theta > 80.0 { 80 } else { 40 },
                    tests: CHI2_TESTS,
                    seed: 10 * a as u64 + k as u64,
                    ..Default::default()
                },
            );
            let ctx = format!("layered r {r}, θo {theta}°:\n{res}");
            println!("{ctx}");
            assert!(res.passed, "{ctx}");
            assert!(res.pdf_integral <= 1.0 + 2e-3, "{ctx}");
        }
    }
}

#[test]
fn layered_furnaces_sample_against_eval() {
    let mut report = String::new();
    for (a, r) in [0.05f32, 0.2, 0.5, 0.9, 1.0].into_iter().enumerate() {
        for (k, theta) in [0.0f32, 30.0, 60.0, 85.0].into_iter().enumerate() {
            let wo = dir(theta, WO_PHI);
            let seed = 1000 + 10 * a as u64 + k as u64;
            for ms in [true, false] {
                // White base: the layer's albedo plus the base's weight 1 − A.
                let l = layered(Vec3::ONE, r, ms);
                let fu = furnace(|u2, u1| l.sample(wo, u1, u2), 200_000, seed);
                let e = fu.energy.mean().x;
                // Black base: what is left is the layer itself, whose albedo Cycles estimates
                // by the table.
                let b = layered(Vec3::ZERO, r, ms);
                let fb = furnace(|u2, u1| b.sample(wo, u1, u2), 200_000, seed).energy;
                let est = b.layer_albedo(wo.z).x as f64;
                report += &format!(
                    "r {r:.2} θo {theta:2}° {}: white base {e:.4}, black base {:.4} (table {est:.4})\n",
                    if ms { "ms" } else { "ss" },
                    fb.mean().x
                );
                assert!(fu.malformed == 0 && fu.delta == 0.0, "{fu}");
                assert!(e < 1.0 + 4.0 * fu.energy.stderr().x + 0.03, "{report}");
                assert!(e > 0.9, "{report}");
                // Cycles' estimate assumes an energy-preserving lobe: with multiscatter it is
                // close; single scattering reflects less than it (by up to 4 % at grazing).
                let tol = 0.02 + 4.0 * fb.stderr().x;
                if ms {
                    assert!((fb.mean().x - est).abs() < tol, "{report}");
                } else {
                    assert!(
                        fb.mean().x < est + tol && fb.mean().x > est - 0.05,
                        "{report}"
                    );
                }
                let ei = eval_integral(|w| l.eval(wo, w).0, 300, seed + 5);
                assert!(
                    ei.agrees(fu.weight_non_delta.mean(), 4.0, 3e-3),
                    "∫eval = {ei}; {fu}"
                );
                let m = sample_matches_eval(
                    |u2, u1| l.sample(wo, u1, u2),
                    |w| l.eval(wo, w),
                    20_000,
                    seed,
                );
                assert!(m.checked > 15_000, "{m:?}");
                assert!(m.weight_rel < 1e-5 && m.pdf_rel < 1e-6, "{m:?}");
            }
        }
    }
    println!("layered furnaces:\n{report}");
}

#[test]
fn only_the_uncompensated_layer_is_reciprocal() {
    for r in [0.2f32, 0.6] {
        let clear = layered(Vec3::ZERO, r, false);
        let res = reciprocity(|wo, wi| clear.eval(wo, wi).0, |_, _| 1.0, 50_000, 11);
        assert!(res.nonzero > 10_000, "{res:?}");
        assert!(res.worst_rel < 1e-4, "single-scatter layer, r {r}: {res:?}");
        // The base weight 1 − A(μo) and the multiscatter factor belong to wo alone.
        for l in [
            layered(Vec3::splat(0.8), r, false),
            layered(Vec3::ZERO, r, true),
        ] {
            let res = reciprocity(|wo, wi| l.eval(wo, wi).0, |_, _| 1.0, 20_000, 12);
            assert!(
                res.worst_rel > 1e-3,
                "expected non-reciprocal: {l:?} {res:?}"
            );
        }
    }
}

/// The local frame (normal +z) seen from `wo`.
fn frame(wo: Vec3) -> Frame {
    Frame::new(wo, Vec3::Z, Vec3::Z, true)
}

#[test]
fn coated_sampling_fits_its_pdf() {
    for (a, (name, b)) in COATED.iter().enumerate() {
        for (k, &theta) in COAT_THETAS.iter().enumerate() {
            let f = frame(dir(theta, WO_PHI));
            let res = chi2_test(
                |u2, u1| {
                    bsdf::sample(b, &f, u1, u2, cosine_local(u2)).map(|s| (s.wi, s.pdf, s.delta))
                },
                |w| bsdf::eval(b, &f, w).1,
                &Chi2Config {
                    // The coat's narrow lobe, pressed against the horizon at 85°.
                    quad: 48,
                    theta_res: if theta > 80.0 { 60 } else { 20 },
                    phi_res: if theta > 80.0 { 80 } else { 40 },
                    tests: CHI2_TESTS,
                    seed: 500 + 10 * a as u64 + k as u64,
                    ..Default::default()
                },
            );
            let ctx = format!("{name}, θo {theta}°:\n{res}");
            println!("{ctx}");
            assert!(res.passed, "{ctx}");
            assert!(res.pdf_integral <= 1.0 + 2e-3, "{ctx}");
        }
    }
}

#[test]
fn coated_furnaces_sample_against_eval() {
    let mut report = String::new();
    for (a, r) in [0.05f32, 0.2, 0.6].into_iter().enumerate() {
        for (k, theta) in [0.0f32, 30.0, 60.0, 85.0].into_iter().enumerate() {
            let f = frame(dir(theta, WO_PHI));
            let seed = 2000 + 10 * a as u64 + k as u64;
            let coat = Coat {
                weight: 1.0,
                roughness: r,
            };
            // The coat's own albedo, as Cycles estimates it (its lobe is always compensated).
            let table = Layered::principled(Vec3::ZERO, 1.5, 1.0, Vec3::ONE, r, true)
                .layer_albedo(f.wo.z)
                .x as f64;
            for (name, b, white) in [
                // Over a white layer: at most what arrives (the layering's estimate is not
                // exact, so a little more than 1 is allowed, as for the layer alone).
                ("white layer", with_coat(Vec3::ONE, 1.0, coat), true),
                // Over a layer that reflects nothing: the coat alone, its table albedo.
                ("nothing", with_coat(Vec3::ZERO, 0.0, coat), false),
            ] {
                let sampler = |u2: Vec2, u1: f32| bsdf::sample(&b, &f, u1, u2, cosine_local(u2));
                let fu = furnace(sampler, 200_000, seed);
                let e = fu.energy.mean().x;
                report += &format!("coat r {r:.2} θo {theta:2}° over {name}: {e:.4}");
                assert!(fu.malformed == 0 && fu.delta == 0.0, "{fu}");
                if white {
                    report += "\n";
                    assert!(e < 1.0 + 4.0 * fu.energy.stderr().x + 0.03, "{report}");
                    assert!(e > 0.9, "{report}");
                } else {
                    report += &format!(" (table {table:.4})\n");
                    let tol = 0.02 + 4.0 * fu.energy.stderr().x;
                    assert!((e - table).abs() < tol, "{report}");
                }
                // The 0.05 coat is a spike (f·cos up to 9e5 at 85°) that 300² uniform strata
                // cannot integrate; 2000² strata give 0.966–1.007 against furnaces of
                // 0.991–1.000 there.
                if r >= 0.2 {
                    let ei = eval_integral(|w| bsdf::eval(&b, &f, w).0, 300, seed + 5);
                    assert!(
                        ei.agrees(fu.weight_non_delta.mean(), 4.0, 3e-3),
                        "coat r {r}, θo {theta}° over {name}: ∫eval = {ei}; {fu}"
                    );
                }
                let m = sample_matches_eval(sampler, |w| bsdf::eval(&b, &f, w), 20_000, seed);
                assert!(m.checked > 15_000, "{m:?}");
                assert!(m.weight_rel < 1e-5 && m.pdf_rel < 1e-6, "{m:?}");
            }
        }
    }
    println!("coated furnaces:\n{report}");
}

/// A layer of roughness 0.5, base `base` and specular factor `specular` (0: no layer, the
/// bare base) under `coat`.
fn with_coat(base: Vec3, specular: f32, coat: Coat) -> Bsdf {
    Bsdf::Layered(NonMetal {
        base,
        ior: 1.5,
        specular,
        specular_color: Vec3::ONE,
        roughness: 0.5,
        ggx: GgxMode::Multiscatter,
        coat,
    })
}

/// The tables at their nodes against plain Monte Carlo with random numbers (not the midpoint
/// grid that built them) through the conductor's own sampler.
#[test]
fn tables_against_independent_monte_carlo() {
    let n = 400_000;
    for (x, y) in [(6usize, 31usize), (16, 10), (31, 3), (25, 20)] {
        let (r, mu) = (x as f32 / 31.0, y as f32 / 31.0);
        let c = RoughConductor {
            f0: Vec3::ONE,
            ggx: Ggx { alpha: r * r },
        };
        let wo = Vec3::new((1.0 - mu * mu).sqrt(), 0.0, mu);
        let fu = furnace(|u2, _| c.sample(wo, u2), n, 50 + x as u64).energy;
        let e = energy::ggx_albedo(mu, r) as f64;
        assert!(
            (fu.mean().x - e).abs() < 4.0 * fu.stderr().x + 2e-4,
            "E(r {r}, μ {mu}) = {e}, MC {}",
            fu.mean().x
        );
    }
    // E_avg: μ drawn with density 2μ, one reflection each.
    for x in [8usize, 20, 31] {
        let r = x as f32 / 31.0;
        let g = Ggx { alpha: r * r };
        let mut rng = rng(70 + x as u64);
        let (mut sum, mut sum2) = (0.0f64, 0.0f64);
        for _ in 0..n {
            let mu = rng.next_f32().sqrt().max(1e-4);
            let wo = Vec3::new((1.0 - mu * mu).sqrt(), 0.0, mu);
            let c = RoughConductor {
                f0: Vec3::ONE,
                ggx: g,
            };
            let w = c
                .sample(wo, rng.next_2d())
                .map_or(0.0, |s| s.weight.x as f64);
            sum += w;
            sum2 += w * w;
        }
        let mean = sum / n as f64;
        let se = ((sum2 / n as f64 - mean * mean) / n as f64).sqrt();
        let e = energy::ggx_albedo_avg(r) as f64;
        assert!(
            (mean - e).abs() < 4.0 * se + 3e-4,
            "E_avg({r}) = {e}, MC {mean}"
        );
    }
    // The layer's s: the mean remap weight of the visible normals whose reflection stays up.
    for (x, y, z) in [(5usize, 15usize, 5usize), (10, 4, 8), (15, 8, 12)] {
        let (r, mu, zz) = (x as f32 / 15.0, y as f32 / 15.0, z as f32 / 15.0);
        let ior = energy::ior_from_f0(zz.powi(4));
        let g = Ggx { alpha: r * r };
        let wo = Vec3::new((1.0 - mu * mu).sqrt(), 0.0, mu);
        let mut rng = rng(90 + x as u64);
        let (mut sum, mut sum2) = (0.0f64, 0.0f64);
        for _ in 0..n {
            let m = g.sample_visible(wo, rng.next_2d());
            let wi = m * (2.0 * wo.dot(m)) - wo;
            let v = if wi.z > 0.0 {
                energy::dielectric_layer_fresnel(wo.dot(m), ior, Vec3::ZERO).x as f64
            } else {
                0.0
            };
            sum += v;
            sum2 += v * v;
        }
        let mean = sum / n as f64;
        let se = ((sum2 / n as f64 - mean * mean) / n as f64).sqrt();
        let s = energy::dielectric_layer_s(mu, r, ior) as f64;
        assert!(
            (mean - s).abs() < 4.0 * se + 2e-4,
            "s(r {r}, μ {mu}, ior {ior}) = {s}, MC {mean}"
        );
    }
}
