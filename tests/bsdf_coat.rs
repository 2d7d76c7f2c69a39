//! The clear coat with a normal of its own (`Frame::nc`, from `clearcoatNormalTexture`)
//! through the statistical harness, over a non-metal and over a metal (the coat that shares
//! the shading normal is tested in `bsdf_layered.rs`). Sampling fits the pdf (χ²), `sample`
//! agrees with `eval`, a white coated model conserves energy, and a tilted coat normal moves
//! the coat's highlight and nothing else.

use glam::{Vec2, Vec3};
use snell::bsdf::{self, BsdfSample, Frame};
use snell::sampling::cosine_local;
use snell::scene::{Bsdf, Coat};

#[path = "support/bsdf_harness.rs"]
mod bsdf_harness;

use bsdf_harness::*;

/// Outgoing polar angles tried.
const WO_THETAS: [f32; 3] = [0.0, 45.0, 80.0];

/// Azimuth of `wo`, off the axes.
const WO_PHI: f32 = 0.7;

/// The coat normal of the tilted cases: 20° off the shading normal, in neither axis plane.
fn tilted() -> Vec3 {
    Vec3::new(0.3, 0.15, 1.0).normalize()
}

/// The models tested: a red non-metal and a gold metal, each under a coat.
fn models(coat_roughness: f32) -> [(&'static str, Bsdf); 2] {
    let coat = Coat {
        weight: 1.0,
        roughness: coat_roughness,
    };
    [
        (
            "coated non-metal",
            Bsdf::non_metal(Vec3::new(0.8, 0.05, 0.04), 1.5, 1.0, Vec3::ONE, 0.5).with_coat(coat),
        ),
        (
            "coated gold",
            Bsdf::metal(Vec3::new(1.0, 0.766, 0.336), 0.35).with_coat(coat),
        ),
    ]
}

fn frame(wo: Vec3, nc: Vec3) -> Frame {
    Frame {
        nc,
        ..Frame::new(wo, Vec3::Z, Vec3::Z, true)
    }
}

fn sampler(b: Bsdf, f: Frame) -> impl Fn(Vec2, f32) -> Option<BsdfSample> {
    move |u2, u1| bsdf::sample(&b, &f, u1, u2, cosine_local(u2))
}

#[test]
fn coated_sampling_fits_its_pdf() {
    let cases = 2 * WO_THETAS.len();
    let mut k = 0;
    for nc in [tilted()] {
        for (name, b) in models(0.3) {
            for &theta in &WO_THETAS {
                let f = frame(dir(theta, WO_PHI), nc);
                let s = sampler(b, f);
                let res = chi2_test(
                    |u2, u1| s(u2, u1).map(|s| (s.wi, s.pdf, s.delta)),
                    |w| bsdf::eval(&b, &f, w).1,
                    &Chi2Config {
                        // The lobes pressed against the horizon at 80° need finer quadrature
                        // of the pdf per cell.
                        quad: if theta > 60.0 { 24 } else { 8 },
                        tests: cases,
                        seed: 4000 + k,
                        ..Default::default()
                    },
                );
                k += 1;
                let ctx = format!("{name}, coat normal {nc}, θo {theta}°:\n{res}");
                println!("{ctx}");
                assert!(res.passed, "{ctx}");
                assert!(res.pdf_integral <= 1.0 + 2e-3, "{ctx}");
            }
        }
    }
}

#[test]
fn coated_sample_agrees_with_eval_and_white_models_keep_their_energy() {
    let mut report = String::new();
    for nc in [tilted()] {
        for coat_roughness in [0.03, 0.3] {
            for &theta in &WO_THETAS {
                let wo = dir(theta, WO_PHI);
                let f = frame(wo, nc);
                let seed = 5000 + (theta as u64) + (coat_roughness * 100.0) as u64;
                for (name, b) in models(coat_roughness) {
                    let m =
                        sample_matches_eval(sampler(b, f), |w| bsdf::eval(&b, &f, w), 20_000, seed);
                    assert!(m.checked > 10_000, "{name}: {m:?}");
                    assert!(m.weight_rel < 1e-4 && m.pdf_rel < 1e-4, "{name}: {m:?}");
                }
                // White base and white metal under a coat: the coat takes its albedo off what
                // the base receives, so nothing is created.
                let white = [
                    Bsdf::non_metal(Vec3::ONE, 1.5, 1.0, Vec3::ONE, 0.5),
                    Bsdf::metal(Vec3::ONE, 0.35),
                ];
                for w in white {
                    let b = w.with_coat(Coat {
                        weight: 1.0,
                        roughness: coat_roughness,
                    });
                    let fu = furnace(sampler(b, f), 100_000, seed + 1);
                    let e = fu.energy.mean().x;
                    report +=
                        &format!("nc {nc:.2} coat r {coat_roughness} θo {theta:2}°: {e:.4}\n");
                    assert!(fu.malformed == 0 && fu.delta == 0.0, "{fu}");
                    assert!(e < 1.0 + 4.0 * fu.energy.stderr().x + 0.02, "{report}");
                    // Directions the tilted coat sends below the shading horizon are lost
                    // (no leaks through the surface): under 1 % at 80°.
                    assert!(e > 0.98, "{report}");
                }
            }
        }
    }
    println!("coated white furnaces:\n{report}");
}

#[test]
fn a_tilted_coat_normal_moves_the_coat_highlight_only() {
    // A black base under a sharp coat: what is reflected is the coat alone, peaked about the
    // mirror direction of the coat normal.
    let b = Bsdf::non_metal(Vec3::ZERO, 1.5, 1.0, Vec3::ONE, 0.5).with_coat(Coat {
        weight: 1.0,
        roughness: 0.1,
    });
    let wo = dir(30.0, WO_PHI);
    let reflect = |n: Vec3| 2.0 * wo.dot(n) * n - wo;
    let nc = tilted();
    let (same, bent) = (frame(wo, Vec3::Z), frame(wo, nc));
    let at = |f: &Frame, w: Vec3| bsdf::eval(&b, f, w).0.x;
    assert!(at(&bent, reflect(nc)) > 10.0 * at(&bent, reflect(Vec3::Z)));
    assert!(at(&same, reflect(Vec3::Z)) > 10.0 * at(&same, reflect(nc)));
    // The base does not see the coat normal: with a white base and no coat weight, the two
    // frames give the same value.
    let base = Bsdf::non_metal(Vec3::ONE, 1.5, 1.0, Vec3::ONE, 0.5);
    for w in [reflect(Vec3::Z), reflect(nc), Vec3::Z] {
        assert_eq!(bsdf::eval(&base, &same, w), bsdf::eval(&base, &bent, w));
    }
}
