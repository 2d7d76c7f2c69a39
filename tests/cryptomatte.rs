//! Cryptomatte layers (`--aov crypto_object,crypto_material`): mattes built from the EXR's
//! manifest and id/coverage channels, as a compositor builds them, isolate each object and
//! material exactly; coverages add up to the pixel's hit fraction; and tiles × sample batches
//! merge to the single render's mattes.

use glam::{Vec2, Vec3};
use snell::cryptomatte::{self, Kind};
use snell::output::exr::Aovs;
use snell::render::{camera_ray, render, IntegratorKind, RenderOptions, Setup};
use snell::scene::{Bsdf, Camera, Environment, Material, Scene, Sphere};

#[path = "support/scratch.rs"]
mod scratch;

#[path = "support/farm.rs"]
mod farm;
use farm::{render_split_and_merge, snell};

#[path = "support/cryptomatte.rs"]
mod crypto;
use crypto::{matte, read_type, Read};

fn material(name: &str, albedo: Vec3) -> Material {
    Material {
        name: name.into(),
        bsdf: Bsdf::Diffuse { albedo },
        emission: Vec3::ZERO,
        double_sided: true,
        two_sided_emission: false,
        absorption: Vec3::ZERO,
        alpha: Default::default(),
        notes: vec![],
        textures: Default::default(),
        pbr: None,
    }
}

/// Three balls under a grey sky: "green ball" hides part of "red ball", and "blue ball" shares
/// the material "red paint" with "red ball".
fn setup(spp: u32) -> Setup {
    let ball = |name: &str, x: f32, z: f32, r: f32, material: u32| Sphere {
        name: name.into(),
        center: Vec3::new(x, 0.0, z),
        radius: r,
        material,
    };
    let scene = Scene {
        source: "three balls (built in tests/cryptomatte.rs)".into(),
        materials: vec![
            material("red paint", Vec3::new(0.8, 0.1, 0.1)),
            material("green paint", Vec3::new(0.1, 0.8, 0.1)),
        ],
        spheres: vec![
            ball("red ball", -0.6, 0.0, 0.7, 0),
            ball("green ball", 0.2, 0.8, 0.45, 1),
            ball("blue ball", 1.5, -0.3, 0.5, 0),
        ],
        environment: Environment::Constant(Vec3::splat(0.5)),
        ..Default::default()
    };
    let camera = Camera::look_at(
        "cam",
        Vec3::new(0.0, 0.5, 5.0),
        Vec3::ZERO,
        Vec3::Y,
        40f32.to_radians(),
    )
    .unwrap();
    Setup {
        scene,
        camera,
        width: 64,
        height: 40,
        spp,
        integrator: IntegratorKind::Path,
        max_depth: 2,
        seed: 0,
        sampler: Default::default(),
    }
}

/// The name of the ball that the camera ray through film position `pos` sees first, if any.
fn seen(s: &Setup, pos: Vec2) -> Option<&str> {
    let ray = camera_ray(&s.camera, s.width, s.height, pos);
    let mut best: Option<(f32, &str)> = None;
    for b in &s.scene.spheres {
        let oc = ray.o - b.center;
        let half_b = oc.dot(ray.d);
        let disc = half_b * half_b - (oc.length_squared() - b.radius * b.radius);
        if disc < 0.0 {
            continue;
        }
        let t = -half_b - disc.sqrt();
        if t > 0.0 && best.is_none_or(|(bt, _)| t < bt) {
            best = Some((t, &b.name));
        }
    }
    best.map(|(_, n)| n)
}

/// Per pixel, what a 9×9 grid of camera rays over the pixel grown by 1/4 pixel on each side
/// sees: `Some(true)` when every ray sees `object`, `Some(false)` when none does, `None` on
/// its edge. (The balls' outlines curve over several pixels, so a part of `object` that a
/// sample can reach inside the pixel reaches some ray of the grown grid.)
fn oracle(s: &Setup, object: &str) -> Vec<Option<bool>> {
    let mut v = Vec::new();
    for y in 0..s.height {
        for x in 0..s.width {
            let mut hits = 0;
            for j in 0..9 {
                for i in 0..9 {
                    let p = Vec2::new(x as f32, y as f32)
                        + Vec2::new(i as f32, j as f32) * (1.5 / 8.0)
                        - Vec2::splat(0.25);
                    hits += (seen(s, p) == Some(object)) as u32;
                }
            }
            v.push(match hits {
                81 => Some(true),
                0 => Some(false),
                _ => None,
            });
        }
    }
    v
}

#[test]
fn a_matte_from_the_manifest_isolates_each_object_and_material() {
    let s = setup(64);
    let opts = RenderOptions {
        threads: Some(2),
        mattes: vec![Kind::Object, Kind::Material],
        ..Default::default()
    };
    let (film, _) = render(&s, &opts).unwrap();
    let path = scratch::fresh("snell-cryptomatte-balls").join("balls.exr");
    let aovs = Aovs {
        crypto_object: true,
        crypto_material: true,
        ..Aovs::NONE
    };
    snell::output::exr::write_exr(&path, &film, aovs, true).unwrap();
    let alpha: Vec<f32> = film.beauty.iter().map(|p| p[3]).collect();

    let objects = read_type(&path, "CryptoObject");
    assert_eq!(objects.attrs["name"], "CryptoObject");
    assert_eq!(objects.attrs["hash"], "MurmurHash3_32");
    assert_eq!(objects.attrs["conversion"], "uint32_to_float32");
    assert_eq!(objects.ranks[0].len(), 6, "the default is 6 ranks");
    assert_eq!(
        objects.manifest.keys().collect::<Vec<_>>(),
        ["blue ball", "green ball", "red ball"]
    );
    for (name, id) in &objects.manifest {
        assert_eq!(*id, cryptomatte::id_of(name));
        assert!(f32::from_bits(*id).is_normal());
    }
    for name in ["red ball", "green ball", "blue ball"] {
        let m = matte(&objects, name);
        let truth = oracle(&s, name);
        let (mut inside, mut edge) = (0, 0);
        for (i, (&c, t)) in m.iter().zip(&truth).enumerate() {
            let (x, y) = (i % s.width as usize, i / s.width as usize);
            match t {
                Some(true) => {
                    assert_eq!(c, 1.0, "{name}: pixel {x},{y} is inside it");
                    inside += 1;
                }
                Some(false) => assert_eq!(c, 0.0, "{name}: pixel {x},{y} is outside it"),
                None => {
                    assert!((0.0..=1.0).contains(&c));
                    edge += (c > 0.0 && c < 1.0) as u32;
                }
            }
        }
        // Partial coverage happens, and only on the edge (the arms above).
        assert!(
            inside > 20 && edge > 10,
            "{name}: {inside} inside, {edge} partial"
        );
    }

    // Every pixel's coverages add up to the fraction of its samples that hit (the beauty's
    // alpha): 1 where the pixel is covered, less on the sky's edge, 0 on the sky.
    for (i, p) in objects.ranks.iter().enumerate() {
        let sum: f32 = p.iter().map(|(_, c)| c).sum();
        assert!(
            (sum - alpha[i]).abs() < 1e-6,
            "pixel {i}: Σ {sum} vs alpha {}",
            alpha[i]
        );
        if alpha[i] == 1.0 {
            assert!((sum - 1.0).abs() < 1e-6);
        }
        // Ranked by coverage.
        assert!(p.windows(2).all(|w| w[0].1 >= w[1].1), "pixel {i}: {p:?}");
    }
    assert!(alpha.iter().any(|&a| a > 0.0 && a < 1.0));

    // The material matte of the shared paint is the union of its two balls.
    let materials = read_type(&path, "CryptoMaterial");
    assert_eq!(
        materials.manifest.keys().collect::<Vec<_>>(),
        ["green paint", "red paint"]
    );
    let red = matte(&materials, "red paint");
    let (a, b) = (matte(&objects, "red ball"), matte(&objects, "blue ball"));
    for i in 0..red.len() {
        assert!((red[i] - (a[i] + b[i])).abs() < 1e-6, "pixel {i}");
    }
    assert_eq!(
        matte(&materials, "green paint"),
        matte(&objects, "green ball")
    );
}

#[test]
fn the_film_does_not_depend_on_the_thread_count() {
    let s = setup(16);
    let run = |threads| {
        let opts = RenderOptions {
            threads: Some(threads),
            mattes: vec![Kind::Object],
            ..Default::default()
        };
        render(&s, &opts).unwrap().0.mattes
    };
    assert_eq!(run(1), run(2));
}

#[test]
fn tiles_by_sample_batches_merge_to_the_single_render() {
    let d = scratch::fresh("snell-cryptomatte-farm");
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
        "crypto_object,crypto_material",
        "--cryptomatte-ranks",
        "4",
    ];
    let full = d.join("full.exr");
    snell(&[&base[..], &["-o", full.to_str().unwrap()]].concat());
    let (merged, log) = render_split_and_merge(&base, &d, 2, &["0..3", "3..8"]);
    let (a, _) = snell::output::exr::read_film(&full).unwrap();
    let (b, aovs) = snell::output::exr::read_film(&merged).unwrap();
    assert!(aovs.crypto_object && aovs.crypto_material && aovs.crypto_ranks == 4);
    assert_eq!(a.mattes.len(), 2);
    assert!(a.mattes[0].manifest.contains_key("mirror_sphere"));
    assert!(a.mattes[1].manifest.contains_key("glass"));
    // No pixel of a batch fills its 4 ranks here, so nothing is lost and the merge is exact.
    assert!(!log.contains("Cryptomatte"), "{log}");
    assert_eq!(a.mattes, b.mattes);
    // The written channels too, bit for bit.
    for t in ["CryptoObject", "CryptoMaterial"] {
        let (x, y) = (read_type(&full, t), read_type(&merged, t));
        assert_eq!(x.attrs, y.attrs);
        let bits = |r: &Read| -> Vec<(u32, u32)> {
            r.ranks
                .iter()
                .flatten()
                .map(|(i, c)| (i.to_bits(), c.to_bits()))
                .collect()
        };
        assert_eq!(bits(&x), bits(&y), "{t}");
    }
}

#[test]
fn help_lists_the_cryptomatte_layers() {
    let help = snell(&["render", "--help"]);
    for word in ["crypto_object", "crypto_material", "--cryptomatte-ranks"] {
        assert!(help.contains(word), "{word} missing from:\n{help}");
    }
}
