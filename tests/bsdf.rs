//! The BSDFs through the statistical harness of `support/bsdf_harness.rs`: the sampler fits
//! its pdf (χ²), white furnaces conserve energy, `sample` agrees with `eval`, and non-delta
//! lobes are reciprocal. The harness is checked too: its p-values against tabulated χ²
//! quantiles, its fit on known distributions (peaked, over both hemispheres, mixed with a
//! delta), and negative controls that a wrong sampler or pdf fails.

use glam::{DVec3, Vec2, Vec3};
use snell::bsdf::conductor::RoughConductor;
use snell::bsdf::microfacet::Ggx;
use snell::bsdf::{self, BsdfSample, Frame};
use snell::sampling::{cosine_local, to_world, uniform_sphere};
use snell::scene::Bsdf;

#[path = "support/bsdf_harness.rs"]
mod bsdf_harness;

use bsdf_harness::*;

use std::f32::consts::PI;

/// χ² tests in this file that are expected to pass (the diffuse and rough-conductor fits and
/// the harness's own), sharing the family-wise α = 0.01 by Šidák's correction.
const CHI2_TESTS: usize = 7 + CONDUCTOR_ALPHAS.len() * WO_THETAS.len() - 1;

/// GGX widths of the rough-conductor tests, from nearly smooth to rough.
const CONDUCTOR_ALPHAS: [f32; 3] = [0.05, 0.3, 0.8];

/// Outgoing polar angles tried, up to nearly grazing.
const WO_THETAS: [f32; 4] = [0.0, 30.0, 60.0, 89.0];

/// An azimuth for `wo` off the grid's cell boundaries and axes, so that nothing passes by
/// symmetry alone.
const WO_PHI: f32 = 0.7;

fn frame(wo: Vec3, front: bool) -> Frame {
    Frame::new(wo, Vec3::Z, Vec3::Z, front)
}

fn cfg(seed: u64) -> Chi2Config {
    Chi2Config {
        tests: CHI2_TESTS,
        seed,
        ..Default::default()
    }
}

/// The sampler of `b` at `f`, as the harness calls it.
fn sampler(b: Bsdf, f: Frame) -> impl Fn(Vec2, f32) -> Option<BsdfSample> {
    move |u2, u1| bsdf::sample(&b, &f, u1, u2, cosine_local(u2))
}

fn dv(v: Vec3) -> DVec3 {
    DVec3::new(v.x as f64, v.y as f64, v.z as f64)
}

/// Unpolarised Fresnel reflectance in f64, written from the Fresnel equations as an
/// independent reference for the renderer's f32 one. `n1` is the index on the incident side.
fn fresnel_reference(cos_i: f64, n1: f64, n2: f64) -> f64 {
    let sin2_t = (n1 / n2).powi(2) * (1.0 - cos_i * cos_i);
    if sin2_t >= 1.0 {
        return 1.0;
    }
    let cos_t = (1.0 - sin2_t).sqrt();
    let rs = (n1 * cos_i - n2 * cos_t) / (n1 * cos_i + n2 * cos_t);
    let rp = (n2 * cos_i - n1 * cos_t) / (n2 * cos_i + n1 * cos_t);
    0.5 * (rs * rs + rp * rp)
}

// ---------------------------------------------------------------------------------------------
// The harness itself
// ---------------------------------------------------------------------------------------------

#[test]
fn p_values_match_tabulated_chi2_quantiles() {
    // Upper quantiles of the χ² distribution (standard tables) and the tail each leaves.
    let table = [
        (1, 3.841_459, 0.05),
        (1, 6.634_897, 0.01),
        (2, 5.991_465, 0.05),
        (10, 18.307_04, 0.05),
        (10, 2.558_212, 0.99),
        (100, 124.342_1, 0.05),
        (100, 135.806_7, 0.01),
        (500, 576.493_1, 0.01),
    ];
    for (dof, x, p) in table {
        let got = chi2_p_value(x, dof);
        assert!(
            (got - p).abs() < 1e-4 * p.max(0.01) * 10.0,
            "χ²({dof}) tail at {x}: {got}, table {p}"
        );
    }
    assert_eq!(chi2_p_value(0.0, 7), 1.0);
    // Far tails stay small and positive rather than cancelling to 0 or going negative.
    let tiny = chi2_p_value(2000.0, 700);
    assert!(tiny > 0.0 && tiny < 1e-100, "{tiny}");
    assert!((ln_gamma(5.0) - 24f64.ln()).abs() < 1e-12);
    assert!((ln_gamma(0.5) - std::f64::consts::PI.sqrt().ln()).abs() < 1e-12);
    assert!((sidak(0.01, 1) - 0.01).abs() < 1e-15);
    assert!(sidak(0.01, CHI2_TESTS) < 0.01 / CHI2_TESTS as f64 * 1.01);
}

#[test]
fn chi2_accepts_known_distributions() {
    // Uniform over the whole sphere: every cell of both hemispheres is exercised.
    let r = chi2_test(
        |u2, _| Some((uniform_sphere(u2), 0.25 / PI, false)),
        |_| 0.25 / PI,
        &cfg(11),
    );
    println!("uniform sphere:\n{r}");
    assert!(r.passed, "uniform sphere:\n{r}");
    assert!((r.pdf_integral - 1.0).abs() < 1e-6, "{r}");

    // A delta lobe chosen 30 % of the time next to a uniform one of density 0.7/4π: the
    // delta samples are counted apart and the continuous part still fits.
    let r = chi2_test(
        |u2, u1| {
            if u1 < 0.3 {
                Some((Vec3::Z, 1.0, true))
            } else {
                Some((uniform_sphere(u2), 0.7 * 0.25 / PI, false))
            }
        },
        |_| 0.7 * 0.25 / PI,
        &cfg(12),
    );
    println!("delta mixture:\n{r}");
    assert!(r.passed, "delta mixture:\n{r}");
    let frac = r.delta as f64 / r.samples as f64;
    assert!((frac - 0.3).abs() < 0.003, "delta fraction {frac}");

    // A peaked Phong lobe (exponent 20) about an axis 75° from the normal, so that it
    // crosses the horizon: the sub-cell quadrature must hold up on a narrow lobe, as GGX
    // lobes will need.
    let n = 20.0f32;
    let axis = dir(75.0, 2.0);
    let pdf = move |w: Vec3| (n + 1.0) / (2.0 * PI) * w.dot(axis).max(0.0).powf(n);
    let r = chi2_test(
        |u2, _| {
            let c = u2.x.powf(1.0 / (n + 1.0));
            let s = (1.0 - c * c).max(0.0).sqrt();
            let phi = 2.0 * PI * u2.y;
            let w = to_world(axis, Vec3::new(s * phi.cos(), s * phi.sin(), c));
            Some((w, pdf(w), false))
        },
        pdf,
        &cfg(13),
    );
    println!("Phong lobe:\n{r}");
    assert!(r.passed, "Phong lobe:\n{r}");
    assert!((r.pdf_integral - 1.0).abs() < 1e-4, "{r}");
}

/// Negative controls: each sampler is wrong for the pdf it claims and reports the claimed
/// pdf itself, so that only the χ² statistic can catch it. They prove the test can fail.
#[test]
fn chi2_rejects_wrong_samplers() {
    let wo = dir(30.0, WO_PHI);
    let f = frame(wo, true);
    let b = Bsdf::Diffuse { albedo: Vec3::ONE };
    let diffuse = |u2: Vec2, u1: f32| bsdf::sample(&b, &f, u1, u2, cosine_local(u2));

    // Cosine-weighted directions claimed uniform over the hemisphere.
    let uniform = |w: Vec3| if w.z > 0.0 { 0.5 / PI } else { 0.0 };
    let r = chi2_test(
        |u2, u1| diffuse(u2, u1).map(|s| (s.wi, uniform(s.wi), false)),
        uniform,
        &cfg(21),
    );
    println!("cosine samples vs uniform-hemisphere pdf:\n{r}");
    assert!(!r.passed && r.p_value < r.significance, "{r}");
    assert_eq!(r.pdf_mismatches, 0);

    // Subtler: a cos^1.15 lobe (a warp off by a small exponent) against the cosine pdf.
    let cosine = |w: Vec3| w.z.max(0.0) / PI;
    let r = chi2_test(
        |u2, _| {
            let c = u2.x.powf(1.0 / 2.15);
            let s = (1.0 - c * c).max(0.0).sqrt();
            let phi = 2.0 * PI * u2.y;
            let w = Vec3::new(s * phi.cos(), s * phi.sin(), c);
            Some((w, cosine(w), false))
        },
        cosine,
        &cfg(22),
    );
    println!("cos^1.15 samples vs cosine pdf:\n{r}");
    assert!(!r.passed && r.p_value < r.significance, "{r}");

    // Subtler still: the right samples, but a pdf 3 % too large (a lost normalisation).
    let high = |w: Vec3| 1.03 * w.z.max(0.0) / PI;
    let r = chi2_test(
        |u2, u1| diffuse(u2, u1).map(|s| (s.wi, high(s.wi), false)),
        high,
        &cfg(23),
    );
    println!("cosine samples vs pdf × 1.03:\n{r}");
    assert!(!r.passed && r.p_value < r.significance, "{r}");

    // And a sampler whose reported pdf disagrees with `pdf` fails even when it fits.
    let r = chi2_test(
        |u2, u1| diffuse(u2, u1).map(|s| (s.wi, s.pdf * 2.0, false)),
        |w| bsdf::eval(&b, &f, w).1,
        &cfg(24),
    );
    assert!(!r.passed && r.pdf_mismatches > 0, "{r}");
}

#[test]
fn reciprocity_check_rejects_a_non_reciprocal_lobe() {
    // f = (1 + cos θo)/2π is a valid-looking lobe that favours wo: not reciprocal.
    let r = reciprocity(
        |wo, wi| {
            Vec3::splat((1.0 + wo.z.abs()) / (2.0 * PI) * wi.z.max(0.0)) * (wo.z > 0.0) as u8 as f32
        },
        |_, _| 1.0,
        10_000,
        31,
    );
    assert!(r.worst_rel > 0.1, "{r:?}");
}

// ---------------------------------------------------------------------------------------------
// Diffuse
// ---------------------------------------------------------------------------------------------

const ALBEDOS: [Vec3; 4] = [
    Vec3::splat(0.2),
    Vec3::new(0.9, 0.5, 0.1),
    Vec3::splat(0.8),
    Vec3::ONE,
];

#[test]
fn diffuse_sampling_fits_its_pdf() {
    for (k, &theta) in WO_THETAS.iter().enumerate() {
        let b = Bsdf::Diffuse { albedo: ALBEDOS[k] };
        let f = frame(dir(theta, WO_PHI), true);
        let r = chi2_test(
            |u2, u1| bsdf::sample(&b, &f, u1, u2, cosine_local(u2)).map(|s| (s.wi, s.pdf, s.delta)),
            |w| bsdf::eval(&b, &f, w).1,
            &cfg(100 + k as u64),
        );
        println!("diffuse, θo = {theta}°:\n{r}");
        assert!(r.passed, "diffuse, θo = {theta}°:\n{r}");
        assert_eq!(r.delta, 0);
        assert!((r.pdf_integral - 1.0).abs() < 1e-4, "{r}");
    }
}

#[test]
fn diffuse_furnace_is_the_albedo() {
    for albedo in ALBEDOS {
        for (k, &theta) in WO_THETAS.iter().enumerate() {
            let b = Bsdf::Diffuse { albedo };
            let f = frame(dir(theta, WO_PHI), true);
            let fu = furnace(sampler(b, f), 100_000, 200 + k as u64);
            let ctx = format!("albedo {albedo}, θo = {theta}°:\n{fu}");
            // The lobe's weight is the albedo itself, so the mean is exact up to the rare
            // sample that lands on the horizon and is dropped.
            assert!(fu.weight.agrees(dv(albedo), 0.0, 1e-4), "{ctx}");
            assert!(fu.energy.mean().max_element() <= 1.0 + 1e-6, "{ctx}");
            assert!(
                fu.failed < 1e-4 && fu.malformed == 0 && fu.delta == 0.0,
                "{ctx}"
            );
            assert_eq!(fu.transmitted, 0.0, "{ctx}");

            // ∫ f·cos by a sampler-independent estimate equals the sampler's E[weight].
            let ei = eval_integral(|w| bsdf::eval(&b, &f, w).0, 400, 300 + k as u64);
            assert!(ei.agrees(dv(albedo), 4.0, 1e-3), "∫eval = {ei}; {ctx}");
            assert!(
                ei.agrees(fu.weight_non_delta.mean(), 4.0, 1e-3),
                "∫eval = {ei}; {ctx}"
            );

            // Pointwise: every sample's weight is f·cos/pdf and its pdf eval's pdf.
            let a = sample_matches_eval(sampler(b, f), |w| bsdf::eval(&b, &f, w), 20_000, 400);
            assert!(a.checked > 19_000, "{a:?}");
            assert!(a.weight_rel < 1e-5 && a.pdf_rel < 1e-5, "{a:?}; {ctx}");
        }
    }
}

#[test]
fn diffuse_is_reciprocal() {
    for albedo in ALBEDOS {
        let b = Bsdf::Diffuse { albedo };
        // For a wo below the surface, the frame is built on that side (mirrored in z), as
        // the `Frame` contract has it.
        let f_cos = |wo: Vec3, wi: Vec3| {
            let m = if wo.z < 0.0 {
                Vec3::new(1.0, 1.0, -1.0)
            } else {
                Vec3::ONE
            };
            bsdf::eval(&b, &frame(wo * m, wo.z >= 0.0), wi * m).0
        };
        let r = reciprocity(f_cos, |_, _| 1.0, 50_000, 500);
        assert!(r.nonzero > 20_000, "{r:?}");
        assert!(r.worst_rel < 1e-5, "albedo {albedo}: {r:?}");
    }
}

#[test]
fn diffuse_leaks_nothing_below_the_surface() {
    let b = Bsdf::Diffuse { albedo: Vec3::ONE };
    let f = frame(dir(45.0, WO_PHI), true);
    let mut rng = rng(600);
    for _ in 0..10_000 {
        let w = uniform_sphere(rng.next_2d());
        if w.z <= 0.0 {
            assert_eq!(bsdf::eval(&b, &f, w), (Vec3::ZERO, 0.0), "{w}");
        }
    }
}

// ---------------------------------------------------------------------------------------------
// Mirror
// ---------------------------------------------------------------------------------------------

#[test]
fn mirror_reflects_its_colour_about_the_normal() {
    for color in [Vec3::ONE, Vec3::new(0.9, 0.5, 0.1)] {
        for &theta in &WO_THETAS {
            let wo = dir(theta, WO_PHI);
            let b = Bsdf::Mirror { color };
            let f = frame(wo, true);
            let fu = furnace(sampler(b, f), 10_000, 700);
            let ctx = format!("mirror {color}, θo = {theta}°:\n{fu}");
            // White reflects everything; a coloured mirror its colour, exactly.
            assert!(fu.energy.agrees(dv(color), 0.0, 1e-6), "{ctx}");
            assert!(fu.weight.agrees(dv(color), 0.0, 1e-6), "{ctx}");
            assert_eq!((fu.delta, fu.reflected), (1.0, 1.0), "{ctx}");

            let s = bsdf::sample(
                &b,
                &f,
                0.5,
                Vec2::splat(0.5),
                cosine_local(Vec2::splat(0.5)),
            )
            .unwrap();
            let mirror = Vec3::new(-wo.x, -wo.y, wo.z);
            assert!(
                (s.wi - mirror).length() < 1e-5,
                "{} vs {mirror}; {ctx}",
                s.wi
            );
            assert_eq!(s.eta, 1.0);
            // A delta lobe has no density for eval to report.
            assert_eq!(bsdf::eval(&b, &f, s.wi), (Vec3::ZERO, 0.0));
        }
    }
}

// ---------------------------------------------------------------------------------------------
// Smooth dielectric
// ---------------------------------------------------------------------------------------------

/// A dielectric at one `wo`: the furnace against the Fresnel reference, and every sampled
/// direction on its side and at its angle.
fn check_dielectric(ior: f32, tint: Vec3, theta: f32, front: bool, seed: u64) {
    let wo = dir(theta, WO_PHI);
    let b = Bsdf::Dielectric { ior, tint };
    let f = frame(wo, front);
    let (n1, n2) = if front {
        (1.0, ior as f64)
    } else {
        (ior as f64, 1.0)
    };
    let cos_i = wo.z as f64;
    let fr = fresnel_reference(cos_i, n1, n2);
    let n = 200_000;
    let fu = furnace(sampler(b, f), n, seed);
    let ctx = format!(
        "dielectric ior {ior} tint {tint}, {} at θo = {theta}°, F = {fr:.5}:\n{fu}",
        if front { "outside" } else { "inside" }
    );
    assert!(
        fu.malformed == 0 && fu.failed == 0.0 && fu.delta == 1.0,
        "{ctx}"
    );
    // The two branches are all there is, and reflection is chosen with probability F.
    assert!((fu.reflected + fu.transmitted - 1.0).abs() < 1e-12, "{ctx}");
    let sigma = (fr * (1.0 - fr) / n as f64).sqrt();
    assert!((fu.reflected - fr).abs() <= 5.0 * sigma + 1e-4, "{ctx}");

    // Energy: F reflected, (1 − F)·tint transmitted, in expectation; ≤ 1, and exactly 1 for
    // white. The weight is the energy: transmitted radiance is not scaled by (n₁/n₂)²
    // (docs/design/thin-glass.md).
    let t = dv(tint);
    assert!(
        fu.energy_reflected.agrees(DVec3::splat(fr), 5.0, 1e-4),
        "{ctx}"
    );
    assert!(
        fu.energy_transmitted.agrees((1.0 - fr) * t, 5.0, 1e-4),
        "{ctx}"
    );
    assert!(
        fu.energy.mean().max_element() <= 1.0 + 5.0 * sigma + 1e-4,
        "{ctx}"
    );
    if tint == Vec3::ONE {
        assert!(fu.energy.agrees(DVec3::ONE, 0.0, 1e-5), "{ctx}");
    }
    let weight = DVec3::splat(fr) + (1.0 - fr) * t;
    assert!(fu.weight.agrees(weight, 5.0, 1e-4), "{ctx}");

    // Directions: reflection mirrors wo; transmission crosses to the other side, keeps the
    // plane of incidence (opposite azimuth) and obeys n₁ sin θi = n₂ sin θt.
    let mirror = Vec3::new(-wo.x, -wo.y, wo.z);
    let mut rng = rng(seed + 1);
    for _ in 0..2_000 {
        let u1 = rng.next_f32();
        let u2 = rng.next_2d();
        let s = bsdf::sample(&b, &f, u1, u2, cosine_local(u2)).unwrap();
        assert!(s.delta);
        if s.wi.z > 0.0 {
            assert!(
                (s.wi - mirror).length() < 1e-5,
                "{} vs {mirror}; {ctx}",
                s.wi
            );
            assert_eq!(s.eta, 1.0);
        } else {
            let sin_i = (1.0 - cos_i * cos_i).sqrt();
            let sin_t = (1.0 - (s.wi.z as f64).powi(2)).max(0.0).sqrt();
            assert!(
                (n1 * sin_i - n2 * sin_t).abs() < 1e-4,
                "Snell: {}; {ctx}",
                s.wi
            );
            if sin_i > 1e-3 {
                let along = Vec2::new(s.wi.x, s.wi.y)
                    .normalize()
                    .dot(Vec2::new(wo.x, wo.y).normalize());
                assert!(
                    (along + 1.0).abs() < 1e-4,
                    "plane of incidence: {}; {ctx}",
                    s.wi
                );
            }
            assert!(
                ((s.eta as f64) - n2 / n1).abs() < 1e-5,
                "eta {}; {ctx}",
                s.eta
            );
        }
        assert_eq!(bsdf::eval(&b, &f, s.wi), (Vec3::ZERO, 0.0));
    }
}

#[test]
fn white_dielectric_reflects_and_transmits_everything() {
    for (k, &theta) in WO_THETAS.iter().enumerate() {
        check_dielectric(1.5, Vec3::ONE, theta, true, 800 + k as u64 * 2);
    }
    // From inside, past the critical angle (41.8° for 1.5) everything is reflected.
    for (k, &theta) in [0.0, 30.0, 41.0, 43.0, 60.0, 89.0].iter().enumerate() {
        check_dielectric(1.5, Vec3::ONE, theta, false, 900 + k as u64 * 2);
    }
}

#[test]
fn tinted_and_index_one_dielectrics() {
    let tint = Vec3::new(0.9, 0.5, 0.1);
    for (k, &theta) in WO_THETAS.iter().enumerate() {
        check_dielectric(1.33, tint, theta, true, 1000 + k as u64 * 2);
        check_dielectric(2.4, tint, theta, false, 1100 + k as u64 * 2);
    }
    // No interface: everything passes straight through.
    let wo = dir(50.0, WO_PHI);
    let fu = furnace(
        sampler(
            Bsdf::Dielectric {
                ior: 1.0,
                tint: Vec3::ONE,
            },
            frame(wo, true),
        ),
        10_000,
        1200,
    );
    assert_eq!(fu.transmitted, 1.0, "{fu}");
    assert!(fu.energy.agrees(DVec3::ONE, 0.0, 1e-6), "{fu}");
}

#[test]
fn delta_lobes_are_counted_apart_by_the_chi2_test() {
    // A delta lobe has no density: all its samples are set aside, nothing is histogrammed,
    // and the pdf that eval reports integrates to nothing.
    let wo = dir(40.0, WO_PHI);
    for b in [
        Bsdf::Mirror { color: Vec3::ONE },
        Bsdf::Dielectric {
            ior: 1.5,
            tint: Vec3::ONE,
        },
    ] {
        for front in [true, false] {
            let f = frame(wo, front);
            let c = Chi2Config {
                samples: 50_000,
                ..cfg(1300)
            };
            let r = chi2_test(
                |u2, u1| {
                    bsdf::sample(&b, &f, u1, u2, cosine_local(u2)).map(|s| (s.wi, s.pdf, s.delta))
                },
                |w| bsdf::eval(&b, &f, w).1,
                &c,
            );
            assert!(r.passed && r.dof == 0, "{b:?}:\n{r}");
            assert_eq!((r.delta, r.failed), (c.samples, 0), "{b:?}:\n{r}");
            assert_eq!(r.pdf_integral, 0.0, "{b:?}:\n{r}");
        }
    }
}

fn conductor(alpha: f32, f0: Vec3) -> RoughConductor {
    RoughConductor {
        f0,
        ggx: Ggx { alpha },
    }
}

#[test]
fn rough_conductor_sampling_fits_its_pdf() {
    for (a, &alpha) in CONDUCTOR_ALPHAS.iter().enumerate() {
        for (k, &theta) in WO_THETAS.iter().enumerate() {
            if alpha < 0.1 && theta > 80.0 {
                // A 3°-wide lobe pressed against the horizon: the grid's Simpson rule cannot
                // integrate its pdf to better than a few per cent in that cell (the furnace
                // and eval-integral test below covers the case).
                continue;
            }
            let c = conductor(alpha, Vec3::new(0.9, 0.6, 0.3));
            let wo = dir(theta, WO_PHI);
            // A narrow lobe needs a finer integration of the pdf over each cell.
            let quad = if alpha < 0.1 { 64 } else { 12 };
            let r = chi2_test(
                |u2, _| c.sample(wo, u2).map(|s| (s.wi, s.pdf, s.delta)),
                |w| c.eval(wo, w).1,
                &Chi2Config {
                    quad,
                    ..cfg(600 + 10 * a as u64 + k as u64)
                },
            );
            let ctx = format!("GGX α {alpha}, θo = {theta}°:\n{r}");
            println!("{ctx}");
            assert!(r.passed, "{ctx}");
            assert_eq!(r.delta, 0, "{ctx}");
            // Samples reflected below the horizon are dropped: the pdf integrates to the rest.
            assert!(r.pdf_integral <= 1.0 + 2e-3, "{ctx}");
        }
    }
}

#[test]
fn rough_conductor_furnace_sample_and_eval_agree() {
    for (a, &alpha) in CONDUCTOR_ALPHAS.iter().enumerate() {
        for (k, &theta) in WO_THETAS.iter().enumerate() {
            let seed = 700 + 10 * a as u64 + k as u64;
            // A white metal: single scattering loses the inter-reflected energy and never
            // gains any.
            let c = conductor(alpha, Vec3::ONE);
            let wo = dir(theta, WO_PHI);
            let fu = furnace(|u2, _| c.sample(wo, u2), 100_000, seed);
            let ctx = format!("GGX α {alpha}, θo = {theta}°:\n{fu}");
            let e = fu.energy.mean();
            assert!(
                e.max_element() <= 1.0 + 4.0 * fu.energy.stderr().max_element(),
                "{ctx}"
            );
            assert!(
                fu.malformed == 0 && fu.delta == 0.0 && fu.transmitted == 0.0,
                "{ctx}"
            );
            if alpha <= 0.05 && theta <= 60.0 {
                assert!(
                    e.min_element() > 0.98,
                    "a nearly smooth metal keeps its energy: {ctx}"
                );
            }
            let ei = eval_integral(|w| c.eval(wo, w).0, 400, seed + 50);
            assert!(
                ei.agrees(fu.weight_non_delta.mean(), 4.0, 2e-3),
                "∫eval = {ei}; {ctx}"
            );
            let m = sample_matches_eval(|u2, _| c.sample(wo, u2), |w| c.eval(wo, w), 20_000, seed);
            assert!(m.checked > 10_000, "{m:?}");
            assert!(m.weight_rel < 1e-4 && m.pdf_rel < 1e-4, "{m:?}; {ctx}");
        }
    }
}

#[test]
fn rough_conductor_is_reciprocal() {
    for alpha in CONDUCTOR_ALPHAS {
        let c = conductor(alpha, Vec3::new(0.9, 0.6, 0.3));
        let r = reciprocity(|wo, wi| c.eval(wo, wi).0, |_, _| 1.0, 50_000, 800);
        assert!(r.nonzero > 10_000, "{r:?}");
        assert!(r.worst_rel < 1e-4, "α {alpha}: {r:?}");
    }
}
