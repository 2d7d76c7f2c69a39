//! The light-path passes (`--aov light`, Cycles' DiffDir … Env): in every pixel Combined =
//! (DiffDir + DiffInd) × DiffCol + (GlossDir + GlossInd) × GlossCol + (TransDir + TransInd) ×
//! TransCol + Emit + Env to float rounding, on a scene with diffuse, glossy, glass and emissive
//! surfaces lit by an environment and by a light; the passes do not change the beauty; and
//! tiles × sample batches merge to the single render.

use glam::Vec3;
use snell::film::{Film, LIGHT_PASSES};
use snell::render::{render, IntegratorKind, RenderOptions, Setup};
use snell::scene::{Bsdf, Camera, Coat, Environment, Light, Material, Scene, Sphere};

#[path = "support/scratch.rs"]
mod scratch;

#[path = "support/farm.rs"]
mod farm;
use farm::{render_split_and_merge, snell};

/// A double-sided material that emits from its front side only.
fn material(name: &str, bsdf: Bsdf, emission: Vec3) -> Material {
    Material {
        name: name.into(),
        bsdf,
        emission,
        two_sided_emission: false,
        ..Material::default_grey()
    }
}

/// Balls on a floor under a blue sky and a point light: a default Principled (diffuse and
/// glossy), rough gold, coated red paint, rough glass, smooth glass, a mirror and an emitter.
fn setup(spp: u32) -> Setup {
    let principled =
        |base: Vec3, roughness: f32| Bsdf::non_metal(base, 1.5, 1.0, Vec3::ONE, roughness);
    let materials = vec![
        material("floor", principled(Vec3::splat(0.5), 0.8), Vec3::ZERO),
        material("default", principled(Vec3::splat(0.8), 0.5), Vec3::ZERO),
        material(
            "gold",
            Bsdf::metal(Vec3::new(1.0, 0.77, 0.34), 0.35),
            Vec3::ZERO,
        ),
        material(
            "paint",
            principled(Vec3::new(0.8, 0.05, 0.04), 0.5).with_coat(Coat {
                weight: 1.0,
                roughness: 0.1,
            }),
            Vec3::ZERO,
        ),
        material("rough glass", Bsdf::glass(1.5, Vec3::ONE, 0.25), Vec3::ZERO),
        material(
            "glass",
            Bsdf::glass(1.5, Vec3::new(0.9, 0.95, 1.0), 0.0),
            Vec3::ZERO,
        ),
        material("mirror", Bsdf::metal(Vec3::splat(0.9), 0.0), Vec3::ZERO),
        material(
            "lamp",
            Bsdf::Diffuse {
                albedo: Vec3::splat(0.5),
            },
            Vec3::new(4.0, 3.0, 2.0),
        ),
    ];
    let ball = |name: &str, x: f32, z: f32, material: u32| Sphere {
        name: name.into(),
        center: Vec3::new(x, 0.5, z),
        radius: 0.5,
        material,
    };
    let scene = Scene {
        source: "balls (built in tests/light_passes.rs)".into(),
        materials,
        spheres: vec![
            Sphere {
                name: "floor".into(),
                center: Vec3::new(0.0, -1000.0, 0.0),
                radius: 1000.0,
                material: 0,
            },
            ball("default", -2.2, 0.0, 1),
            ball("gold", -1.1, 0.0, 2),
            ball("paint", 0.0, 0.0, 3),
            ball("rough glass", 1.1, 0.0, 4),
            ball("glass", 2.2, 0.0, 5),
            ball("mirror", -0.6, -1.2, 6),
            ball("lamp", 0.8, -1.4, 7),
        ],
        lights: vec![Light::Point {
            position: Vec3::new(-2.0, 4.0, 3.0),
            intensity: Vec3::splat(20.0),
        }],
        environment: Environment::Constant(Vec3::new(0.3, 0.4, 0.6)),
        ..Default::default()
    };
    let camera = Camera::look_at(
        "cam",
        Vec3::new(0.0, 1.6, 6.0),
        Vec3::new(0.0, 0.4, 0.0),
        Vec3::Y,
        45f32.to_radians(),
    )
    .unwrap();
    Setup {
        scene,
        camera,
        width: 96,
        height: 64,
        spp,
        integrator: IntegratorKind::Path,
        max_depth: 8,
        seed: 3,
        sampler: Default::default(),
    }
}

fn index(name: &str) -> usize {
    LIGHT_PASSES.iter().position(|p| *p == name).unwrap()
}

/// The passes recombined as a compositor adds them up.
fn recombined(p: &[[f32; 3]; 11]) -> [f32; 3] {
    let v = |n: &str| Vec3::from_array(p[index(n)]);
    let lobe = |l: &str| (v(&format!("{l}Dir")) + v(&format!("{l}Ind"))) * v(&format!("{l}Col"));
    (lobe("Diff") + lobe("Gloss") + lobe("Trans") + v("Emit") + v("Env")).to_array()
}

/// The largest difference between the beauty and the recombined passes, relative to the
/// beauty (or to 1 where it is darker than 1).
fn identity_error(film: &Film) -> f32 {
    let mut worst = 0.0f32;
    for (b, p) in film.beauty.iter().zip(&film.passes) {
        let r = recombined(p);
        for c in 0..3 {
            worst = worst.max((b[c] - r[c]).abs() / b[c].abs().max(1.0));
        }
    }
    worst
}

#[test]
fn the_passes_add_up_to_the_beauty_in_every_pixel() {
    let s = setup(16);
    let opts = RenderOptions {
        light_passes: true,
        ..Default::default()
    };
    let (film, _) = render(&s, &opts).unwrap();
    assert_eq!(film.passes.len(), film.beauty.len());
    let err = identity_error(&film);
    assert!(err < 1e-5, "beauty vs recombined passes: {err}");

    // Every pass has light somewhere but TransDir: light that passes through a closed glass
    // ball has been scattered twice, entering and leaving (so it is TransInd, in Cycles too).
    let mean = |name: &str| {
        let i = index(name);
        film.passes
            .iter()
            .map(|p| p[i].iter().sum::<f32>() as f64)
            .sum::<f64>()
            / film.passes.len() as f64
    };
    for name in LIGHT_PASSES.into_iter().filter(|n| *n != "TransDir") {
        assert!(mean(name) > 0.0, "{name} is black");
    }

    // The passes do not change the beauty.
    let (plain, _) = render(&s, &RenderOptions::default()).unwrap();
    assert!(plain.beauty == film.beauty, "the passes changed the beauty");
}

#[test]
fn the_whitted_integrator_refuses_the_passes_with_a_reason() {
    let mut s = setup(1);
    s.integrator = IntegratorKind::Whitted;
    let opts = RenderOptions {
        light_passes: true,
        ..Default::default()
    };
    let e = render(&s, &opts).unwrap_err().to_string();
    assert!(e.contains("path integrator"), "{e}");
}

#[test]
fn the_exr_holds_every_pass_and_tiles_by_batches_merge_to_the_single_render() {
    let d = scratch::fresh("snell-light-passes-farm");
    let scene = concat!(env!("CARGO_MANIFEST_DIR"), "/models/room.gltf");
    let base = [
        "render",
        scene,
        "--width",
        "40",
        "--spp",
        "8",
        "--quiet",
        "--aov",
        "light,albedo",
    ];
    let full = d.join("full.exr");
    snell(&[&base[..], &["-o", full.to_str().unwrap()]].concat());
    let (a, aovs) = snell::output::exr::read_film(&full).unwrap();
    assert_eq!(
        aovs.light_passes,
        snell::output::exr::Aovs::ALL_LIGHT_PASSES
    );
    assert!(identity_error(&a) < 1e-5, "{}", identity_error(&a));
    let (merged, _) = render_split_and_merge(&base, &d, 2, &["0..3", "3..8"]);
    let (b, aovs_b) = snell::output::exr::read_film(&merged).unwrap();
    assert_eq!(aovs, aovs_b);
    let bits = |f: &Film| -> Vec<u32> {
        f.passes
            .iter()
            .flatten()
            .flatten()
            .map(|v| v.to_bits())
            .collect()
    };
    assert!(
        bits(&a) == bits(&b),
        "merged passes differ from the single render"
    );
    assert!(a.beauty == b.beauty);
}

#[test]
fn help_lists_the_light_passes() {
    let help = snell(&["render", "--help"]);
    for word in LIGHT_PASSES {
        assert!(help.contains(word), "{word} missing from:\n{help}");
    }
}
